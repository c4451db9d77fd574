// Tests of PreviewController: gains against an independent Riccati solve, tracking in Kajita's
// textbook setting, configuration refusal, and the per-tick guards.

#include "naokick/preview_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

// ---- allocation counter: every global operator new in this binary goes through here ----------
namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// GCC 12 flags free() on memory from operator new even though this operator new uses malloc
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace naokick {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using LD = long double;
template <int D>
using MatL = Eigen::Matrix<LD, D, D>;
template <int D>
using VecL = Eigen::Matrix<LD, D, 1>;

// Structure-preserving doubling algorithm (Chu, Fan, Lin 2005) for the DARE
//   X = AᵀX(I + GX)⁻¹A + H,  G = B R⁻¹ Bᵀ, H = CᵀQC,
// which equals eq. (3.21) by the Woodbury identity. Quadratically convergent, long double:
// an answer independent of the library's (linear, double) Riccati iteration.
template <int D>
MatL<D> SolveDareSda(const MatL<D>& a, const VecL<D>& b, const MatL<D>& h, LD r) {
  MatL<D> ak = a;
  MatL<D> gk = b * b.transpose() / r;
  MatL<D> hk = h;
  const MatL<D> eye = MatL<D>::Identity();
  for (int it = 0; it < 200; ++it) {
    const Eigen::FullPivLU<MatL<D>> w(eye + gk * hk);
    const MatL<D> winv_a = w.solve(ak);
    const MatL<D> winv_g = w.solve(gk);
    const MatL<D> h_next = hk + ak.transpose() * hk * winv_a;
    const MatL<D> g_next = gk + ak * winv_g * ak.transpose();
    const MatL<D> a_next = ak * winv_a;
    const LD change = (h_next - hk).norm() / h_next.norm();
    hk = 0.5L * (h_next + h_next.transpose());
    gk = 0.5L * (g_next + g_next.transpose());
    ak = a_next;
    if (change < 1e-17L) break;
  }
  return hk;
}

struct CartTable {
  MatL<3> a;
  VecL<3> b;
  Eigen::Matrix<LD, 1, 3> c;
};

CartTable MakeCartTable(const PreviewControllerConfig& cfg) {
  const LD dt = cfg.dt_s;
  CartTable m;
  m.a << 1, dt, dt * dt / 2, 0, 1, dt, 0, 0, 1;
  m.b << dt * dt * dt / 6, dt * dt / 2, dt;
  m.c << 1, 0, -static_cast<LD>(cfg.com_height_m) / static_cast<LD>(cfg.gravity_m_s2);
  return m;
}

// Independent plain gains (long double): P by SDA, K by eq. (3.19), f_i by eq. (3.20).
struct ReferenceGains {
  MatL<3> p;
  Eigen::Matrix<LD, 1, 3> k;
  std::vector<LD> f;
};

ReferenceGains IndependentGains(const PreviewControllerConfig& cfg, int n) {
  const CartTable m = MakeCartTable(cfg);
  const LD q = cfg.q;
  const LD r = cfg.r;
  ReferenceGains g;
  g.p = SolveDareSda<3>(m.a, m.b, m.c.transpose() * q * m.c, r);
  const LD s = r + (m.b.transpose() * g.p * m.b)(0, 0);
  g.k = m.b.transpose() * g.p * m.a / s;
  const MatL<3> act = (m.a - m.b * g.k).transpose();
  VecL<3> x = m.c.transpose() * q;
  for (int i = 0; i < n; ++i) {
    g.f.push_back((m.b.transpose() * x)(0, 0) / s);
    x = act * x;
  }
  return g;
}

double RelErr(double got, LD want, LD scale) {
  return static_cast<double>(std::fabs(static_cast<LD>(got) - want) / scale);
}

// Runs a controller on one axis (x) over `steps` ticks with reference ref(k) and returns the
// model ZMP and CoM per tick. Window semantics: after Reset and N+1 pushes the window holds
// p_ref(0..N); each tick is Step() then PushReference(p_ref(k+1+N)).
struct Trace {
  std::vector<double> zmp, com, ref;
};

template <typename Ref>
Trace RunAxisX(PreviewController* pc, int steps, Ref ref) {
  const int n = pc->preview_steps();
  EXPECT_TRUE(pc->Reset(Eigen::Vector2d(ref(0), 0.0), Eigen::Vector2d(ref(0), 0.0)));
  for (int i = 0; i <= n; ++i) EXPECT_TRUE(pc->PushReference(Eigen::Vector2d(ref(i), 0.0)));
  Trace t;
  for (int k = 0; k < steps; ++k) {
    EXPECT_DOUBLE_EQ(pc->zmp_ref_now().x(), ref(k));
    EXPECT_TRUE(pc->Step());
    EXPECT_TRUE(pc->PushReference(Eigen::Vector2d(ref(k + 1 + n), 0.0)));
    t.zmp.push_back(pc->zmp().x());
    t.com.push_back(pc->com().x());
    t.ref.push_back(ref(k + 1));
  }
  return t;
}

PreviewControllerConfig KajitaConfig(bool integral) {
  PreviewControllerConfig c;
  c.com_height_m = 0.814;
  c.dt_s = 0.005;
  c.q = 1.0;
  c.r = 1e-6;
  c.horizon_s = 1.6;
  c.integral = integral;
  return c;
}

class PreviewControllerTest : public ::testing::Test {
 protected:
  // Configurations compared against the independent solve: the defaults, Kajita's textbook
  // setting and seeded random ones.
  static std::vector<PreviewControllerConfig> GainConfigs() {
    std::vector<PreviewControllerConfig> cfgs{PreviewControllerConfig{}, KajitaConfig(false)};
    std::mt19937 rng(20240611);
    std::uniform_real_distribution<double> zc(0.15, 1.0), logdt(std::log(0.002), std::log(0.02)),
        logq(std::log(0.1), std::log(10.0)), logr(std::log(1e-8), std::log(1e-3)), hz(0.3, 2.0);
    for (int i = 0; i < 6; ++i) {
      PreviewControllerConfig c;
      c.com_height_m = zc(rng);
      c.dt_s = std::exp(logdt(rng));
      c.q = std::exp(logq(rng));
      c.r = std::exp(logr(rng));
      c.horizon_s = std::min(hz(rng), 1000 * c.dt_s);
      cfgs.push_back(c);
    }
    return cfgs;
  }

  // Expects `fn` to throw std::invalid_argument whose message names `field`.
  template <typename Fn>
  static void ExpectRefused(Fn fn, const std::string& field, const std::string& what) {
    try {
      fn();
      ADD_FAILURE() << what << ": accepted, expected a refusal naming " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos)
          << what << ": message does not name " << field << ": " << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "not one line";
    }
  }
};

TEST_F(PreviewControllerTest, PlainGainsMatchIndependentRiccatiSolve) {
  for (const PreviewControllerConfig& cfg : GainConfigs()) {
    SCOPED_TRACE("z_c=" + std::to_string(cfg.com_height_m) + " dt=" + std::to_string(cfg.dt_s) +
                 " q=" + std::to_string(cfg.q) + " r=" + std::to_string(cfg.r));
    const PreviewController pc(cfg);
    const int n = pc.preview_steps();
    ASSERT_EQ(n, static_cast<int>(std::lround(cfg.horizon_s / cfg.dt_s)));
    const ReferenceGains ref = IndependentGains(cfg, n);

    const LD p_scale = ref.p.cwiseAbs().maxCoeff();
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        EXPECT_LT(RelErr(pc.riccati_solution()(i, j), ref.p(i, j), p_scale), 1e-9) << i << j;
        // entry-wise too, wherever the entry is not a cancellation-sized value
        if (std::fabs(ref.p(i, j)) > 1e-6L * p_scale) {
          EXPECT_LT(RelErr(pc.riccati_solution()(i, j), ref.p(i, j), std::fabs(ref.p(i, j))), 1e-8)
              << "P(" << i << "," << j << ")";
        }
      }
    }
    for (int j = 0; j < 3; ++j) {
      EXPECT_LT(RelErr(pc.state_gain()(j), ref.k(j), std::fabs(ref.k(j))), 1e-8) << "K" << j;
    }
    LD f_scale = 0;
    for (LD f : ref.f) f_scale = std::max(f_scale, std::fabs(f));
    for (int i = 1; i <= n; ++i) {
      ASSERT_LT(RelErr(pc.preview_gain(i), ref.f[static_cast<std::size_t>(i - 1)], f_scale), 1e-8)
          << "f_" << i;
    }
    EXPECT_EQ(pc.preview_gain(0), 0.0);
    EXPECT_EQ(pc.preview_gain(n + 1), 0.0);
    EXPECT_GT(pc.riccati_iterations(), 1);
  }
}

TEST_F(PreviewControllerTest, DefaultGainsReported) {
  const PreviewController pc(PreviewControllerConfig{});
  const PreviewController kajita(KajitaConfig(false));
  std::printf("[defaults z_c 0.26 dt 0.01 Q 1 R 1e-6] N=%d iterations=%d K=[%.9g, %.9g, %.9g] "
              "f1..3=[%.9g, %.9g, %.9g]\n",
              pc.preview_steps(), pc.riccati_iterations(), pc.state_gain()(0), pc.state_gain()(1),
              pc.state_gain()(2), pc.preview_gain(1), pc.preview_gain(2), pc.preview_gain(3));
  std::printf("[Kajita z_c 0.814 dt 0.005] N=%d iterations=%d K=[%.9g, %.9g, %.9g]\n",
              kajita.preview_steps(), kajita.riccati_iterations(), kajita.state_gain()(0),
              kajita.state_gain()(1), kajita.state_gain()(2));
  EXPECT_EQ(pc.preview_steps(), 160);
  EXPECT_EQ(kajita.preview_steps(), 320);
}

// The infinite-horizon tracker has no steady-state error: Σ_{i≥1} f_i = K_0 (the equilibrium
// x = [p, 0, 0], u = 0 must satisfy K x = Σ f_i p). A check of the f_i that does not use P.
TEST_F(PreviewControllerTest, PreviewGainsSumToPositionGainForLongHorizon) {
  PreviewControllerConfig cfg;
  cfg.horizon_s = 8.0;  // N = 800, the tail beyond is ~exp(-8 / 0.16)
  const PreviewController pc(cfg);
  double sum = 0.0;
  for (int i = 1; i <= pc.preview_steps(); ++i) sum += pc.preview_gain(i);
  EXPECT_NEAR(sum / pc.state_gain()(0), 1.0, 1e-9);
  // and the gains decay: the last one is negligible against the largest
  double f_max = 0.0;
  for (int i = 1; i <= pc.preview_steps(); ++i) f_max = std::max(f_max, std::fabs(pc.preview_gain(i)));
  EXPECT_LT(std::fabs(pc.preview_gain(pc.preview_steps())), 1e-12 * f_max);
}

TEST_F(PreviewControllerTest, IntegralGainsMatchIndependentAugmentedSolve) {
  for (PreviewControllerConfig cfg : {PreviewControllerConfig{}, KajitaConfig(true)}) {
    cfg.integral = true;
    const PreviewController pc(cfg);
    const int n = pc.preview_steps();
    const CartTable m = MakeCartTable(cfg);
    MatL<4> at = MatL<4>::Zero();
    at(0, 0) = 1;
    at.block<1, 3>(0, 1) = m.c * m.a;
    at.block<3, 3>(1, 1) = m.a;
    VecL<4> bt;
    bt(0) = (m.c * m.b)(0, 0);
    bt.tail<3>() = m.b;
    MatL<4> qt = MatL<4>::Zero();
    qt(0, 0) = cfg.q;
    const LD r = cfg.r;
    const MatL<4> p = SolveDareSda<4>(at, bt, qt, r);
    const LD s = r + (bt.transpose() * p * bt)(0, 0);
    const Eigen::Matrix<LD, 1, 4> kt = bt.transpose() * p * at / s;

    const LD p_scale = p.cwiseAbs().maxCoeff();
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        EXPECT_LT(RelErr(pc.integral_riccati_solution()(i, j), p(i, j), p_scale), 1e-9);
      }
    }
    EXPECT_LT(RelErr(pc.integral_gain(), kt(0), std::fabs(kt(0))), 1e-8);
    for (int j = 0; j < 3; ++j) {
      EXPECT_LT(RelErr(pc.integral_state_gain()(j), kt(j + 1), std::fabs(kt(j + 1))), 1e-8);
    }
    // G_d(j) = −s⁻¹ B̃ᵀ ((Ã − B̃K̃)ᵀ)^(j−1) P̃ Ĩ
    const MatL<4> act = (at - bt * kt).transpose();
    VecL<4> x = p.col(0);
    LD gd_scale = 0;
    std::vector<LD> gd;
    for (int j = 0; j < n; ++j) {
      gd.push_back(-(bt.transpose() * x)(0, 0) / s);
      gd_scale = std::max(gd_scale, std::fabs(gd.back()));
      x = act * x;
    }
    for (int j = 1; j <= n; ++j) {
      ASSERT_LT(RelErr(pc.integral_preview_gain(j), gd[static_cast<std::size_t>(j - 1)], gd_scale), 1e-8)
          << "G_d(" << j << ")";
    }
    // Kajita's identity G_d(1) = −G_I
    EXPECT_NEAR(pc.integral_preview_gain(1), -pc.integral_gain(), 1e-9 * pc.integral_gain());
    EXPECT_GT(pc.integral_riccati_iterations(), 1);
  }
}

TEST_F(PreviewControllerTest, LibraryRiccatiSolutionSatisfiesTheDare) {
  const PreviewControllerConfig cfg = KajitaConfig(false);
  const PreviewController pc(cfg);
  const CartTable m = MakeCartTable(cfg);
  const MatL<3> p = pc.riccati_solution().cast<LD>();
  const LD r = cfg.r;
  const LD s = r + (m.b.transpose() * p * m.b)(0, 0);
  const MatL<3> rhs = m.a.transpose() * p * m.a + m.c.transpose() * static_cast<LD>(cfg.q) * m.c -
                      m.a.transpose() * p * m.b * (m.b.transpose() * p * m.a) / s;
  EXPECT_LT(static_cast<double>((rhs - p).norm() / p.norm()), 1e-10);
}

// Kajita's textbook setting, ZMP step 0 → 0.1 m at t = 1 s, held.
TEST_F(PreviewControllerTest, StepReferencePlainOffsetIntegralNone) {
  const auto ref = [](int k) { return k * 0.005 >= 1.0 ? 0.1 : 0.0; };
  const int steps = 1200;  // 6 s; settled by ~3 s
  PreviewController plain(KajitaConfig(false));
  PreviewController servo(KajitaConfig(true));
  const Trace tp = RunAxisX(&plain, steps, ref);
  const Trace ts = RunAxisX(&servo, steps, ref);

  // steady state over the last second: ZMP and CoM settle on the same value
  double plain_offset = 0.0, servo_offset = 0.0, plain_spread = 0.0;
  for (int k = steps - 200; k < steps; ++k) {
    const auto i = static_cast<std::size_t>(k);
    plain_offset = std::max(plain_offset, std::fabs(tp.zmp[i] - 0.1));
    servo_offset = std::max(servo_offset, std::fabs(ts.zmp[i] - 0.1));
    plain_spread = std::max(plain_spread, std::fabs(tp.zmp[i] - tp.zmp.back()));
    EXPECT_NEAR(tp.com[i], tp.zmp[i], 1e-7);  // at rest: c̈ ≈ 0
  }
  std::printf("[Kajita step 0.1 m] plain offset %.6g m, integral offset %.6g m\n", plain_offset,
              servo_offset);
  EXPECT_GT(plain_offset, 1e-5);
  EXPECT_LT(plain_offset, 5e-3);
  EXPECT_LT(plain_spread, 1e-7);  // settled: an offset, not a slow transient
  EXPECT_LT(servo_offset, 1e-4);

  // independent prediction of the plain offset: at equilibrium K_0 c = Σ f_i · 0.1
  double sum_f = 0.0;
  for (int i = 1; i <= plain.preview_steps(); ++i) sum_f += plain.preview_gain(i);
  const double predicted = 0.1 * (1.0 - sum_f / plain.state_gain()(0));
  EXPECT_NEAR(0.1 - tp.zmp.back(), predicted, 1e-7);

  // the CoM moves before the step (preview) and the ZMP first moves against it (the
  // non-minimum-phase cart-table)
  const auto at = [](double t) { return static_cast<std::size_t>(std::lround(t / 0.005)) - 1; };
  EXPECT_GT(ts.com[at(0.99)], 0.01);
  EXPECT_LT(*std::min_element(ts.zmp.begin(), ts.zmp.begin() + 200), -1e-3);
}

// The window is used exactly: a step beyond the horizon has no effect until it enters it.
TEST_F(PreviewControllerTest, PreviewStartsWhenTheStepEntersTheWindow) {
  const int step_tick = 500;  // t = 2.5 s, beyond the 1.6 s horizon at the start
  const auto ref = [&](int k) { return k >= step_tick ? 0.1 : 0.0; };
  for (bool integral : {false, true}) {
    PreviewController pc(KajitaConfig(integral));
    const int first_seen = step_tick - pc.preview_steps();  // Step(k) uses p_ref(k+1..k+N)
    const Trace t = RunAxisX(&pc, step_tick, ref);
    for (int k = 0; k < first_seen; ++k) ASSERT_EQ(t.com[static_cast<std::size_t>(k)], 0.0) << k;
    EXPECT_NE(t.com[static_cast<std::size_t>(first_seen)], 0.0);
  }
}

// A walking-like staircase: footsteps every 0.8 s, 0.3 m forward on x, ±0.1 m on y
// (Kajita's example walk), then standing still between the feet.
TEST_F(PreviewControllerTest, StaircaseReferenceIsTracked) {
  const int step_ticks = 160;  // 0.8 s
  const int n_steps = 6;
  const auto x_ref = [&](int k) {
    const int s = std::clamp(k / step_ticks, 0, n_steps);
    return 0.3 * s;
  };
  const auto y_ref = [&](int k) {
    const int s = k / step_ticks;
    if (s == 0 || s > n_steps) return 0.0;
    return (s % 2 == 1) ? 0.1 : -0.1;
  };
  for (bool integral : {false, true}) {
    SCOPED_TRACE(integral ? "integral" : "plain");
    PreviewController pc(KajitaConfig(integral));
    const int n = pc.preview_steps();
    ASSERT_TRUE(pc.Reset(Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()));
    for (int i = 0; i <= n; ++i) ASSERT_TRUE(pc.PushReference(Eigen::Vector2d(x_ref(i), y_ref(i))));
    const int total = (n_steps + 4) * step_ticks;
    double mid_err_max = 0.0, sq_err = 0.0, com_y_max = 0.0;
    int counted = 0;
    for (int k = 0; k < total; ++k) {
      ASSERT_TRUE(pc.Step());
      ASSERT_TRUE(pc.PushReference(Eigen::Vector2d(x_ref(k + 1 + n), y_ref(k + 1 + n))));
      const Eigen::Vector2d e = pc.zmp() - Eigen::Vector2d(x_ref(k + 1), y_ref(k + 1));
      if (k + 1 >= step_ticks && k + 1 < (n_steps + 1) * step_ticks) {
        sq_err += e.squaredNorm();
        ++counted;
        // mid-footstep (0.2–0.75 s after a jump, which the continuous ZMP cannot follow)
        const int phase = (k + 1) % step_ticks;
        if (phase >= 40 && phase <= 150) mid_err_max = std::max(mid_err_max, e.cwiseAbs().maxCoeff());
        com_y_max = std::max(com_y_max, std::fabs(pc.com().y()));
      }
    }
    const double rms = std::sqrt(sq_err / counted);
    std::printf("[staircase %s] ZMP error rms %.4g m, mid-footstep max %.4g m; CoM |y| max %.4g m; "
                "final ZMP (%.6g, %.3g)\n",
                integral ? "integral" : "plain", rms, mid_err_max, com_y_max, pc.zmp().x(),
                pc.zmp().y());
    // the plain variant's offset grows with the distance walked: 1 − Σf/K_0 of the reference
    double sum_f = 0.0;
    for (int i = 1; i <= n; ++i) sum_f += pc.preview_gain(i);
    const double offset_ratio = integral ? 0.0 : 1.0 - sum_f / pc.state_gain()(0);
    EXPECT_LT(mid_err_max, 5e-3 + offset_ratio * 0.3 * n_steps);
    EXPECT_LT(rms, 0.03);
    // the CoM sways less than the ZMP (cart-table) but towards each support foot
    EXPECT_LT(com_y_max, 0.1);
    EXPECT_GT(com_y_max, 0.03);
    // standing at the end: settled on the last footstep, x offset only for the plain variant
    EXPECT_NEAR(pc.zmp().y(), 0.0, 1e-4);
    EXPECT_NEAR(0.3 * n_steps - pc.zmp().x(), offset_ratio * 0.3 * n_steps, 1e-4);
    EXPECT_NEAR(pc.com_velocity().x(), 0.0, 1e-4);
  }
}

TEST_F(PreviewControllerTest, BadConfigsAreRefusedNamingTheField) {
  struct Case {
    const char* field;
    void (*set)(PreviewControllerConfig*, double);
    std::vector<double> bad;
  };
  const std::vector<Case> cases = {
      {"com_height_m", [](PreviewControllerConfig* c, double v) { c->com_height_m = v; },
       {kNaN, -0.26, 0.0, 0.05, 2.01, kInf}},
      {"dt_s", [](PreviewControllerConfig* c, double v) { c->dt_s = v; }, {kNaN, -0.01, 0.0, 0.11, kInf}},
      {"q", [](PreviewControllerConfig* c, double v) { c->q = v; }, {kNaN, -1.0, 0.0, kInf}},
      {"r", [](PreviewControllerConfig* c, double v) { c->r = v; }, {kNaN, -1e-6, 0.0, kInf}},
      {"horizon_s", [](PreviewControllerConfig* c, double v) { c->horizon_s = v; },
       {kNaN, -1.6, 0.0, 0.004, 10.26, 20.0, kInf}},
      {"gravity_m_s2", [](PreviewControllerConfig* c, double v) { c->gravity_m_s2 = v; },
       {kNaN, -9.81, 0.0, kInf}},
      {"max_iterations",
       [](PreviewControllerConfig* c, double v) { c->max_iterations = static_cast<int>(v); }, {0.0, -5.0}},
      {"tolerance", [](PreviewControllerConfig* c, double v) { c->tolerance = v; },
       {kNaN, -1e-12, 0.0, 0.5, kInf}},
  };
  for (const Case& c : cases) {
    for (double v : c.bad) {
      PreviewControllerConfig cfg;
      c.set(&cfg, v);
      const std::string what = std::string(c.field) + " = " + std::to_string(v);
      ExpectRefused([&] { cfg.Validate(); }, c.field, what);
      ExpectRefused([&] { PreviewController pc(cfg); }, c.field, what + " (constructor)");
    }
  }
  // the edges that are inside the ranges are accepted
  PreviewControllerConfig edge;
  edge.com_height_m = 2.0;
  edge.horizon_s = 10.24;  // N = 1024 = kMaxPreview
  EXPECT_NO_THROW(edge.Validate());
  EXPECT_EQ(PreviewController(edge).preview_steps(), PreviewController::kMaxPreview);
  edge.horizon_s = 0.005;  // N = 1
  EXPECT_EQ(PreviewController(edge).preview_steps(), 1);
}

TEST_F(PreviewControllerTest, NonConvergenceThrows) {
  PreviewControllerConfig cfg;
  cfg.max_iterations = 2;
  EXPECT_THROW(PreviewController pc(cfg), std::runtime_error);

  // a budget enough for the plain DARE but not the augmented one: the integral solve refuses
  PreviewControllerConfig kaj = KajitaConfig(true);
  const PreviewController full(kaj);
  ASSERT_GT(full.integral_riccati_iterations(), full.riccati_iterations());
  kaj.max_iterations = full.riccati_iterations();
  try {
    PreviewController pc(kaj);
    ADD_FAILURE() << "integral solve accepted with too few iterations";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("integral"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("max_iterations"), std::string::npos) << e.what();
  }
  kaj.integral = false;
  EXPECT_NO_THROW(PreviewController pc(kaj));
}

TEST_F(PreviewControllerTest, WindowIsARingBufferOfTheLatestReferences) {
  PreviewControllerConfig cfg;
  cfg.horizon_s = 0.05;  // N = 5, so the buffer wraps many times
  PreviewController pc(cfg);
  const int n = pc.preview_steps();
  ASSERT_EQ(n, 5);
  ASSERT_TRUE(pc.Reset(Eigen::Vector2d(0.01, -0.02), Eigen::Vector2d(0.03, 0.04)));
  for (int i = 0; i <= n; ++i) EXPECT_EQ(pc.Preview(i), Eigen::Vector2d(0.03, 0.04));
  for (int pushed = 1; pushed <= 23; ++pushed) {
    ASSERT_TRUE(pc.PushReference(Eigen::Vector2d(pushed, -pushed)));
    for (int i = 0; i <= n; ++i) {
      // entry i is the (n − i)-th latest push, or the reset value before that many pushes
      const int id = pushed - (n - i);
      const Eigen::Vector2d want = id >= 1 ? Eigen::Vector2d(id, -id) : Eigen::Vector2d(0.03, 0.04);
      ASSERT_EQ(pc.Preview(i), want) << "pushed " << pushed << " i " << i;
    }
  }
  EXPECT_EQ(pc.Preview(-3), pc.Preview(0));
  EXPECT_EQ(pc.Preview(99), pc.Preview(n));
  EXPECT_EQ(pc.zmp_ref_now(), pc.Preview(0));
  ASSERT_TRUE(pc.FillReference(Eigen::Vector2d(0.5, 0.6)));
  for (int i = 0; i <= n; ++i) EXPECT_EQ(pc.Preview(i), Eigen::Vector2d(0.5, 0.6));
}

TEST_F(PreviewControllerTest, StepAppliesTheControlLawAndTheModel) {
  PreviewControllerConfig cfg;
  cfg.horizon_s = 0.3;
  PreviewController pc(cfg);
  const int n = pc.preview_steps();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  ASSERT_TRUE(pc.Reset(Eigen::Vector2d(u(rng), u(rng)), Eigen::Vector2d(u(rng), u(rng))));
  for (int i = 0; i < 2 * n + 3; ++i) ASSERT_TRUE(pc.PushReference(Eigen::Vector2d(u(rng), u(rng))));
  ASSERT_TRUE(pc.SetState(Axis::kX, Eigen::Vector3d(u(rng), u(rng), u(rng))));
  ASSERT_TRUE(pc.SetState(Axis::kY, Eigen::Vector3d(u(rng), u(rng), u(rng))));
  const double dt = cfg.dt_s;
  for (int axis = 0; axis < 2; ++axis) {
    const Eigen::Vector3d x0 = pc.state(static_cast<Axis>(axis));
    // eq. (3.18) written out with the textbook matrices
    double jerk = -pc.state_gain().dot(x0);
    for (int i = 1; i <= n; ++i) jerk += pc.preview_gain(i) * pc.Preview(i)(axis);
    const double c = x0(0) + dt * x0(1) + dt * dt / 2 * x0(2) + dt * dt * dt / 6 * jerk;
    const double cd = x0(1) + dt * x0(2) + dt * dt / 2 * jerk;
    const double cdd = x0(2) + dt * jerk;
    PreviewController copy = pc;
    ASSERT_TRUE(copy.Step());
    EXPECT_NEAR(copy.last_jerk()(axis), jerk, 1e-9 * std::fabs(jerk) + 1e-12);
    EXPECT_NEAR(copy.com()(axis), c, 1e-14);
    EXPECT_NEAR(copy.com_velocity()(axis), cd, 1e-13);
    EXPECT_NEAR(copy.com_acceleration()(axis), cdd, 1e-12);
    EXPECT_NEAR(copy.zmp()(axis), cdd * -cfg.com_height_m / cfg.gravity_m_s2 + c, 1e-14);
    EXPECT_EQ(copy.x().col(axis), copy.state(static_cast<Axis>(axis)));
  }
}

TEST_F(PreviewControllerTest, IntegralResetIsAnEquilibrium) {
  PreviewController pc(KajitaConfig(true));
  ASSERT_TRUE(pc.Reset(Eigen::Vector2d(0.02, -0.05), Eigen::Vector2d(0.02, -0.05)));
  for (int k = 0; k < 400; ++k) ASSERT_TRUE(pc.Step());
  EXPECT_NEAR(pc.com().x(), 0.02, 1e-12);
  EXPECT_NEAR(pc.com().y(), -0.05, 1e-12);
  EXPECT_LT(pc.last_jerk().cwiseAbs().maxCoeff(), 1e-9);
}

TEST_F(PreviewControllerTest, NonFiniteInputsAreRefusedAndOutputsStayFinite) {
  for (bool integral : {false, true}) {
    PreviewControllerConfig cfg;
    cfg.integral = integral;
    PreviewController pc(cfg);
    ASSERT_TRUE(pc.Reset(Eigen::Vector2d(0.01, 0.02), Eigen::Vector2d(0.01, 0.02)));

    // Reset: non-finite CoM keeps the current CoM, non-finite reference uses the CoM
    EXPECT_FALSE(pc.Reset(Eigen::Vector2d(kNaN, 0.03), Eigen::Vector2d(0.04, kInf)));
    EXPECT_EQ(pc.com(), Eigen::Vector2d(0.01, 0.03));
    EXPECT_EQ(pc.zmp_ref_now(), Eigen::Vector2d(0.04, 0.03));
    EXPECT_TRUE(pc.x().allFinite());

    // PushReference: a non-finite component repeats the last entry of that axis
    ASSERT_TRUE(pc.PushReference(Eigen::Vector2d(0.05, 0.06)));
    EXPECT_FALSE(pc.PushReference(Eigen::Vector2d(kNaN, 0.07)));
    EXPECT_EQ(pc.Preview(pc.preview_steps()), Eigen::Vector2d(0.05, 0.07));
    EXPECT_FALSE(pc.PushReference(Eigen::Vector2d(-kInf, kNaN)));
    EXPECT_EQ(pc.Preview(pc.preview_steps()), Eigen::Vector2d(0.05, 0.07));
    EXPECT_FALSE(pc.FillReference(Eigen::Vector2d(kNaN, 0.0)));
    EXPECT_EQ(pc.Preview(0), Eigen::Vector2d(0.04, 0.03));

    // SetState: refused as a whole
    const Eigen::Matrix<double, 3, 2> before = pc.x();
    EXPECT_FALSE(pc.SetState(Axis::kX, Eigen::Vector3d(0.0, kNaN, 0.0)));
    EXPECT_FALSE(pc.SetState(Axis::kY, Eigen::Vector3d(kInf, 0.0, 0.0)));
    EXPECT_EQ(pc.x(), before);

    for (int k = 0; k < 300; ++k) {
      ASSERT_TRUE(pc.Step());
      ASSERT_TRUE(pc.x().allFinite() && pc.zmp().allFinite() && pc.last_jerk().allFinite());
    }
    // a state whose next step overflows: refused, state kept, jerk zero, still finite
    ASSERT_TRUE(pc.SetState(Axis::kX, Eigen::Vector3d(1e307, 1e307, 1e307)));
    const Eigen::Matrix<double, 3, 2> huge = pc.x();
    EXPECT_FALSE(pc.Step());
    EXPECT_EQ(pc.x(), huge);
    EXPECT_EQ(pc.last_jerk(), Eigen::Vector2d::Zero());
    // and the controller recovers after a sane reset
    ASSERT_TRUE(pc.Reset(Eigen::Vector2d::Zero(), Eigen::Vector2d(0.02, 0.0)));
    for (int k = 0; k < 500; ++k) ASSERT_TRUE(pc.Step());
    EXPECT_NEAR(pc.zmp().x(), 0.02, integral ? 1e-4 : 5e-3);
  }
}

TEST_F(PreviewControllerTest, PerTickMethodsDoNotAllocate) {
  PreviewController pc(KajitaConfig(true));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  const long before = g_allocations.load();
  bool ok = pc.Reset(Eigen::Vector2d(u(rng), u(rng)), Eigen::Vector2d(u(rng), u(rng)));
  for (int k = 0; k < 1000; ++k) {
    ok = pc.PushReference(Eigen::Vector2d(u(rng), u(rng))) && ok;
    ok = pc.Step() && ok;
    ok = pc.SetState(Axis::kY, pc.state(Axis::kY)) && ok;
  }
  ok = pc.FillReference(pc.zmp()) && ok;
  const long after = g_allocations.load();
  EXPECT_TRUE(ok);
  EXPECT_EQ(after - before, 0);
  // the counter does count (a test that could not fail would prove nothing)
  std::vector<int>* v = new std::vector<int>(3);
  EXPECT_GT(g_allocations.load(), after);
  delete v;
}

}  // namespace
}  // namespace naokick
