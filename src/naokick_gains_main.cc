// naokick_gains: solves the preview-control Riccati equation for a cart-table configuration and
// prints the gains as JSON (numbers with %.17g), for tuning and for cross-checking other tools.
//
//   naokick_gains --com-height 0.26 --dt 0.01 --q 1 --r 1e-6 --horizon 1.6 [--integral]
//
// Exit status: 0 on success; 2 on bad arguments or a configuration whose Riccati iteration does
// not converge, with one line on stderr naming the flag and the accepted range.

#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "naokick/preview_controller.h"

namespace {

struct FlagName {
  const char* field;
  const char* flag;
};

// Validate() names config fields; on the command line the user knows the flags.
constexpr FlagName kFlags[] = {
    {"com_height_m", "--com-height"}, {"dt_s", "--dt"},
    {"q", "--q"},                     {"r", "--r"},
    {"horizon_s", "--horizon"},       {"gravity_m_s2", "--gravity"},
    {"max_iterations", "--max-iterations"}, {"tolerance", "--tolerance"},
};

std::string WithFlagName(const std::string& message) {
  const std::string prefix = "PreviewControllerConfig.";
  const std::size_t at = message.find(prefix);
  if (at == std::string::npos) return message;
  const std::size_t field_begin = at + prefix.size();
  const std::size_t field_end = message.find(' ', field_begin);
  const std::string field = message.substr(field_begin, field_end - field_begin);
  for (const FlagName& f : kFlags) {
    if (field == f.field) {
      return message.substr(0, at) + f.flag + " (" + field + ")" + message.substr(field_end);
    }
  }
  return message;
}

void AppendNumber(std::string* out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  *out += buf;
}

template <typename Get>
void AppendList(std::string* out, int n, Get get) {
  *out += '[';
  for (int i = 0; i < n; ++i) {
    if (i > 0) *out += ", ";
    AppendNumber(out, get(i));
  }
  *out += ']';
}

template <typename Matrix>
void AppendMatrix(std::string* out, const Matrix& m) {
  *out += '[';
  for (int i = 0; i < m.rows(); ++i) {
    if (i > 0) *out += ", ";
    AppendList(out, static_cast<int>(m.cols()), [&](int j) { return m(i, j); });
  }
  *out += ']';
}

std::string ToJson(const naokick::PreviewController& pc) {
  const naokick::PreviewControllerConfig& c = pc.config();
  const int n = pc.preview_steps();
  std::string j = "{\"K\": ";
  AppendList(&j, 3, [&](int i) { return pc.state_gain()(i); });
  j += ", \"f\": ";
  AppendList(&j, n, [&](int i) { return pc.preview_gain(i + 1); });
  j += ", \"P\": ";
  AppendMatrix(&j, pc.riccati_solution());
  j += ", \"g\": ";
  AppendNumber(&j, c.gravity_m_s2);
  j += ", \"com_height_m\": ";
  AppendNumber(&j, c.com_height_m);
  j += ", \"dt_s\": ";
  AppendNumber(&j, c.dt_s);
  j += ", \"q\": ";
  AppendNumber(&j, c.q);
  j += ", \"r\": ";
  AppendNumber(&j, c.r);
  j += ", \"horizon_s\": ";
  AppendNumber(&j, c.horizon_s);
  j += ", \"N\": " + std::to_string(n);
  j += ", \"iterations\": " + std::to_string(pc.riccati_iterations());
  j += ", \"integral\": ";
  j += c.integral ? "true" : "false";
  if (c.integral) {
    j += ", \"G_I\": ";
    AppendNumber(&j, pc.integral_gain());
    j += ", \"G_x\": ";
    AppendList(&j, 3, [&](int i) { return pc.integral_state_gain()(i); });
    j += ", \"G_d\": ";
    AppendList(&j, n, [&](int i) { return pc.integral_preview_gain(i + 1); });
    j += ", \"P_aug\": ";
    AppendMatrix(&j, pc.integral_riccati_solution());
    j += ", \"iterations_integral\": " + std::to_string(pc.integral_riccati_iterations());
  }
  j += "}\n";
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  naokick::PreviewControllerConfig config;
  CLI::App app{"Prints the cart-table ZMP preview-control gains (Kajita 2003) as JSON."};
  app.add_option("--com-height", config.com_height_m, "CoM height z_c [m], (0.05, 2]")
      ->capture_default_str();
  app.add_option("--dt", config.dt_s, "control period [s], (0, 0.1]")->capture_default_str();
  app.add_option("--q", config.q, "ZMP tracking weight Q, (0, 1e12]")->capture_default_str();
  app.add_option("--r", config.r, "jerk weight R, (0, 1e12]")->capture_default_str();
  app.add_option("--horizon", config.horizon_s,
                 "preview horizon [s]; round(horizon/dt) in [1, 1024]")
      ->capture_default_str();
  app.add_option("--gravity", config.gravity_m_s2, "g [m/s^2], (0, 100]")->capture_default_str();
  app.add_flag("--integral", config.integral, "integral (servo) variant: also print G_I, G_x, G_d");
  app.add_option("--max-iterations", config.max_iterations, "Riccati iteration budget, [1, 1e8]")
      ->capture_default_str();
  app.add_option("--tolerance", config.tolerance,
                 "Riccati convergence, relative change of P, (0, 1e-3]")
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "naokick_gains: %s\n", e.what());
    return 2;
  }

  try {
    const naokick::PreviewController pc(config);
    std::fputs(ToJson(pc).c_str(), stdout);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "naokick_gains: %s\n", WithFlagName(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {
    // the Riccati iteration did not converge: the budget flags are the ones to change
    std::fprintf(stderr, "naokick_gains: %s (flags --max-iterations, --tolerance)\n", e.what());
    return 2;
  }
  return 0;
}
