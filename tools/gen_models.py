#!/usr/bin/python3
"""Generate the NAO V6 H25 models from the repository's facts file (models/nao_facts.yaml).

Writes models/nao.urdf (read by libnaokick through urdfdom) and models/kick_scene.xml (the
MuJoCo 2.2 scene: robot, carpet, SPL ball, target marker) from ONE in-memory description, so
the two files always carry the same masses, CoMs, inertias, joint origins, axes and limits.

Usage: /usr/bin/python3 tools/gen_models.py [FACTS_YAML] [--out-dir DIR]
  FACTS_YAML defaults to <repo>/models/nao_facts.yaml, DIR to <repo>/models.

The output is deterministic (no timestamps, no absolute paths): running it twice on the same
facts file gives byte-identical files. Needs python3-yaml and python3-numpy (Debian's
/usr/bin/python3).
"""

import argparse
import hashlib
import math
import os
import sys

import numpy
import yaml

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_FACTS = os.path.join(REPO, "models", "nao_facts.yaml")
FACTS_NAME = "models/nao_facts.yaml"

# NAOqi joint order (include/naokick/joints.h). The MJCF writes the bodies depth-first in this
# order, so mjModel joint k+1 (after the free joint) is JointId k.
JOINT_ORDER = [
    "HeadYaw", "HeadPitch",
    "LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll", "LWristYaw", "LHand",
    "LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll",
    "RHipYawPitch", "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll",
    "RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll", "RWristYaw", "RHand",
]

# Grippers: the URDF's LHand/RHand joints need a moving child body; MuJoCo refuses a moving
# body without mass, so both models give it a negligible mass and inertia (identical values).
GRIPPER_MASS_KG = 1e-6
GRIPPER_INERTIA_KG_M2 = 1e-9  # diagonal; ~ a 1e-6 kg point spread over a few cm

# Foot: one box per foot (nao_facts.yaml discrepancies.foot_outline; size of the V6 URDF
# collision box), bottom on the sole plane z = -FootHeight.
FOOT_BOX_SIZE = (0.16, 0.09, 0.035)
FOOT_BOX_X = 0.0225
FOOT_BOX_Y_OUT = 0.0075  # outward: +y left foot, -y right foot

# Primitives of collision_primitives_v6 used in both models (the foot box replaces
# L/RAnkleRollBothCollision; L/RAnklePitchSphereCollision, a 5 cm sphere whose bottom is only
# 5 mm above the sole, is left out so that it never takes the foot's floor contact).
USED_PRIMITIVES = [
    "TorsoUpCollision", "TorsoUpBackCollision", "TorsoDownCollision", "TorsoDownBackCollision",
    "HeadPitchBothCollision",
    "LHipYawPitchCollision", "LHipPitchBothCollision", "LHipPitchMidCollision",
    "LKneePitchBothCollision", "LElbowRollBothCollision", "LElbowRollSphereCollision",
    "RHipYawPitchCollision", "RHipPitchBothCollision", "RHipPitchMidCollision",
    "RKneePitchBothCollision", "RElbowRollBothCollision", "RElbowRollSphereCollision",
]

# ---- MuJoCo scene parameters (each one justified where it is written into the scene) --------
TIMESTEP_S = 0.002
GRAVITY = -9.81
CONTACT_SOLREF = (0.02, 1.0)  # MuJoCo's default; 0.02 s >= 2 x timestep (0.004 s)
BALL_FLOOR_SOLIMP = (0.99, 0.999, 0.001)  # dmin, dmax, width [m]: see the ball-floor pair
FOOT_FRICTION = (1.0, 0.005, 0.0001)
FLOOR_FRICTION = (1.0, 0.005, 0.0001)
BALL_FRICTION = (0.5, 0.005)  # sliding, torsional; rolling from rolling_friction()
# joint dynamics: HULKs' NaoV6H25 MJCF (nao_facts.yaml discrepancies.mujoco_joint_dynamics); the facts have no
# per-motor identification (rotor inertia, friction: "Not found"), so all groups share them.
JOINT_DAMPING = 1.084
JOINT_ARMATURE = 0.045
JOINT_FRICTIONLOSS = 0.03
KP = {"legs": 150.0, "arms": 30.0, "head": 20.0}
# SPL ball (spl_ball): radius 0.05 m, mass 0.044 kg. Solid foam: 0.044 kg in 5.24e-4 m^3 is
# 84 kg/m^3, a uniform foam density, so I = 2/5 m r^2 (k = 2/5).
BALL_INERTIA_FACTOR = 0.4
BALL_START = (0.17, -0.05, 0.05)
TARGET_POS = (2.0, 0.0, 0.001)
# Rolling-friction calibration factor: MuJoCo's soft contact lets the ball sink slightly and
# its rolling friction acts on the contact, not exactly on the ideal rigid rolling model;
# the analytic coefficient is scaled by this factor, measured by test/sim_ball_roll_test.cc.
ROLLING_CALIBRATION = 1.0
# Leg-leg contacts (issue 11): the feet and shins of the left leg carry contype LEG_BIT, those of
# the right leg conaffinity LEG_BIT when this is on, so only left-right pairs can collide (never
# a foot with its own shin, which overlap at the ankle). On by default (models/: a kick whose legs
# touch shows it, e.g. the +-150 deg heel kicks); --no-leg-contacts writes a scene without them
# (no leg-leg pair; measured: about 8 % less time per closed-loop tick).
LEG_LEG_CONTACTS = True
LEG_BIT = 4
LEG_CONTACT_GEOMS = {"l": ["l_foot", "LKneePitchBothCollision"],
                     "r": ["r_foot", "RKneePitchBothCollision"]}


def contact_mix(geom_a, geom_b):
    """condim and the 5 friction coefficients MuJoCo 2.2 gives a dynamic contact of two geoms
    (both with the default solmix): the larger condim, the element-wise larger friction
    (sliding, torsional, rolling), sliding and rolling used for both tangent directions."""
    condim = max(geom_a["condim"], geom_b["condim"])
    f = [max(a, b) for a, b in zip(geom_a["friction"], geom_b["friction"])]
    return condim, [f[0], f[0], f[1], f[2], f[2]]


def fmt(x):
    """Shortest stable text for a float: 10 significant digits, no '-0'."""
    if isinstance(x, bool):
        raise TypeError("bool is not a number here")
    v = float(x)
    if not math.isfinite(v):
        raise ValueError(f"non-finite number {x!r}")
    if abs(v) < 1e-15:
        return "0"
    s = f"{v:.10g}"
    if "e" not in s and "." in s:
        s = s.rstrip("0").rstrip(".")
    return s


def vec(values):
    return " ".join(fmt(v) for v in values)


def die(msg):
    sys.stderr.write(f"gen_models.py: {msg}\n")
    sys.exit(2)


# ---------------------------------------------------------------------------------------------
# the robot description (shared by both writers)
# ---------------------------------------------------------------------------------------------
class Robot:
    def __init__(self, facts):
        self.facts = facts
        self.links = {}
        for link in facts["links"]["list"]:
            self.links[link["name"]] = {
                "mass": float(link["mass"]),
                "com": [float(c) for c in link["com"]],
                "inertia": {k: float(v) for k, v in link["inertia_about_com"].items()},
            }
        head = facts["links"]["v6_head_override"]
        self.links[head["name"]] = {
            "mass": float(head["mass"]),
            "com": [float(c) for c in head["com"]],
            "inertia": {k: float(v) for k, v in head["inertia_about_com"].items()},
        }
        for g in ("l_gripper", "r_gripper"):
            i = GRIPPER_INERTIA_KG_M2
            self.links[g] = {"mass": GRIPPER_MASS_KG, "com": [0.0, 0.0, 0.0],
                             "inertia": {"ixx": i, "iyy": i, "izz": i,
                                         "ixy": 0.0, "ixz": 0.0, "iyz": 0.0}}

        by_name = {j["name"]: j for j in facts["joints"]["list"]}
        missing = [n for n in JOINT_ORDER if n not in by_name]
        if missing:
            die(f"facts file lacks joints {missing}")
        self.joints = []
        for name in JOINT_ORDER:
            j = by_name[name]
            origin = [float(v) for v in j["origin_xyz_in_parent"]]
            if name == "RHand":
                # nao_facts.yaml discrepancies.hand_offset_z: the ros V5 URDF's 0.01213 is a typo; the docs and
                # the V6 URDF use HandOffsetZ = 0.01231 on both sides.
                origin[2] = -float(facts["kinematics"]["recommended"]["HandOffsetZ"])
            stall = j["motor_v6"]["derived_stall_torque_Nm"]
            self.joints.append({
                "name": name,
                "parent": j["parent_link"],
                "child": j["child_link"],
                "origin": origin,
                "axis": [float(v) for v in j["axis"]],
                "lower": float(j["range_rad"]["lower"]),
                "upper": float(j["range_rad"]["upper"]),
                "velocity": float(j["max_velocity_rad_s"]),
                "effort": float(j["effort_limit_Nm_urdf"]),
                "stall": float(stall),
                "mimic": j.get("coupling", {}).get("mimics"),
            })
        for j in self.joints:
            for end in ("parent", "child"):
                if j[end] not in self.links:
                    die(f"joint {j['name']}: {end} link '{j[end]}' has no mass entry")
        self.children = {}
        for j in self.joints:
            self.children.setdefault(j["parent"], []).append(j)
        self.joint_by_name = {j["name"]: j for j in self.joints}
        self.joint_by_child = {j["child"]: j for j in self.joints}

        self.foot_height = float(facts["kinematics"]["recommended"]["FootHeight"])
        self._check_torso_height()
        self.primitives = self._collision_primitives()
        self._check_inertias()

    def total_mass(self):
        return sum(link["mass"] for link in self.links.values())

    def group(self, joint_name):
        if joint_name.startswith("Head"):
            return "head"
        if any(k in joint_name for k in ("Hip", "Knee", "Ankle")):
            return "legs"
        return "arms"

    def _check_torso_height(self):
        # zero pose: torso origin above the sole plane = hip depth + thigh + tibia + foot height
        z = 0.0
        link = "l_ankle"
        while link != "torso":
            j = self.joint_by_child[link]
            z += j["origin"][2]
            link = j["parent"]
        self.torso_height = -z + self.foot_height
        derived = float(self.facts["kinematics"]["derived"]["torso_origin_height_straight_legs"])
        if abs(self.torso_height - derived) > 1e-9:
            die(f"torso height {self.torso_height} != facts derived value {derived}")

    def _check_inertias(self):
        for name, link in self.links.items():
            i = link["inertia"]
            m = numpy.array([[i["ixx"], i["ixy"], i["ixz"]], [i["ixy"], i["iyy"], i["iyz"]],
                             [i["ixz"], i["iyz"], i["izz"]]])
            # positive definite (Cholesky exists) and the triangle inequality MuJoCo checks
            try:
                numpy.linalg.cholesky(m)
            except numpy.linalg.LinAlgError:
                die(f"link {name}: inertia not positive definite")
            a, b, c = i["ixx"], i["iyy"], i["izz"]
            if a + b < c or a + c < b or b + c < a:
                die(f"link {name}: inertia violates the triangle inequality")

    def _collision_primitives(self):
        """Primitives per link: dicts with type, centre (link frame) and size/axis."""
        joint_child = {j["name"]: j["child"] for j in self.joints}
        joint_child["Torso"] = "torso"
        prims = {}
        listed = {p["name"]: p for p in self.facts["collision_primitives_v6"]["list"]}
        for name in USED_PRIMITIVES:
            if name not in listed:
                die(f"collision primitive {name} missing in the facts file")
            p = listed[name]
            link = joint_child[p["attached_to"]]
            entry = {"name": name, "type": p["type"],
                     "center": [float(v) for v in p["center_rel_joint"]],
                     "radius": float(p["radius"])}
            if p["type"] == "cylinder":
                axis = [float(v) for v in p["axis_torso"]]
                norm = math.sqrt(sum(v * v for v in axis))
                entry["axis"] = [v / norm for v in axis]
                entry["length"] = float(p["length"])
            elif p["type"] != "sphere":
                die(f"primitive {name}: unexpected type {p['type']}")
            prims.setdefault(link, []).append(entry)
        return prims

    def foot_box(self, side):
        sign = 1.0 if side == "l" else -1.0
        return {"size": FOOT_BOX_SIZE,
                "center": [FOOT_BOX_X, sign * FOOT_BOX_Y_OUT,
                           -self.foot_height + FOOT_BOX_SIZE[2] / 2.0]}


def rpy_z_to(axis):
    """URDF rpy (R = Rz(0) Ry(p) Rx(r)) that turns +z into the unit vector `axis`."""
    ax, ay, az = axis
    roll = -math.asin(max(-1.0, min(1.0, ay)))
    pitch = math.atan2(ax, az) if abs(ax) + abs(az) > 1e-12 else 0.0
    return [roll, pitch, 0.0]


def header(robot, what, facts_sha):
    lines = [
        f"{what}",
        "NAO V6 H25: V5 links (links.list) + V6 head (links.v6_head_override).",
        f"GENERATED by tools/gen_models.py from {FACTS_NAME} (sha256 {facts_sha[:16]}).",
        "Do not edit by hand: change the facts or the generator and re-run it.",
        "Sources of every number: the 'source' fields of that facts file; where sources disagree,",
        "its 'discrepancies' section says which value is used.",
        "Inertias are tensors about the link CoM (inertia_about_com), in link axes.",
        "Joint ranges: range_rad (URDF V5); velocity: max_velocity_rad_s.",
        "RHand joint z offset: HandOffsetZ 0.01231 on both sides (discrepancies.hand_offset_z).",
        f"Robot mass {fmt(robot.total_mass())} kg = V6 link sum "
        f"{fmt(robot.facts['total_mass']['V6_sum_of_links'])} kg + 2 grippers of "
        f"{fmt(GRIPPER_MASS_KG)} kg.",
    ]
    return lines


# ---------------------------------------------------------------------------------------------
# URDF
# ---------------------------------------------------------------------------------------------
def urdf_inertial(link, ind):
    i = link["inertia"]
    return [
        f"{ind}<inertial>",
        f"{ind}  <origin xyz=\"{vec(link['com'])}\" rpy=\"0 0 0\"/>",
        f"{ind}  <mass value=\"{fmt(link['mass'])}\"/>",
        f"{ind}  <inertia ixx=\"{fmt(i['ixx'])}\" ixy=\"{fmt(i['ixy'])}\" ixz=\"{fmt(i['ixz'])}\" "
        f"iyy=\"{fmt(i['iyy'])}\" iyz=\"{fmt(i['iyz'])}\" izz=\"{fmt(i['izz'])}\"/>",
        f"{ind}</inertial>",
    ]


def write_urdf(robot, facts_sha):
    out = ["<!--"]
    out += ["  " + line for line in header(robot, "models/nao.urdf: the NAO for libnaokick "
                                                  "(urdfdom).", facts_sha)]
    out += [
        "  Gripper links l_gripper/r_gripper: mass 1e-06 kg, inertia 1e-09 kg m^2 (so that",
        "  MuJoCo accepts the moving body; same values in kick_scene.xml).",
        "  Sole frames l_sole/r_sole: FootHeight 0.04519 below the ankle (discrepancies.foot_height).",
        "  FSR frames LFsrFL_frame ... RFsrRR_frame (massless, fixed to the ankle): the foot",
        "  pressure sensors at foot.fsr_positions_ankle_frame; the library reads their x/y.",
        "  Foot collision box 0.16 x 0.09 x 0.035 with its bottom on the sole plane: the library",
        "  reads the sole outline (x/y size and centre) from it. Other collisions are the NAOqi",
        "  primitives of collision_primitives_v6 (torso axes; cylinders along their axis).",
        "-->",
        "<robot name=\"NaoH25V60\">",
    ]

    def emit_link(name):
        link = robot.links[name]
        out.append(f"  <link name=\"{name}\">")
        out.extend(urdf_inertial(link, "    "))
        if name in ("l_ankle", "r_ankle"):
            box = robot.foot_box(name[0])
            out.extend([
                "    <collision name=\"%s\">" % ("l_foot" if name == "l_ankle" else "r_foot"),
                f"      <origin xyz=\"{vec(box['center'])}\" rpy=\"0 0 0\"/>",
                f"      <geometry><box size=\"{vec(box['size'])}\"/></geometry>",
                "    </collision>",
            ])
        for p in robot.primitives.get(name, []):
            rpy = rpy_z_to(p["axis"]) if p["type"] == "cylinder" else [0.0, 0.0, 0.0]
            if p["type"] == "cylinder":
                geo = f"<cylinder radius=\"{fmt(p['radius'])}\" length=\"{fmt(p['length'])}\"/>"
            else:
                geo = f"<sphere radius=\"{fmt(p['radius'])}\"/>"
            out.extend([
                f"    <collision name=\"{p['name']}\">",
                f"      <origin xyz=\"{vec(p['center'])}\" rpy=\"{vec(rpy)}\"/>",
                f"      <geometry>{geo}</geometry>",
                "    </collision>",
            ])
        out.append("  </link>")

    def emit_joint(j):
        out.append(f"  <joint name=\"{j['name']}\" type=\"revolute\">")
        out.append(f"    <parent link=\"{j['parent']}\"/>")
        out.append(f"    <child link=\"{j['child']}\"/>")
        out.append(f"    <origin xyz=\"{vec(j['origin'])}\" rpy=\"0 0 0\"/>")
        out.append(f"    <axis xyz=\"{vec(j['axis'])}\"/>")
        out.append(f"    <limit lower=\"{fmt(j['lower'])}\" upper=\"{fmt(j['upper'])}\" "
                   f"effort=\"{fmt(j['effort'])}\" velocity=\"{fmt(j['velocity'])}\"/>")
        if j["mimic"]:
            out.append(f"    <mimic joint=\"{j['mimic']}\" multiplier=\"1\" offset=\"0\"/>")
        out.append("  </joint>")

    # depth-first in NAOqi order: every link follows the joint that creates it
    def walk(link_name):
        emit_link(link_name)
        for j in robot.children.get(link_name, []):
            emit_joint(j)
            walk(j["child"])
        if link_name in ("l_ankle", "r_ankle"):
            side = link_name[0]
            sole = f"{side}_sole"
            out.append(f"  <joint name=\"{side.upper()}Leg_sole_joint\" type=\"fixed\">")
            out.append(f"    <parent link=\"{link_name}\"/>")
            out.append(f"    <child link=\"{sole}\"/>")
            out.append(f"    <origin xyz=\"0 0 {fmt(-robot.foot_height)}\" rpy=\"0 0 0\"/>")
            out.append("  </joint>")
            out.append(f"  <link name=\"{sole}\"/>")
            fsr = robot.facts["foot"]["fsr_positions_ankle_frame"]
            table = fsr["left" if side == "l" else "right"]
            for key in ("FL", "FR", "RL", "RR"):
                xy = table[key]
                frame = f"{side.upper()}Fsr{key}_frame"
                out.append(f"  <joint name=\"{frame}_joint\" type=\"fixed\">")
                out.append(f"    <parent link=\"{link_name}\"/>")
                out.append(f"    <child link=\"{frame}\"/>")
                out.append(f"    <origin xyz=\"{vec([xy[0], xy[1], float(fsr['z'])])}\" rpy=\"0 0 0\"/>")
                out.append("  </joint>")
                out.append(f"  <link name=\"{frame}\"/>")

    walk("torso")
    out.append("</robot>")
    return "\n".join(out) + "\n"


# ---------------------------------------------------------------------------------------------
# MJCF
# ---------------------------------------------------------------------------------------------
def look_at_xyaxes(pos, target, up=(0.0, 0.0, 1.0)):
    """MuJoCo camera xyaxes for a camera at pos looking at target (camera looks along -z)."""
    f = [t - p for p, t in zip(pos, target)]
    n = math.sqrt(sum(v * v for v in f))
    f = [v / n for v in f]
    # x = f x up, y = x x f
    x = [f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]]
    n = math.sqrt(sum(v * v for v in x))
    x = [v / n for v in x]
    y = [x[1] * f[2] - x[2] * f[1], x[2] * f[0] - x[0] * f[2], x[0] * f[1] - x[1] * f[0]]
    return x + y


def rolling_friction(facts):
    """Rolling-friction coefficient [m] for a ball decelerating at spl_ball's stated value.

    A ball rolling without slip with rolling-resistance torque tau = mu_r N (MuJoCo's rolling
    friction, N = m g) obeys m a = -F and I a / r = F r - tau, so
        a = mu_r g / (r (1 + k)),  I = k m r^2,  hence  mu_r = a r (1 + k) / g.
    """
    a = float(facts["spl_ball"]["rolling_deceleration_bhuman_m_s2"])
    r = float(facts["spl_ball"]["diameter"]) / 2.0
    return a * r * (1.0 + BALL_INERTIA_FACTOR) / abs(GRAVITY) * ROLLING_CALIBRATION


def write_mjcf(robot, facts_sha):
    facts = robot.facts
    ball_r = float(facts["spl_ball"]["diameter"]) / 2.0
    ball_m = float(facts["spl_ball"]["mass"])
    ball_i = BALL_INERTIA_FACTOR * ball_m * ball_r * ball_r
    decel = float(facts["spl_ball"]["rolling_deceleration_bhuman_m_s2"])
    mu_roll = rolling_friction(facts)
    # contact properties of the geoms that take part in the explicit pairs
    contact_geoms = {
        "floor": {"condim": 3, "friction": FLOOR_FRICTION},
        "l_foot": {"condim": 3, "friction": FOOT_FRICTION},
        "r_foot": {"condim": 3, "friction": FOOT_FRICTION},
        "ball": {"condim": 6, "friction": BALL_FRICTION[:2] + (mu_roll,)},
    }

    out = ["<!--"]
    out += ["  " + line for line in header(robot, "models/kick_scene.xml: MuJoCo 2.2.2 scene "
                                                  "(NAO, carpet, SPL ball, target).", facts_sha)]
    out += [
        "  Same bodies as the URDF links, same joint names; bodies are written depth-first in",
        "  the NAOqi joint order, so qpos[7 + k] / qvel[6 + k] is JointId k (joints.h) and",
        "  joint 0 is the torso free joint 'root'.",
        f"  Timestep {fmt(TIMESTEP_S)} s: 5 steps per 10 ms engine tick; contact solref "
        f"{fmt(CONTACT_SOLREF[0])} s >= 2 x timestep,",
        "  and the stiffest loop (legs, kp 150 on armature 0.045 + link inertia) has",
        "  omega dt = sqrt(150/0.05) x 0.002 = 0.11, well inside explicit-Euler stability.",
        "  Speed (README, Results): a sparse constraint Jacobian (26 of the about 47 rows are the",
        "  joints' frictionloss, one dof each, which the dense J'DJ handled as full rows), and",
        "  contacts only through the explicit pairs of <contact> (feet-floor, ball-floor,",
        "  feet-ball): every geom has contype 0 / conaffinity 0 apart from the leg-leg bits, so",
        "  MuJoCo's broad phase has nothing to pair (in the runs of the README table no other",
        "  robot geom touched the floor or the ball: with the automatic contacts limited",
        "  to these geoms the CSVs were byte-identical). Sparse Jacobian and pairs change the",
        "  order of sums: CSVs differ in the 9th-10th digit, kick outcomes by < 1e-6.",
        "  Timestep, integrator, cone and solver are unchanged: a 2.5 or 5 ms step changed the",
        "  kicks' ball distances by up to 8 and 17 %, a pyramidal cone the side kick's by 127 %,",
        "  'implicit' doubled the cost of a step; Newton needs about 2 iterations a step.",
        "-->",
        "<mujoco model=\"naokick_kick_scene\">",
        "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>",
        f"  <option timestep=\"{fmt(TIMESTEP_S)}\" gravity=\"0 0 {fmt(GRAVITY)}\" "
        "integrator=\"Euler\" cone=\"elliptic\" jacobian=\"sparse\"/>",
        "  <size nconmax=\"200\" njmax=\"1000\"/>",
        "  <statistic center=\"0.6 0 0.25\" extent=\"1.2\"/>",
        "  <visual>",
        "    <global offwidth=\"1280\" offheight=\"720\" azimuth=\"135\" elevation=\"-20\"/>",
        "    <headlight ambient=\"0.3 0.3 0.3\" diffuse=\"0.5 0.5 0.5\" specular=\"0 0 0\"/>",
        "    <quality shadowsize=\"4096\"/>",
        "  </visual>",
        "",
        "  <asset>",
        "    <!-- green carpet with a white line every 1 m (checker edge marks) -->",
        "    <texture name=\"carpet\" type=\"2d\" builtin=\"checker\" width=\"512\" height=\"512\"",
        "             rgb1=\"0.13 0.45 0.15\" rgb2=\"0.13 0.45 0.15\" mark=\"edge\" "
        "markrgb=\"1 1 1\"/>",
        "    <material name=\"carpet\" texture=\"carpet\" texuniform=\"true\" texrepeat=\"0.5 0.5\"",
        "              reflectance=\"0\"/>",
        "    <texture name=\"ball\" type=\"cube\" builtin=\"checker\" width=\"64\" height=\"64\"",
        "             rgb1=\"1 1 1\" rgb2=\"0.1 0.1 0.1\"/>",
        "    <material name=\"ball\" texture=\"ball\"/>",
        "    <material name=\"shell\" rgba=\"0.92 0.92 0.92 1\"/>",
        "    <material name=\"joint_part\" rgba=\"0.35 0.35 0.4 1\"/>",
        "    <material name=\"foot\" rgba=\"0.25 0.25 0.3 1\"/>",
        "    <material name=\"target\" rgba=\"0.9 0.1 0.1 1\"/>",
        "  </asset>",
        "",
        "  <default>",
        "    <!-- geoms take part in no automatic contact (contype 0 / conaffinity 0): the",
        "         contacts are the explicit pairs of <contact>, plus left-right leg pairs (feet",
        "         and shins; tools/gen_models.py --no-leg-contacts leaves them out) -->",
        f"    <geom contype=\"0\" conaffinity=\"0\" condim=\"3\" friction=\"{vec(FOOT_FRICTION)}\"",
        f"          solref=\"{vec(CONTACT_SOLREF)}\" material=\"shell\"/>",
        "    <site size=\"0.005\" group=\"4\" rgba=\"1 0.5 0 1\"/>",
        "    <joint type=\"hinge\" limited=\"true\"/>",
        "    <position ctrllimited=\"true\" forcelimited=\"true\"/>",
        f"    <!-- joint dynamics for every group: damping {fmt(JOINT_DAMPING)} N m s/rad, "
        f"armature {fmt(JOINT_ARMATURE)} kg m^2,",
        f"         frictionloss {fmt(JOINT_FRICTIONLOSS)} N m (HULKs' NaoV6H25 MJCF, "
        "discrepancies.mujoco_joint_dynamics).",
        "         kp per group [N m/rad]:",
        f"         legs {fmt(KP['legs'])}: standing the ankles/hips carry about M g x 2 cm = "
        "1 N m, one-leg",
        "           support about M g x 5 cm = 2.6 N m, i.e. 1 deg of error at kp 150; the",
        "           V6 stall torques (8.5 / 13.1 N m, forcerange) cap it.",
        f"         arms {fmt(KP['arms'])}: an arm held forward needs about 0.55 N m at the "
        "shoulder (0.58 kg",
        "           at 0.1 m), about 1 deg of error; stall 2.1-3.4 N m.",
        f"         head {fmt(KP['head'])}: the head CoM is nearly over its axes (torque near 0).",
        "         The hands use the arm class (their 0..1 'angle' is an open fraction). -->",
    ]
    for grp in ("legs", "arms", "head"):
        out += [
            f"    <default class=\"{grp}\">",
            f"      <joint damping=\"{fmt(JOINT_DAMPING)}\" armature=\"{fmt(JOINT_ARMATURE)}\" "
            f"frictionloss=\"{fmt(JOINT_FRICTIONLOSS)}\"/>",
            f"      <position kp=\"{fmt(KP[grp])}\"/>",
            "    </default>",
        ]
    out += [
        "    <default class=\"visual\">",
        "      <geom contype=\"0\" conaffinity=\"0\" group=\"1\" material=\"joint_part\"/>",
        "    </default>",
        "  </default>",
        "",
        "  <worldbody>",
        "    <light name=\"sun\" directional=\"true\" pos=\"0 0 4\" dir=\"0.2 0.3 -1\" "
        "diffuse=\"0.7 0.7 0.7\"",
        "           specular=\"0.1 0.1 0.1\" castshadow=\"true\"/>",
        "    <light name=\"fill\" directional=\"true\" pos=\"0 0 4\" dir=\"-0.3 -0.2 -1\" "
        "diffuse=\"0.3 0.3 0.3\"",
        "           specular=\"0 0 0\" castshadow=\"false\"/>",
        "    <!-- carpet: 10 x 8 m plane, sliding friction 1; contacts through <contact> -->",
        "    <geom name=\"floor\" type=\"plane\" size=\"5 4 0.05\" material=\"carpet\" "
        "contype=\"0\" conaffinity=\"0\"",
        f"          condim=\"3\" friction=\"{vec(FLOOR_FRICTION)}\"/>",
    ]
    side_pos = (0.4, 2.2, 0.45)
    top_pos = (0.8, 0.0, 3.2)
    out.append(f"    <camera name=\"side\" pos=\"{vec(side_pos)}\" "
               f"xyaxes=\"{vec(look_at_xyaxes(side_pos, (0.4, 0.0, 0.2)))}\" fovy=\"45\"/>")
    out.append(f"    <camera name=\"top\" pos=\"{vec(top_pos)}\" "
               f"xyaxes=\"0 -1 0 1 0 0\" fovy=\"45\"/>")

    # ---- the robot
    def inertial(link, ind):
        i = link["inertia"]
        return (f"{ind}<inertial pos=\"{vec(link['com'])}\" mass=\"{fmt(link['mass'])}\" "
                f"fullinertia=\"{vec([i['ixx'], i['iyy'], i['izz'], i['ixy'], i['ixz'], i['iyz']])}"
                f"\"/>")

    fsr = facts["foot"]["fsr_positions_ankle_frame"]
    fsr_z = float(fsr["z"])

    def leg_bits(geom):
        for side, names in LEG_CONTACT_GEOMS.items():
            if geom in names:
                if side == "l":
                    return f" contype=\"{LEG_BIT}\" conaffinity=\"0\""
                return f" contype=\"0\" conaffinity=\"{LEG_BIT if LEG_LEG_CONTACTS else 0}\""
        return ""

    def collision_geoms(name, ind):
        lines = []
        if name in ("l_ankle", "r_ankle"):
            box = robot.foot_box(name[0])
            half = [s / 2.0 for s in box["size"]]
            geom = "l_foot" if name == "l_ankle" else "r_foot"
            lines.append(f"{ind}<geom name=\"{geom}\" type=\"box\" size=\"{vec(half)}\" "
                         f"pos=\"{vec(box['center'])}\"{leg_bits(geom)} material=\"foot\"/>")
        for p in robot.primitives.get(name, []):
            if p["type"] == "sphere":
                lines.append(f"{ind}<geom name=\"{p['name']}\" type=\"sphere\" "
                             f"size=\"{fmt(p['radius'])}\" pos=\"{vec(p['center'])}\"/>")
            else:
                # capsule with the cylinder's overall extent: segment = length - 2 r
                half_seg = max(p["length"] / 2.0 - p["radius"], 0.0)
                a = [p["center"][k] - half_seg * p["axis"][k] for k in range(3)]
                b = [p["center"][k] + half_seg * p["axis"][k] for k in range(3)]
                lines.append(f"{ind}<geom name=\"{p['name']}\" type=\"capsule\" "
                             f"size=\"{fmt(p['radius'])}\" fromto=\"{vec(a + b)}\""
                             f"{leg_bits(p['name'])}/>")
        return lines

    def visual_geoms(name, ind):
        # non-colliding, massless shapes so that the links without primitives show up
        shapes = {
            "Neck": "type=\"cylinder\" size=\"0.02 0.02\" pos=\"0 0 -0.02\"",
            "LShoulder": "type=\"sphere\" size=\"0.03\"",
            "RShoulder": "type=\"sphere\" size=\"0.03\"",
            "LBicep": "type=\"capsule\" size=\"0.028\" fromto=\"0.01 0 0 0.095 0.015 0\"",
            "RBicep": "type=\"capsule\" size=\"0.028\" fromto=\"0.01 0 0 0.095 -0.015 0\"",
            "LElbow": "type=\"sphere\" size=\"0.025\"",
            "RElbow": "type=\"sphere\" size=\"0.025\"",
            "l_wrist": "type=\"box\" size=\"0.035 0.02 0.025\" pos=\"0.035 0 0\"",
            "r_wrist": "type=\"box\" size=\"0.035 0.02 0.025\" pos=\"0.035 0 0\"",
            "LAnklePitch": "type=\"sphere\" size=\"0.03\"",
            "RAnklePitch": "type=\"sphere\" size=\"0.03\"",
        }
        if name not in shapes:
            return []
        return [f"{ind}<geom class=\"visual\" {shapes[name]}/>"]

    def sites(name, ind):
        lines = []
        if name == "torso":
            acc = next(s for s in facts["sensors_frames"]["list"] if s["name"] == "Accelerometer")
            lines.append(f"{ind}<site name=\"imu\" pos=\"{vec(acc['xyz'])}\"/>")
        if name in ("l_ankle", "r_ankle"):
            side = name[0]
            lines.append(f"{ind}<site name=\"{side}_sole\" pos=\"0 0 {fmt(-robot.foot_height)}\"/>")
            table = fsr["left" if side == "l" else "right"]
            for key in ("FL", "FR", "RL", "RR"):
                xy = table[key]
                lines.append(f"{ind}<site name=\"{side.upper()}Fsr{key}\" "
                             f"pos=\"{vec([xy[0], xy[1], fsr_z])}\"/>")
        return lines

    def body(name, joint, depth):
        ind = "  " * depth
        pos = joint["origin"] if joint else [0.0, 0.0, robot.torso_height]
        out.append(f"{ind}<body name=\"{name}\" pos=\"{vec(pos)}\">")
        inner = ind + "  "
        if joint is None:
            out.append(f"{inner}<freejoint name=\"root\"/>")
        else:
            out.append(f"{inner}<joint name=\"{joint['name']}\" class=\"{robot.group(joint['name'])}\" "
                       f"axis=\"{vec(joint['axis'])}\" "
                       f"range=\"{fmt(joint['lower'])} {fmt(joint['upper'])}\"/>")
        out.append(inertial(robot.links[name], inner))
        out.extend(collision_geoms(name, inner))
        out.extend(visual_geoms(name, inner))
        out.extend(sites(name, inner))
        for j in robot.children.get(name, []):
            body(j["child"], j, depth + 1)
        out.append(f"{ind}</body>")

    out.append("")
    out.append(f"    <!-- zero pose: torso origin at the facts' derived height "
               f"{fmt(robot.torso_height)} m, soles on the floor -->")
    body("torso", None, 2)

    # ---- ball and target
    out += [
        "",
        f"    <!-- SPL ball (spl_ball): radius {fmt(ball_r)} m, mass {fmt(ball_m)} kg, solid foam "
        f"I = 2/5 m r^2 = {fmt(ball_i)} kg m^2.",
        "         condim 6 adds torsional and rolling friction to ball contacts. The rolling",
        f"         coefficient {fmt(mu_roll)} m gives the stated rolling deceleration "
        f"{fmt(decel)} m/s^2",
        "         (spl_ball.rolling_deceleration_bhuman_m_s2): a = mu_r g / (r (1 + 2/5)),",
        "         measured by test/sim_ball_roll_test.cc. Friction combines by max, so the floor's",
        "         sliding 1 applies to ball-floor contacts. -->",
        f"    <body name=\"ball\" pos=\"{vec(BALL_START)}\">",
        "      <freejoint name=\"ball_root\"/>",
        f"      <inertial pos=\"0 0 0\" mass=\"{fmt(ball_m)}\" "
        f"diaginertia=\"{vec([ball_i] * 3)}\"/>",
        f"      <geom name=\"ball\" type=\"sphere\" size=\"{fmt(ball_r)}\" material=\"ball\" "
        "contype=\"0\" conaffinity=\"0\"",
        f"            condim=\"6\" friction=\"{vec(contact_geoms['ball']['friction'])}\"/>",
        "    </body>",
        "",
        "    <!-- kick target marker (moved by the simulation), never collides -->",
        f"    <body name=\"target\" mocap=\"true\" pos=\"{vec(TARGET_POS)}\">",
        "      <geom name=\"target\" type=\"cylinder\" size=\"0.08 0.001\" material=\"target\" "
        "contype=\"0\" conaffinity=\"0\"/>",
        "    </body>",
        "  </worldbody>",
        "",
        "  <contact>",
        "    <!-- the only contacts the plant needs. condim and friction are what MuJoCo's",
        "         automatic contact of the two geoms would get (larger condim, element-wise",
        "         larger friction), so the ball's rolling friction acts on ball-floor and",
        "         ball-foot contacts as before; geom1/geom2 in the automatic contacts' order -->",
    ]
    for g1, g2 in (("floor", "l_foot"), ("floor", "r_foot"), ("floor", "ball"),
                   ("ball", "l_foot"), ("ball", "r_foot")):
        condim, fr = contact_mix(contact_geoms[g1], contact_geoms[g2])
        # ball-floor: the default impedance (solimp 0.9 0.95) leaves the rolling friction so
        # soft that below ~0.3 m/s it acts like viscous drag and the ball creeps for 15 s
        # (launched at 1 m/s: rest at 2.82 m after 18 s instead of the ~1.99 m of constant
        # deceleration). With d = 0.99..0.999 it rolls to rest as Coulomb rolling friction
        # predicts (1.988 m after 6.1 s; test/sim_ball_roll_test.cc). Other pairs unchanged.
        solimp = f" solimp=\"{vec(BALL_FLOOR_SOLIMP)}\"" if (g1, g2) == ("floor", "ball") else ""
        out.append(f"    <pair geom1=\"{g1}\" geom2=\"{g2}\" condim=\"{condim}\" "
                   f"friction=\"{vec(fr)}\" solref=\"{vec(CONTACT_SOLREF)}\"{solimp}/>")
    out += [
        "  </contact>",
        "",
        "  <equality>",
        "    <!-- one motor drives both hip yaw-pitch joints: q_RHipYawPitch = q_LHipYawPitch -->",
        "    <joint name=\"hip_yaw_pitch_coupling\" joint1=\"RHipYawPitch\" joint2=\"LHipYawPitch\" "
        "polycoef=\"0 1 0 0 0\"",
        "           solref=\"0.004 1\"/>",
        "  </equality>",
        "",
        "  <actuator>",
        "    <!-- position servos named like their joints (25: RHipYawPitch follows the left",
        "         joint through the equality), ctrlrange = joint range, forcerange = +-V6 stall",
        "         torque (motor_v6.derived_stall_torque_Nm; discrepancies.velocities_and_torques) -->",
    ]
    for j in robot.joints:
        if j["mimic"]:
            continue
        out.append(f"    <position name=\"{j['name']}\" joint=\"{j['name']}\" "
                   f"class=\"{robot.group(j['name'])}\" "
                   f"ctrlrange=\"{fmt(j['lower'])} {fmt(j['upper'])}\" "
                   f"forcerange=\"{fmt(-j['stall'])} {fmt(j['stall'])}\"/>")
    out += [
        "  </actuator>",
        "",
        "  <sensor>",
        "    <framequat name=\"imu_quat\" objtype=\"site\" objname=\"imu\"/>",
        "    <gyro name=\"imu_gyro\" site=\"imu\"/>",
        "    <accelerometer name=\"imu_acc\" site=\"imu\"/>",
        "  </sensor>",
        "</mujoco>",
    ]
    return "\n".join(out) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("facts", nargs="?", default=DEFAULT_FACTS,
                        help="facts file (default: <repo>/models/nao_facts.yaml)")
    parser.add_argument("--out-dir", default=os.path.join(REPO, "models"),
                        help="output directory (default: <repo>/models)")
    parser.add_argument("--no-leg-contacts", action="store_true",
                        help="no left-right contacts of the feet and shins (issue 11: models/ has them)")
    args = parser.parse_args()
    global LEG_LEG_CONTACTS
    LEG_LEG_CONTACTS = not args.no_leg_contacts
    try:
        with open(args.facts, "rb") as f:
            raw = f.read()
    except OSError as e:
        die(f"cannot read the facts file '{args.facts}': {e.strerror}")
    facts = yaml.safe_load(raw)
    sha = hashlib.sha256(raw).hexdigest()
    robot = Robot(facts)
    expected = float(facts["total_mass"]["V6_sum_of_links"])
    links_only = robot.total_mass() - 2 * GRIPPER_MASS_KG
    if abs(links_only - expected) > 1e-6:
        die(f"link masses sum to {links_only} kg, facts say V6_sum_of_links {expected} kg")
    os.makedirs(args.out_dir, exist_ok=True)
    for name, text in (("nao.urdf", write_urdf(robot, sha)),
                       ("kick_scene.xml", write_mjcf(robot, sha))):
        path = os.path.join(args.out_dir, name)
        with open(path, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
        print(f"wrote {path}")
    print(f"robot mass {robot.total_mass():.8f} kg, torso height {robot.torso_height:.5f} m, "
          f"ball rolling friction {rolling_friction(facts):.6g} m")


if __name__ == "__main__":
    main()
