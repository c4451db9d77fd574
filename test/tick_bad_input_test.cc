// KickEngine::Tick under bad input (issue 7): every state field NaN/±Inf at every phase of a
// kick, out-of-range but finite values, every request field malformed (non-finite, out of the
// field, target on the ball, enum values outside the enum), time and tick counters that jump or
// run backwards. The contract checked on every command: finite, inside the joint limits, within
// velocity limit × dt of the previous command, stiffness in [0, 1], a status that says why, and a
// hold (the exact previous command) on a bad state. Reset() must give the same outputs as a
// freshly constructed engine.
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "naokick/kick_engine.h"
#include "naokick/robot_model.h"

namespace naokick {
namespace {

const std::string kUrdf = std::string(NAOKICK_MODEL_DIR) + "/nao.urdf";
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

class TickBadInputTest : public ::testing::Test {
 protected:
  KickEngineConfig config_;
  KickEngine engine_{config_, kUrdf};
  JointArray previous_{};
  bool have_previous_ = false;
  std::uint64_t tick_ = 0;

  RobotState Following() const {
    RobotState s;
    s.tick = tick_;
    s.time_s = 0.01 * static_cast<double>(tick_);
    s.joint_angles_rad = have_previous_ ? previous_ : engine_.StandPose();
    s.fsr_n.fill(13.0);
    return s;
  }

  static KickRequest DefaultKick() {
    KickRequest r;
    r.action = KickAction::kKick;
    r.id = 1;
    return r;
  }

  // one tick with the contract checked against the previous command
  JointCommand Tick(const RobotState& s, const KickRequest& r) {
    const JointCommand c = engine_.Tick(s, r);
    ExpectContract(c, s.tick);
    previous_ = c.angles_rad;
    have_previous_ = true;
    ++tick_;
    return c;
  }

  void ExpectContract(const JointCommand& c, std::uint64_t tick) const {
    const RobotModel& m = engine_.model();
    EXPECT_EQ(c.tick, tick);
    for (int j = 0; j < kNumJoints; ++j) {
      const std::size_t i = static_cast<std::size_t>(j);
      const double q = c.angles_rad[i];
      ASSERT_TRUE(std::isfinite(q)) << kJointNames[i] << " tick " << tick;
      ASSERT_GE(q, m.limits(j).lower_rad - 1e-12) << kJointNames[i] << " tick " << tick;
      ASSERT_LE(q, m.limits(j).upper_rad + 1e-12) << kJointNames[i] << " tick " << tick;
      if (have_previous_) {
        ASSERT_LE(std::abs(q - previous_[i]), m.limits(j).velocity_rad_s * config_.dt_s + 1e-12)
            << kJointNames[i] << " tick " << tick;
      }
      ASSERT_TRUE(c.stiffness[i] >= 0.0 && c.stiffness[i] <= 1.0) << kJointNames[i];
    }
    ASSERT_TRUE(std::isfinite(c.phase_progress));
    ASSERT_TRUE(c.diag.com_ref_m.allFinite() && c.diag.zmp_ref_m.allFinite() && c.diag.kick_foot_m.allFinite())
        << "tick " << tick;
  }

  // runs the default kick with perfect tracking until `phase` is reached (or fails)
  void RunUntil(Phase phase) {
    const KickRequest r = DefaultKick();
    for (int k = 0; k < 400; ++k) {
      if (Tick(Following(), r).phase == phase) return;
    }
    FAIL() << "phase " << PhaseName(phase) << " never reached";
  }
};

// a state with field `f` (0..44 over every scalar of RobotState) set to `v`
RobotState WithField(RobotState s, int f, double v) {
  if (f == 0) {
    s.time_s = v;
  } else if (f <= kNumJoints) {
    s.joint_angles_rad[static_cast<std::size_t>(f - 1)] = v;
  } else if (f <= kNumJoints + 3) {
    s.imu_rpy_rad(f - kNumJoints - 1) = v;
  } else if (f <= kNumJoints + 6) {
    s.gyro_rad_s(f - kNumJoints - 4) = v;
  } else {
    s.fsr_n[static_cast<std::size_t>(f - kNumJoints - 7)] = v;
  }
  return s;
}
constexpr int kNumStateFields = 1 + kNumJoints + 3 + 3 + kNumFsr;

TEST_F(TickBadInputTest, EveryNonFiniteStateFieldHoldsTheLastCommandInEveryPhase) {
  const KickRequest r = DefaultKick();
  for (Phase phase : {Phase::kLean, Phase::kLift, Phase::kSwingBack, Phase::kKick, Phase::kReturn,
                      Phase::kPutDown, Phase::kCenter}) {
    RunUntil(phase);
    for (int f = 0; f < kNumStateFields; ++f) {
      for (double bad : {kNan, kInf, -kInf}) {
        const JointArray before = previous_;
        const JointCommand c = Tick(WithField(Following(), f, bad), r);
        EXPECT_EQ(c.status, KickStatus::kInvalidInput) << "field " << f << " phase " << PhaseName(phase);
        EXPECT_EQ(c.phase, phase) << "field " << f;
        EXPECT_EQ(0, std::memcmp(before.data(), c.angles_rad.data(), sizeof(double) * kNumJoints))
            << "field " << f << " value " << bad << ": not a hold";
      }
    }
  }
  // the kick carries on afterwards: the bad ticks did not advance or corrupt the machine
  for (int k = 0; k < 400 && Tick(Following(), r).phase != Phase::kStand; ++k) {
  }
  EXPECT_EQ(Tick(Following(), r).phase, Phase::kStand);
}

// Engine bug (reported to the lead, issue 7): Tick() advances its internal tick counter before it
// checks the state, so held (invalid-input) ticks move the ZMP plan's clock while the state
// machine stands still — after 60 held ticks in the lift phase the ZMP reference has left the
// support foot although the kicking foot is still up (60 held ticks = 0.6 s). Enable once src/kick_engine.cc is fixed.
TEST_F(TickBadInputTest, HeldTicksDoNotAdvanceThePlanClock) {
  const KickRequest r = DefaultKick();
  RunUntil(Phase::kLift);
  for (int k = 0; k < 60; ++k) (void)Tick(WithField(Following(), 1, kNan), r);
  for (int k = 0; k < 100; ++k) {
    const JointCommand c = Tick(Following(), r);
    if (c.phase != Phase::kLift && c.phase != Phase::kSwingBack && c.phase != Phase::kKick &&
        c.phase != Phase::kReturn) {
      break;
    }
    ASSERT_NEAR(c.diag.zmp_ref_m.y(), c.diag.support_foot_m.y(), 0.02)
        << "ZMP reference off the support foot " << k << " ticks after the hold, phase " << PhaseName(c.phase);
  }
}

TEST_F(TickBadInputTest, HugeFiniteStateValuesStayInLimits) {
  const KickRequest r = DefaultKick();
  std::mt19937 rng(77);
  std::uniform_int_distribution<int> field(0, kNumStateFields - 1);
  const double extremes[] = {1e308, -1e308, 1e-308, -4.9e-324, 1e6, -1e6, 3.3, -3.3};
  std::uniform_int_distribution<int> pick(0, 7);
  RunUntil(Phase::kLift);
  for (int k = 0; k < 2000; ++k) {
    RobotState s = Following();
    for (int n = 0; n < 3; ++n) s = WithField(s, field(rng), extremes[pick(rng)]);
    const JointCommand c = Tick(s, r);
    if (HasFatalFailure()) return;
    EXPECT_NE(c.status, KickStatus::kIdle);
  }
}

TEST_F(TickBadInputTest, TiltedImuGivesTheProtectivePoseWithLowStiffness) {
  const KickRequest r = DefaultKick();
  RunUntil(Phase::kSwingBack);
  RobotState s = Following();
  s.imu_rpy_rad.x() = 1.2;  // 69° roll: falling
  JointCommand c;
  for (int k = 0; k < 100; ++k) {  // it stays in the protective pose while the robot lies tilted
    c = Tick(s, r);
    EXPECT_EQ(c.status, KickStatus::kFalling);
    for (double st : c.stiffness) EXPECT_LT(st, 0.5);
  }
  // upright and calm again: the fall is released after fall_release_s, not before, and the
  // engine stands up from the protective pose within the rate limits; the kick counts as aborted.
  const int release = static_cast<int>(std::lround(engine_.config().estimator.fall_release_s / 0.01));
  for (int k = 0; k < release - 1; ++k) EXPECT_EQ(Tick(Following(), r).status, KickStatus::kFalling);
  int ticks = 0;
  do {
    c = Tick(Following(), r);
    ++ticks;
  } while (c.status == KickStatus::kFalling && ticks < 10);
  EXPECT_LT(ticks, 10);
  EXPECT_EQ(c.status, KickStatus::kAborted);
  // the servos take hold gradually: stiffness rises by stiffness_rise_per_s x dt per tick to 1
  const double rise = engine_.config().stiffness_rise_per_s * 0.01;
  double before = engine_.config().falling.stiffness;
  int ramp = 1;
  for (double st : c.stiffness) EXPECT_NEAR(st, before + rise, 1e-12);
  before += rise;
  while (c.stiffness[0] < 1.0 && ramp < 200) {
    c = Tick(Following(), r);
    for (double st : c.stiffness) EXPECT_NEAR(st, std::min(1.0, before + rise), 1e-12);
    before = std::min(1.0, before + rise);
    ++ramp;
  }
  EXPECT_EQ(ramp, static_cast<int>(std::ceil((1.0 - engine_.config().falling.stiffness) / rise - 1e-9)));
  for (double st : c.stiffness) EXPECT_EQ(st, 1.0);
  for (int k = 0; k < 300; ++k) c = Tick(Following(), r);
  EXPECT_EQ(c.phase, Phase::kStand);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_NEAR(c.angles_rad[static_cast<std::size_t>(j)], engine_.StandPose()[static_cast<std::size_t>(j)], 0.02);
}

TEST_F(TickBadInputTest, TimeAndTickCountersThatJumpOrRunBackwards) {
  const KickRequest r = DefaultKick();
  const double times[] = {-1.0, 1e9, 0.0, 0.0, 5.0, 4.99, -1e300, 1e300};
  for (int k = 0; k < 600; ++k) {
    RobotState s = Following();
    s.time_s = times[k % 8];
    s.tick = static_cast<std::uint64_t>(k % 3 == 0 ? 0 : 1000000 - k);
    const JointCommand c = engine_.Tick(s, r);
    ExpectContract(c, s.tick);
    if (HasFatalFailure()) return;
    previous_ = c.angles_rad;
    have_previous_ = true;
  }
}

TEST_F(TickBadInputTest, MalformedRequestsFromStandingAreRefusedAndTheRobotStands) {
  std::vector<KickRequest> bad;
  for (double v : {kNan, kInf, -kInf, 20.5, -1e9}) {
    for (int f = 0; f < 4; ++f) {
      KickRequest r = DefaultKick();
      (f < 2 ? r.ball_m : r.target_m)(f % 2) = v;
      bad.push_back(r);
    }
  }
  KickRequest on_ball = DefaultKick();
  on_ball.target_m = on_ball.ball_m + Eigen::Vector2d(0.03, 0.0);
  bad.push_back(on_ball);
  for (int v : {-1, 4, 1000, std::numeric_limits<int>::min()}) {
    KickRequest a = DefaultKick();
    a.action = static_cast<KickAction>(v);
    bad.push_back(a);
  }
  for (int v : {-1, 3, std::numeric_limits<int>::max()}) {
    KickRequest m = DefaultKick();
    m.mode = static_cast<KickMode>(v);
    bad.push_back(m);
    KickRequest l = DefaultKick();
    l.leg = static_cast<KickLeg>(v);
    bad.push_back(l);
  }
  for (std::size_t i = 0; i < bad.size(); ++i) {
    engine_.Reset();
    have_previous_ = false;
    for (int k = 0; k < 30; ++k) {
      const JointCommand c = Tick(Following(), bad[i]);
      ASSERT_EQ(c.phase, Phase::kStand) << "request " << i << " started an action";
      if (k == 0 && bad[i].action == KickAction::kKick) {
        EXPECT_EQ(c.status, KickStatus::kInvalidInput) << "request " << i;
      }
    }
  }
}

TEST_F(TickBadInputTest, RequestGoingBadBeforeTheKickAbortsIntoASafeStance) {
  for (Phase phase : {Phase::kLean, Phase::kLift, Phase::kSwingBack}) {
    engine_.Reset();
    have_previous_ = false;
    RunUntil(phase);
    KickRequest r = DefaultKick();
    r.ball_m.y() = kNan;
    JointCommand c = Tick(Following(), r);
    EXPECT_EQ(c.status, KickStatus::kAborted) << PhaseName(phase);
    int ticks = 0;
    while (c.phase != Phase::kStand && ticks++ < 300) {
      c = Tick(Following(), r);
      ASSERT_NE(c.phase, Phase::kKick) << "kicked after an abort in " << PhaseName(phase);
    }
    EXPECT_EQ(c.phase, Phase::kStand) << PhaseName(phase);
    EXPECT_EQ(c.status, KickStatus::kAborted) << "the status must keep saying why";
    // safe stance: back at the stand pose (both feet down, CoM centred)
    for (int k = 0; k < 100; ++k) c = Tick(Following(), r);
    for (int j = 0; j < kNumJoints; ++j) {
      if (j == Index(JointId::kHeadYaw) || j == Index(JointId::kHeadPitch)) continue;
      EXPECT_NEAR(c.angles_rad[static_cast<std::size_t>(j)], engine_.StandPose()[static_cast<std::size_t>(j)], 0.05)
          << kJointNames[static_cast<std::size_t>(j)] << " after an abort in " << PhaseName(phase);
    }
  }
}

// Reset() must really forget: a sequence after Reset gives the same bits as a new engine.
TEST_F(TickBadInputTest, ResetAfterBadInputEqualsAFreshEngine) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  KickRequest left = DefaultKick();
  left.ball_m = {0.17, 0.05};
  left.leg = KickLeg::kLeft;
  for (int k = 0; k < 300; ++k) {
    RobotState s = Following();
    if (k % 17 == 0) s.imu_rpy_rad.y() = kNan;
    if (k == 250) s.imu_rpy_rad.x() = 1.0;  // ends falling
    (void)Tick(s, left);
  }
  engine_.Reset(/*keep_last_command=*/false);
  KickEngine fresh(config_, kUrdf);
  const KickRequest r = DefaultKick();
  JointArray qa = engine_.StandPose(), qb = fresh.StandPose();
  for (std::uint64_t k = 0; k < 300; ++k) {
    RobotState sa;
    sa.tick = k;
    sa.time_s = 0.01 * static_cast<double>(k);
    sa.fsr_n.fill(13.0 + u(rng));
    RobotState sb = sa;
    sa.joint_angles_rad = qa;
    sb.joint_angles_rad = qb;
    const JointCommand a = engine_.Tick(sa, r);
    const JointCommand b = fresh.Tick(sb, r);
    ASSERT_EQ(0, std::memcmp(a.angles_rad.data(), b.angles_rad.data(), sizeof(double) * kNumJoints)) << "tick " << k;
    ASSERT_EQ(a.phase, b.phase) << k;
    ASSERT_EQ(a.status, b.status) << k;
    qa = a.angles_rad;
    qb = b.angles_rad;
  }
}

}  // namespace
}  // namespace naokick
