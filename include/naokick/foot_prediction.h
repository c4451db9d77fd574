#pragma once
/// @file foot_prediction.h
/// KickPlanner::PredictedFootGap() run a slice at a time: the engine predicts where the real
/// kicking foot goes over a few ticks of standing instead of in the one tick that accepts the
/// kick (a prediction is 130–175 predicted ticks, ~2 ms on a desktop core; in slices of 25 the
/// tick pays ~0.32 ms). Allocation-free; the state of a prediction lives in the object.

#include <optional>

#include <Eigen/Core>

#include "naokick/easing.h"
#include "naokick/joints.h"
#include "naokick/kick_planner.h"
#include "naokick/output_limiter.h"
#include "naokick/robot_model.h"
#include "naokick/whole_body_ik.h"

namespace naokick {

class FootPrediction {
 public:
  /// Longest actuation delay predicted [ticks] (tracking.delay_s beyond it is clamped).
  static constexpr int kMaxDelayTicks = 10;

  /// Predictions for `planner`'s plans (not owned; it must outlive this object).
  explicit FootPrediction(const KickPlanner& planner) noexcept;

  /// Starts predicting the timed `plan` (KickPlanner::Time()) from the joints `start_q` with the
  /// CoM target `com_target` [m]: the robot brought to rest at the lifted neutral pose (a few
  /// whole-body IK solves). An untimed plan or a non-finite target is done at once (gaps +∞).
  void Start(const KickPlan& plan, const Eigen::Vector2d& com_target, const JointArray& start_q) noexcept;

  /// Predicts up to `ticks` more engine ticks (≥ 1; the timing of each move and of the kick
  /// phase counts as one); true once the prediction is done (also when none was started).
  bool Advance(int ticks) noexcept;

  bool done() const noexcept { return stage_ == Stage::kDone; }
  /// The gaps so far (final once done()).
  const KickPlanner::FootGaps& gaps() const noexcept { return gaps_; }

 private:
  enum class Stage { kSwingBack, kKick, kReturn, kHold, kRaisedReturn, kRaisedHold, kDone };

  // The predicted robot: the engine's command pipeline (a copy of its whole-body IK, an output
  // limiter), the commands in flight, and the leg joints as they move.
  struct Robot {
    Robot(const WholeBodyIK& body, const OutputLimiter& out) : probe(body), limiter(out) {}
    WholeBodyIK probe;
    OutputLimiter limiter;
    JointArray q{};        // the last wanted angles (the IK's warm start)
    JointArray command{};  // the last command
    JointArray actual{};   // where the joints are
    std::array<JointArray, kMaxDelayTicks + 1> in_flight{};
    // the kicking leg's joints (hip yaw-pitch, hip roll, hip pitch, knee, ankle pitch, ankle
    // roll): gravity torque, velocity and joint-space inertia (RobotModel::ChainInertia plus the
    // armature); how far each support-leg joint gives
    std::array<double, kNumLegJoints> gravity{}, sag{};
    Eigen::Matrix<double, kNumLegJoints, 1> rate = Eigen::Matrix<double, kNumLegJoints, 1>::Zero();
    RobotModel::LegInertia inertia = RobotModel::LegInertia::Identity();
    int tick = 0;
  };

  void Loads(Robot* r) noexcept;
  void Step(Robot* r, const Eigen::Isometry3d& sole) noexcept;
  // times the point-to-point move as the engine's StretchMove does; its ticks
  int TimeMove(Robot* r, double nominal_s, bool catch_up) noexcept;
  // the stage's first step: time its move or the kick phase, and set its ticks
  void Begin(Stage stage) noexcept;

  const KickPlanner& planner_;
  Side side_ = Side::kRight;
  Side support_ = Side::kLeft;
  int delay_ = 0;
  int substeps_ = 1;
  double h_ = 0.001;
  std::array<double, kNumLegJoints> torque_max_{};
  Eigen::Vector2d com_target_ = Eigen::Vector2d::Zero();
  KickPlan kick_;  // the plan, its kick phase timed where the prediction reaches it
  std::optional<Robot> level_, raised_;
  Robot* robot_ = nullptr;  // the one the stage moves
  Stage stage_ = Stage::kDone;
  bool begun_ = false;  // the stage's move (or kick phase) is timed
  FootMove move_;
  int stage_ticks_ = 0, k_ = 0;
  KickPlanner::FootGaps gaps_;
  RobotModel::LinkPoses poses_{};
};

}  // namespace naokick
