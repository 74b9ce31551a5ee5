// Second-order piston and flap generation (issue 15, wavemaker.order 2): the transfer functions
// against Madsen's (1971) closed form, their convergence in the evanescent modes and
// their symmetry, the paddle's pair sum against the pair formula, order 1 untouched,
// and the rejections. The tank runs that show the free waves cancelled are in
// test_second_order_validation.cpp (label validation).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/analytic/second_order.h"
#include "nwt/bem/error.h"
#include "nwt/bem/waves/second_order_paddle.h"
#include "nwt/bem/waves/wave_spectrum.h"
#include "nwt/bem/waves/wavemaker.h"

using namespace nwt::bem;
using analytic::Complex;

namespace {
constexpr double kG = 9.81;

WavemakerOptions piston(double f, double amplitude, int order) {
  WavemakerOptions o;
  o.type = WavemakerType::Piston;
  o.frequency = f, o.amplitude = amplitude, o.order = order, o.ramp = 2.0;
  return o;
}
}  // namespace

// Madsen (1971): with no evanescent modes and the depth-integrated paddle condition,
// the self term of a regular wave X1 = A sin(wt) is X2 = H^2/(32h) (3 cosh kh / sinh^3 kh
// - 2/m1) sin 2wt, H = 2 A m1. X2 = Re(G (iA)^2 e^{-2iwt}): its sine part is Im(-A^2 G),
// its cosine part Re(-A^2 G) = 0. Relative tolerance 1e-10 (both are closed forms).
TEST(SecondOrder, MadsenMonochromaticLimit) {
  const double h = 1.0, A = 0.01;
  for (double T : {1.0, 1.5, 2.0, 3.0, 6.0}) {
    const double w = 2.0 * M_PI / T, k = analytic::waveNumber(w, h, kG);
    const Complex G = analytic::pistonSumTransfer(w, w, h, kG, 0, analytic::PaddleProjection::DepthIntegral);
    const double H = 2.0 * A * analytic::bieselPiston(k, h);
    const double madsen = analytic::madsenPistonStroke(H, w, h, kG);
    EXPECT_NEAR((-A * A * G).imag(), madsen, 1e-10 * std::abs(madsen)) << "T = " << T;
    EXPECT_NEAR((-A * A * G).real(), 0.0, 1e-12 * std::abs(madsen)) << "T = " << T;
  }
  // Hand value: h = 1 m, T = 3 s gives kh = 0.72279, m1 = H/S = 0.81394, and
  // X2 = H^2/(32h) (3 cosh kh/sinh^3 kh - 2/m1) = 3.2550e-5 m for A = 0.01 m.
  const double w = 2.0 * M_PI / 3.0, k = analytic::waveNumber(w, h, kG);
  EXPECT_NEAR(k * h, 0.72279, 1e-5);
  EXPECT_NEAR(analytic::madsenPistonStroke(2.0 * A * analytic::bieselPiston(k, h), w, h, kG), 3.2550e-5, 1e-9);
}

// The free-mode projection agrees with Madsen in shallow water (kh = 0.084: the
// depth profile of the free mode is flat there), within 0.1%.
TEST(SecondOrder, FreeModeShallowLimit) {
  const double h = 1.0, A = 0.01, w = 2.0 * M_PI / 24.0, k = analytic::waveNumber(w, h, kG);
  const Complex G = analytic::pistonSumTransfer(w, w, h, kG, 0);
  const double madsen = analytic::madsenPistonStroke(2.0 * A * analytic::bieselPiston(k, h), w, h, kG);
  EXPECT_NEAR((-A * A * G).imag() / madsen, 1.0, 1e-3);
}

// The evanescent series converges like 1/J: J = 32 lies within 2% of J = 160 (sum and
// difference, kh about 1 in 0.5 m of water), and the first-order evanescent modes
// matter (J = 0 is off by more than 40% for the sum): the piston's profile is far
// from the progressive wave's.
TEST(SecondOrder, EvanescentConvergence) {
  const double h = 0.5, w1 = 2.0 * M_PI * 0.7, w2 = 2.0 * M_PI * 0.6;
  const Complex s32 = analytic::pistonSumTransfer(w1, w2, h, kG, 32), s160 = analytic::pistonSumTransfer(w1, w2, h, kG, 160);
  const Complex d32 = analytic::pistonDifferenceTransfer(w1, w2, h, kG, 32);
  const Complex d160 = analytic::pistonDifferenceTransfer(w1, w2, h, kG, 160);
  EXPECT_LT(std::abs(s32 - s160), 0.02 * std::abs(s160));
  EXPECT_LT(std::abs(d32 - d160), 0.02 * std::abs(d160));
  EXPECT_GT(std::abs(analytic::pistonSumTransfer(w1, w2, h, kG, 0) - s160), 0.4 * std::abs(s160));
}

// G+ is symmetric in its two frequencies (to rounding).
TEST(SecondOrder, SumTransferSymmetric) {
  const double h = 0.5, w1 = 2.0 * M_PI * 0.9, w2 = 2.0 * M_PI * 0.55;
  const Complex a = analytic::pistonSumTransfer(w1, w2, h, kG, 8), b = analytic::pistonSumTransfer(w2, w1, h, kG, 8);
  EXPECT_LT(std::abs(a - b), 1e-12 * std::abs(a));
  EXPECT_THROW(analytic::pistonDifferenceTransfer(w2, w1, h, kG), nwt::InputError);
}

// The paddle's terms for two components are the pair formula: two self terms at
// 2 w_i, one sum and one difference term, q = G xi xi with xi = i X e^{i phase}.
TEST(SecondOrder, PaddleTermsArePairFormula) {
  const double h = 0.5;
  std::vector<WaveComponent> c(2);
  c[0].omega = 2.0 * M_PI * 0.6, c[0].stroke = 0.02, c[0].phase = 0.3;
  c[1].omega = 2.0 * M_PI * 0.8, c[1].stroke = 0.01, c[1].phase = -1.1;
  const SecondOrderPaddle p(c, h, kG, 4);
  ASSERT_EQ(p.terms().size(), 4u);
  const Complex xi0 = Complex(0, 1) * 0.02 * std::polar(1.0, 0.3), xi1 = Complex(0, 1) * 0.01 * std::polar(1.0, -1.1);
  const Complex q01 = analytic::pistonSumTransfer(c[0].omega, c[1].omega, h, kG, 4) * xi0 * xi1;
  const Complex qd = analytic::pistonDifferenceTransfer(c[1].omega, c[0].omega, h, kG, 4) * xi1 * std::conj(xi0);
  EXPECT_NEAR(p.terms()[1].omega, c[0].omega + c[1].omega, 1e-12);
  EXPECT_LT(std::abs(p.terms()[1].q - q01), 1e-12 * std::abs(q01));
  EXPECT_NEAR(p.terms()[2].omega, c[1].omega - c[0].omega, 1e-12);
  EXPECT_LT(std::abs(p.terms()[2].q - qd), 1e-12 * std::abs(qd));
  // evaluate: the derivatives are those of the sum of Re(q e^{-i w t}) (central differences).
  double s, sd, sdd, sp, spd, spdd, sm, smd, smdd;
  const double t = 3.7, e = 1e-4;
  p.evaluate(t, s, sd, sdd), p.evaluate(t + e, sp, spd, spdd), p.evaluate(t - e, sm, smd, smdd);
  EXPECT_NEAR(sd, (sp - sm) / (2 * e), 1e-6 * std::abs(sd) + 1e-12);
  EXPECT_NEAR(sdd, (spd - smd) / (2 * e), 1e-6 * std::abs(sdd) + 1e-12);
}

// Order 1 is the linear stroke, bit for bit; order 2 adds r^2 Re(-A^2 G e^{-2iwt}).
TEST(SecondOrder, WavemakerRegular) {
  const double h = 0.5, f = 0.8, A = 0.02, w = 2.0 * M_PI * f;
  const Wavemaker one(piston(f, A, 1), h, kG), two(piston(f, A, 2), h, kG);
  EXPECT_TRUE(one.secondOrder().empty());
  const Complex q = -A * A * analytic::pistonSumTransfer(w, w, h, kG);
  for (double t : {0.5, 1.3, 2.5, 7.1}) {
    double X1, V1, A1, L1, LV1, LA1, X2, V2, A2;
    one.displacement(t, X1, V1, A1), one.linearDisplacement(t, L1, LV1, LA1), two.displacement(t, X2, V2, A2);
    EXPECT_EQ(X1, L1);
    EXPECT_EQ(V1, LV1);
    EXPECT_EQ(A1, LA1);
    double r, rd, rdd;
    one.ramp(t, r, rd, rdd);
    const double x2 = q.real() * std::cos(2 * w * t) + q.imag() * std::sin(2 * w * t);
    EXPECT_NEAR(X2 - X1, r * r * x2, 1e-15) << "t = " << t;
  }
}

TEST(SecondOrder, Rejections) {
  const double h = 0.5;
  auto key = [&](WavemakerOptions o) -> std::string {
    try {
      Wavemaker w(o, h, kG);
    } catch (const nwt::InputError& e) {
      return e.key();
    }
    return "";
  };
  WavemakerOptions o = piston(0.8, 0.02, 3);
  EXPECT_EQ(key(o), "wavemaker.order");
  o = piston(0.8, 0.02, 2), o.type = WavemakerType::Flap;
  EXPECT_EQ(key(o), "");  // a flap has its own transfer functions (FlapShapeIntegrals below)
  o = piston(0.8, 0.02, 2), o.signal = WaveSignal::Bichromatic;
  o.frequencies = {0.6, 0.7}, o.amplitudes = {0.01};
  EXPECT_EQ(key(o), "wavemaker.amplitudes");
  o.frequencies = {0.6, 0.6}, o.amplitudes = {0.01, 0.01};
  EXPECT_EQ(key(o), "wavemaker.frequencies");
  o.frequencies = {0.6, 0.7}, o.amplitudes = {0.01, 0.01};
  EXPECT_EQ(key(o), "");
  EXPECT_EQ(Wavemaker(o, h, kG).secondOrder().terms().size(), 4u);
}

// The flap's shape integrals (analytic/second_order.h) against brute force: 2000-panel
// composite Simpson on [h - d, h], for progressive, evanescent (imaginary) and mixed
// wavenumbers, above and below the |rho| h = 0.5 switch to Gauss-Legendre; relative 1e-9.
// Hand values: rho -> 0 gives int f dz = d/2 and shapeSlope -> 0; a piston's slope is 0.
TEST(SecondOrder, FlapShapeIntegrals) {
  const double h = 0.5;
  for (double d : {0.5, 0.3}) {
    const double u0 = h - d;
    auto simpson = [&](auto g) {
      const int n = 2000;
      const double du = d / n;
      Complex sum = g(u0) + g(h);
      for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * g(u0 + i * du);
      return sum * du / 3.0;
    };
    for (Complex rho : {Complex(0.3, 0), Complex(0.9, 0), Complex(6.3, 0), Complex(0, 0.4), Complex(0, 37.0),
                        Complex(2.1, 9.4), Complex(-3.2, 0.7)}) {
      const Complex c = simpson([&](double u) { return (u - u0) / d * std::cosh(rho * u); });
      const Complex sl = simpson([&](double u) { return std::sinh(rho * u) / d; });
      EXPECT_LT(std::abs(analytic::shapeCosh(rho, h, d) - c), 1e-9 * std::abs(c)) << "d " << d << " rho " << rho;
      EXPECT_LT(std::abs(analytic::shapeSlope(rho, h, d) - sl), 1e-9 * std::abs(sl)) << "d " << d << " rho " << rho;
    }
    EXPECT_NEAR(analytic::shapeCosh(0.0, h, d).real(), d / 2, 1e-15);
    EXPECT_EQ(std::abs(analytic::shapeSlope(0.0, h, d)), 0.0);
  }
  EXPECT_EQ(std::abs(analytic::shapeSlope(Complex(2.0, 1.0), h, 0.0)), 0.0);
  EXPECT_NEAR(analytic::shapeCosh(2.0, h, 0.0).real(), std::sinh(2.0 * h) / 2.0, 1e-15);
}

// The flap's first-order modes make its linear wave: the progressive amplitude |c_0 cosh(kh)
// k / w| per metre of stroke is the flap's Biesel transfer (linear_waves.h), within 1e-12,
// for a flap hinged at the bottom and one 0.2 m above it.
TEST(SecondOrder, FlapModesGiveBiesel) {
  const double h = 0.5;
  for (double hinge : {0.0, 0.2})
    for (double f : {0.5, 0.9, 1.4}) {
      const double w = 2.0 * M_PI * f;
      const analytic::PaddleModes m = analytic::paddleModes(w, h, kG, 8, h - hinge);
      const Complex k = m.k[0];
      // eta = (i w / g) phi at z = 0: |a| = w |c_0| cosh(kh) / g
      const double a = w * std::abs(m.c[0]) * std::cosh(k.real() * h) / kG;
      WavemakerOptions o;
      o.type = WavemakerType::Flap, o.hinge_height = hinge;
      EXPECT_NEAR(a, paddleTransfer(o, k.real(), h), 1e-12) << "hinge " << hinge << " f " << f;
    }
}

// The flap's transfer functions converge in the evanescent modes like the piston's
// (J = 32 within 3% of J = 160), are symmetric in the pair, and differ from the piston's
// (the shape and the slope term matter: more than 10% apart).
TEST(SecondOrder, FlapTransferConvergesAndDiffersFromPiston) {
  const double h = 0.5, w1 = 2.0 * M_PI * 0.8, w2 = 2.0 * M_PI * 0.5;
  for (double d : {0.5, 0.3}) {
    const Complex s32 = analytic::flapSumTransfer(w1, w2, h, kG, d, 32), s160 = analytic::flapSumTransfer(w1, w2, h, kG, d, 160);
    const Complex d32 = analytic::flapDifferenceTransfer(w1, w2, h, kG, d, 32);
    const Complex d160 = analytic::flapDifferenceTransfer(w1, w2, h, kG, d, 160);
    std::printf("flap d = %.2f m: G+ = %.6g%+.6gi (J 32), %.6g%+.6gi (J 160); G- = %.6g%+.6gi, %.6g%+.6gi 1/m\n", d,
                s32.real(), s32.imag(), s160.real(), s160.imag(), d32.real(), d32.imag(), d160.real(), d160.imag());
    EXPECT_LT(std::abs(s32 - s160), 0.03 * std::abs(s160));
    EXPECT_LT(std::abs(d32 - d160), 0.03 * std::abs(d160));
    EXPECT_LT(std::abs(analytic::flapSumTransfer(w2, w1, h, kG, d, 8) - analytic::flapSumTransfer(w1, w2, h, kG, d, 8)),
              1e-12 * std::abs(s32));
    const Complex p = analytic::pistonSumTransfer(w1, w2, h, kG, 32);
    EXPECT_GT(std::abs(s32 - p), 0.1 * std::abs(p));
  }
  EXPECT_THROW(analytic::flapSumTransfer(w1, w2, h, kG, 0.6), nwt::InputError);  // hinge below the bottom
}
