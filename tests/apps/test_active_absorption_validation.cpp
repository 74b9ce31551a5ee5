// Absorption at the paddle side (issue 31, section 3; docs/validation.md, "Absorption at
// the paddle"): the wave that a far wall reflects must leave the tank at the paddle side
// with at most 1 % of its amplitude, with the absorbing zone of the defaults and with active
// absorption; active absorption off its design frequency must reflect what linear theory
// says (active_absorption.h); a fixed body's first-harmonic force must not change by more
// than 1 % when the zone is twice as long. Long: LABELS validation.
//
// The paddle side's reflection coefficient: in a 12 m flap tank (1 m deep, 1 Hz) with a
// reflecting far wall, three gauges at 8.0, 8.156, 8.39 m (Mansard & Funke's spacings
// L/10, L/4) split the first harmonic into the wave going to the wall, A_I, and the one
// coming back, A_R; the same tank with a beach at the far end (nothing comes back) gives
// A_0. What the paddle side sends out again is A_I - A_0, and r = |A_I - A_0| / |A_R|, in
// the windows 44-50 and 50-56 s (the wall's reflection has come back to the gauges after
// the paddle side). H = 2 mm (k a = 0.004): the coefficient is a linear property, and at
// 20 mm the waves running against each other shift each other's phase (a third-order
// effect over the 8 m to the gauges) by more than what is measured.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "nwt/bem/active_absorber.h"
#include "nwt/bem/analytic/harmonic_fit.h"
#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/analytic/reflection.h"
#include "nwt/bem/wavemaker.h"
#include "nwt_cli_util.h"

namespace fs = std::filesystem;
using cd = std::complex<double>;

namespace {
const fs::path kWork = fs::path(NWT_BINARY_DIR) / "test_active_absorption_validation";
const std::string kTank = std::string(NWT_SOURCE_DIR) + "/data/absorber_tank.yaml";
const std::string kGauges = " --set 'gauges=[{name: a, x: 8.0}, {name: b, x: 8.156}, {name: c, x: 8.39}]'";

std::map<std::string, std::vector<double>> run(const std::string& file, const std::string& sets, const std::string& tag,
                                               const std::string& csv = "gauges.csv") {
  const fs::path out = kWork / tag;
  fs::remove_all(out);
  EXPECT_EQ(nwt_test::runNwt(kWork, "run " + file + sets + " --quiet --out " + out.string()), 0)
      << tag << ": " << nwt_test::slurp(nwt_test::errPath(kWork));
  return nwt_test::readColumns(out / csv);
}

/// The incident wave A_I and the reflected A_R [m] at x = 0 of the frequency f [Hz] at the
/// three gauges over [t0, t1) s; with `other` [Hz] > 0 the fit holds that frequency too.
std::pair<cd, cd> separate(std::map<std::string, std::vector<double>>& c, double f, double t0, double t1) {
  const double w = 2 * M_PI * f, k = nwt::bem::analytic::waveNumber(w, 1.0, 9.81);
  std::vector<cd> Z;
  for (const char* g : {"a", "b", "c"}) {
    const auto fit = nwt::bem::analytic::fitFirstHarmonic(c["t"], c[g], w, t0, t1 - 1e-9);
    Z.push_back(std::polar(fit.amplitude, -fit.phase));
  }
  const auto s = nwt::bem::analytic::separateReflection(k, {8.0, 8.156, 8.39}, Z);
  return {s.incident, s.reflected};
}

/// r = |A_I(wall) - A_I(beach)| / |A_R(wall)| (header) of the frequency f over [t0, t1).
double paddleSideReflection(std::map<std::string, std::vector<double>>& wall,
                            std::map<std::string, std::vector<double>>& beach, double f, double t0, double t1) {
  const auto [Iw, Rw] = separate(wall, f, t0, t1);
  const auto [Ib, Rb] = separate(beach, f, t0, t1);
  return std::abs(Iw - Ib) / std::abs(Rw);
}
}  // namespace

// The zone of the defaults (absorber: {}: from 1 m, 3 wavelengths = 4.68 m, strength 0.3)
// and active absorption at the paddle (no zone): below 1 % (issue 31). The zone of
// data/absorber_tank.yaml (2.5 m, strength 1, strength's default until 2026-12) sends back
// 11 %: above 5 %, so that the measurement can tell a poor absorber.
TEST(ActiveAbsorptionValidation, PaddleSideSendsBackLessThanOnePercent) {
  const std::string base = " --set tank.length=12 --set time.end=56 --set wavemaker.wave_height=0.002" + kGauges;
  for (const auto& [tag, sets, lo, hi] :
       {std::tuple<std::string, std::string, double, double>{"zone_defaults", " --set 'absorber={}'", 0.0, 0.01},
        {"active", " --set absorber=null --set wavemaker.absorption=active", 0.0, 0.01},
        {"zone_of_the_file", "", 0.05, 1.0}}) {
    auto wall = run(kTank, base + sets, tag + "_wall");
    auto beach = run(kTank, base + sets + " --set beach.enabled=true", tag + "_beach");
    for (double t0 : {44.0, 50.0}) {
      const double r = paddleSideReflection(wall, beach, 1.0, t0, t0 + 6.0);
      std::printf("%s, %.0f-%.0f s: the paddle side sends back %.4f of the wave\n", tag.c_str(), t0, t0 + 6, r);
      RecordProperty(tag + "_" + std::to_string(int(t0)), std::to_string(r));
      EXPECT_GT(r, lo) << tag << " " << t0;
      EXPECT_LT(r, hi) << tag << " " << t0;
    }
  }
}

// Off its design frequency (1 Hz) the active absorber reflects R(w) = |1 + K (G - E)| /
// |1 - K (G + E)| with its filter's gain K (ActiveAbsorber::reflection): 0.117 at 0.8 Hz and
// 0.093 at 1.2 Hz for this flap. A bichromatic wave (1 mm at each) through the same tank,
// wall against beach, windows of 5 s (whole periods of both) from 57 s on: within 0.01 of it
// (the separation's scatter between windows is 0.004).
TEST(ActiveAbsorptionValidation, OffDesignReflectionIsLinearTheorys) {
  const std::string sets = " --set tank.length=12 --set time.end=72 --set absorber=null --set wavemaker.absorption=active"
                           " --set wavemaker.signal=bichromatic --set wavemaker.wave_height=0"
                           " --set 'wavemaker.frequencies=[0.8, 1.2]' --set 'wavemaker.amplitudes=[0.001, 0.001]'" +
                           kGauges;
  auto wall = run(kTank, sets, "bichromatic_wall");
  auto beach = run(kTank, sets + " --set beach.enabled=true", "bichromatic_beach");
  nwt::bem::TankOptions o;
  o.tank.depth = 1.0;
  o.wavemaker.frequency = 1.0;
  o.wavemaker.amplitude = 0.01;
  o.wavemaker.absorption = nwt::bem::Absorption::Active;
  const nwt::bem::ActiveAbsorber a(o, nwt::bem::Wavemaker(o.wavemaker, 1.0, 9.81));
  for (double f : {0.8, 1.2}) {
    const double R = a.reflection(2 * M_PI * f);
    for (double t0 : {57.0, 62.0, 67.0}) {
      // the two frequencies are orthogonal over 5 s; the other one is left in the residual
      const double r = paddleSideReflection(wall, beach, f, t0, t0 + 5.0);
      std::printf("%.1f Hz, %.0f-%.0f s: measured %.4f, linear theory %.4f\n", f, t0, t0 + 5, r, R);
      EXPECT_NEAR(r, R, 0.01) << f << " Hz, " << t0;
    }
  }
}

// data/fixed_box.yaml: the box held fixed 12 m from the flap, the zone of the defaults
// (4.68 m) against one twice as long (9.36 m), and the zone with active absorption (both):
// the first harmonic of the sway force over 50-60 s within 1 % of each other (issue 31).
TEST(ActiveAbsorptionValidation, FixedBodysForceDoesNotDependOnTheZone) {
  const std::string file = std::string(NWT_SOURCE_DIR) + "/data/fixed_box.yaml";
  auto force = [&](const std::string& sets, const std::string& tag) {
    auto c = run(file, sets, tag, "bodies.csv");
    return nwt::bem::analytic::fitFirstHarmonic(c["t"], c["box.fx"], 2 * M_PI, 50.0, 60.0 - 1e-9).amplitude;
  };
  const double zone = force("", "box_zone"), twice = force(" --set absorber.length=9.3619", "box_zone_twice");
  const double both = force(" --set wavemaker.absorption=both", "box_both");
  std::printf("first-harmonic sway force: zone %.4f N/m, twice as long %.4f N/m (%+.2f %%), both %.4f N/m (%+.2f %%)\n",
              zone, twice, 100 * (twice / zone - 1), both, 100 * (both / zone - 1));
  RecordProperty("force_zone", std::to_string(zone));
  RecordProperty("force_twice", std::to_string(twice));
  EXPECT_NEAR(twice / zone, 1.0, 0.01);
  EXPECT_NEAR(both / zone, 1.0, 0.01);
}
