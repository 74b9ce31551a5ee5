// Wavemaker signals (issue 15): spectra (hand values of their moments and peak),
// the bit-identical random phases of a seed, the NewWave focus of the linear sum,
// the replayed file's spline and its rejections, and wave_height honoured in bem.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/waves/csv_table.h"
#include "nwt/bem/error.h"
#include "nwt/bem/tank/tank.h"
#include "nwt/bem/waves/wave_signal.h"
#include "nwt/bem/waves/wave_spectrum.h"
#include "nwt/bem/waves/wavemaker.h"

namespace fs = std::filesystem;
using namespace nwt::bem;

namespace {

SpectrumOptions spectrum(SpectrumType type, double hs = 0.05, double tp = 1.4, double gamma = 3.3) {
  SpectrumOptions o;
  o.type = type, o.hs = hs, o.tp = tp, o.gamma = gamma;
  return o;
}

WavemakerOptions irregular(std::uint64_t seed, int n = 200) {
  WavemakerOptions w;
  w.type = WavemakerType::Flap;
  w.signal = WaveSignal::Irregular;
  w.spectrum = spectrum(SpectrumType::Jonswap);
  w.components = n;
  w.seed = seed;
  return w;
}

/// sum_i S(f_i) df over the default band of `w`.
double discreteM0(const WavemakerOptions& w) {
  const WaveSpectrum s(w.spectrum);
  const ComponentBand b = componentBand(w, s);
  double m0 = 0.0;
  for (int i = 0; i < b.n; ++i) m0 += s.density(b.frequency(i)) * b.df();
  return m0;
}

}  // namespace

// Pierson-Moskowitz: int_a^b S df = Hs^2/16 [exp(-5/4 (fp/b)^4) - exp(-5/4 (fp/a)^4)] in
// closed form (substitute u = 5/4 (fp/f)^4). With a = fp/2, b = 3 fp: 0.984686 Hs^2/16;
// 200 midpoint bands reproduce it to 1e-4 (midpoint rule, h = 2.5 fp / 200).
TEST(WaveSpectrum, PiersonMoskowitzMomentAndPeakByHand) {
  WavemakerOptions w = irregular(0);
  w.spectrum = spectrum(SpectrumType::PiersonMoskowitz, 0.05, 1.4);
  const double fp = 1 / 1.4, m0 = 0.05 * 0.05 / 16;
  const double inBand = m0 * (std::exp(-1.25 / 81.0) - std::exp(-1.25 * 16.0));
  EXPECT_NEAR(inBand / m0, 0.984686, 1e-6);
  EXPECT_NEAR(discreteM0(w) / inBand, 1.0, 1e-4);
  const WaveSpectrum s(w.spectrum);
  EXPECT_GT(s.density(fp), s.density(fp * 0.999));  // dS/df = 0 at fp
  EXPECT_GT(s.density(fp), s.density(fp * 1.001));
  // S(fp) = 5/16 Hs^2 / fp e^-5/4 by hand
  EXPECT_NEAR(s.density(fp), 5.0 / 16.0 * 0.05 * 0.05 / fp * std::exp(-1.25), 1e-15);
}

// JONSWAP: normalised so that m0 = Hs^2/16 over (0, inf); gamma = 1 is Pierson-Moskowitz
// (I(1) = 1/5). Over the default band [fp/2, 3 fp] the truncated m0 lies between that of
// PM (0.98469, a heavier tail) and 1. The peak is at fp.
TEST(WaveSpectrum, JonswapNormalisedWithItsPeakAtOneOverTp) {
  EXPECT_NEAR(jonswapShapeIntegral(1.0), 0.2, 1e-12);
  // DNV-RP-C205 (2010), 3.5.5.2: S_J = A_gamma S_PM gamma^r with A_gamma = 1 - 0.287 ln gamma,
  // an approximation of the exact normalisation 0.2 / I(gamma) "within 1%" for 1 <= gamma <= 7.
  for (double g : {2.0, 3.3, 5.0}) EXPECT_NEAR((1 - 0.287 * std::log(g)) * jonswapShapeIntegral(g) / 0.2, 1.0, 0.01);
  const WavemakerOptions w = irregular(0, 2000);
  const double m0 = 0.05 * 0.05 / 16;
  const double r = discreteM0(w) / m0;
  EXPECT_GT(r, 0.984686);
  EXPECT_LT(r, 1.0);
  const WaveSpectrum s(w.spectrum), pm(spectrum(SpectrumType::Jonswap, 0.05, 1.4, 1.0)),
      pmRef(spectrum(SpectrumType::PiersonMoskowitz, 0.05, 1.4));
  const double fp = 1 / 1.4;
  EXPECT_GT(s.density(fp), s.density(fp * 0.999));
  EXPECT_GT(s.density(fp), s.density(fp * 1.001));
  for (double f : {0.4, 0.7, 1.3, 2.0}) EXPECT_NEAR(pm.density(f), pmRef.density(f), 1e-12 * pmRef.density(fp));
}

TEST(WaveSpectrum, TableIsLinearAndRejectsBadRows) {
  SpectrumOptions t;
  t.type = SpectrumType::Table;
  t.table_f = {0.2, 0.5, 1.0};
  t.table_S = {0.0, 2e-4, 1e-4};
  const WaveSpectrum s(t);
  EXPECT_DOUBLE_EQ(s.density(0.35), 1e-4);
  EXPECT_DOUBLE_EQ(s.density(1.5), 0.0);
  EXPECT_DOUBLE_EQ(s.peakFrequency(), 0.5);
  t.table_f = {0.2, 0.2, 1.0};
  EXPECT_THROW(WaveSpectrum{t}, nwt::InputError);
  t.table_f = {0.2, 0.5, 1.0};
  t.table_S = {0.0, -1.0, 1.0};
  EXPECT_THROW(WaveSpectrum{t}, nwt::InputError);
  EXPECT_THROW(WaveSpectrum(spectrum(SpectrumType::Jonswap, 0.05, 1.4, 0.5)), nwt::InputError);
  EXPECT_THROW(WaveSpectrum(spectrum(SpectrumType::Jonswap, 0.0, 1.4)), nwt::InputError);
}

// std::mt19937_64's 10000th output for the default seed 5489 is 9981545732273789042
// (C++ standard, [rand.predef]); u = (x >> 11) 2^-53.
TEST(WaveComponents, PhasesOfASeedAreBitIdentical) {
  std::mt19937_64 g;
  for (int i = 0; i < 9999; ++i) g();
  EXPECT_EQ(g(), 9981545732273789042ull);
  PortableUniform u(5489);
  for (int i = 0; i < 9999; ++i) u.next();
  EXPECT_EQ(u.next(), static_cast<double>(9981545732273789042ull >> 11) * 0x1.0p-53);
  // Seed 1: the phases of components 0, 1 and 199, printed by a first run (%.17g) and
  // reproduced bit for bit (they are 2 pi u of the first 200 outputs).
  const auto c = irregularComponents(irregular(1), 1.0, 9.81);
  ASSERT_EQ(c.size(), 200u);
  std::mt19937_64 ref(1);
  const double u0 = static_cast<double>(ref() >> 11) * 0x1.0p-53;
  EXPECT_EQ(c[0].phase, 2.0 * M_PI * u0);
  EXPECT_EQ(c[0].phase, 0.84117176263405691);
  EXPECT_EQ(c[1].phase, 0.85707068669200193);
  EXPECT_EQ(c[199].phase, 0.37130181235354193);
  const auto again = irregularComponents(irregular(1), 1.0, 9.81);
  for (size_t i = 0; i < c.size(); ++i) ASSERT_EQ(c[i].phase, again[i].phase);
  const auto other = irregularComponents(irregular(2), 1.0, 9.81);
  int same = 0;
  for (size_t i = 0; i < c.size(); ++i) same += c[i].phase == other[i].phase;
  EXPECT_EQ(same, 0);
  // Deterministic amplitudes a_i = sqrt(2 S df) and the paddle stroke a_i / (H/S).
  const WaveSpectrum s(irregular(1).spectrum);
  const ComponentBand b = componentBand(irregular(1), s);
  EXPECT_DOUBLE_EQ(c[7].a, std::sqrt(2 * s.density(b.frequency(7)) * b.df()));
  EXPECT_DOUBLE_EQ(c[7].stroke, c[7].a / analytic::bieselFlap(c[7].k, 1.0, 0.0));
}

// Rayleigh amplitudes: the same phases (the first N draws), mean square 2 S df: over 20000
// components of a flat table the mean of a^2 / (2 S df) is 1 within 3 standard errors (1/sqrt(N)).
TEST(WaveComponents, RayleighAmplitudesKeepThePhases) {
  WavemakerOptions w = irregular(4, 20000);
  w.spectrum.type = SpectrumType::Table;
  w.spectrum.table_f = {0.1, 3.0};
  w.spectrum.table_S = {1e-4, 1e-4};
  w.f_min = 0.5, w.f_max = 2.5;
  const auto det = irregularComponents(w, 1.0, 9.81);
  w.random_amplitudes = true;
  const auto ray = irregularComponents(w, 1.0, 9.81);
  double mean = 0.0;
  for (size_t i = 0; i < ray.size(); ++i) {
    ASSERT_EQ(ray[i].phase, det[i].phase);
    mean += ray[i].a * ray[i].a / (det[i].a * det[i].a) / ray.size();
  }
  EXPECT_NEAR(mean, 1.0, 3.0 / std::sqrt(20000.0));
}

// NewWave: the linear sum at (focus_x, focus_t) is sum a_i = crest (to rounding), and
// it is the largest elevation there in time and along the tank.
TEST(WaveComponents, NewWaveCrestsAtTheFocus) {
  WavemakerOptions w = irregular(0);
  w.signal = WaveSignal::Focused;
  w.spectrum.hs = 0.0;  // the shape only
  w.crest = 0.04, w.focus_x = 5.0, w.focus_t = 20.0;
  const auto c = focusedComponents(w, 1.0, 9.81);
  EXPECT_NEAR(linearElevation(c, 5.0, 20.0), 0.04, 1e-15);
  for (double dt : {-0.3, -0.1, 0.1, 0.3}) EXPECT_LT(linearElevation(c, 5.0, 20.0 + dt), 0.04);
  for (double dx : {-0.5, 0.2, 0.5}) EXPECT_LT(linearElevation(c, 5.0 + dx, 20.0), 0.04);
}

// The paddle sum: X = sum stroke sin(omega t - phase), its rates analytic; compared with
// central differences of X (h = 1e-4 s: error ~ h^2 X''' ~ 1e-10 m/s).
TEST(PaddleSignal, ComponentsSumAndRates) {
  const WavemakerOptions w = irregular(3);
  const PaddleSignal p(w, 1.0, 9.81);
  double s, sd, sdd, sm, sp, d1, d2;
  const double t = 7.3, h = 1e-4;
  p.evaluate(t, s, sd, sdd);
  p.evaluate(t - h, sm, d1, d2);
  p.evaluate(t + h, sp, d1, d2);
  EXPECT_NEAR(sd, (sp - sm) / (2 * h), 1e-8);
  EXPECT_NEAR(sdd, (sp - 2 * s + sm) / (h * h), 1e-4);
  double ref = 0.0;
  for (const auto& c : p.components()) ref += c.stroke * std::sin(c.omega * t - c.phase);
  EXPECT_DOUBLE_EQ(s, ref);
}

namespace {
PaddleTable smoothTable(int n, double dt) {  // X = 0.01 sin^3(0.5 t): at rest at t = 0
  PaddleTable p;
  for (int i = 0; i < n; ++i) {
    const double t = i * dt, s = std::sin(0.5 * t);
    p.t.push_back(t);
    p.value.push_back(0.01 * s * s * s);
  }
  return p;
}
}  // namespace

// A C2 spline through samples of a smooth X(t): not-a-knot errors h^4 X''''/384 ~ 2e-10 m
// for X, h^3 in X', h^2 in X'' (h = 0.05 s); held at rest after the last sample.
TEST(PaddleSignal, FileSplineReproducesASmoothSignalAndItsRates) {
  WavemakerOptions w;
  w.type = WavemakerType::Piston;
  w.signal = WaveSignal::File;
  w.table = smoothTable(201, 0.05);
  const PaddleSignal p(w, 1.0, 9.81);
  double maxE0 = 0, maxE1 = 0, maxE2 = 0;
  for (double t = 0.013; t < 9.9; t += 0.0371) {
    double s, sd, sdd;
    p.evaluate(t, s, sd, sdd);
    const double a = 0.5 * t, sn = std::sin(a), cs = std::cos(a);
    maxE0 = std::max(maxE0, std::abs(s - 0.01 * sn * sn * sn));
    maxE1 = std::max(maxE1, std::abs(sd - 0.01 * 1.5 * sn * sn * cs));
    maxE2 = std::max(maxE2, std::abs(sdd - 0.01 * 0.75 * (2 * sn * cs * cs - sn * sn * sn)));
  }
  EXPECT_LT(maxE0, 1e-8);
  EXPECT_LT(maxE1, 1e-6);
  EXPECT_LT(maxE2, 1e-4);
  double s, sd, sdd, s1, d, dd;
  p.evaluate(10.0, s1, d, dd);
  p.evaluate(12.0, s, sd, sdd);
  EXPECT_EQ(s, s1);
  EXPECT_EQ(sd, 0.0);
  // A flap's angles: X = (h - l) tan(theta) splined.
  w.type = WavemakerType::Flap;
  w.hinge_height = 0.2;
  w.table.kind = PaddleTable::Kind::Angle;
  for (double& v : w.table.value) v = std::atan(v / 0.8);
  const PaddleSignal q(w, 1.0, 9.81);
  q.evaluate(3.3, s, sd, sdd);
  p.evaluate(3.3, s1, d, dd);
  EXPECT_NEAR(s, s1, 1e-8);
}

namespace {
std::string writeCsv(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("nwt_test_wave_signal_" + name + ".csv");
  std::ofstream(p) << text;
  return p.string();
}
/// The message of the InputError thrown by building a piston wavemaker from `file`.
std::string rejection(const std::string& file) {
  try {
    WavemakerOptions w;
    w.type = WavemakerType::Piston;
    w.signal = WaveSignal::File;
    w.table = readPaddleCsv(file);
    Wavemaker(w, 1.0, 9.81);
  } catch (const nwt::InputError& e) {
    EXPECT_EQ(e.key(), "wavemaker.file");
    return e.what();
  }
  return "(accepted)";
}
}  // namespace

// Every rejection names the file and the CSV line.
TEST(PaddleSignal, FileRejectionsNameTheLine) {
  const std::string head = "# a lab signal\nt,stroke\n";
  const std::string ok = "0,0\n0.1,0.0001\n0.2,0.0008\n0.3,0.0027\n0.4,0.0064\n";  // X = 0.1 t^3
  EXPECT_EQ(rejection(writeCsv("ok", head + ok)), "(accepted)");
  std::string f = writeCsv("order", head + "0,0\n0.1,0\n0.1,0.001\n0.3,0.002\n");
  EXPECT_NE(rejection(f).find(f + ":5: t = 0.1 s after t = 0.1 s"), std::string::npos) << rejection(f);
  f = writeCsv("nan", head + "0,0\n0.1,0\n0.2,nan\n0.3,0.002\n");
  EXPECT_NE(rejection(f).find(f + ":5: column `stroke` = `nan`"), std::string::npos) << rejection(f);
  f = writeCsv("inf", head + "0,0\n0.1,inf\n0.2,0\n0.3,0.002\n");
  EXPECT_NE(rejection(f).find(f + ":4:"), std::string::npos) << rejection(f);
  f = writeCsv("short", head + "0,0\n0.1,0\n0.2,0\n");
  EXPECT_NE(rejection(f).find(f + ":5: a paddle signal needs >= 4 samples"), std::string::npos) << rejection(f);
  f = writeCsv("abrupt", head + "0,0\n0.1,0.01\n0.2,0.02\n0.3,0.03\n0.4,0.04\n");  // starts at full speed
  EXPECT_NE(rejection(f).find(f + ":3: the paddle starts abruptly"), std::string::npos) << rejection(f);
  f = writeCsv("offset", head + "0,0.05\n0.1,0.05\n0.2,0.05\n0.3,0.04\n0.4,0.03\n");  // starts displaced
  EXPECT_NE(rejection(f).find(f + ":3: the paddle starts abruptly"), std::string::npos) << rejection(f);
  f = writeCsv("columns", "t,x\n0,0\n");
  EXPECT_NE(rejection(f).find(f + ":1: expected columns `t`"), std::string::npos) << rejection(f);
  f = writeCsv("fields", head + "0,0\n0.1\n");
  EXPECT_NE(rejection(f).find(f + ":4: 1 fields"), std::string::npos) << rejection(f);
  EXPECT_NE(rejection("/nonexistent/p.csv").find("cannot open `/nonexistent/p.csv`"), std::string::npos);
}

// issue 18 item 2: wave_height is honoured in bem (Biesel), amplitude 0 given.
TEST(Wavemaker, WaveHeightGivesTheBieselAmplitude) {
  WavemakerOptions w;
  w.type = WavemakerType::Flap;
  w.frequency = 0.9;
  w.wave_height = 0.01;
  const double k = analytic::waveNumber(2 * M_PI * 0.9, 1.0, 9.81);
  const double a = 0.01 / (2 * analytic::bieselFlap(k, 1.0, 0.0));
  const Wavemaker m(w, 1.0, 9.81);
  EXPECT_DOUBLE_EQ(m.options().amplitude, a);
  double X, Xd, Xdd;
  m.displacement(10.0, X, Xd, Xdd);
  EXPECT_DOUBLE_EQ(X, a * std::sin(2 * M_PI * 0.9 * 10.0));
  TankOptions o;
  o.wavemaker = w;
  EXPECT_DOUBLE_EQ(Tank(o).getOptions().wavemaker.amplitude, a);
  w.amplitude = 2 * a;  // both, disagreeing
  EXPECT_THROW(Wavemaker(w, 1.0, 9.81), nwt::InputError);
  w.amplitude = a;  // both, agreeing (what the scenario loader hands over)
  EXPECT_NO_THROW(Wavemaker(w, 1.0, 9.81));
}
