// Model tests in the tank (issue 31, docs/validation.md "Model tests"): a body held fixed
// in regular waves (its exciting heave force against the Haskind relation, its mean drift
// force against Maruo's far-field relation), and bodies on a rig (roll alone about G
// against the natural period from GM and the added inertia; heave alone against the
// Maskell-Ursell decay). Built twice: test_model_tests (fast: the Haskind force on a
// coarse step, seconds) and, with NWT_MODEL_TESTS_VALIDATION, test_model_tests_validation
// (label validation, minutes).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "nwt/bem/analytic/harmonic_fit.h"
#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/analytic/reflection.h"
#include "nwt/bem/analytic/ursell_heave.h"
#include "nwt_cli_util.h"

namespace fs = std::filesystem;
namespace an = nwt::bem::analytic;

namespace {
const fs::path kWork = fs::path(NWT_BINARY_DIR) / "test_model_tests";
const std::string kData = std::string(NWT_SOURCE_DIR) + "/data/";
constexpr double kRho = 1000.0, kG = 9.81, kPi = 3.14159265358979323846;
using Columns = std::map<std::string, std::vector<double>>;

/// Runs `scenario` with `sets` into build/test_model_tests/TAG. With NWT_VALIDATION_REUSE
/// set, a completed run's folder is analysed again without re-running it.
fs::path run(const std::string& scenario, const std::string& sets, const std::string& tag) {
  const fs::path out = kWork / tag;
  if (std::getenv("NWT_VALIDATION_REUSE") && nwt_test::slurp(out / "summary.json").find("\"completed\"") != std::string::npos)
    return out;
  fs::remove_all(out);
  EXPECT_EQ(nwt_test::runNwt(kWork, "run " + kData + scenario + sets +
                                        " --set output.plots=false --set output.snapshot_every=0 -q --out " + out.string()),
            0)
      << nwt_test::slurp(nwt_test::errPath(kWork));
  return out;
}

/// The first harmonic Z [unit of y] of y(t) over [t0, t1], y ~ mean + Re(Z e^{i omega t}).
std::complex<double> harmonic(const std::vector<double>& t, const std::vector<double>& y, double omega, double t0,
                              double t1) {
  const an::HarmonicFit f = an::fitFirstHarmonic(t, y, omega, t0, t1);
  return std::polar(f.amplitude, -f.phase);
}

/// A fixed body in regular waves of frequency f [Hz] in water of depth h [m]: the
/// incident and reflected waves split at `gauges` (Mansard & Funke 1980), over whole
/// periods from t0 [s]; the body's heave force's first harmonic and its mean sway force.
struct FixedBodyWaves {
  an::WaveSeparation split;
  double transmitted = 0.0;  ///< [m] first harmonic at the gauge `behind`
  double heave = 0.0;        ///< |F3| [N/m]
  double drift = 0.0;        ///< mean fx [N/m]
  double residual = 0.0;     ///< ||Z - the two waves|| / ||Z|| at the gauges [-]
};
FixedBodyWaves analyseFixedBody(const fs::path& out, const std::string& body, double f, double h, double t0,
                                int periods) {
  const double w = 2 * kPi * f, k = an::waveNumber(w, h, kG), t1 = t0 + periods / f;
  Columns g = nwt_test::readColumns(out / "gauges.csv"), b = nwt_test::readColumns(out / "bodies.csv");
  std::vector<double> x;
  std::vector<std::complex<double>> Z;
  const double xs[6] = {1.95, 2.05, 2.15, 2.25, 2.40, 2.55};  // data/fixed_circle_waves.yaml's g1-g6
  for (int i = 0; i < 6; ++i) {
    x.push_back(xs[i]);
    Z.push_back(harmonic(g["t"], g["g" + std::to_string(i + 1)], w, t0, t1));
  }
  FixedBodyWaves r;
  r.split = an::separateReflection(k, x, Z);
  double miss = 0, norm = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const std::complex<double> I(0, 1);
    miss += std::norm(Z[i] - r.split.incident * std::exp(-I * k * x[i]) - r.split.reflected * std::exp(I * k * x[i]));
    norm += std::norm(Z[i]);
  }
  r.residual = std::sqrt(miss / norm);
  r.transmitted = std::abs(harmonic(g["t"], g["behind"], w, t0, t1));
  r.heave = std::abs(harmonic(b["t"], b[body + ".fy"], w, t0, t1));
  r.drift = an::fitFirstHarmonic(b["t"], b[body + ".fx"], w, t0, t1).mean;
  return r;
}

/// Haskind (Newman 1977, Marine Hydrodynamics, sec. 6.19, in two dimensions): the exciting
/// heave force on a symmetric body in waves of amplitude A from the damping b33 of its heave
/// radiation. From Green's theorem the force is 2 rho g A cg |alpha| with alpha the radiated
/// wave amplitude per unit heave velocity on the side the waves come from; the radiated
/// energy flux, the same on both sides, gives b33 = 2 rho g cg |alpha|^2, so
///   |F3| / (rho g A) = sqrt(2 cg b33 / (rho g))   [m],
/// in deep water (cg = g / 2 omega) sqrt(b33 / (rho omega)) = Abar / K: Ursell's amplitude
/// ratio over K = omega^2 / g. b33 from Ursell (1949) (bem/analytic/ursell_heave.h, the
/// table validated by test_radiation and test_ursell_heave), deep water: k h = 6.0 and 4.2
/// here, so tanh k h = 1 - 1e-5 and 5e-4.
double haskindHeave(double f, double a, double h) {
  const double w = 2 * kPi * f, b33 = an::ursellHeave(w, a, kRho, kG).b33;
  return std::sqrt(2 * an::groupSpeed(w, h, kG) * b33 / (kRho * kG));
}

// The fast check: data/fixed_circle_waves.yaml (K a = 1) on the uniform 0.025 m surface
// and 50 steps a period, 16 s (the force steady over 12-15.8 s, before the paddle's
// re-reflection matters). Tolerance 3% (issue 31). Measured: |F3| / (rho g A a) 0.7893
// against 0.7891.
#ifndef NWT_MODEL_TESTS_VALIDATION
TEST(ModelTests, HaskindHeaveForceOnAFixedCircle) {
  const double f = 1.5763, a = 0.1, h = 0.6;
  const fs::path out = run("fixed_circle_waves.yaml",
                           " --set mesh.body_spacing=0 --set time.dt=0.01269 --set time.end=16", "haskind_fast");
  const FixedBodyWaves r = analyseFixedBody(out, "cylinder", f, h, 12.0, 6);
  const double A = std::abs(r.split.incident), ratio = r.heave / (kRho * kG * A) / haskindHeave(f, a, h);
  RecordProperty("incident_mm", std::to_string(1e3 * A));
  RecordProperty("heave_over_haskind", std::to_string(ratio));
  EXPECT_NEAR(A, 0.005, 0.0005);  // the wave asked for: 5 mm
  EXPECT_NEAR(ratio, 1.0, 0.03);
}
#endif

#ifdef NWT_MODEL_TESTS_VALIDATION
// The fixed circle of data/fixed_circle_waves.yaml at K a = 1 and 0.7, steady over 16-23.6 s
// (12 and 10 periods): the heave force against Haskind (3%, issue 31) and the mean sway
// force against Maruo's far-field relation (5%, issue 31). Maruo (1960), finite depth
// (Longuet-Higgins 1977, "The mean forces exerted by waves on floating or submerged
// bodies", J. Fluid Mech. 83, 3.1): the mean momentum flux S_xx = E (2n - 1/2) of the
// waves on each side, E = rho g a^2 / 2, n = cg / c, with the mean levels of a common
// mean Bernoulli constant (the set-down -k a^2 / (2 sinh 2kh) of each side's waves),
// gives F = n rho g (a_I^2 + a_R^2 - a_T^2) / 2 and, with the energy a_I^2 = a_R^2 + a_T^2
// of a fixed body, F = n rho g a_R^2 = rho g a_R^2 / 2 (1 + 2kh / sinh 2kh): rho g a_R^2 / 2
// in deep water. a_R split in the tank between the zone and the body.
TEST(ModelTestsValidation, HaskindAndDriftOnAFixedCircle) {
  const double a = 0.1, h = 0.6;
  struct Case { double f, dt; const char* tag; };
  for (const Case c : {Case{1.5763, 0.006345, "ka1"}, Case{1.31886, 0.0075823, "ka07"}}) {
    const fs::path out = run("fixed_circle_waves.yaml", " --set wavemaker.frequency=" + std::to_string(c.f) +
                                                            " --set time.dt=" + std::to_string(c.dt), c.tag);
    const FixedBodyWaves r = analyseFixedBody(out, "cylinder", c.f, h, 16.0, c.f > 1.5 ? 12 : 10);
    const double w = 2 * kPi * c.f, k = an::waveNumber(w, h, kG), n = an::groupSpeed(w, h, kG) / (w / k);
    const double A = std::abs(r.split.incident), aR = std::abs(r.split.reflected);
    const double heave = r.heave / (kRho * kG * A) / haskindHeave(c.f, a, h), drift = r.drift / (n * kRho * kG * aR * aR);
    const std::string t = c.tag;
    RecordProperty(t + "_incident_mm", std::to_string(1e3 * A));
    RecordProperty(t + "_reflection", std::to_string(r.split.reflection));
    RecordProperty(t + "_reflection_from_energy", std::to_string(std::sqrt(1 - std::pow(r.transmitted / A, 2))));
    RecordProperty(t + "_heave_over_haskind", std::to_string(heave));
    RecordProperty(t + "_drift_N_per_m", std::to_string(r.drift));
    RecordProperty(t + "_drift_over_maruo", std::to_string(drift));
    EXPECT_NEAR(heave, 1.0, 0.03) << t;
    EXPECT_NEAR(drift, 1.0, 0.05) << t;
    EXPECT_LT(r.residual, 0.02) << t;  // two waves explain the gauges
  }
}

// Roll alone about G (data/rig_roll_decay.yaml: the box on motion.dofs [roll], the axle
// at G): the damped natural period of its free decay against the one from the restoring
// moment C = m g GM and the added inertia about G. The added inertia a44 and damping b44
// about G come from the tank itself: the same section forced in roll about G (motion.type:
// roll, a Planar with a Motion, not the rig's Pin), 0.03 rad at 0.95 and 1.05 Hz, from the
// moment's first harmonic, M / Theta = -C + a44 w^2 - i w b44 (the forced-oscillation
// method of Vugts 1968), linear in f between them. Then w_n solves w^2 (I + a44(w)) = C,
// zeta = b44 / (2 sqrt(C (I + a44))), T_d = 2 pi / (w_n sqrt(1 - zeta^2)); the decay's
// T_d is from its first to its third zero crossing. Tolerance 2%.
TEST(ModelTestsValidation, RollAboutGAtTheNaturalPeriodFromGMAndTheAddedInertia) {
  const double m = 40.0, I = 0.6667, B = 0.4, T = 0.1, zG = -0.02;  // the data file's box
  const double C = kRho * kG * (B * T * (-T / 2 - zG) + B * B * B / 12);  // rho g (V (z_B - z_G) + I_wp) = m g GM
  ASSERT_NEAR(C, m * kG * (T / 2 + B * B / (12 * T) - (T + zG)), 1e-9);
  std::vector<double> fs_, a44, b44;
  for (double f : {0.95, 1.05}) {
    const fs::path out = run("rig_roll_decay.yaml",
                             " --set 'bodies.0.motion={type: roll, amplitude: 0.03, frequency: " + std::to_string(f) +
                                 ", ramp: 2}' --set bodies.0.initial.droll=0 --set time.end=16",
                             "forced_roll_" + std::to_string(f));
    Columns b = nwt_test::readColumns(out / "bodies.csv");
    const double w = 2 * kPi * f, t0 = 9.0, t1 = t0 + 6 / f;
    const std::complex<double> H = harmonic(b["t"], b["box.mz"], w, t0, t1) / harmonic(b["t"], b["box.roll"], w, t0, t1);
    fs_.push_back(f);
    a44.push_back((H.real() + C) / (w * w));
    b44.push_back(-H.imag() / w);
  }
  auto at = [&](const std::vector<double>& v, double f) { return v[0] + (v[1] - v[0]) * (f - fs_[0]) / (fs_[1] - fs_[0]); };
  double lo = fs_[0], hi = fs_[1];  // w^2 (I + a44) - C changes sign between them
  for (int i = 0; i < 60; ++i) {
    const double f = 0.5 * (lo + hi), w = 2 * kPi * f;
    (w * w * (I + at(a44, f)) - C > 0 ? hi : lo) = f;
  }
  const double fn = 0.5 * (lo + hi), zeta = at(b44, fn) / (2 * std::sqrt(C * (I + at(a44, fn))));
  const double Td = 1 / (fn * std::sqrt(1 - zeta * zeta));
  const fs::path out = run("rig_roll_decay.yaml", "", "roll_decay");
  Columns b = nwt_test::readColumns(out / "bodies.csv");
  an::DecayCurve decay{b["t"], b["box.roll"]};
  const double measured = an::dampedPeriod(decay);
  RecordProperty("a44_kg_m2", std::to_string(at(a44, fn)));
  RecordProperty("b44", std::to_string(at(b44, fn)));
  RecordProperty("natural_frequency_Hz", std::to_string(fn));
  RecordProperty("zeta", std::to_string(zeta));
  RecordProperty("period_predicted_s", std::to_string(Td));
  RecordProperty("period_measured_s", std::to_string(measured));
  EXPECT_NEAR(measured / Td, 1.0, 0.02);
  // The rig holds G: the box's G stays where it was (x, y of the frame at G).
  for (size_t i = 0; i < b["t"].size(); ++i) {
    EXPECT_NEAR(b["box.x"][i], 3.0, 1e-12);
    EXPECT_NEAR(b["box.y"][i], -0.02, 1e-12);
  }
}

// Heave alone (motion.dofs [heave]) on data/heave_decay.yaml, the Maskell & Ursell (1970)
// decay of the half-immersed circle released 0.05 a high: the extrema and the damped period
// against the Cummins equation with Ursell's damping (bem/analytic/ursell_heave.h), with the
// tolerances of the free case's test (Floating.HeaveDecayMatchesCummins): 5% in the times
// and the period, 0.05 x0 in the values.
TEST(ModelTestsValidation, HeaveAloneFollowsTheMaskellUrsellDecay) {
  const double a = 0.1, lift = 0.005;
  const fs::path out = run("heave_decay.yaml", " --set 'bodies.0.motion={dofs: [heave]}'", "heave_alone");
  Columns b = nwt_test::readColumns(out / "bodies.csv");
  an::DecayCurve mine{b["t"], {}};
  for (double y : b["cylinder.y"]) mine.x.push_back(y / lift);
  const an::DecayCurve ref = an::cumminsHeaveDecay(a, 1.0, kRho, kG, b["t"].back(), 0.0005);
  const auto ext = an::extrema(mine), refExt = an::extrema(ref);
  ASSERT_GE(ext.size(), 3u);
  ASSERT_GE(refExt.size(), 3u);
  const double s = std::sqrt(kG / a);
  for (int i = 0; i < 3; ++i) {
    RecordProperty("extremum" + std::to_string(i + 1), std::to_string(ext[i].first * s) + " " + std::to_string(ext[i].second));
    EXPECT_NEAR(ext[i].first / refExt[i].first, 1.0, 0.05) << i;
    EXPECT_NEAR(ext[i].second, refExt[i].second, 0.05) << i;
  }
  const double Tm = an::dampedPeriod(mine), Tr = an::dampedPeriod(ref);
  RecordProperty("period_tau", std::to_string(Tm * s));
  EXPECT_NEAR(Tm / Tr, 1.0, 0.05);
}
#endif

}  // namespace
