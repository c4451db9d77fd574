#pragma once
/// @file closed_loop.h
/// The closed loop of kick_sim (README, "kick_sim"), shared by the in-process engine and the remote
/// engine over LCM (kick_sim --lcm) or over LoLA (kick_sim --lola): each tick (tick_s, 10 ms by default)
///   RobotState s = plant.ReadState();  request.ball_m = true ball;  controller.Tick(s, request)
///   → metrics, CSV row, observer → plant.Apply(command); plant.Step()
/// until the duration cap (a kick: 2 s after it ended, at most 20 s), a fall or a blow-up, then
/// the run summary and kick_sim's exit code. Both controllers see the same inputs in the same
/// order, so they give the same outcome (bit-identical CSV when the controller is deterministic).

#include <cstdint>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "naokick/joint_command.h"
#include "naokick/kick_engine.h"
#include "naokick/kick_request.h"
#include "naokick/robot_state.h"
#include "plant.h"
#include "run_summary.h"

namespace naokick::sim {

inline constexpr double kTickS = 0.01;            ///< default engine period [s] (ClosedLoopConfig::tick_s)
inline constexpr double kKickCapS = 20.0;         ///< default kick run: at most this long [s] …
inline constexpr double kAfterKickS = 2.0;        ///< … and until this long after the kick ended [s]
inline constexpr double kBallRestSpeedMps = 0.005;  ///< a ball slower than this is at rest (summary) [m/s]
inline constexpr double kBalanceDefaultS = 5.0;   ///< stand / lean / lift default duration [s]
inline constexpr double kMinBallMoveM = 0.1;      ///< a kick must move the ball farther than this [m]

/// What computes the joint command of a tick: the in-process KickEngine or a remote one.
class Controller {
 public:
  virtual ~Controller() = default;
  /// The command for `state` under `request`. Returns false if no command could be had (the run
  /// then ends with LoopEnd::kControllerFailed and error() says why). Called on the loop thread.
  virtual bool Tick(const RobotState& state, const KickRequest& request, JointCommand* command) noexcept = 0;
  /// One line: why the last Tick() returned false.
  virtual std::string error() const { return {}; }
};

/// The engine in this process: Tick() is KickEngine::Tick().
class EngineController final : public Controller {
 public:
  explicit EngineController(KickEngine* engine) : engine_(engine) {}
  bool Tick(const RobotState& state, const KickRequest& request, JointCommand* command) noexcept override {
    *command = engine_->Tick(state, request);
    return true;
  }

 private:
  KickEngine* engine_;
};

/// Per-tick CSV log (the README's columns, then the 26 joint targets). An empty path logs nothing.
class CsvLog {
 public:
  /// Opens `path` and writes the header; throws std::runtime_error if it cannot be written.
  explicit CsvLog(const std::string& path);
  ~CsvLog();
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;

  void Row(double t_s, const JointCommand& command, const PlantTruth& truth);
  /// Closes the file; false if it could not be written completely.
  bool Close();
  /// Closes and deletes the file (a failed run leaves no partial result).
  void Remove();

 private:
  void V(double v);
  void V3(const Eigen::Vector3d& v);
  std::string path_;
  std::FILE* file_ = nullptr;
};

/// Called every tick with the plant, the command of that tick and its time [s] (t = k · tick_s),
/// after the controller's Tick() and the CSV row and before the command is applied: the plant
/// shows the state at t. Set up outside the loop (e.g. a renderer); runs on the loop thread,
/// never inside the controller's Tick().
using TickObserver = std::function<void(NaoPlant& plant, const JointCommand& command, double t_s)>;

struct ClosedLoopConfig {
  /// The request of every tick; ball_m is replaced by the true ball position each tick.
  KickRequest request;
  std::string scenario = "kick";         ///< echoed in the summary
  std::optional<double> duration_s;      ///< simulated seconds; empty: the defaults above
  /// From this time on [s] the request's ball is NaN (the ball "vanished", issue 7).
  std::optional<double> ball_vanish_s;
  /// The request keeps its ball (the start position) on every tick instead of the true ball: a
  /// host without ball perception, e.g. naokick_lola --ball (kick_sim --fixed-ball).
  bool fixed_ball = false;
  int delay_ticks = 1;                   ///< echoed in the summary
  /// FK of the commanded joints for the kicking foot's tracking error (RunSummary::
  /// kick_foot_max_position_error_m); null: not measured. Not owned; outlives the run.
  const RobotModel* robot_model = nullptr;
  std::vector<Push> pushes;              ///< echoed with their capture-point bounds
  double com_height_m = 0.26;            ///< the engine's CoM height (summary, capture-point bound) [m]
  /// The engine's ablation switches (BalanceConfig), echoed in the summary.
  bool preview_enabled = true;
  bool feedback_enabled = true;
  bool arms_enabled = true;
  double tick_s = kTickS;                ///< the engine's period = the plant's tick (kick_sim: config dt_s) [s]
  /// The request's action from this time on [s]; before it a stand request (same ball and
  /// target, id 0), so the engine sees the ball and the robot before it is asked (kick_sim
  /// --request-at). Empty: from the first tick.
  std::optional<double> request_at_s;
  /// The perceived ball (kick_sim --ball-latency, --ball-noise): the request carries the true
  /// ball of this many ticks ago [ticks], [0, 100] (before the first tick: the start position) …
  int ball_latency_ticks = 0;
  /// … plus Gaussian noise of this σ on each coordinate [m], [0, 0.1], from its own generator
  /// seeded by ball_noise_seed (kick_sim: --noise-seed), so the plant's sensor noise is unchanged.
  double ball_noise_m = 0.0;
  std::uint32_t ball_noise_seed = 0;

  /// Duration cap of the run [s] (duration_s, or 20 s for a kick, 5 s otherwise).
  double DurationCap() const noexcept;
};

/// How the loop ended.
enum class LoopEnd : int {
  kCompleted = 0,     ///< ran to its end (summary and exit code valid)
  kUnreachable,       ///< a kick the engine refused as unreachable before it started
  kControllerFailed,  ///< the controller gave no command (error says why)
};

struct ClosedLoopResult {
  LoopEnd end = LoopEnd::kCompleted;
  /// kick_sim's exit code: 0 the robot stayed up (and a kick moved the ball), 1 otherwise.
  int exit_code = 0;
  RunSummary summary;
  std::string error;  ///< for kControllerFailed
  long ticks = 0;
  KickRefusal refusal = KickRefusal::kNone;  ///< for kUnreachable: why (kNone: not reported, e.g. over LCM)
};

/// Runs the loop on `plant` with `controller`, logging to `log` (may be null) and calling
/// `observer` (may be empty) after each tick.
ClosedLoopResult RunClosedLoop(const ClosedLoopConfig& config, NaoPlant* plant, Controller* controller,
                               CsvLog* log, const TickObserver& observer = {});

}  // namespace naokick::sim
