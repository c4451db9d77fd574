#pragma once
/// @file kick_state_machine.h
/// The kick's phases as data (a transition table and per-phase durations) plus one transition
/// function, and the choice of kicking leg and strength (docs/method.md).

#include <array>

#include <Eigen/Core>

#include "naokick/joints.h"
#include "naokick/kick_phase.h"
#include "naokick/kick_request.h"

namespace naokick {

/// Durations of the timed phases [s]. The kick phase lasts num_points ticks (one Bézier
/// interpolation point per tick).
struct PhaseDurations {
  double lean_s = 0.30;
  double lift_s = 0.20;
  double swing_back_s = 0.25;
  double return_s = 0.25;
  double put_down_s = 0.25;
  double center_s = 0.09;
  /// The kick phase: a precise and a strong kick's curve is followed in this time (one Bézier
  /// interpolation point per tick: round(kick_*_s / dt_s) points); a strong kick is stretched when
  /// its joints need longer (KickPlanner::Time). The thesis used 10 and 5 points in Webots; on the
  /// NAO's joint velocity limits (6.4 rad/s pitch) the foot cannot follow a 0.1 s curve, so the
  /// defaults are the times measured best in kick_sim (20 and 14 ticks of 10 ms).
  double kick_precise_s = 0.20;
  double kick_strong_s = 0.14;
};

struct KickStateMachineConfig {
  double dt_s = 0.01;                 ///< tick [s], (0, 0.1]
  PhaseDurations durations;           ///< each in [dt, 10] s
  int precise_control_points = 4;     ///< Bézier control points of a precise kick, 3 or 4
  int strong_control_points = 3;      ///< Bézier control points of a strong kick, 3 or 4
  double strong_distance_m = 2.5;     ///< ball→target distance above which kAuto kicks strong, (0, 60] m
  double central_band_m = 0.03;       ///< |ball y| below this: the ball is "central", [0, 0.5] m
  /// A ball clearly on one side whose kick bearing points this far towards that side or more is
  /// kicked by the other leg (cross kick), (0, π] rad.
  double cross_kick_bearing_rad = 1.0471975511965976;
  /// Cross kicks only for a ball in front of the feet: |ball y| below this [m], > 0, and ahead
  /// of the sole centres (ball x > 0). A ball beside a foot (further out) kicked outwards is a
  /// side kick of that foot, one behind the feet a heel kick of its own foot.
  double cross_kick_max_abs_y_m = 0.1;
  void Validate() const;
};

/// How the kicking foot's target moves during a phase (the engine's foot-target generator).
enum class FootMotion : int {
  kGround = 0,    ///< on its ground pose
  kToLifted,      ///< from where the phase began to the lifted neutral pose (smoothstep)
  kOverBall,      ///< as kToLifted, rising over the ball's path by its radius at the middle (after a kick)
  kToSwingBack,   ///< to the plan's swing-back point, following the latest ball (smoothstep)
  kAlongCurve,    ///< along the plan's Bézier curve, by its time law
  kToGround,      ///< down to its ground pose (smoothstep)
  kHoldPose,      ///< lifted neutral while the foot is in the air, else on the ground
};

/// Where the ZMP reference is by the end of a phase.
enum class ZmpGoal : int {
  kCenter = 0,  ///< the middle between the feet
  kSupport,     ///< the centre of the support foot
};

/// A condition of the phase (on the foot being in the air) for a balance element.
enum class When : int { kNever = 0, kAlways, kFootInAir, kFeetDown };

/// What must hold, besides the phase's time being up, before the phase may end.
enum class ReadyWhen : int {
  kTimeUp = 0,     ///< nothing more
  kComOverSupport, ///< the estimated capture point lies over the support foot (at most kMaxWaitS later)
};

/// One phase as data: its foot-target generator, ZMP goal, balance policy, abort successor,
/// ready predicate. The duration comes from PhaseDurations (the kick phase from the plan).
struct PhaseRecord {
  Phase phase;
  FootMotion foot;
  ZmpGoal zmp;
  bool foot_in_air;           ///< the kicking foot is off the ground (kHold: in a lift action only)
  When stabilise;             ///< the CoM stabiliser acts
  When arms;                  ///< the arm P controller acts
  When leg_free;              ///< the lifted leg has no task of its own (the counterweight acts)
  Phase abort_to;             ///< the phase an abort goes to (the phase itself: no change)
  bool abort_on_bad_request;  ///< a request that goes bad here aborts (before the kick)
  ReadyWhen ready;
};

/// Leg and strength chosen for one kick.
struct KickChoice {
  Side kick_side = Side::kRight;
  bool strong = false;
  int num_points = 10;          ///< ticks of the kick phase
  int num_control_points = 4;   ///< 3 (strong) or 4 (precise)
};

/// The phase sequence of a kick and of the balance actions.
///
/// kick:  stand → lean → lift → swing_back → kick → return → put_down → center → stand
/// lean:  stand → lean → hold;   lift: stand → lean → lift → hold
/// abort: lean → center; lift/swing_back/kick/return → put_down → center; hold → center if the
///        foot is down, else put_down.
class KickStateMachine {
 public:
  explicit KickStateMachine(const KickStateMachineConfig& config);

  /// Leg choice (docs/method.md): ball clearly right → right leg, clearly left → left leg; a central
  /// ball is kicked by the leg opposite the target side ("target right → left leg"); a ball
  /// clearly on one side, in front of the feet, kicked steeply towards that side uses the other
  /// leg (cross kick).
  /// Strength: ball→target distance > strong_distance_m → strong. Both overridable by `request`.
  KickChoice Choose(const KickRequest& request) const noexcept { return Choose(request, config_.strong_distance_m); }
  /// The same with kAuto kicking strong above `strong_distance_m` (the distance model's longest
  /// precise kick) instead of the configuration's.
  KickChoice Choose(const KickRequest& request, double strong_distance_m) const noexcept;

  /// Starts an action from kStand. For kKick, `choice` sets the kick phase length.
  void Start(KickAction action, const KickChoice& choice) noexcept;

  /// Advances one tick; returns true when the phase changed at this tick.
  /// `ready` must be true for a timed phase to end (e.g. the CoM arrived); a phase that is not
  /// ready when its time is up waits (at most `max_wait_s` extra), then moves on anyway.
  bool Next(bool ready = true) noexcept;

  /// Leaves the current action safely (see the class comment). No-op in kStand.
  void Abort() noexcept;

  /// Sets the length of the kick phase [ticks, >= 1] (the engine stretches it so that the
  /// kicking leg's joints stay within their velocity limits); takes effect at once.
  void SetKickTicks(int ticks) noexcept { choice_.num_points = ticks < 1 ? 1 : ticks; }

  /// Lengthens a timed phase of the running action to `ticks` (at least its nominal length from
  /// PhaseDurations; the engine stretches a foot move so that its joints stay within their
  /// velocity limits). For kKick as SetKickTicks; kStand and kHold are not timed (no-op). The
  /// stretch holds until the next Start().
  void StretchPhase(Phase p, int ticks) noexcept;

  Phase phase() const noexcept { return phase_; }
  KickAction action() const noexcept { return action_; }
  const KickChoice& choice() const noexcept { return choice_; }
  bool aborted() const noexcept { return aborted_; }
  /// Ticks spent in the current phase (0 on its first tick).
  int ticks_in_phase() const noexcept { return ticks_; }
  /// Ticks phase `p` lasts in the running action (its nominal length or StretchPhase's).
  int PhaseTicks(Phase p) const noexcept;
  /// Ticks phase `p` lasts by PhaseDurations (the kick phase: the choice's points).
  int NominalTicks(Phase p) const noexcept;
  /// The nominal length of a whole kick, lean start to center end, with a kick phase of
  /// `kick_ticks` [s] (a ready predicate or a stretched foot move may make it longer).
  double KickDuration(int kick_ticks) const noexcept;
  /// 0..1 progress within the current phase.
  double progress() const noexcept;
  /// True while the kicking foot is (planned to be) off the ground.
  bool FootInAir() const noexcept;

  /// The record of phase `p` (the phase table).
  static const PhaseRecord& Record(Phase p) noexcept;
  /// The record of the current phase.
  const PhaseRecord& record() const noexcept { return Record(phase_); }
  /// `w` evaluated for the current phase (foot in the air or not).
  bool Holds(When w) const noexcept;
  /// The phase after `p` in `action` (the transition table).
  static Phase Successor(KickAction action, Phase p) noexcept;

  static constexpr double kMaxWaitS = 0.5;

 private:
  void Enter(Phase p) noexcept;

  KickStateMachineConfig config_;
  KickAction action_ = KickAction::kStand;
  KickChoice choice_;
  Phase phase_ = Phase::kStand;
  int ticks_ = 0;
  bool aborted_ = false;
  std::array<int, kNumPhases> stretched_{};  // StretchPhase's lengths [ticks]; 0: nominal
};

}  // namespace naokick
