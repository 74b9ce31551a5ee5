// The wavemaker signals through `nwt` (issue 15): a paddle signal written by an
// irregular run (paddle.csv) replayed through `wavemaker.signal: file` gives the same
// gauge record (check 5), and bad signal keys exit 2 naming file:line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "nwt_cli_util.h"

namespace fs = std::filesystem;
using nwt_test::slurp;

namespace {
const fs::path kWork = fs::path(NWT_BINARY_DIR) / "test_waves";
int nwt(const std::string& args) { return nwt_test::runNwt(kWork, args); }
std::string err() { return slurp(nwt_test::errPath(kWork)); }
// The flap tank as these tests were written for: RK4 at 0.025 s (the file ships ABM4, dt auto).
const std::string kFlap = std::string(NWT_SOURCE_DIR) + "/data/flap_tank.yaml --set time.integrator=rk4 --set time.dt=0.025";
// The flap tank shortened to 6 m (61 free-surface nodes), an irregular sea of Hs = 20 mm.
const std::string kSmall =
    " --set tank.length=6 --set mesh.free_surface_spacing=0.1 --set gauges.1.x=4.5 --set output.plots=false"
    " --set output.snapshot_every=0 --set wavemaker.wave_height=0 --set time.end=6 --quiet";
const std::string kIrregular = kSmall +
    " --set wavemaker.signal=irregular --set wavemaker.hs=0.02 --set wavemaker.tp=1.2 --set wavemaker.seed=5"
    " --set wavemaker.ramp=2";

/// The gauge columns of gauges.csv, row by row (t dropped).
std::vector<std::vector<double>> gaugeRows(const fs::path& p) {
  std::istringstream in(slurp(p));
  std::string line, cell;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::istringstream ls(line);
    std::getline(ls, cell, ',');
    while (std::getline(ls, cell, ',')) r.push_back(std::stod(cell));
    rows.push_back(r);
  }
  return rows;
}
}  // namespace

// Check 5: 6 s of the irregular sea (240 steps), then the same tank driven by the run's
// paddle.csv (t, stroke, angle; 17 digits, every step) with no ramp of its own: every
// gauge value within 1e-6 of the record's range. The spline of the sampled stroke
// differs from the sum of sines by ~ dt^4 X''''/384 at RK4's half steps.
TEST(Waves, PaddleSignalReplaysThroughSignalFile) {
  const fs::path a = kWork / "irregular", b = kWork / "replayed";
  fs::remove_all(a), fs::remove_all(b);
  ASSERT_EQ(nwt("run " + kFlap + kIrregular + " --out " + a.string()), 0) << err();
  ASSERT_TRUE(fs::exists(a / "paddle.csv"));
  ASSERT_EQ(nwt("run " + kFlap + kSmall + " --set wavemaker.signal=file --set wavemaker.file=" +
                (a / "paddle.csv").string() + " --set wavemaker.ramp=0 --out " + b.string()),
            0)
      << err();
  const auto ra = gaugeRows(a / "gauges.csv"), rb = gaugeRows(b / "gauges.csv");
  ASSERT_EQ(ra.size(), rb.size());
  ASSERT_EQ(ra.size(), 241u);
  double lo = 0, hi = 0, diff = 0;
  for (size_t i = 0; i < ra.size(); ++i)
    for (size_t g = 0; g < ra[i].size(); ++g) {
      lo = std::min(lo, ra[i][g]), hi = std::max(hi, ra[i][g]);
      diff = std::max(diff, std::abs(ra[i][g] - rb[i][g]));
    }
  EXPECT_GT(hi - lo, 0.008);  // the sea arrived
  std::printf("replay: max |difference| %.3g m over a range of %.4g m\n", diff, hi - lo);
  EXPECT_LT(diff, 1e-6 * (hi - lo)) << "max |difference| " << diff << " m, range " << hi - lo << " m";
}

TEST(Waves, BadSignalKeysExitTwoWithTheLine) {
  EXPECT_EQ(nwt("check " + kFlap + " --set wavemaker.signal=irregular --set wavemaker.wave_height=0"), 2);
  EXPECT_NE(err().find("flap_tank.yaml:9:3: missing required key `wavemaker.tp`"), std::string::npos) << err();
  const fs::path csv = kWork / "abrupt.csv";
  fs::create_directories(kWork);
  std::ofstream(csv) << "t,angle\n0,0\n0.1,0.01\n0.2,0.02\n0.3,0.03\n";
  EXPECT_EQ(nwt("run " + kFlap + " --set wavemaker.wave_height=0 --set wavemaker.signal=file --set wavemaker.file=" +
                csv.string() + " --out " + (kWork / "abrupt").string()),
            2);
  EXPECT_NE(err().find(csv.string() + ":2: the paddle starts abruptly"), std::string::npos) << err();
  // An incident gauge needs a wave to record (gauges.N.incident).
  EXPECT_EQ(nwt("check " + kFlap + " --set wavemaker.type=none --set 'gauges=[{name: g1, x: 2.0, incident: true}]'"), 2);
  EXPECT_NE(err().find("gauges.0.incident = true: an incident gauge records the paddle's linear wave"), std::string::npos)
      << err();
}

// summary.json of a focused run reports where, when and how high the group focused: the
// largest sample of gauges.csv, refined by a parabola (so at least that high, within a
// step of its time), at a gauge's x (or between its neighbours).
TEST(Waves, FocusedRunReportsTheMeasuredFocus) {
  const fs::path out = kWork / "focused";
  fs::remove_all(out);
  ASSERT_EQ(nwt("run " + kFlap + kSmall +
                " --set time.end=4 --set wavemaker.signal=focused --set wavemaker.tp=1.2 --set wavemaker.f_max=1.25"
                " --set wavemaker.focus_x=3 --set wavemaker.focus_t=3.5 --set wavemaker.crest=0.01"
                " --set wavemaker.ramp=1 --out " + out.string()),
            0)
      << err();
  const auto rows = gaugeRows(out / "gauges.csv");
  double top = -1;
  size_t at = 0, gauge = 0;
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t g = 0; g < rows[i].size(); ++g)
      if (rows[i][g] > top) top = rows[i][g], at = i, gauge = g;
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  ASSERT_TRUE(j.contains("focus")) << j.dump();
  const auto& f = j["focus"];
  EXPECT_EQ(f["gauge"], gauge == 0 ? "g3" : "g6");
  EXPECT_GE(f["crest_m"].get<double>(), top - 1e-9);
  EXPECT_LT(f["crest_m"].get<double>(), top * 1.05);
  EXPECT_NEAR(f["t_s"].get<double>(), at * 0.025, 0.025);
  EXPECT_EQ(f["x_m"].get<double>(), gauge == 0 ? 3.0 : 4.5);  // two gauges: no neighbours on both sides
  EXPECT_EQ(f["asked_x_m"].get<double>(), 3.0);
  EXPECT_EQ(f["linear_crest_m"].get<double>(), 0.01);
}
