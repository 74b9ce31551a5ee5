// Validation (long, label validation; figures in docs/validation.md): a bichromatic
// piston sea in the tank, run with wavemaker.order 1 and 2 (issue 15, check 4).
//
// Method. Components f1 = 0.5 Hz and f2 = 0.8 Hz, a = 15 mm each, in h = 0.5 m.
// Gauges every 0.25 m over x in [3, 9] m (6 h to 18 h; the first-order evanescent
// modes have decayed there). Over a steady window [t0, t_end] the record of every
// gauge is fitted by least squares to mean + sum over w in {w1, w2, 2w1, 2w2, w1+w2,
// w2-w1} of Re(Z_w e^{-i w t}). Across the gauges, the complex amplitude at the sum
// frequency is then fitted to  Z(x) = B e^{i (k1 + k2) x} + F e^{i k_s x}
// (bound + free; k_s from w_s^2 = g k_s tanh k_s h), and at the difference frequency to
// Z(x) = B e^{i (k2 - k1) x} + F e^{i k_d x} + R e^{-i k_d x} (R: the long wave that the
// beach reflects). |F| is the spurious free wave; order 2 must cut it by >= 80%.
//
// The irregular case does the same for an irregular sea (signal irregular, JONSWAP, random
// phases): every difference frequency of every pair of components, each pair with its own
// bound wave.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <cstdio>
#include <map>

#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/waves/wave_spectrum.h"
#include "tank_test_util.h"

using namespace nwt::bem;
using nwt::bem::testing::runTank;
using Cplx = std::complex<double>;

namespace {
constexpr double kG = 9.81, kH = 0.5, kF1 = 0.5, kF2 = 0.8, kA = 0.015;

TankOptions bichromaticTank(int order, WavemakerType type = WavemakerType::Piston) {
  TankOptions o;
  o.tank.depth = kH;
  auto& w = o.wavemaker;
  w.type = type;
  w.signal = WaveSignal::Bichromatic;
  w.frequencies = {kF1, kF2}, w.amplitudes = {kA, kA};
  w.order = order;
  w.frequency = kF1;  // the beach's damping scale
  w.ramp = 4.0;
  for (int g = 0; g <= 24; ++g) o.gauges.push_back({3.0 + 0.25 * g});
  o.beach = {true, 7.0, 1.0};
  o.tank.length = 9.5 + o.beach.length;
  o.mesh.free_surface_spacing = 0.05;  // 18 nodes per free sum wavelength (0.92 m)
  o.mesh.wall_spacing = 0.05;
  o.mesh.bottom_spacing = 0.25;
  o.time.dt = 1.0 / (1.3 * 32.0);  // 32 steps per sum-frequency period
  o.time.integrator = Integrator::ABM4;
  return o;
}

/// Least-squares amplitudes Z_w (y ~ m + sum Re(Z_w e^{-i w t})) over t in [t0, t1].
std::vector<Cplx> harmonics(const std::vector<double>& t, const std::vector<double>& y, const std::vector<double>& w,
                            double t0) {
  std::vector<int> rows;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0) rows.push_back(static_cast<int>(i));
  Eigen::MatrixXd A(rows.size(), 1 + 2 * w.size());
  Eigen::VectorXd b(rows.size());
  for (size_t r = 0; r < rows.size(); ++r) {
    const double ti = t[rows[r]];
    A(r, 0) = 1.0;
    for (size_t j = 0; j < w.size(); ++j) A(r, 1 + 2 * j) = std::cos(w[j] * ti), A(r, 2 + 2 * j) = std::sin(w[j] * ti);
    b(r) = y[rows[r]];
  }
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(b);
  std::vector<Cplx> z;
  for (size_t j = 0; j < w.size(); ++j) z.emplace_back(c(1 + 2 * j), c(2 + 2 * j));  // Re(Z e^{-iwt}) = Zr cos + Zi sin
  return z;
}

/// Least squares Z(x_g) ~ sum_j C_j e^{i k_j x_g}: the C_j.
std::vector<Cplx> waveFit(const std::vector<double>& x, const std::vector<Cplx>& z, const std::vector<double>& k) {
  Eigen::MatrixXcd A(x.size(), k.size());
  Eigen::VectorXcd b(x.size());
  for (size_t g = 0; g < x.size(); ++g) {
    for (size_t j = 0; j < k.size(); ++j) A(g, j) = std::polar(1.0, k[j] * x[g]);
    b(g) = z[g];
  }
  const Eigen::VectorXcd c = A.colPivHouseholderQr().solve(b);
  return {c.data(), c.data() + c.size()};
}

struct FreeWaves {
  double sum_free = 0, sum_bound = 0, diff_free = 0, diff_bound = 0;
};

FreeWaves measure(int order, WavemakerType type = WavemakerType::Piston) {
  const TankOptions o = bichromaticTank(order, type);
  const auto r = runTank(o, 44.0);
  const double w1 = 2 * M_PI * kF1, w2 = 2 * M_PI * kF2;
  const std::vector<double> w = {w1, w2, 2 * w1, 2 * w2, w1 + w2, w2 - w1};
  const double t0 = 24.0;  // the free sum wave (cg = 0.6 m/s) has passed x = 9 m after the 4 s ramp
  std::vector<double> x;
  std::vector<Cplx> zs, zd;
  for (size_t g = 0; g < o.gauges.size(); ++g) {
    const auto z = harmonics(r.t, r.eta[g], w, t0);
    x.push_back(o.gauges[g].x), zs.push_back(z[4]), zd.push_back(z[5]);
  }
  const double k1 = analytic::waveNumber(w1, kH, kG), k2 = analytic::waveNumber(w2, kH, kG);
  const double ks = analytic::waveNumber(w1 + w2, kH, kG), kd = analytic::waveNumber(w2 - w1, kH, kG);
  const auto s = waveFit(x, zs, {k1 + k2, ks});
  const auto d = waveFit(x, zd, {k2 - k1, kd, -kd});
  FreeWaves f{std::abs(s[1]), std::abs(s[0]), std::abs(d[1]), std::abs(d[0])};
  std::printf("%s, order %d: sum bound %.4g m, free %.4g m; difference bound %.4g m, free %.4g m, reflected %.4g m\n",
              type == WavemakerType::Flap ? "flap" : "piston", order, f.sum_bound, f.sum_free, f.diff_bound, f.diff_free, std::abs(d[2]));
  return f;
}
}  // namespace

namespace {
/// Runs order 1 and 2 with this paddle and checks the tolerances.
void expectFreeWavesCut(WavemakerType type) {
  const FreeWaves one = measure(1, type), two = measure(2, type);
  ::testing::Test::RecordProperty("sum_free_order1_m", std::to_string(one.sum_free));
  ::testing::Test::RecordProperty("sum_free_order2_m", std::to_string(two.sum_free));
  ::testing::Test::RecordProperty("diff_free_order1_m", std::to_string(one.diff_free));
  ::testing::Test::RecordProperty("diff_free_order2_m", std::to_string(two.diff_free));
  // The bound waves are the same physics in both runs (within 10%).
  EXPECT_NEAR(two.sum_bound / one.sum_bound, 1.0, 0.1);
  EXPECT_LE(two.sum_free, 0.2 * one.sum_free);
  EXPECT_LE(two.diff_free, 0.2 * one.diff_free);
}
}  // namespace

TEST(SecondOrderValidation, BichromaticPistonFreeWaves) { expectFreeWavesCut(WavemakerType::Piston); }

// The same sea from a flap hinged at the bottom (d = h = 0.5 m): Schäffer's flap terms
// (the face's shape and slope, analytic/second_order.h); the same tolerances.
TEST(SecondOrderValidation, BichromaticFlapFreeWaves) { expectFreeWavesCut(WavemakerType::Flap); }

namespace {
// An irregular piston sea: JONSWAP hs = 0.05 m, tp = 1.1 s, gamma 3.3, 4 components over
// the band [0.55, 1.35] Hz (bin centres 0.65, 0.85, 1.05, 1.25 Hz, df = 0.2 Hz: every sum
// and difference frequency differs from every component, so that a record separates them),
// random phases (seed 7), amplitudes sqrt(2 S df) (printed). Differences 0.2, 0.4,
// 0.6 Hz: long waves of 4-11 m.
TankOptions irregularTank(int order) {
  TankOptions o = bichromaticTank(order);
  auto& w = o.wavemaker;
  w.signal = WaveSignal::Irregular;
  w.spectrum.hs = 0.05, w.spectrum.tp = 1.1;
  w.components = 4, w.f_min = 0.55, w.f_max = 1.35, w.seed = 7;
  w.frequency = 0.65;
  o.time.dt = 0.02;  // 20 steps per period of the highest sum (2.5 Hz); runs 54 s
  return o;
}

struct LongWaves {
  double free = 0, bound = 0, reflected = 0;  // [m] rms over the difference frequencies
};

LongWaves measureLongWaves(int order) {
  const TankOptions o = irregularTank(order);
  const auto c = irregularComponents(o.wavemaker, kH, kG);
  std::vector<double> w;  // every frequency in the record: components, sums, differences
  auto add = [&](double v) {
    for (size_t i = 0; i < w.size(); ++i)
      if (std::abs(w[i] - v) < 1e-9) return static_cast<int>(i);
    w.push_back(v);
    return static_cast<int>(w.size()) - 1;
  };
  for (const auto& ci : c) add(ci.omega), std::printf("component %.3f Hz: a = %.4g m\n", ci.f, ci.a);
  for (size_t i = 0; i < c.size(); ++i)
    for (size_t j = i; j < c.size(); ++j) add(c[i].omega + c[j].omega);
  std::map<int, std::vector<double>> boundK;  // difference frequency index -> the pairs' k_j - k_i
  for (size_t i = 0; i < c.size(); ++i)
    for (size_t j = i + 1; j < c.size(); ++j) boundK[add(c[j].omega - c[i].omega)].push_back(c[j].k - c[i].k);
  const auto r = runTank(o, 54.0);
  std::vector<double> x;
  std::vector<std::vector<Cplx>> z;
  for (size_t g = 0; g < o.gauges.size(); ++g) x.push_back(o.gauges[g].x), z.push_back(harmonics(r.t, r.eta[g], w, 24.0));
  LongWaves lw;
  for (const auto& [d, kb] : boundK) {
    std::vector<Cplx> zd;
    for (const auto& zg : z) zd.push_back(zg[d]);
    const double kd = analytic::waveNumber(w[d], kH, kG);
    std::vector<double> k = {kd, -kd};
    k.insert(k.end(), kb.begin(), kb.end());
    const auto f = waveFit(x, zd, k);
    Cplx bound6 = 0;  // the pairs' bound waves together at x = 6 m (one by one they are near-collinear)
    for (size_t p = 2; p < k.size(); ++p) bound6 += f[p] * std::polar(1.0, k[p] * 6.0);
    std::printf("order %d, %.2f Hz (%zu pairs): free %.4g m, reflected %.4g m, bound at 6 m %.4g m\n", order,
                w[d] / (2 * M_PI), kb.size(), std::abs(f[0]), std::abs(f[1]), std::abs(bound6));
    lw.free += std::norm(f[0]), lw.reflected += std::norm(f[1]), lw.bound += std::norm(bound6);
  }
  const double n = static_cast<double>(boundK.size());
  lw.free = std::sqrt(lw.free / n), lw.reflected = std::sqrt(lw.reflected / n), lw.bound = std::sqrt(lw.bound / n);
  return lw;
}
}  // namespace

// Issue 15: "the difference-frequency (long-wave) amplitude in an irregular case is reduced
// likewise" (at least 80%, as the bichromatic case). Tolerances: the rms free long wave of
// order 2 at most 20% of order 1's; the bound long waves the same physics in both, within 10%.
TEST(SecondOrderValidation, IrregularPistonFreeLongWaves) {
  const LongWaves one = measureLongWaves(1), two = measureLongWaves(2);
  RecordProperty("long_free_rms_order1_m", std::to_string(one.free));
  RecordProperty("long_free_rms_order2_m", std::to_string(two.free));
  RecordProperty("long_bound_rms_order1_m", std::to_string(one.bound));
  RecordProperty("long_bound_rms_order2_m", std::to_string(two.bound));
  std::printf("rms: order 1 free %.4g m, bound %.4g m, reflected %.4g m; order 2 free %.4g m, bound %.4g m, "
              "reflected %.4g m\n", one.free, one.bound, one.reflected, two.free, two.bound, two.reflected);
  EXPECT_NEAR(two.bound / one.bound, 1.0, 0.1);
  EXPECT_LE(two.free, 0.2 * one.free);
}
