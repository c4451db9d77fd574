// KickEngine: the facade over a full kick with the robot following its commands exactly
// (kinematic loop): phase sequence, limits and rate limits on every output, the kicking foot
// reaching the ball along the kick direction, re-planning, bad input, determinism.
#include "naokick/kick_engine.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "naokick/kick_state_machine.h"
#include "naokick/robot_model.h"

namespace naokick {
namespace {

const std::string kUrdf = std::string(NAOKICK_MODEL_DIR) + "/nao.urdf";

class KickEngineTest : public ::testing::Test {
 protected:
  KickEngineConfig config_;
  KickEngine engine_{config_, kUrdf};

  // a robot that follows the commands exactly, with its weight on the feet as planned: on both
  // feet evenly, or, after `last` lifted a foot, all on the other one.
  RobotState StateFrom(const JointArray& q, std::uint64_t tick, const JointCommand* last = nullptr) const {
    RobotState s;
    s.tick = tick;
    s.time_s = 0.01 * static_cast<double>(tick);
    s.joint_angles_rad = q;
    s.fsr_n.fill(13.0);
    const bool in_air = last != nullptr && last->phase >= Phase::kLift && last->phase <= Phase::kPutDown;
    if (in_air) {
      const std::size_t lifted = last->kick_left ? 0 : 4;  // FSR order: left foot's four, then the right's
      for (std::size_t i = 0; i < 8; ++i) s.fsr_n[i] = i >= lifted && i < lifted + 4 ? 0.0 : 26.0;
    }
    return s;
  }

  KickRequest Kick(double bx, double by, double tx, double ty) const {
    KickRequest r;
    r.action = KickAction::kKick;
    r.ball_m = {bx, by};
    r.target_m = {tx, ty};
    r.id = 1;
    return r;
  }

  struct Run {
    std::vector<JointCommand> commands;
  };

  // Ticks within which a new kick is started or refused: its foot is predicted a slice per tick
  // (tracking.slice_ticks, status waiting for planning), for up to three faces.
  static constexpr int kDecideTicks = 20;

  Run RunKick(const KickRequest& request, int max_ticks = 600) {
    Run run;
    JointArray q = engine_.StandPose();
    for (int k = 0; k < max_ticks; ++k) {
      const JointCommand cmd = engine_.Tick(
          StateFrom(q, static_cast<std::uint64_t>(k), run.commands.empty() ? nullptr : &run.commands.back()),
          request);
      run.commands.push_back(cmd);
      q = cmd.angles_rad;
      if (k > 5 && cmd.phase == Phase::kStand && cmd.status != KickStatus::kRunning && cmd.status != KickStatus::kWaiting) break;
    }
    return run;
  }

  // `start`: the joints the robot was in at the first tick (default: the stand pose).
  void ExpectSafe(const Run& run, const JointArray* start = nullptr) const {
    const RobotModel& m = engine_.model();
    JointArray prev = start != nullptr ? *start : engine_.StandPose();
    for (const JointCommand& c : run.commands) {
      for (int j = 0; j < kNumJoints; ++j) {
        const double v = c.angles_rad[static_cast<std::size_t>(j)];
        ASSERT_TRUE(std::isfinite(v));
        ASSERT_GE(v, m.limits(j).lower_rad - 1e-12) << kJointNames[static_cast<std::size_t>(j)];
        ASSERT_LE(v, m.limits(j).upper_rad + 1e-12) << kJointNames[static_cast<std::size_t>(j)];
        ASSERT_LE(std::abs(v - prev[static_cast<std::size_t>(j)]),
                  m.limits(j).velocity_rad_s * config_.dt_s + 1e-12)
            << kJointNames[static_cast<std::size_t>(j)];
      }
      ASSERT_EQ(c.angles_rad[Index(JointId::kLHipYawPitch)], c.angles_rad[Index(JointId::kRHipYawPitch)]);
      prev = c.angles_rad;
    }
  }
};

// z_c of the cart-table model is the CoM height of the pose the robot stands in: the FK of
// StandPose() at StandTorsoPose() (arms neutral), not of another pose.
TEST_F(KickEngineTest, ComHeightIsTheStandPosesCom) {
  const Eigen::Vector3d com = engine_.StandTorsoPose() * engine_.model().CenterOfMass(engine_.StandPose());
  EXPECT_NEAR(engine_.com_height_m(), com.z(), 1e-9);
  // the stand pose's CoM lies over the middle of the feet
  EXPECT_NEAR(com.x(), engine_.model().foot_outline(Side::kLeft).center_m.x(), 1e-6);
  EXPECT_NEAR(com.y(), 0.0, 1e-6);
}

// The lean ends only when the weight is on the support foot (its ready predicate: the estimated
// capture point inside the support sole), at most KickStateMachine::kMaxWaitS late: a robot that
// follows its commands lifts the foot after lean_s; one that stays in the stand pose (its CoM
// between the feet) after lean_s + kMaxWaitS.
TEST_F(KickEngineTest, TheFootLiftsOnlyWithTheWeightOnTheSupportFoot) {
  KickEngineConfig config = config_;
  config.joint_follow.enabled = false;  // the robot that stays put would be a joint fault
  const auto lean_ticks = [&](bool follows) {
    KickEngine engine(config, kUrdf);
    const KickRequest r = Kick(0.17, -0.05, 2.0, 0.0);
    JointArray q = engine.StandPose();
    int ticks = 0;
    for (int k = 0; k < 300; ++k) {
      const JointCommand cmd = engine.Tick(StateFrom(q, static_cast<std::uint64_t>(k)), r);
      if (follows) q = cmd.angles_rad;
      if (cmd.phase == Phase::kLean) ++ticks;
      if (cmd.phase == Phase::kLift) break;
    }
    return ticks;
  };
  const int lean = static_cast<int>(std::lround(config_.phases.durations.lean_s / config_.dt_s));
  const int wait = static_cast<int>(std::lround(KickStateMachine::kMaxWaitS / config_.dt_s));
  EXPECT_EQ(lean_ticks(true), lean);
  EXPECT_EQ(lean_ticks(false), lean + wait);
}

TEST_F(KickEngineTest, DefaultKickRunsAllPhasesAndTouchesTheBall) {
  const Run run = RunKick(Kick(0.17, -0.05, 2.0, 0.0));
  ExpectSafe(run);
  std::vector<Phase> phases;
  for (const auto& c : run.commands) {
    if (phases.empty() || phases.back() != c.phase) phases.push_back(c.phase);
  }
  // standing while the foot is predicted (waiting for planning), then the kick's phases
  const std::vector<Phase> expected = {Phase::kStand, Phase::kLean, Phase::kLift, Phase::kSwingBack, Phase::kKick,
                                       Phase::kReturn, Phase::kPutDown, Phase::kCenter, Phase::kStand};
  EXPECT_EQ(phases, expected);
  int planning = 0;
  while (run.commands[static_cast<std::size_t>(planning)].phase == Phase::kStand) {
    EXPECT_EQ(run.commands[static_cast<std::size_t>(planning)].status, KickStatus::kWaiting);
    EXPECT_EQ(run.commands[static_cast<std::size_t>(planning)].wait_reason, WaitReason::kPlanning);
    ++planning;
  }
  EXPECT_GE(planning, 2) << "the geometry on the first tick, the prediction on the next";
  EXPECT_LE(planning, kDecideTicks);
  EXPECT_EQ(run.commands.back().status, KickStatus::kDone);
  EXPECT_FALSE(run.commands.back().kick_left);
  EXPECT_FALSE(run.commands.back().strong);
  // A real ball (the SPL ball, r 0.05 m, resting at (0.17, -0.05)) against the kicking foot as the
  // commanded joints place it (RobotModel FK, the support sole on the ground; the foot a box of its
  // outline and 35 mm high, the V6 collision box of models/nao_facts.yaml): untouched until the
  // kick phase, then met by the foot, which drives at least 2 cm into where the ball was (the
  // loop has no ball: follow-through), first touching it from behind along the kick direction.
  const Eigen::Vector3d ball(0.17, -0.05, 0.05);
  constexpr double kRadius = 0.05, kFootHeight = 0.035;
  const FootOutline& outline = engine_.model().foot_outline(Side::kRight);
  double deepest = 1.0;
  bool first_touch_seen = false;
  for (const auto& c : run.commands) {
    const Eigen::Isometry3d support_in_torso = engine_.model().SolePose(Side::kLeft, c.angles_rad);
    Eigen::Isometry3d support_ground = Eigen::Isometry3d::Identity();
    support_ground.translation() = Eigen::Vector3d(0.0, engine_.config().stance.foot_y_m, 0.0);
    const Eigen::Isometry3d kick_sole =
        support_ground * support_in_torso.inverse() * engine_.model().SolePose(Side::kRight, c.angles_rad);
    const Eigen::Vector3d local = kick_sole.inverse() * ball;
    const Eigen::Vector3d box_min(outline.center_m.x() - 0.5 * outline.size_m.x(),
                                  outline.center_m.y() - 0.5 * outline.size_m.y(), 0.0);
    const Eigen::Vector3d box_max(outline.center_m.x() + 0.5 * outline.size_m.x(),
                                  outline.center_m.y() + 0.5 * outline.size_m.y(), kFootHeight);
    const Eigen::Vector3d nearest = local.cwiseMax(box_min).cwiseMin(box_max);
    const double gap = (local - nearest).norm() - kRadius;  // < 0: the foot is in the ball's volume
    if (c.phase != Phase::kKick) {
      if (c.phase == Phase::kLean || c.phase == Phase::kLift || c.phase == Phase::kSwingBack) {
        EXPECT_GT(gap, 0.0) << "the foot touches the ball in " << PhaseName(c.phase);
      }
      continue;
    }
    deepest = std::min(deepest, gap);
    if (!first_touch_seen && gap <= 0.0) {
      first_touch_seen = true;
      const Eigen::Vector3d normal = kick_sole.linear() * (local - nearest);  // foot → ball centre
      const double bearing = std::atan2(normal.y(), normal.x());
      EXPECT_LT(std::abs(bearing), 10.0 * M_PI / 180.0) << "first touch pushes the ball towards " << bearing;
    }
  }
  EXPECT_TRUE(first_touch_seen) << "the foot never reached the ball (closest " << deepest << " m)";
  EXPECT_LT(deepest, -0.02);
}


// Every point-to-point move of the kicking foot (lift, swing back, return, put down) is timed for
// the joints' velocity limits (KickPlanner::TimeMove), so the rate limiter does not bend it: it
// clips a leg joint's command (a step of its limit v dt) on at most 3 % of the move ticks, and only
// in a move's first 0.1 s (the joints catching up with the end of a kick that lay beyond reach, or
// with the torso settling); and the lift, swing back and put down keep the sole, as the commanded
// joints place it (FK, the support sole on the ground), within 5 mm of its target. This loop has
// no ball to kick away, so every return rises over the ball. Kicks: the default, the side-back
// kick whose return the
// rate limiter capped for 0.2 s at the phases' nominal lengths (ball -0.10, 0.18 to 120 deg: the
// sole swung 5 cm outwards into the ball and came down on it in kick_sim), and seeded random
// bearings from their placements moved up to 2 cm. (The return's sole is not held to 5 mm: with
// the hip yaw-pitch shared with the support leg, the lifted leg reaches a turning foot's pose only
// approximately, measured up to 14 mm off in these kicks without any joint at its rate limit.)
TEST_F(KickEngineTest, TheRateLimiterDoesNotBendTheFootMoves) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> bearing(-M_PI, M_PI), jitter(-0.02, 0.02);
  std::vector<KickRequest> kicks = {Kick(0.17, -0.05, 2.0, 0.0), Kick(-0.10, 0.18, -1.10, 1.912)};
  for (int i = 0; i < 8; ++i) {
    const double b = bearing(rng);
    const KickPlacement p = engine_.Placement(b);
    if (p.status != PlacementStatus::kOk) continue;
    const Eigen::Vector2d ball = p.placement + Eigen::Vector2d(jitter(rng), jitter(rng));
    kicks.push_back(Kick(ball.x(), ball.y(), ball.x() + 2.0 * std::cos(b), ball.y() + 2.0 * std::sin(b)));
  }
  int kicked = 0, move_ticks = 0, capped_ticks = 0;
  for (const KickRequest& k : kicks) {
    engine_.Reset();
    const Run run = RunKick(k);
    if (run.commands.back().status != KickStatus::kDone) continue;  // refused: nothing moved
    ++kicked;
    const Side kick = run.commands.back().kick_left ? Side::kLeft : Side::kRight;
    int in_phase = 0;
    for (std::size_t t = 1; t < run.commands.size(); ++t) {
      const JointCommand& c = run.commands[t];
      in_phase = c.phase == run.commands[t - 1].phase ? in_phase + 1 : 0;
      const bool move = c.phase == Phase::kLift || c.phase == Phase::kSwingBack || c.phase == Phase::kReturn ||
                        c.phase == Phase::kPutDown;
      if (!move) continue;
      ++move_ticks;
      bool capped = false;
      for (Side leg : {Side::kLeft, Side::kRight}) {
        for (int j = 0; j < kNumLegJoints; ++j) {
          const int id = LegJoint(leg, j);
          const double step = std::abs(c.angles_rad[static_cast<std::size_t>(id)] -
                                       run.commands[t - 1].angles_rad[static_cast<std::size_t>(id)]);
          if (step < (1.0 - 1e-9) * engine_.model().limits(id).velocity_rad_s * config_.dt_s) continue;  // not clipped
          capped = true;
          EXPECT_LT(in_phase, 10) << kJointNames[static_cast<std::size_t>(id)] << " at its rate limit in "
                                  << PhaseName(c.phase) << " tick " << in_phase << ", ball " << k.ball_m.transpose()
                                  << " target " << k.target_m.transpose();
        }
      }
      capped_ticks += capped ? 1 : 0;
      if (c.phase == Phase::kReturn) continue;
      const Eigen::Isometry3d support_in_torso = engine_.model().SolePose(Other(kick), c.angles_rad);
      Eigen::Isometry3d support_ground = Eigen::Isometry3d::Identity();
      support_ground.translation() = Eigen::Vector3d(0.0, SideSign(Other(kick)) * engine_.config().stance.foot_y_m, 0.0);
      const Eigen::Vector3d sole =
          (support_ground * support_in_torso.inverse() * engine_.model().SolePose(kick, c.angles_rad)).translation();
      EXPECT_LT((sole - c.diag.kick_foot_m).norm(), 0.005)
          << PhaseName(c.phase) << " tick " << in_phase << ", ball " << k.ball_m.transpose();
    }
  }
  EXPECT_GE(kicked, 6);
  EXPECT_LE(capped_ticks, 0.03 * move_ticks) << capped_ticks << " of " << move_ticks << " move ticks at a rate limit";
}

// The foot's way back from a kick rises over the ball (by its radius) only when the ball, as the
// engine sees it and rolling on at its filtered velocity, would come within reach of the level
// way back; otherwise it goes back level, in the nominal return time. The default kick's return
// in this loop (no ball physics): with the ball still where it was (never kicked away) the foot
// target rises >= 4 cm over the lifted neutral height, and the return lasts longer (its joints
// need it); with the ball seen rolling away along the kick from the kick phase on (1.5 m/s) it
// stays within 5 mm of that height and the return lasts its nominal time.
TEST_F(KickEngineTest, TheReturnRisesOverTheBallOnlyWhenTheBallIsInItsWay) {
  const double lifted_z = config_.stance.lift_height_m;
  for (const bool kicked_away : {false, true}) {
    engine_.Reset();
    KickRequest r = Kick(0.17, -0.05, 2.0, 0.0);
    JointArray q = engine_.StandPose();
    std::vector<JointCommand> commands;
    int kick_ticks = 0;
    for (int k = 0; k < 600; ++k) {
      const JointCommand cmd =
          engine_.Tick(StateFrom(q, static_cast<std::uint64_t>(k), commands.empty() ? nullptr : &commands.back()), r);
      commands.push_back(cmd);
      q = cmd.angles_rad;
      if (kicked_away && cmd.phase == Phase::kKick) r.ball_m.x() = 0.17 + 1.5 * 0.01 * ++kick_ticks;
      if (k > 5 && cmd.phase == Phase::kStand && cmd.status != KickStatus::kRunning && cmd.status != KickStatus::kWaiting) break;
    }
    double highest = 0.0;
    int return_ticks = 0;
    for (const JointCommand& c : commands) {
      if (c.phase != Phase::kReturn) continue;
      highest = std::max(highest, c.diag.kick_foot_m.z());
      ++return_ticks;
    }
    const int nominal = static_cast<int>(std::lround(config_.phases.durations.return_s / config_.dt_s));
    if (kicked_away) {
      EXPECT_LT(highest, lifted_z + 0.005);
      EXPECT_EQ(return_ticks, nominal);
    } else {
      EXPECT_GT(highest, lifted_z + 0.04);
      EXPECT_GT(return_ticks, nominal);
    }
  }
}

// KickDiagnostics::replans counts the plans made again for a ball (or target) that moved since
// the plan before, the first plan not included: a still ball's kick has none; a ball that moves
// once in the first half of the swing back (before ball_filter.freeze_swing_back) is re-planned
// at least once, and at most once a tick from the move to the freeze; a ball that moves after the
// freeze (the second half of the swing back, or during the kick) is not re-planned at all.
TEST_F(KickEngineTest, BallMovedDuringSwingBackIsReplanned) {
  ASSERT_GT(config_.ball_filter.freeze_swing_back, 0.2);  // room for a move before the freeze
  ASSERT_LT(config_.ball_filter.freeze_swing_back, 1.0);  // and for one after it
  const Eigen::Vector2d moved(0.19, -0.08);
  struct Count {
    int max_replans = -1;    // over every tick of the kick
    int at_kick = -1;        // in the kick phase
    int ticks_to_freeze = 0;  // planning steps from the move to the freeze
    Eigen::Vector3d contact = Eigen::Vector3d::Zero();
  };
  // one kick of the ball at (0.17, -0.05); `move_at(cmd)` says whether the ball is at `moved` from
  // the next tick on (once moved it stays)
  auto kick = [&](auto move_at) {
    KickEngine engine(config_, kUrdf);
    KickRequest r = Kick(0.17, -0.05, 2.0, 0.0);
    JointArray q = engine.StandPose();
    Count c;
    bool is_moved = false;
    for (int k = 0; k < 600; ++k) {
      const JointCommand cmd = engine.Tick(StateFrom(q, static_cast<std::uint64_t>(k)), r);
      q = cmd.angles_rad;
      c.max_replans = std::max(c.max_replans, cmd.diag.replans);
      if (is_moved && cmd.phase == Phase::kSwingBack && cmd.phase_progress < config_.ball_filter.freeze_swing_back) {
        ++c.ticks_to_freeze;
      }
      if (!is_moved && move_at(cmd)) {
        is_moved = true;
        r.ball_m = moved;
      }
      if (cmd.phase == Phase::kKick) {
        c.contact = cmd.diag.contact_m;
        c.at_kick = cmd.diag.replans;
      }
      if (cmd.phase == Phase::kStand && k > 10) break;
    }
    return c;
  };
  // a ball that stays where it was is planned once: nothing is counted as a re-plan
  const Count still = kick([](const JointCommand&) { return false; });
  EXPECT_EQ(still.max_replans, 0);
  EXPECT_EQ(still.at_kick, 0);
  // moved early in the swing back
  const Count early = kick([](const JointCommand& cmd) { return cmd.phase == Phase::kSwingBack; });
  EXPECT_GE(early.at_kick, 1);
  EXPECT_LE(early.at_kick, early.ticks_to_freeze + 1);  // one re-plan a planning step at most
  EXPECT_EQ(early.max_replans, early.at_kick);           // none later
  // moved after the freeze: in the swing back's second half, or during the kick
  const double freeze = config_.ball_filter.freeze_swing_back;
  const Count late = kick([freeze](const JointCommand& cmd) {
    return cmd.phase == Phase::kSwingBack && cmd.phase_progress > freeze + 0.1;
  });
  EXPECT_EQ(late.max_replans, 0);
  const Count in_kick = kick([](const JointCommand& cmd) { return cmd.phase == Phase::kKick; });
  EXPECT_EQ(in_kick.max_replans, 0);
  std::printf("re-plans: still %d, early %d (%d ticks to the freeze), late %d, in kick %d\n", still.max_replans, early.at_kick,
              early.ticks_to_freeze, late.max_replans, in_kick.max_replans);
  const Eigen::Vector3d contact_kick = early.contact;
  // the curve ends behind the moved ball on the line from the target through it.
  const Eigen::Vector2d dir = (Eigen::Vector2d(2.0, 0.0) - Eigen::Vector2d(0.19, -0.08)).normalized();
  const Eigen::Vector2d contact = Eigen::Vector2d(0.19, -0.08) - 0.05 * dir;
  const Eigen::Vector2d end = contact_kick.head<2>();
  // the curve's last control point is contact + follow-through along the kick direction.
  const double along = (end - contact).dot(dir);
  const double across = std::abs(dir.x() * (end - contact).y() - dir.y() * (end - contact).x());
  EXPECT_NEAR(along, config_.bezier.follow_through_m, 1e-9);
  EXPECT_LT(across, 1e-9);
}

// Before the plan freezes, a ball (or target) that moves where the kick under way (its leg,
// strength and face) cannot be done aborts it into a safe stance, with the reason, once that
// holds for 5 ticks or on the last tick before the freeze; a ball refused for fewer ticks and back
// is followed, and so are one within 2 cm of where the kick was accepted and one that moves where
// the kick still works
// (BallMovedDuringSwingBackIsReplanned).
TEST_F(KickEngineTest, BallMovedOutOfTheKickAbortsIt) {
  const double f = config_.ball_filter.freeze_swing_back;
  struct Case {
    const char* what;
    Phase at;              // the move starts on the tick after the first one in this phase ...
    bool last_before_freeze;  // ... or on the last tick before the plan freezes
    int for_ticks;         // the ball (and target) stay moved this many ticks (0: for good)
    Eigen::Vector2d ball, target;
    KickRefusal why;       // kNone: the kick goes on
    bool raw = false;      // without the ball filter: the engine sees each request's ball at once
  };
  const Eigen::Vector2d start(0.17, -0.05), target(2.0, 0.0);
  const Case cases[] = {
      {"13 cm forward in the lift", Phase::kLift, false, 0, {0.30, -0.05}, target, KickRefusal::kOutOfReach},
      {"7 cm inwards in the swing back", Phase::kSwingBack, false, 0, {0.17, 0.02}, target, KickRefusal::kFeetTooClose},
      {"beside the foot in the swing back", Phase::kSwingBack, false, 0, {0.12, -0.20}, target, KickRefusal::kOutOfReach},
      {"target behind the robot in the lift", Phase::kLift, false, 0, start, {-2.0, -0.05}, KickRefusal::kOutOfReach},
      {"2 cm in the swing back", Phase::kSwingBack, false, 0, {0.19, -0.06}, target, KickRefusal::kNone},
      // refused by the check (a fresh request 1 cm inwards is: the feet too close), but within 2 cm
      // of where the kick was accepted: followed, as a ball estimate wandering near a placement
      {"1.5 cm inwards in the swing back, within the 2 cm gate", Phase::kSwingBack, false, 0, {0.17, -0.035}, target,
       KickRefusal::kNone},
      {"13 cm forward for 3 ticks of the lift, unfiltered", Phase::kLift, false, 3, {0.30, -0.05}, target,
       KickRefusal::kNone, true},
      {"13 cm forward on the last tick before the freeze, unfiltered", Phase::kSwingBack, true, 0, {0.30, -0.05}, target,
       KickRefusal::kOutOfReach, true},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    KickEngineConfig config = config_;
    config.ball_filter.enabled = !c.raw;
    KickEngine engine(config, kUrdf);
    const KickRequest original = Kick(start.x(), start.y(), target.x(), target.y());
    KickRequest r = original;
    JointArray q = engine.StandPose();
    Run run;
    int moved_at = -1, in_phase = 0, aborted_ticks = 0;
    bool kicked = false;
    double progress_step = 0.0, last_progress = 0.0;
    for (int k = 0; k < 600; ++k) {
      const JointCommand cmd = engine.Tick(StateFrom(q, static_cast<std::uint64_t>(k)), r);
      run.commands.push_back(cmd);
      q = cmd.angles_rad;
      kicked = kicked || cmd.phase == Phase::kKick;
      if (cmd.status == KickStatus::kAborted) ++aborted_ticks;
      if (cmd.phase == Phase::kStand && k > 10 && cmd.status != KickStatus::kRunning && cmd.status != KickStatus::kWaiting) break;
      // which request the next tick gets
      in_phase = cmd.phase == c.at ? in_phase + 1 : 0;
      if (cmd.phase == Phase::kSwingBack && in_phase >= 2) progress_step = cmd.phase_progress - last_progress;
      last_progress = cmd.phase_progress;
      bool start_now = false;
      if (moved_at < 0 && !c.last_before_freeze) start_now = in_phase == 1;
      if (moved_at < 0 && c.last_before_freeze && progress_step > 0.0) {
        // the next tick's progress is below the freeze, the one after it not
        start_now = cmd.phase_progress + progress_step < f - 1e-9 && cmd.phase_progress + 2.0 * progress_step >= f - 1e-9;
      }
      if (start_now) {
        moved_at = k + 1;
        r.ball_m = c.ball;
        r.target_m = c.target;
      }
      if (moved_at >= 0 && c.for_ticks > 0 && k + 1 == moved_at + c.for_ticks) {
        r.ball_m = original.ball_m;
        r.target_m = original.target_m;
      }
    }
    ASSERT_GE(moved_at, 0);
    ExpectSafe(run);
    const JointCommand& last = run.commands.back();
    EXPECT_EQ(last.phase, Phase::kStand);
    if (c.why != KickRefusal::kNone) {
      EXPECT_FALSE(kicked) << "the kick curve is never flown";
      EXPECT_GE(aborted_ticks, 1);
      EXPECT_EQ(last.status, KickStatus::kAborted);
      EXPECT_EQ(last.abort_reason, AbortReason::kBallMoved);
      EXPECT_EQ(last.refusal, c.why) << KickRefusalText(last.refusal);
      if (c.last_before_freeze) {  // aborted on the tick the ball moved, not 5 ticks later
        ASSERT_GT(static_cast<int>(run.commands.size()), moved_at);
        EXPECT_EQ(run.commands[static_cast<std::size_t>(moved_at)].status, KickStatus::kAborted);
      }
    } else {
      EXPECT_TRUE(kicked);
      EXPECT_EQ(aborted_ticks, 0);
      EXPECT_EQ(last.status, KickStatus::kDone);
      EXPECT_EQ(last.abort_reason, AbortReason::kNone);
    }
  }
}

TEST_F(KickEngineTest, LegAndStrengthFollowTheRequest) {
  // ball in front of the left foot, target ahead → the left foot, a precise kick.
  Run run = RunKick(Kick(0.17, 0.05, 2.0, 0.05));
  ExpectSafe(run);
  EXPECT_TRUE(run.commands.back().kick_left);
  EXPECT_FALSE(run.commands.back().strong);
  EXPECT_EQ(run.commands.back().status, KickStatus::kDone);
  engine_.Reset(/*keep_last_command=*/false);  // RunKick starts the robot in the stand pose
  KickRequest strong = Kick(0.17, 0.05, 4.0, 0.0);
  run = RunKick(strong);
  ExpectSafe(run);
  EXPECT_TRUE(run.commands.back().kick_left);
  EXPECT_TRUE(run.commands.back().strong);
  // the strong kick lasts its points, or longer if the kicking leg's joints need longer at
  // kick_speed_fraction of their velocity limits, so that the rate limit does not bend the
  // foot's path: the kicking sole of the commanded joints (FK, relative to the support sole)
  // stays on the planned curve.
  int kick_ticks = 0;
  double worst = 0.0;
  const RobotModel& model = engine_.model();
  for (const JointCommand& c : run.commands) {
    if (c.phase != Phase::kKick) continue;
    ++kick_ticks;
    RobotModel::LinkPoses poses;
    model.ForwardKinematics(c.angles_rad, &poses);
    const Eigen::Isometry3d left = poses[static_cast<std::size_t>(model.sole_link(Side::kLeft))];
    const Eigen::Isometry3d right = poses[static_cast<std::size_t>(model.sole_link(Side::kRight))];
    const Eigen::Vector3d reached = (right.inverse() * left).translation();
    const Eigen::Vector3d planned = c.diag.kick_foot_m - c.diag.support_foot_m;
    worst = std::max(worst, (reached - planned).norm());
  }
  EXPECT_GE(kick_ticks, std::lround(config_.phases.durations.kick_strong_s / config_.dt_s));
  EXPECT_LE(kick_ticks, 100);
  EXPECT_LT(worst, 0.01) << "the commanded foot left the kick curve by " << worst << " m";
}

// Side-back kick (ball beside the left foot, target 150°): the swing back must not touch the
// ball. The kicking sole of the commanded joints (FK, placed by the support sole on the ground)
// keeps its outline at least a ball radius from the ball centre until the kick phase.
TEST_F(KickEngineTest, SwingBackKeepsOffTheBall) {
  const double bx = -0.05, by = 0.16, bearing = 150.0 * M_PI / 180.0;
  const Run run = RunKick(Kick(bx, by, bx + 2.0 * std::cos(bearing), by + 2.0 * std::sin(bearing)));
  ExpectSafe(run);
  const RobotModel& model = engine_.model();
  const FootOutline foot = model.foot_outline(Side::kLeft);
  double closest = 1.0;
  int swing_ticks = 0;
  for (const JointCommand& c : run.commands) {
    if (c.phase != Phase::kLift && c.phase != Phase::kSwingBack) continue;
    swing_ticks += c.phase == Phase::kSwingBack;
    RobotModel::LinkPoses poses;
    model.ForwardKinematics(c.angles_rad, &poses);
    const Eigen::Isometry3d left = poses[static_cast<std::size_t>(model.sole_link(Side::kLeft))];
    const Eigen::Isometry3d right = poses[static_cast<std::size_t>(model.sole_link(Side::kRight))];
    Eigen::Isometry3d support = Eigen::Isometry3d::Identity();
    support.translation() = c.diag.support_foot_m;
    const Eigen::Isometry3d sole = support * right.inverse() * left;
    const Eigen::Vector3d ball(bx, by, sole.translation().z());
    const Eigen::Vector2d local = (sole.inverse() * ball).head<2>() - foot.center_m;
    const Eigen::Vector2d outside = (local.cwiseAbs() - 0.5 * foot.size_m).cwiseMax(0.0);
    closest = std::min(closest, outside.norm());
  }
  EXPECT_GT(swing_ticks, 0);
  EXPECT_GT(closest, config_.bezier.ball_radius_m) << "the swing back came within " << closest
                                                   << " m of the ball centre";
}

// kAuto picks the strong kick for a target beyond the precise kick's reach; from a ball the strong
// kick cannot be done from (its foot would pass the support foot), it kicks the precise kick instead
// of refusing, with the prediction in slices and in one tick alike. Asked for the strong kick, the
// same request is refused; from a ball neither can be done from, kAuto gives the strong kick's
// refusal (the kick asked for: the behaviour walks to its placement).
TEST_F(KickEngineTest, AutoFallsBackToThePreciseKickWhereTheStrongOneIsRefused) {
  KickRequest far = Kick(0.117, -0.177, 7.1, -7.16);  // -45 deg, 9.9 m away
  far.mode = KickMode::kStrong;
  const JointCommand strong = RunKick(far, kDecideTicks).commands.back();
  ASSERT_EQ(strong.status, KickStatus::kUnreachable) << "the strong kick is refused from this ball";
  KickEngineConfig one_tick = config_;
  one_tick.tracking.slice_ticks = 0;
  KickEngine unsliced(one_tick, kUrdf);
  for (KickEngine* e : {&engine_, &unsliced}) {
    e->Reset(/*keep_last_command=*/false);
    far.mode = KickMode::kAuto;
    ++far.id;
    Run run;
    JointArray q = e->StandPose();
    for (int k = 0; k < 600; ++k) {
      const JointCommand cmd =
          e->Tick(StateFrom(q, static_cast<std::uint64_t>(k), run.commands.empty() ? nullptr : &run.commands.back()), far);
      run.commands.push_back(cmd);
      q = cmd.angles_rad;
      if (k > 5 && cmd.phase == Phase::kStand && cmd.status != KickStatus::kRunning && cmd.status != KickStatus::kWaiting) break;
    }
    ExpectSafe(run);
    EXPECT_EQ(run.commands.back().status, KickStatus::kDone) << (e == &unsliced ? "one tick" : "sliced");
    EXPECT_FALSE(run.commands.back().strong);
    EXPECT_TRUE(std::any_of(run.commands.begin(), run.commands.end(), [](const JointCommand& c) { return c.phase == Phase::kKick; }));
  }
  // a ball between the feet: neither kick exists, and the refusal is the strong kick's
  engine_.Reset(/*keep_last_command=*/false);
  KickRequest between = Kick(0.17, -0.04, 9.17, -0.04);
  between.mode = KickMode::kStrong;
  const JointCommand asked = RunKick(between, kDecideTicks).commands.back();
  ASSERT_EQ(asked.status, KickStatus::kUnreachable);
  engine_.Reset(/*keep_last_command=*/false);
  between.mode = KickMode::kAuto;
  ++between.id;
  const JointCommand automatic = RunKick(between, 2 * kDecideTicks).commands.back();
  EXPECT_EQ(automatic.status, KickStatus::kUnreachable);
  EXPECT_EQ(automatic.refusal, asked.refusal);
}

// The fallback over seeded random balls around the feet and far targets in every direction:
// kAuto kicks exactly where the strong or the precise kick is accepted, precise where only that
// is, and where neither is it gives the strong kick's refusal.
TEST_F(KickEngineTest, AutoKicksWhereEitherStrengthIsAccepted) {
  // whether the engine started the request (after its planning ticks: three faces of each
  // strength), and the command that ends the decision (its refusal where it refused)
  struct Decision {
    bool started;
    JointCommand last;
  };
  auto decide = [&](const KickRequest& r) {
    engine_.Reset(/*keep_last_command=*/false);
    const Run run = RunKick(r, 3 * kDecideTicks);
    const bool started = std::any_of(run.commands.begin(), run.commands.end(),
                                     [](const JointCommand& c) { return c.status == KickStatus::kRunning; });
    return Decision{started, run.commands.back()};
  };
  // the ball within 3 cm of the precise or of the strong kick's placement for a random bearing
  std::mt19937 rng(20261225);
  std::uniform_real_distribution<double> unit(0.0, 1.0), bearing(-M_PI, M_PI);
  int fell_back = 0, neither = 0;
  for (int i = 0; i < 60; ++i) {
    const double b = bearing(rng);
    const KickPlacement at = engine_.Placement(b, i % 2 == 0 ? KickMode::kPrecise : KickMode::kStrong);
    const double rad = 0.03 * std::sqrt(unit(rng)), a = 2.0 * M_PI * unit(rng);
    const double bx = at.placement.x() + rad * std::cos(a), by = at.placement.y() + rad * std::sin(a);
    KickRequest r = Kick(bx, by, bx + 6.0 * std::cos(b), by + 6.0 * std::sin(b));
    r.mode = KickMode::kStrong;
    const Decision strong = decide(r);
    r.mode = KickMode::kPrecise;
    const Decision precise = decide(r);
    r.mode = KickMode::kAuto;
    const Decision automatic = decide(r);
    EXPECT_EQ(automatic.started, strong.started || precise.started) << bx << "," << by << " bearing " << b;
    if (strong.started) {
      EXPECT_TRUE(automatic.last.strong) << bx << "," << by;
    } else if (precise.started) {
      EXPECT_FALSE(automatic.last.strong) << bx << "," << by;
      ++fell_back;
    } else {
      EXPECT_EQ(automatic.last.refusal, strong.last.refusal) << bx << "," << by;
      ++neither;
    }
  }
  EXPECT_GT(fell_back, 0) << "no ball where only the precise kick was accepted";
  EXPECT_GT(neither, 0);
}

TEST_F(KickEngineTest, BallOutOfReachIsRefusedWithItsReason) {
  const Run run = RunKick(Kick(0.6, -0.05, 2.0, 0.0), 50);
  EXPECT_EQ(run.commands.back().status, KickStatus::kUnreachable);
  EXPECT_EQ(run.commands.back().refusal, KickRefusal::kOutOfReach);
  // the done signal: refused at the first tick
  EXPECT_EQ(run.commands.back().outcome, KickOutcome::kRefused);
  EXPECT_EQ(run.commands.back().kick_id, 1U);
  EXPECT_EQ(run.commands.back().end_tick, 0);
  for (const auto& c : run.commands) EXPECT_EQ(c.phase, Phase::kStand);
  ExpectSafe(run);
  // a ball on (or touching) a foot: toe at x = 0.1025, so a ball at x = 0.14 overlaps it.
  engine_.Reset();
  const JointCommand on_toe = RunKick(Kick(0.14, -0.05, 2.0, 0.0), 20).commands.back();
  EXPECT_EQ(on_toe.status, KickStatus::kUnreachable);
  EXPECT_EQ(on_toe.refusal, KickRefusal::kBallOnFoot);
  engine_.Reset();
  EXPECT_EQ(RunKick(Kick(0.0, 0.0, 2.0, 0.0), 20).commands.back().refusal, KickRefusal::kBallOnFoot);
  // straight ahead from 1 cm inside the default ball: the right toe would have to pass 7.5 mm from
  // the left foot (the margin is 10 mm), which is the reason given
  engine_.Reset();
  const JointCommand inside = RunKick(Kick(0.17, -0.04, 2.17, -0.04), 20).commands.back();
  EXPECT_EQ(inside.status, KickStatus::kUnreachable);
  EXPECT_EQ(inside.refusal, KickRefusal::kFeetTooClose);
  // the ball beside the left foot's outside, kicked 30° to the left with the toe: every swing back
  // would sweep the turning foot into the ball (kick_sim: it went 98° off before this was refused)
  engine_.Reset();
  const JointCommand swept = RunKick(Kick(0.04, 0.16, 0.04 + 2.0 * std::cos(M_PI / 6), 0.16 + 2.0 * std::sin(M_PI / 6)), 20).commands.back();
  EXPECT_EQ(swept.status, KickStatus::kUnreachable);
  EXPECT_EQ(swept.refusal, KickRefusal::kBallInSwingPath);
  // an accepted kick clears the reason
  engine_.Reset();
  const Run ok = RunKick(Kick(0.17, -0.05, 2.0, 0.0));
  EXPECT_EQ(ok.commands.back().status, KickStatus::kDone);
  EXPECT_EQ(ok.commands.back().refusal, KickRefusal::kNone);
}

// A refused kick names the nearest ball position from which the same kick (target moved with the
// ball) is accepted: within the 8 cm search, and the engine then kicks from there; an accepted
// request is its own answer; nothing is named for a ball far out of reach or a NaN ball.
TEST_F(KickEngineTest, RefusedKicksNameTheNearestAcceptedBall) {
  struct Case {
    double bx, by, tx, ty;
  };
  for (const Case& c : {Case{0.17, -0.04, 2.17, -0.04}, Case{0.14, -0.05, 2.0, -0.05}, Case{0.30, -0.05, 2.3, -0.05},
                        Case{0.07, 0.17, 2.07, 0.17}}) {
    engine_.Reset(false);
    const KickRequest asked = Kick(c.bx, c.by, c.tx, c.ty);
    ASSERT_EQ(RunKick(asked, kDecideTicks).commands.back().status, KickStatus::kUnreachable) << c.bx << "," << c.by;
    const KickPlacement p = engine_.NearestPlacement(asked);
    ASSERT_EQ(p.status, PlacementStatus::kOk) << c.bx << "," << c.by;
    const Eigen::Vector2d moved = p.placement - asked.ball_m;
    EXPECT_GT(moved.norm(), 0.0);
    EXPECT_LE(moved.norm(), 0.08 + 1e-9);
    engine_.Reset(false);
    const JointCommand there =
        RunKick(Kick(p.placement.x(), p.placement.y(), c.tx + moved.x(), c.ty + moved.y()), kDecideTicks).commands.back();
    EXPECT_NE(there.status, KickStatus::kUnreachable) << "from " << p.placement.transpose();
    EXPECT_EQ(there.phase, Phase::kLean);
  }
  const KickPlacement same = engine_.NearestPlacement(Kick(0.17, -0.05, 2.0, 0.0));
  EXPECT_EQ(same.status, PlacementStatus::kOk);
  EXPECT_EQ(same.placement, Eigen::Vector2d(0.17, -0.05));
  EXPECT_EQ(engine_.NearestPlacement(Kick(1.5, -0.05, 3.0, 0.0)).status, PlacementStatus::kNoKick);
  EXPECT_EQ(engine_.NearestPlacement(Kick(std::nan(""), -0.05, 3.0, 0.0)).status, PlacementStatus::kNoKick);
}

// The foot prediction in slices (tracking.slice_ticks 25, the default) decides as the one-tick
// prediction (0) does: over seeded random kicks near their placements, half of them moved up to
// 4 cm, and a heel kick the prediction refuses, the same verdict and refusal, and an accepted kick
// the same plan (face, predicted gap, curve) and the same commands (to 1e-5 rad), started the
// planning ticks later; the engine stands meanwhile (status waiting, reason planning) within kDecideTicks.
TEST_F(KickEngineTest, TheSlicedPredictionDecidesAsTheOneTickPrediction) {
  KickEngineConfig at_once = config_;
  at_once.tracking.slice_ticks = 0;
  KickEngine sliced(config_, kUrdf), whole(at_once, kUrdf);
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> bearing(-M_PI, M_PI), off(-0.04, 0.04);
  std::vector<KickRequest> requests;
  for (int i = 0; i < 16; ++i) {
    const double b = bearing(rng);
    KickRequest r = Kick(0.0, 0.0, 0.0, 0.0);
    r.ball_m = engine_.Placement(b).placement;
    if (i % 2 == 1) r.ball_m += Eigen::Vector2d(off(rng), off(rng));
    r.target_m = r.ball_m + 2.0 * Eigen::Vector2d(std::cos(b), std::sin(b));
    requests.push_back(r);
  }
  const double heel = 150.0 * M_PI / 180.0;  // the heel kick whose feet would touch (README)
  requests.push_back(Kick(-0.11, 0.13, -0.11 + 2.0 * std::cos(heel), 0.13 + 2.0 * std::sin(heel)));
  int accepted = 0, refused_for_feet = 0, most_planning = 0;
  for (const KickRequest& r : requests) {
    sliced.Reset(false);
    whole.Reset(false);
    const auto run = [&](KickEngine* e, std::vector<JointCommand>* out) {
      JointArray q = e->StandPose();
      for (int k = 0; k < 260; ++k) {
        const JointCommand c = e->Tick(StateFrom(q, static_cast<std::uint64_t>(k), out->empty() ? nullptr : &out->back()), r);
        out->push_back(c);
        q = c.angles_rad;
        if (c.status == KickStatus::kUnreachable) break;
      }
    };
    std::vector<JointCommand> a, b;
    run(&sliced, &a);
    run(&whole, &b);
    int planning = 0;
    while (planning < static_cast<int>(a.size()) && a[static_cast<std::size_t>(planning)].status == KickStatus::kWaiting) {
      EXPECT_EQ(a[static_cast<std::size_t>(planning)].wait_reason, WaitReason::kPlanning);
      EXPECT_EQ(a[static_cast<std::size_t>(planning)].phase, Phase::kStand);
      ++planning;
    }
    ASSERT_LT(planning, kDecideTicks) << "ball " << r.ball_m.transpose();
    most_planning = std::max(most_planning, planning);
    const JointCommand& first = a[static_cast<std::size_t>(planning)];
    EXPECT_NE(b.front().status, KickStatus::kWaiting);
    EXPECT_EQ(first.status, b.front().status) << "ball " << r.ball_m.transpose();
    EXPECT_EQ(first.refusal, b.front().refusal);
    if (first.status != KickStatus::kRunning) {
      if (first.refusal == KickRefusal::kFeetTooClose) ++refused_for_feet;
      continue;
    }
    ++accepted;
    EXPECT_EQ(first.diag.face_normal_rad, b.front().diag.face_normal_rad);
    EXPECT_EQ(first.diag.predicted_feet_gap_m, b.front().diag.predicted_feet_gap_m);
    EXPECT_EQ(first.diag.control_points_m[1], b.front().diag.control_points_m[1]);
    // the kick itself: the same commands, shifted by the planning ticks (the robot stood still)
    double worst = 0.0;
    for (std::size_t k = 0; k + static_cast<std::size_t>(planning) < a.size() && k < b.size(); ++k) {
      for (int j = 0; j < kNumJoints; ++j) {
        const std::size_t u = static_cast<std::size_t>(j);
        worst = std::max(worst, std::abs(a[k + static_cast<std::size_t>(planning)].angles_rad[u] - b[k].angles_rad[u]));
      }
    }
    // to a few µrad (3.8e-6 rad measured): the stand command still settles over the planning ticks
    EXPECT_LT(worst, 1e-5) << "ball " << r.ball_m.transpose();
  }
  std::printf("%d accepted, %d refused for the feet; the plan took at most %d ticks\n", accepted, refused_for_feet,
              most_planning);
  EXPECT_GT(accepted, 8);
  EXPECT_GE(refused_for_feet, 1);
}

// Accepts() is the verdict the engine's tick gives once the kick is planned (kDecideTicks), without
// the search: true where the engine starts the lean, false where it answers kUnreachable, and false for what Tick() calls kInvalidInput.
TEST_F(KickEngineTest, AcceptsAgreesWithTheFirstTickAndRefusesInvalidRequests) {
  struct Case {
    double bx, by, tx, ty;
  };
  for (const Case& c : {Case{0.17, -0.05, 2.0, 0.0}, Case{0.17, -0.04, 2.17, -0.04}, Case{0.14, -0.05, 2.0, -0.05},
                        Case{0.05, 0.18, 0.05, 2.18}, Case{0.07, 0.17, 2.07, 0.17}, Case{-0.14, -0.08, -2.0, 0.5}}) {
    engine_.Reset(false);
    const KickRequest asked = Kick(c.bx, c.by, c.tx, c.ty);
    const bool accepts = engine_.Accepts(asked);
    const JointCommand first = RunKick(asked, kDecideTicks).commands.back();
    EXPECT_EQ(accepts, first.status != KickStatus::kUnreachable) << c.bx << "," << c.by << " status " << static_cast<int>(first.status);
  }
  EXPECT_FALSE(engine_.Accepts(Kick(std::nan(""), -0.05, 2.0, 0.0)));
  EXPECT_FALSE(engine_.Accepts(Kick(0.17, -0.05, 0.17, -0.03)));  // the target 2 cm from the ball
  EXPECT_FALSE(engine_.Accepts(Kick(0.17, -0.05, 50.0, 0.0)));    // beyond request.max_abs_m
  KickRequest bad_leg = Kick(0.17, -0.05, 2.0, 0.0);
  bad_leg.leg = static_cast<KickLeg>(7);
  EXPECT_FALSE(engine_.Accepts(bad_leg));
}

// The done signal (issue 13): the kick's id and outcome on every command, the tick it ended at
// (back in the stand phase), and motion_stable false from the lean until the body has settled.
TEST_F(KickEngineTest, DoneSignalAndMotionStableOfADefaultKick) {
  const KickRequest request = Kick(0.17, -0.05, 2.0, 0.0);
  JointArray q = engine_.StandPose();
  std::int64_t stand_again = -1, stable_again = -1;
  for (int k = 0; k < 600 && stable_again < 0; ++k) {
    const JointCommand c = engine_.Tick(StateFrom(q, static_cast<std::uint64_t>(k)), request);
    q = c.angles_rad;
    EXPECT_EQ(c.kick_id, 1U);
    if (c.status == KickStatus::kWaiting) {
      // a calm robot and a resting ball pass the gate at once: the kick waits for its plan only
      EXPECT_EQ(c.wait_reason, WaitReason::kPlanning) << k;
      EXPECT_EQ(c.phase, Phase::kStand);
      EXPECT_EQ(c.outcome, KickOutcome::kWaiting);
      EXPECT_LT(k, kDecideTicks);
      EXPECT_EQ(c.end_tick, -1);
      EXPECT_FALSE(c.motion_stable);
      continue;
    }
    EXPECT_EQ(c.wait_reason, WaitReason::kNone);
    if (stand_again < 0) {
      EXPECT_FALSE(c.motion_stable) << "tick " << k << " phase " << PhaseName(c.phase);
      if (c.outcome == KickOutcome::kFinished) {
        stand_again = k;
        EXPECT_EQ(c.status, KickStatus::kDone);
        EXPECT_EQ(c.end_tick, k);
        EXPECT_DOUBLE_EQ(c.end_time_s, 0.01 * k);
      } else {
        EXPECT_EQ(c.outcome, KickOutcome::kRunning) << k;
        EXPECT_EQ(c.end_tick, -1);
      }
    } else {
      EXPECT_EQ(c.outcome, KickOutcome::kFinished);
      EXPECT_EQ(c.end_tick, stand_again);
      EXPECT_EQ(c.phase, Phase::kStand);
      if (c.motion_stable) stable_again = k;
    }
  }
  ASSERT_GT(stand_again, 0);
  ASSERT_GT(stable_again, 0);
  // at least the settling time after the stand; the kinematic robot settles within 1 s
  EXPECT_GE(stable_again - stand_again, std::lround(config_.stable.settle_s / config_.dt_s));
  EXPECT_LE(stable_again - stand_again, 100);
  std::printf("kinematic default kick: back in stand at tick %lld, motion_stable from tick %lld\n",
              static_cast<long long>(stand_again), static_cast<long long>(stable_again));
}

// The start gate in the engine: a swaying robot holds the kick (status waiting, reason swaying,
// standing), and after gate.max_wait_s it is given up; a new request on a calm robot kicks (once
// planned).
TEST_F(KickEngineTest, StartGateHoldsAKickWhileTheRobotSwaysThenGivesUp) {
  const KickRequest request = Kick(0.17, -0.05, 2.0, 0.0);
  JointArray q = engine_.StandPose();
  const int max_wait = static_cast<int>(std::lround(config_.gate.max_wait_s / config_.dt_s));
  Run run;
  int k = 0;
  for (; k <= max_wait + 10; ++k) {
    RobotState s = StateFrom(q, static_cast<std::uint64_t>(k));
    s.gyro_rad_s = Eigen::Vector3d(0.0, 0.3 * std::sin(0.3 * k), 0.3 * std::cos(0.3 * k));  // |gyro| 0.3 rad/s
    const JointCommand c = engine_.Tick(s, request);
    run.commands.push_back(c);
    q = c.angles_rad;
    EXPECT_EQ(c.phase, Phase::kStand);
    EXPECT_EQ(c.kick_id, 1U);
    EXPECT_EQ(c.wait_reason, WaitReason::kRobotSwaying);
    EXPECT_FALSE(c.motion_stable);
    if (k < max_wait) {
      EXPECT_EQ(c.status, KickStatus::kWaiting) << k;
      EXPECT_EQ(c.outcome, KickOutcome::kWaiting);
      EXPECT_EQ(c.end_tick, -1);
    } else {
      EXPECT_EQ(c.status, KickStatus::kGaveUp) << k;
      EXPECT_EQ(c.outcome, KickOutcome::kGaveUp);
      EXPECT_EQ(c.end_tick, max_wait);
    }
  }
  ExpectSafe(run);
  // calm again, the same id stays given up; a new id kicks at once
  for (; k < max_wait + 40; ++k) {
    const JointCommand c = engine_.Tick(StateFrom(q, static_cast<std::uint64_t>(k)), request);
    q = c.angles_rad;
    EXPECT_EQ(c.status, KickStatus::kGaveUp);
  }
  KickRequest again = request;
  again.id = 2;
  JointCommand c = engine_.Tick(StateFrom(q, static_cast<std::uint64_t>(k)), again);
  for (int planned = 0; c.status == KickStatus::kWaiting && planned < kDecideTicks; ++planned) {
    EXPECT_EQ(c.wait_reason, WaitReason::kPlanning);
    q = c.angles_rad;
    c = engine_.Tick(StateFrom(q, static_cast<std::uint64_t>(++k)), again);
  }
  EXPECT_EQ(c.status, KickStatus::kRunning);
  EXPECT_EQ(c.outcome, KickOutcome::kRunning);
  EXPECT_EQ(c.kick_id, 2U);
  EXPECT_EQ(c.wait_reason, WaitReason::kNone);
}

// A ball still rolling when the kick is asked for (its positions in the requests): the kick
// waits for it (reason ball_rolling) and starts once it has stopped, planned at where it lies.
TEST_F(KickEngineTest, StartGateWaitsForARollingBallAndKicksItWhereItStopped) {
  KickRequest request = Kick(0.40, -0.05, 2.0, 0.0);
  request.action = KickAction::kStand;  // the behaviour watches the ball first
  request.id = 0;
  JointArray q = engine_.StandPose();
  double v = 0.2;  // towards the robot, decelerating at 0.13 m/s^2: stops at x = 0.246
  int first_wait = -1, start = -1, planning = 0;
  for (int k = 0; k < 400 && start < 0; ++k) {
    if (k == 10) {
      request.action = KickAction::kKick;
      request.id = 1;
    }
    const JointCommand c = engine_.Tick(StateFrom(q, static_cast<std::uint64_t>(k)), request);
    q = c.angles_rad;
    if (c.status == KickStatus::kWaiting && c.wait_reason == WaitReason::kPlanning) {
      ++planning;  // the gate has passed: the foot is predicted
    } else if (c.status == KickStatus::kWaiting) {
      if (first_wait < 0) first_wait = k;
      EXPECT_EQ(c.wait_reason, WaitReason::kBallRolling) << k;
      EXPECT_EQ(planning, 0) << "planned only once the ball lies still";
    }
    if (c.status == KickStatus::kRunning) start = k;
    request.ball_m.x() -= std::max(v, 0.0) * config_.dt_s;
    v -= 0.13 * config_.dt_s;
  }
  EXPECT_EQ(first_wait, 10);
  ASSERT_GT(start, 0);
  // the ball stopped at tick 164 (0.2 / 0.13 / 0.01): the kick starts within the window after
  const int stopped = static_cast<int>(std::ceil(0.2 / 0.13 / config_.dt_s));
  EXPECT_GE(start, stopped - 30);
  EXPECT_LE(planning, kDecideTicks);
  EXPECT_LE(start, stopped + std::lround(config_.gate.ball_window_s / config_.dt_s) + planning);
  std::printf("rolling ball: waiting from tick %d, the kick starts at tick %d (the ball stopped at %d)\n", first_wait,
              start, stopped);
}

// The perceived ball (issue 13): with 1 cm of noise on every tick's ball the swing-back point the
// foot moves to stays put (the BallFilter moves the planned ball only when the ball moved more
// than the noise explains), and from half the swing back on the plan is frozen: a ball that
// jumps 3 cm then changes neither the swing back nor the kick curve.
TEST_F(KickEngineTest, NoisyBallKeepsTheSwingBackSteadyAndTheLatePlanFrozen) {
  // sigma [m]: the ball's noise. Unfiltered, every noisy ball is taken as where the ball is; one
  // 1 cm inwards of (0.17, -0.05) brings the feet too close, but none stays there for 5 ticks or
  // comes on the tick before the freeze with this seed, so the kick goes on (ball_moved otherwise)
  bool ball_moved_abort = false;  // of the last run
  const auto swing_back_changes = [this, &ball_moved_abort](bool filter, double sigma, bool jump_late,
                                                            Eigen::Vector3d* contact) {
    ball_moved_abort = false;
    KickEngineConfig c;
    c.ball_filter.enabled = filter;
    KickEngine engine(c, kUrdf);
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, sigma);
    KickRequest r = Kick(0.17, -0.05, 2.0, 0.0);
    JointArray q = engine.StandPose();
    int changes = 0;
    Eigen::Vector3d last = Eigen::Vector3d::Constant(std::nan(""));
    for (int k = 0; k < 300; ++k) {
      KickRequest seen = r;
      seen.ball_m += Eigen::Vector2d(noise(rng), noise(rng));
      const JointCommand cmd = engine.Tick(StateFrom(q, static_cast<std::uint64_t>(k)), seen);
      q = cmd.angles_rad;
      ball_moved_abort = ball_moved_abort || cmd.abort_reason == AbortReason::kBallMoved;
      if (cmd.phase == Phase::kSwingBack) {
        if (last.allFinite() && cmd.diag.swing_back_m != last) ++changes;
        last = cmd.diag.swing_back_m;
        if (jump_late && cmd.phase_progress >= 0.6) r.ball_m = Eigen::Vector2d(0.17, -0.02);  // 3 cm to the left
      }
      if (cmd.phase == Phase::kKick) *contact = cmd.diag.contact_m;
    }
    return changes;
  };
  Eigen::Vector3d contact_filtered, contact_raw, contact_jump;
  const int filtered = swing_back_changes(true, 0.01, false, &contact_filtered);
  EXPECT_FALSE(ball_moved_abort);
  const int raw = swing_back_changes(false, 0.01, false, &contact_raw);
  EXPECT_FALSE(ball_moved_abort) << "unfiltered, no noisy ball stays out of the kick for 5 ticks or at the freeze";
  const int jumped = swing_back_changes(true, 0.01, true, &contact_jump);
  std::printf("swing-back point changes over the swing back with 1 cm noise: %d filtered, %d unfiltered\n", filtered,
              raw);
  EXPECT_LE(filtered, 2);
  EXPECT_GE(raw, 10);
  EXPECT_EQ(jumped, filtered) << "frozen from half the swing back";
  EXPECT_EQ(contact_jump, contact_filtered) << "the kick curve is built from the frozen ball";
  // the contact lies at the ball within the filter's error (unfiltered: one noisy position)
  EXPECT_LT((contact_filtered.head<2>() - Eigen::Vector2d(0.17, -0.05)).norm(), config_.bezier.ball_radius_m + 0.01);
}

TEST_F(KickEngineTest, LiftHoldsTheFootUpUntilAStandRequest) {
  KickRequest lift;
  lift.action = KickAction::kLift;
  lift.support_left = true;
  lift.id = 3;
  JointArray q = engine_.StandPose();
  JointCommand cmd;
  for (int k = 0; k < 300; ++k) {
    cmd = engine_.Tick(StateFrom(q, static_cast<std::uint64_t>(k)), lift);
    q = cmd.angles_rad;
  }
  EXPECT_EQ(cmd.phase, Phase::kHold);
  EXPECT_NEAR(cmd.diag.kick_foot_m.z(), config_.stance.lift_height_m, 1e-9);
  EXPECT_LT(cmd.diag.kick_foot_m.y(), 0.0) << "the right foot is lifted";
  // the CoM reference sits over the left (support) foot.
  EXPECT_GT(cmd.diag.com_ref_m.y(), 0.04);
  KickRequest stand;
  stand.id = 4;
  for (int k = 300; k < 500; ++k) {
    cmd = engine_.Tick(StateFrom(q, static_cast<std::uint64_t>(k)), stand);
    q = cmd.angles_rad;
  }
  EXPECT_EQ(cmd.phase, Phase::kStand);
  EXPECT_NEAR(cmd.diag.kick_foot_m.z(), 0.0, 1e-9);
}

TEST_F(KickEngineTest, NonFiniteInputHoldsAndNeverPassesNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  JointArray q = engine_.StandPose();
  KickRequest r = Kick(0.17, -0.05, 2.0, 0.0);
  Run run;
  // the joints follow the commands (a robot whose joints stay put is a joint fault, below)
  for (int k = 0; k < 40; ++k) {
    run.commands.push_back(engine_.Tick(StateFrom(q, k), r));
    q = run.commands.back().angles_rad;
  }
  for (int field = 0; field < 6; ++field) {
    RobotState s = StateFrom(q, 100 + field);
    switch (field) {
      case 0: s.joint_angles_rad[10] = nan; break;
      case 1: s.imu_rpy_rad.x() = inf; break;
      case 2: s.gyro_rad_s.z() = nan; break;
      case 3: s.fsr_n[2] = -inf; break;
      case 4: s.time_s = nan; break;
      default: s.joint_angles_rad[0] = inf; break;
    }
    const JointCommand c = engine_.Tick(s, r);
    run.commands.push_back(c);
    EXPECT_EQ(c.status, KickStatus::kInvalidInput) << field;
  }
  // a NaN ball before the kick is refused; mid-kick it aborts into a safe stance.
  KickRequest bad = r;
  bad.ball_m.x() = nan;
  JointCommand c = engine_.Tick(StateFrom(q, 200), bad);
  EXPECT_EQ(c.status, KickStatus::kAborted);
  run.commands.push_back(c);
  for (int k = 0; k < 200; ++k) {
    c = engine_.Tick(StateFrom(c.angles_rad, 201 + k), bad);
    run.commands.push_back(c);
    EXPECT_NE(c.phase, Phase::kKick);
  }
  EXPECT_EQ(c.phase, Phase::kStand);
  ExpectSafe(run);
}

TEST_F(KickEngineTest, RandomInputsKeepEveryCommandInLimits) {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const RobotModel& m = engine_.model();
  Run run;
  KickRequest r = Kick(0.17, -0.05, 2.0, 0.0);
  for (int k = 0; k < 3000; ++k) {
    RobotState s;
    s.tick = static_cast<std::uint64_t>(k);
    s.time_s = 0.01 * k;
    for (int j = 0; j < kNumJoints; ++j) {
      const JointLimits& lim = m.limits(j);
      s.joint_angles_rad[static_cast<std::size_t>(j)] = 0.5 * (lim.lower_rad + lim.upper_rad) + 1.5 * u(rng) * (lim.upper_rad - lim.lower_rad);
    }
    s.imu_rpy_rad = 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    s.gyro_rad_s = 5.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    for (double& f : s.fsr_n) f = 30.0 * u(rng);
    if (k % 300 == 0) {
      r.id = static_cast<std::uint32_t>(k);
      r.ball_m = {0.1 + 0.3 * u(rng), 0.3 * u(rng)};
      r.target_m = {3.0 * u(rng), 3.0 * u(rng)};
      r.action = static_cast<KickAction>(k / 300 % 4);
      r.leg = static_cast<KickLeg>(k / 300 % 3);
      r.mode = static_cast<KickMode>(k / 300 % 3);
    }
    run.commands.push_back(engine_.Tick(s, r));
  }
  ExpectSafe(run);
}

TEST_F(KickEngineTest, DeterministicBitForBit) {
  KickEngine other(config_, kUrdf);
  const KickRequest r = Kick(0.15, 0.07, 1.0, 1.0);
  JointArray qa = engine_.StandPose(), qb = other.StandPose();
  for (int k = 0; k < 400; ++k) {
    const JointCommand a = engine_.Tick(StateFrom(qa, k), r);
    const JointCommand b = other.Tick(StateFrom(qb, k), r);
    ASSERT_EQ(0, std::memcmp(a.angles_rad.data(), b.angles_rad.data(), sizeof(double) * kNumJoints)) << k;
    qa = a.angles_rad;
    qb = b.angles_rad;
  }
}

TEST(KickEngineConfigTest, YamlOverridesDefaultsAndNamesBadKeys) {
  const KickEngineConfig c = ParseKickEngineConfig(
      "stance:\n  torso_height_m: 0.3\nphases:\n  durations: {lean_s: 0.6, kick_precise_s: 0.12}\n"
      "balance: {arms_enabled: false}\n",
      "inline");
  EXPECT_DOUBLE_EQ(c.stance.torso_height_m, 0.3);
  EXPECT_DOUBLE_EQ(c.phases.durations.lean_s, 0.6);
  EXPECT_DOUBLE_EQ(c.phases.durations.kick_precise_s, 0.12);
  EXPECT_FALSE(c.balance.arms_enabled);
  const auto message = [](const std::string& yaml) {
    try {
      ParseKickEngineConfig(yaml, "bad.yaml");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("stance: {torso_hieght_m: 0.3}").find("stance.torso_hieght_m"), std::string::npos);
  EXPECT_NE(message("stance: {torso_height_m: abc}").find("must be a number"), std::string::npos);
  EXPECT_NE(message("stance: {torso_height_m: 0.9}").find("stance.torso_height_m"), std::string::npos);
  EXPECT_NE(message("preview: {q: .nan}").find("q"), std::string::npos);
  EXPECT_NE(message("phases: [1, 2").find("not valid YAML"), std::string::npos);
  EXPECT_NE(message("- 1\n- 2\n").find("mapping"), std::string::npos);
  EXPECT_NE(message("x: 1").find("bad.yaml"), std::string::npos);
  EXPECT_THROW(LoadKickEngineConfig("/nonexistent.yaml"), std::runtime_error);
  KickEngineConfig bad;
  bad.stance.foot_y_m = -1.0;
  EXPECT_THROW(KickEngine(bad, kUrdf), std::invalid_argument);
  EXPECT_THROW(KickEngine(KickEngineConfig{}, "/nonexistent.urdf"), std::runtime_error);
}
TEST_F(KickEngineTest, ResetMidKickNeverJumps) {
  // a host resets the engine in the middle of a kick (the LCM bridge after a timeout), and the
  // measured joints are far from the last command: the commands after the reset still stay within
  // the rate limits of the last one sent.
  const Run run = RunKick(Kick(0.17, -0.05, 2.0, 0.0), 110);  // into the kick phase
  ASSERT_NE(run.commands.back().phase, Phase::kStand);
  const JointArray last = run.commands.back().angles_rad;
  engine_.Reset();
  Run after;
  JointArray measured = engine_.StandPose();
  measured[Index(JointId::kHeadYaw)] = 2.0;
  for (int k = 0; k < 200; ++k) {
    after.commands.push_back(engine_.Tick(StateFrom(measured, 1000 + k), KickRequest{}));
    measured = after.commands.back().angles_rad;
  }
  ExpectSafe(after, &last);
  EXPECT_EQ(after.commands.back().phase, Phase::kStand);
}


// A default right kick whose right knee freezes from tick 60 (the lift phase) on: the joints
// follow their commands except that one. Calls `each(tick, command)`; returns the last measured
// joints.
template <typename Each>
JointArray KickWithStuckKnee(KickEngine* engine, int ticks, Each each) {
  KickRequest r;
  r.id = 1;
  r.action = KickAction::kKick;
  r.ball_m = Eigen::Vector2d(0.17, -0.05);
  r.target_m = Eigen::Vector2d(2.0, 0.0);
  const std::size_t knee = static_cast<std::size_t>(JointId::kRKneePitch);
  JointArray q = engine->StandPose();
  double stuck = 0.0;
  for (int k = 0; k < ticks; ++k) {
    RobotState s;
    s.tick = static_cast<std::uint64_t>(k);
    s.time_s = 0.01 * k;
    s.joint_angles_rad = q;
    const JointCommand c = engine->Tick(s, r);
    each(k, c);
    if (k == 60) stuck = q[knee];
    q = c.angles_rad;
    if (k >= 60) q[knee] = stuck;
  }
  return q;
}

// The stuck knee: the engine aborts with the reason and the joint, brings the foot down, and
// starts no new kick until Reset().
TEST(KickEngineJointFault, StuckKneeAbortsAndBlocksNewKicksUntilReset) {
  KickEngine engine(KickEngineConfig{}, std::string(NAOKICK_MODEL_DIR) + "/nao.urdf");
  const int knee = static_cast<int>(JointId::kRKneePitch);
  bool aborted = false, kicked = false;
  JointCommand c;
  JointArray q = KickWithStuckKnee(&engine, 400, [&](int k, const JointCommand& cmd) {
    c = cmd;
    if (c.phase == Phase::kKick) kicked = true;
    if (c.status == KickStatus::kAborted && !aborted) {
      aborted = true;
      EXPECT_EQ(c.abort_reason, AbortReason::kJointNotFollowing);
      EXPECT_EQ(c.fault_joint, knee);
      EXPECT_TRUE(c.phase == Phase::kPutDown || c.phase == Phase::kCenter) << PhaseName(c.phase);
      EXPECT_LT(k, 75 + 20) << "reported late";
    }
    for (double v : c.angles_rad) ASSERT_TRUE(std::isfinite(v));
  });
  EXPECT_TRUE(aborted);
  EXPECT_FALSE(kicked);
  EXPECT_EQ(c.phase, Phase::kStand);
  EXPECT_EQ(c.fault_joint, knee);
  // a new kick request is refused while the fault is latched...
  KickRequest r;
  r.id = 2;
  r.action = KickAction::kKick;
  r.ball_m = Eigen::Vector2d(0.17, -0.05);
  r.target_m = Eigen::Vector2d(2.0, 0.0);
  RobotState s;
  s.joint_angles_rad = q;
  for (int k = 0; k < 20; ++k) {
    s.tick = static_cast<std::uint64_t>(400 + k);
    c = engine.Tick(s, r);
    EXPECT_EQ(c.phase, Phase::kStand);
    EXPECT_EQ(c.status, KickStatus::kAborted);
  }
  // ...and accepted after Reset() (the knee repaired)
  engine.Reset();
  q = c.angles_rad;
  r.id = 3;
  bool started = false;
  for (int k = 0; k < 60 && !started; ++k) {
    s.tick = static_cast<std::uint64_t>(500 + k);
    s.joint_angles_rad = q;
    c = engine.Tick(s, r);
    q = c.angles_rad;
    started = c.phase == Phase::kLean;
  }
  EXPECT_TRUE(started);
  EXPECT_EQ(c.fault_joint, -1);
  EXPECT_EQ(c.abort_reason, AbortReason::kNone);
}

// With the check disabled the same stuck knee goes unnoticed (the check is what aborts).
TEST(KickEngineJointFault, DisabledCheckDoesNotAbort) {
  KickEngineConfig config;
  config.joint_follow.enabled = false;
  KickEngine engine(config, std::string(NAOKICK_MODEL_DIR) + "/nao.urdf");
  bool kicked = false;
  (void)KickWithStuckKnee(&engine, 300, [&](int, const JointCommand& c) {
    EXPECT_NE(c.status, KickStatus::kAborted);
    kicked = kicked || c.phase == Phase::kKick;
  });
  EXPECT_TRUE(kicked);
}

// Fall detection from the support polygon: a robot tipping sideways (IMU roll growing by
// 0.02 rad per tick, joints as commanded) moves its measured CoM at ~0.5 m/s, so its capture
// point leaves the feet's polygon long before the 0.7 rad tilt rule. With the capture-point
// rule off (margin 1 m) only the tilt rule reports the fall.
TEST(KickEngineFall, CapturePointOutsideTheFeetIsAFall) {
  const auto first_falling_roll = [](double margin_m) {
    KickEngineConfig config;
    config.balance.fall_capture_margin_m = margin_m;
    // the fall rules alone: the capture-point feedback would lean the commanded CoM up to 3 cm
    // against the tip, which this plant (joints as commanded, no dynamics) takes off the measured CoM
    config.balance.capture_point_gain = 0.0;
    KickEngine engine(config, std::string(NAOKICK_MODEL_DIR) + "/nao.urdf");
    JointArray q = engine.StandPose();
    for (int k = 0; k < 100; ++k) {
      RobotState s;
      s.tick = static_cast<std::uint64_t>(k);
      s.time_s = 0.01 * k;
      s.joint_angles_rad = q;
      s.imu_rpy_rad.x() = k < 20 ? 0.0 : 0.02 * (k - 20);
      s.gyro_rad_s.x() = k < 20 ? 0.0 : 2.0;  // the rate of that roll [rad/s]
      const JointCommand c = engine.Tick(s, KickRequest{});
      if (c.status == KickStatus::kFalling) {
        for (double st : c.stiffness) EXPECT_LT(st, 0.5);
        return s.imu_rpy_rad.x();
      }
      q = c.angles_rad;
    }
    return -1.0;
  };
  const double early = first_falling_roll(0.05);
  const double tilt_only = first_falling_roll(1.0);
  EXPECT_GT(early, 0.0);
  EXPECT_LT(early, 0.4);
  EXPECT_GT(tilt_only, 0.69);
  EXPECT_LT(tilt_only, 0.75);
}

}  // namespace
}  // namespace naokick
