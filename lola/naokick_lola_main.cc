// naokick_lola: the naokick kick engine on a NAO V6, speaking LoLA (issue 14).
//
//   naokick_lola [--socket PATH] [--config F] [--lcm URL]
//                [--kick --ball X,Y --target X,Y [--mode auto|precise|strong] [--leg auto|left|right]]
//
// Connects to LoLA's Unix socket (default /tmp/robocup), decodes each sensor message, runs
// KickEngine::Tick at LoLA's 12 ms (the engine configured with dt_s 0.012) and answers each sensor
// message with one actuator message. The safety behaviour (start ramp from the measured pose, hold
// answers to bad messages, falling, shutdown ramp) is lola_session.h's. Requests: one kick from the
// command line (then it holds the stand), or NAOKICK_REQUEST over LCM (--lcm). Every wait is at
// most one cycle. SIGINT/SIGTERM ramp the stiffness down, then it exits 0. Exit 1: LoLA closed the
// connection or went silent; 2: bad input (one line on stderr).

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli_util.h"
#include "engine_cli.h"
#include "lola_codec.h"
#include "lola_session.h"
#include "naokick/kick_engine.h"
#include "naokick/kick_engine_config.h"
#include "unix_socket.h"
#ifdef NAOKICK_HAVE_LCM
#include "lola_lcm_link.h"
#endif

namespace {

using naokick::cli::OneLine;
using naokick::cli::UsageError;
namespace nl = naokick::lola;
using Clock = std::chrono::steady_clock;

constexpr double kLolaCycleS = 0.012;  // LoLA: 83 Hz
constexpr std::size_t kReadChunk = 4096;

volatile sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

struct Options {
  std::string socket_path = "/tmp/robocup";
  std::string config_path = std::string(NAOKICK_CONFIG_DIR) + "/lola.yaml";
  std::string urdf_path = std::string(NAOKICK_MODEL_DIR) + "/nao.urdf";
  std::string distance_path = std::string(NAOKICK_MODEL_DIR) + "/kick_distance.yaml";  // --distance-model
  std::string regions_path = std::string(NAOKICK_MODEL_DIR) + "/kick_regions.yaml";    // --regions
  std::string lcm_url;
  double request_timeout_s = 0.5;
  bool kick = false;
  naokick::KickRequest request;  // the --kick request
  double connect_timeout_s = 10.0;
  double silence_timeout_s = 1.0;
  nl::LolaSessionConfig session;
  std::string stats_path;
};

// "X,Y": two finite numbers within the field (|.| <= 10 m)
Eigen::Vector2d ParseXY(const std::string& flag, const std::string& text) {
  std::istringstream in(text);
  double x = 0.0, y = 0.0;
  char comma = 0;
  const bool ok = static_cast<bool>(in >> x >> comma >> y) && comma == ',' && (in >> std::ws).eof();
  if (!ok || !std::isfinite(x) || !std::isfinite(y) || std::abs(x) > 10.0 || std::abs(y) > 10.0) {
    throw UsageError(flag, "'" + text + "' is not X,Y on the field", "X,Y finite with |X|, |Y| <= 10 m");
  }
  return {x, y};
}

void RequireRange(const std::string& flag, double v, double lo, double hi, const std::string& unit) {
  if (!(v >= lo && v <= hi)) {
    std::ostringstream what, accepted;
    what << v << " is out of range";
    accepted << "[" << lo << ", " << hi << "] " << unit;
    throw UsageError(flag, what.str(), accepted.str());
  }
}

std::optional<Options> ParseArgs(int argc, char** argv) {
  CLI::App app{"naokick_lola: the naokick kick engine on a NAO V6 over LoLA (/tmp/robocup, 12 ms)", "naokick_lola"};
  Options o;
  std::string ball = "0.17,-0.05", target = "2,0", mode = "auto", leg = "auto";
  app.add_option("--socket", o.socket_path, "LoLA's Unix socket (default /tmp/robocup)");
  app.add_option("--config", o.config_path, "engine parameters (YAML) with dt_s: 0.012 (default config/lola.yaml "
                                            "of the source tree)");
  app.add_option("--urdf", o.urdf_path, "robot model (default models/nao.urdf of the source tree)");
  app.add_option("--distance-model", o.distance_path, "distance control from this calibration (default models/kick_distance.yaml; 'none': off)");
  app.add_option("--regions", o.regions_path, "the face's aim offsets per bearing from this region calibration "
                                              "(default models/kick_regions.yaml; 'none': the face along the target)");
#ifdef NAOKICK_HAVE_LCM
  app.add_option("--lcm", o.lcm_url, "requests over NAOKICK_REQUEST, command/status out, on this LCM URL");
  app.add_option("--request-timeout", o.request_timeout_s, "with --lcm: no request for this long -> stand [s] (0.5)");
#endif
  app.add_flag("--kick", o.kick, "kick once (--ball, --target, --mode, --leg), then hold the stand");
  app.add_option("--ball", ball, "ball centre X,Y on the ground, robot frame [m] (default 0.17,-0.05)");
  app.add_option("--target", target, "where the ball should go X,Y [m] (default 2,0)");
  app.add_option("--mode", mode, "kick strength auto|precise|strong (default auto)");
  app.add_option("--leg", leg, "kicking leg auto|left|right (default auto)");
  app.add_option("--connect-timeout", o.connect_timeout_s, "wait this long for LoLA's socket [s] (default 10)");
  app.add_option("--silence-timeout", o.silence_timeout_s, "exit 1 after this long without a sensor message [s] (1)");
  app.add_option("--ramp-in", o.session.ramp_in_s, "stiffness 0 -> 1 at start [s] (default 1)");
  app.add_option("--ramp-out", o.session.ramp_out_s, "stiffness -> 0 at SIGINT/SIGTERM [s] (default 1)");
  app.add_option("--stats", o.stats_path, "write counters and timing JSON to PATH at exit");
  if (!naokick::cli::ParseCommandLine(app, argc, argv, "naokick_lola")) return std::nullopt;
  o.request.action = o.kick ? naokick::KickAction::kKick : naokick::KickAction::kStand;
  o.request.ball_m = ParseXY("--ball", ball);
  o.request.target_m = ParseXY("--target", target);
  o.request.id = 1;
  o.request.mode = naokick::cli::PickChoice<naokick::KickMode>(
      "--mode", mode, {{"auto", naokick::KickMode::kAuto}, {"precise", naokick::KickMode::kPrecise},
                       {"strong", naokick::KickMode::kStrong}});
  o.request.leg = naokick::cli::PickChoice<naokick::KickLeg>(
      "--leg", leg, {{"auto", naokick::KickLeg::kAuto}, {"left", naokick::KickLeg::kLeft},
                     {"right", naokick::KickLeg::kRight}});
  if (o.kick && !o.lcm_url.empty()) {
    throw UsageError("--kick", "cannot be combined with --lcm", "either one command-line kick or requests over LCM");
  }
  RequireRange("--connect-timeout", o.connect_timeout_s, 0.0, 600.0, "s");
  RequireRange("--silence-timeout", o.silence_timeout_s, 0.05, 600.0, "s");
  RequireRange("--request-timeout", o.request_timeout_s, 0.01, 60.0, "s");
  RequireRange("--ramp-in", o.session.ramp_in_s, 0.0, 10.0, "s");
  RequireRange("--ramp-out", o.session.ramp_out_s, 0.0, 10.0, "s");
  if (!std::ifstream(o.config_path)) {
    throw UsageError("--config", "'" + o.config_path + "' cannot be read", "a readable YAML engine-parameters file");
  }
  if (!std::ifstream(o.urdf_path)) throw UsageError("--urdf", "'" + o.urdf_path + "' cannot be read", "a NAO URDF");
  return o;
}

struct Timing {
  std::size_t count = 0;
  double median_us = 0.0, p99_us = 0.0, max_us = 0.0;
};

Timing Stats(std::vector<double> v) {
  Timing t;
  t.count = v.size();
  if (v.empty()) return t;
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) {
    const auto i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1;
    return v[std::min(i, v.size() - 1)];
  };
  t.median_us = at(0.5);
  t.p99_us = at(0.99);
  t.max_us = v.back();
  return t;
}

// One line per second at most about bad sensor messages (the count since the last line and the
// last message's error).
class BadMessageLog {
 public:
  void Report(const char* text) {
    ++unreported_;
    const auto now = Clock::now();
    if (reported_ && now - last_ < std::chrono::seconds(1)) return;
    std::fprintf(stderr, "naokick_lola: %llu bad sensor message(s), answered with hold; last: %s\n",
                 static_cast<unsigned long long>(unreported_), text);
    reported_ = true;
    last_ = now;
    unreported_ = 0;
  }

 private:
  bool reported_ = false;
  Clock::time_point last_{};
  std::uint64_t unreported_ = 0;
};

naokick::KickEngineConfig LoadConfig(const Options& o) {
  const naokick::KickEngineConfig config = naokick::cli::LoadConfigOption(o.config_path);
  if (std::abs(config.dt_s - kLolaCycleS) > 1e-9) {
    std::ostringstream what;
    what << "dt_s = " << config.dt_s << " s in '" << o.config_path << "'";
    throw UsageError("--config", what.str(), "dt_s: 0.012 (LoLA's 12 ms cycle), e.g. config/lola.yaml");
  }
  return config;
}

int Run(const Options& o) {
  const naokick::KickEngineConfig config = LoadConfig(o);
  // the engine's own request limit (config request.min_target_distance_m), said before it starts
  const double min_distance = config.request.min_target_distance_m;
  if (o.kick && (o.request.target_m - o.request.ball_m).norm() < min_distance) {
    std::ostringstream what, accepted;
    what << "'" << o.request.target_m.x() << "," << o.request.target_m.y() << "' is within " << min_distance
         << " m of the ball";
    accepted << "a target at least " << min_distance << " m from the ball";
    throw UsageError("--target", what.str(), accepted.str());
  }
  std::optional<naokick::KickEngine> engine;
  naokick::cli::MakeEngine(config, o.urdf_path, &engine);
  if (o.distance_path != "none") engine->SetDistanceModel(naokick::cli::LoadDistanceOption(o.distance_path));
  if (o.regions_path != "none") engine->SetRegionTable(naokick::cli::LoadRegionOption(o.regions_path));
  nl::LolaSessionConfig sc = o.session;
  sc.dt_s = kLolaCycleS;
  nl::LolaSession session(&*engine, sc);
  nl::LolaStreamDecoder decoder(nl::LolaMessage::kSensor);
#ifdef NAOKICK_HAVE_LCM
  std::optional<lcm::LCM> lcm_instance;
  std::optional<nl::LolaLcmLink> lcm;
  if (!o.lcm_url.empty()) {
    lcm_instance.emplace(o.lcm_url);
    if (!lcm_instance->good()) {
      throw UsageError("--lcm", "cannot open '" + o.lcm_url + "'", "an LCM URL such as udpm://239.255.76.67:7667?ttl=0");
    }
    lcm.emplace(&*lcm_instance, o.request_timeout_s);
  }
#endif

  std::string error;
  nl::UnixSocket lola = nl::UnixSocket::Connect(o.socket_path, o.connect_timeout_s, &error);
  if (!lola.valid()) throw UsageError("--socket", "cannot connect: " + error, "the socket LoLA (or kick_sim --lola) listens on");

  struct sigaction sa {};
  sa.sa_handler = OnSignal;  // no SA_RESTART: a signal ends the current wait at once
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  std::fprintf(stderr, "naokick_lola: connected to %s\n", o.socket_path.c_str());

  const long cycle_us = std::lround(kLolaCycleS * 1e6);
  std::vector<double> cycle_us_samples;
  cycle_us_samples.reserve(1 << 20);  // 3.5 h of cycles; later ones are not timed
  BadMessageLog bad_log;
  naokick::KickRequest stand;
  stand.action = naokick::KickAction::kStand;
  stand.id = 2;
  naokick::KickRequest request = o.kick ? o.request : stand;
  nl::LolaSensorFrame frame;
  nl::LolaBuffer out;
  std::uint64_t write_failures = 0;
  const auto start = Clock::now();
  auto last_message = start;
  int exit_code = 0;
  const char* end_reason = "shut down";

  const auto answer = [&](const nl::LolaActuatorFrame& a, Clock::time_point t0, const char* bad_text) {
    const std::size_t n = nl::EncodeActuatorFrame(a, &out);
    if (cycle_us_samples.size() < cycle_us_samples.capacity()) {
      cycle_us_samples.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    }
    if (n == 0 || !lola.WriteAll(out.data(), n, cycle_us / 2)) ++write_failures;
#ifdef NAOKICK_HAVE_LCM
    if (lcm) lcm->Publish(session.command(), session.state().time_s, bad_text);
#else
    (void)bad_text;
#endif
  };

  // A frame LoLA writes at once arrives at once or within microseconds; one still incomplete half
  // a cycle after its first bytes was cut off (its rest would only come stitched to the next frame).
  const auto partial_limit = std::chrono::microseconds(cycle_us / 2);
  auto partial_since = Clock::now();
  while (!session.finished()) {
    if (g_stop != 0) {
      if (session.mode() == nl::LolaMode::kWaiting) break;  // never stiffened: nothing to ramp down
      session.BeginShutdown();
    }
    long timeout_us = cycle_us;
    if (decoder.pending_bytes() > 0) {
      const auto left = partial_since + partial_limit - Clock::now();
      timeout_us = std::max(0L, static_cast<long>(std::chrono::duration_cast<std::chrono::microseconds>(left).count()));
    }
    char* buffer = decoder.WriteBuffer(kReadChunk);
    const long n = buffer == nullptr ? -1 : lola.ReadSome(buffer, kReadChunk, timeout_us);
    if (n < 0) {
      exit_code = 1;
      end_reason = "LoLA closed the connection";
      break;
    }
    const auto t0 = Clock::now();
    if (n == 0) {
      // nothing more: a frame cut off gets its hold answer; silence is waited out
      if (decoder.pending_bytes() > 0 && t0 - partial_since >= partial_limit && decoder.DropPartial()) {
        bad_log.Report(decoder.error_text());
        answer(session.OnBadFrame(), t0, decoder.error_text());
      } else if (t0 - last_message > std::chrono::duration<double>(o.silence_timeout_s)) {
        exit_code = 1;
        end_reason = "LoLA went silent";
        break;
      }
      continue;
    }
    if (decoder.pending_bytes() == 0) partial_since = t0;  // these bytes begin a frame
    decoder.Commit(static_cast<std::size_t>(n));
    last_message = t0;
    for (;;) {
      const auto t_frame = Clock::now();
      const nl::LolaDecodeStatus st = decoder.NextSensor(&frame);
      if (st == nl::LolaDecodeStatus::kNeedMore) break;
      partial_since = t0;  // a frame ended in this read: what follows began here
      if (st == nl::LolaDecodeStatus::kError) {
        bad_log.Report(decoder.error_text());
        answer(session.OnBadFrame(), t_frame, decoder.error_text());
        continue;
      }
#ifdef NAOKICK_HAVE_LCM
      if (lcm) {
        lcm->Poll(std::chrono::duration<double>(t_frame - start).count());
        request = lcm->request();
      }
#endif
      answer(session.OnFrame(frame, request), t_frame, nullptr);
      // one kick from the command line, then the stand
      const naokick::KickStatus s = session.command().status;
      if (o.kick && session.mode() == nl::LolaMode::kEngine &&
          (s == naokick::KickStatus::kDone || s == naokick::KickStatus::kAborted ||
           s == naokick::KickStatus::kUnreachable || s == naokick::KickStatus::kGaveUp)) {
        request = stand;
      }
    }
  }

  const Timing t = Stats(cycle_us_samples);
  const nl::LolaSessionCounters& c = session.counters();
  const nl::LolaDecodeCounters& d = decoder.counters();
  std::fprintf(stderr,
               "naokick_lola: %s after %llu cycles (%llu frames, %llu bad, %llu engine ticks, mode %s); "
               "decode+tick+encode median %.1f us, p99 %.1f us, max %.1f us\n",
               end_reason, static_cast<unsigned long long>(c.cycles), static_cast<unsigned long long>(c.frames),
               static_cast<unsigned long long>(c.bad), static_cast<unsigned long long>(c.engine_ticks),
               nl::LolaModeName(session.mode()), t.median_us, t.p99_us, t.max_us);
  if (!o.stats_path.empty()) {
    std::ofstream stats(o.stats_path, std::ios::trunc);
    stats << "{\"cycles\": " << c.cycles << ", \"frames\": " << c.frames << ", \"bad\": " << c.bad
          << ", \"engine_ticks\": " << c.engine_ticks << ", \"max_consecutive_bad\": " << c.max_consecutive_bad
          << ", \"write_failures\": " << write_failures << ", \"mode\": \"" << nl::LolaModeName(session.mode())
          << "\", \"errors\": {";
    for (int e = 1; e < nl::kNumLolaErrors; ++e) {
      stats << (e > 1 ? ", " : "") << "\"" << nl::LolaErrorName(static_cast<nl::LolaError>(e))
            << "\": " << d.by_error[static_cast<std::size_t>(e)];
    }
    stats << "}, \"cycle_us\": {\"count\": " << t.count << ", \"median\": " << t.median_us << ", \"p99\": " << t.p99_us
          << ", \"max\": " << t.max_us << "}}\n";
    if (!stats) throw UsageError("--stats", "'" + o.stats_path + "' could not be written", "a writable file path");
  }
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  return naokick::cli::GuardedMain("naokick_lola", [&] {
    const std::optional<Options> options = ParseArgs(argc, argv);
    return options ? Run(*options) : 0;
  });
}
