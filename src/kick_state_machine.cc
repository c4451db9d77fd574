#include "naokick/kick_state_machine.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace naokick {
namespace {

void Require(bool ok, const char* field, double value, const char* range) {
  if (!ok) {
    throw std::invalid_argument(std::string("KickStateMachineConfig.") + field + " = " +
                                std::to_string(value) + " is out of range; accepted: " + range);
  }
}

int Ticks(double seconds, double dt) noexcept {
  return std::max(1, static_cast<int>(std::lround(seconds / dt)));
}

}  // namespace

void KickStateMachineConfig::Validate() const {
  Require(std::isfinite(dt_s) && dt_s > 0.0 && dt_s <= 0.1, "dt_s", dt_s, "(0, 0.1]");
  const auto duration = [&](const char* name, double v) {
    Require(std::isfinite(v) && v >= dt_s && v <= 10.0, name, v, "[dt_s, 10] s");
  };
  duration("durations.lean_s", durations.lean_s);
  duration("durations.lift_s", durations.lift_s);
  duration("durations.swing_back_s", durations.swing_back_s);
  duration("durations.return_s", durations.return_s);
  duration("durations.put_down_s", durations.put_down_s);
  duration("durations.center_s", durations.center_s);
  // the kick phase: at least 2 interpolation points, at most 200
  const auto kick = [&](const char* name, double v) {
    Require(std::isfinite(v) && v >= 2.0 * dt_s && v <= 200.0 * dt_s, name, v, "[2 dt_s, 200 dt_s] s");
  };
  kick("durations.kick_precise_s", durations.kick_precise_s);
  kick("durations.kick_strong_s", durations.kick_strong_s);
  Require(precise_control_points == 3 || precise_control_points == 4, "precise_control_points",
          precise_control_points, "3 or 4");
  Require(strong_control_points == 3 || strong_control_points == 4, "strong_control_points",
          strong_control_points, "3 or 4");
  // requests lie within ±20 m (KickEngine), so no ball-target distance exceeds 57 m; a ball
  // more than 0.5 m to the side is beside the robot, not in front of it.
  Require(std::isfinite(strong_distance_m) && strong_distance_m > 0.0 && strong_distance_m <= 60.0,
          "strong_distance_m", strong_distance_m, "(0, 60] m");
  Require(std::isfinite(central_band_m) && central_band_m >= 0.0 && central_band_m <= 0.5,
          "central_band_m", central_band_m, "[0, 0.5] m");
  Require(std::isfinite(cross_kick_max_abs_y_m) && cross_kick_max_abs_y_m > 0.0 && cross_kick_max_abs_y_m <= 0.5,
          "cross_kick_max_abs_y_m", cross_kick_max_abs_y_m, "(0, 0.5] m");
  Require(std::isfinite(cross_kick_bearing_rad) && cross_kick_bearing_rad > 0.0 &&
              cross_kick_bearing_rad <= M_PI,
          "cross_kick_bearing_rad", cross_kick_bearing_rad, "(0, pi] rad");
}

KickStateMachine::KickStateMachine(const KickStateMachineConfig& config) : config_(config) {
  config_.Validate();
}

KickChoice KickStateMachine::Choose(const KickRequest& request, double strong_distance_m) const noexcept {
  KickChoice c;
  const Eigen::Vector2d d = request.target_m - request.ball_m;
  const double bearing = std::atan2(d.y(), d.x());
  const double ball_y = request.ball_m.y();
  if (std::abs(ball_y) < config_.central_band_m) {
    // central ball: the target side decides (target right → left leg, and vice versa).
    c.kick_side = bearing < 0.0 ? Side::kLeft : Side::kRight;
  } else {
    c.kick_side = ball_y > 0.0 ? Side::kLeft : Side::kRight;
    const double towards_ball_side = ball_y > 0.0 ? bearing : -bearing;
    // (a ball beside or behind the feet, x <= 0, is kicked that way by the heel or the outside of
    // its own foot: the other foot cannot cross behind the support foot)
    if (towards_ball_side >= config_.cross_kick_bearing_rad &&
        std::abs(ball_y) < config_.cross_kick_max_abs_y_m && request.ball_m.x() > 0.0) {
      c.kick_side = Other(c.kick_side);
    }
  }
  if (request.leg == KickLeg::kLeft) c.kick_side = Side::kLeft;
  if (request.leg == KickLeg::kRight) c.kick_side = Side::kRight;

  c.strong = request.mode == KickMode::kStrong ||
             (request.mode == KickMode::kAuto && d.norm() > strong_distance_m);
  c.num_points = Ticks(c.strong ? config_.durations.kick_strong_s : config_.durations.kick_precise_s, config_.dt_s);
  c.num_control_points = c.strong ? config_.strong_control_points : config_.precise_control_points;
  return c;
}

void KickStateMachine::Start(KickAction action, const KickChoice& choice) noexcept {
  action_ = action;
  choice_ = choice;
  aborted_ = false;
  stretched_.fill(0);
  Enter(action == KickAction::kStand ? Phase::kStand : Phase::kLean);
}

Phase KickStateMachine::Successor(KickAction action, Phase p) noexcept {
  // the transition table of the kick; balance actions end early in kHold.
  struct Edge {
    Phase from;
    Phase to;
  };
  static constexpr std::array<Edge, 7> kKickEdges = {{
      {Phase::kLean, Phase::kLift},
      {Phase::kLift, Phase::kSwingBack},
      {Phase::kSwingBack, Phase::kKick},
      {Phase::kKick, Phase::kReturn},
      {Phase::kReturn, Phase::kPutDown},
      {Phase::kPutDown, Phase::kCenter},
      {Phase::kCenter, Phase::kStand},
  }};
  if (action == KickAction::kLean && p == Phase::kLean) return Phase::kHold;
  if (action == KickAction::kLift && p == Phase::kLift) return Phase::kHold;
  if (p == Phase::kHold) return Phase::kHold;
  for (const Edge& e : kKickEdges) {
    if (e.from == p) return e.to;
  }
  return Phase::kStand;
}

int KickStateMachine::PhaseTicks(Phase p) const noexcept {
  const int stretched = stretched_[static_cast<std::size_t>(p)];
  return stretched > 0 && p != Phase::kKick ? stretched : NominalTicks(p);
}

int KickStateMachine::NominalTicks(Phase p) const noexcept {
  const PhaseDurations& d = config_.durations;
  switch (p) {
    case Phase::kLean: return Ticks(d.lean_s, config_.dt_s);
    case Phase::kLift: return Ticks(d.lift_s, config_.dt_s);
    case Phase::kSwingBack: return Ticks(d.swing_back_s, config_.dt_s);
    case Phase::kKick: return std::max(1, choice_.num_points);
    case Phase::kReturn: return Ticks(d.return_s, config_.dt_s);
    case Phase::kPutDown: return Ticks(d.put_down_s, config_.dt_s);
    case Phase::kCenter: return Ticks(d.center_s, config_.dt_s);
    case Phase::kStand:
    case Phase::kHold: return 1;
  }
  return 1;
}

double KickStateMachine::KickDuration(int kick_ticks) const noexcept {
  int ticks = 0;
  for (Phase p = Phase::kLean; p != Phase::kStand; p = Successor(KickAction::kKick, p)) {
    ticks += p == Phase::kKick ? std::max(1, kick_ticks) : NominalTicks(p);
  }
  return ticks * config_.dt_s;
}

double KickStateMachine::progress() const noexcept {
  if (phase_ == Phase::kStand || phase_ == Phase::kHold) return 1.0;
  return std::min(1.0, static_cast<double>(ticks_ + 1) / PhaseTicks(phase_));
}

const PhaseRecord& KickStateMachine::Record(Phase p) noexcept {
  using F = FootMotion;
  using Z = ZmpGoal;
  using W = When;
  // phase       foot             ZMP by the end  in air  stabiliser      arms     leg free         abort to          bad request aborts  ready
  static constexpr std::array<PhaseRecord, kNumPhases> kTable = {{
      {Phase::kStand, F::kGround, Z::kCenter, false, W::kAlways, W::kNever, W::kNever, Phase::kStand, false, ReadyWhen::kTimeUp},
      {Phase::kLean, F::kGround, Z::kSupport, false, W::kNever, W::kAlways, W::kNever, Phase::kCenter, true, ReadyWhen::kComOverSupport},
      {Phase::kLift, F::kToLifted, Z::kSupport, true, W::kNever, W::kAlways, W::kNever, Phase::kPutDown, true, ReadyWhen::kTimeUp},
      {Phase::kSwingBack, F::kToSwingBack, Z::kSupport, true, W::kNever, W::kAlways, W::kNever, Phase::kPutDown, true, ReadyWhen::kTimeUp},
      {Phase::kKick, F::kAlongCurve, Z::kSupport, true, W::kNever, W::kAlways, W::kNever, Phase::kPutDown, false, ReadyWhen::kTimeUp},
      {Phase::kReturn, F::kOverBall, Z::kSupport, true, W::kNever, W::kAlways, W::kNever, Phase::kPutDown, false, ReadyWhen::kTimeUp},
      {Phase::kPutDown, F::kToGround, Z::kSupport, true, W::kNever, W::kAlways, W::kNever, Phase::kPutDown, false, ReadyWhen::kTimeUp},
      {Phase::kCenter, F::kGround, Z::kCenter, false, W::kNever, W::kAlways, W::kNever, Phase::kCenter, false, ReadyWhen::kTimeUp},
      // a held pose: the lift hold keeps the foot up (arms on), the lean hold both feet down (stabiliser on)
      {Phase::kHold, F::kHoldPose, Z::kSupport, false, W::kFeetDown, W::kFootInAir, W::kFootInAir, Phase::kCenter, true, ReadyWhen::kTimeUp},
  }};
  return kTable[static_cast<std::size_t>(p)];
}

bool KickStateMachine::FootInAir() const noexcept {
  if (phase_ == Phase::kHold) return action_ == KickAction::kLift && !aborted_;
  return record().foot_in_air;
}

bool KickStateMachine::Holds(When w) const noexcept {
  switch (w) {
    case When::kNever: return false;
    case When::kAlways: return true;
    case When::kFootInAir: return FootInAir();
    case When::kFeetDown: return !FootInAir();
  }
  return false;
}

bool KickStateMachine::Next(bool ready) noexcept {
  if (phase_ == Phase::kStand || phase_ == Phase::kHold) return false;
  ++ticks_;
  const int duration = PhaseTicks(phase_);
  const int max_wait = Ticks(kMaxWaitS, config_.dt_s);
  if (ticks_ < duration || (!ready && ticks_ < duration + max_wait)) return false;
  Phase next = Successor(action_, phase_);
  if (aborted_ && phase_ == Phase::kPutDown) next = Phase::kCenter;
  if (next == Phase::kStand) action_ = KickAction::kStand;
  Enter(next);
  return true;
}

void KickStateMachine::Abort() noexcept {
  if (phase_ == Phase::kStand) return;
  const bool in_air = FootInAir();
  aborted_ = true;
  action_ = KickAction::kKick;  // the kick table holds the way back to standing
  // a held pose with the foot up must put it down first; put_down and center already lead back.
  Enter(phase_ == Phase::kHold && in_air ? Phase::kPutDown : record().abort_to);
}

void KickStateMachine::StretchPhase(Phase p, int ticks) noexcept {
  if (p == Phase::kStand || p == Phase::kHold) return;
  if (p == Phase::kKick) {
    SetKickTicks(ticks);
    return;
  }
  stretched_[static_cast<std::size_t>(p)] = std::max(NominalTicks(p), ticks);
}

void KickStateMachine::Enter(Phase p) noexcept {
  phase_ = p;
  ticks_ = 0;
}

}  // namespace naokick
