// The air gap of `nwt run` (airgap.csv, beams.N.wet_deck, the wet-deck contacts in
// events.csv and summary.json): a still tank, where the clearance is the deck's height
// above the still water; a prescribed heave of the structure, which the clearance follows,
// its velocity the rate at which it closes; a forced contact, one event at its start, which
// on_contact: stop turns into exit 3; and a restart in the middle of a contact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "nwt_cli_util.h"

namespace fs = std::filesystem;
using nwt_test::readColumns;
using nwt_test::slurp;

namespace {

const fs::path kWork = fs::path(NWT_BINARY_DIR) / "test_airgap";
int nwt(const std::string& args) { return nwt_test::runNwt(kWork, args); }
std::string err() { return slurp(nwt_test::errPath(kWork)); }

// The seed's hulls 1.85 m apart in a 6 m tank, joined by a rigid 7-link beam from their
// inner deck edges (x = 2.3 to 3.7 m, y = 0.2 m); hull 1 heaves (prescribed), hull 2 hangs
// on the beam, so the whole structure heaves as one. Gauges every 0.05 m over the span.
constexpr double kDeckY = 0.2, kA = 0.02, kF = 1.0, kRamp = 0.5;  // [m], [m], [Hz], [s]
std::string scenario(double amplitude, double offset, double end, const std::string& onContact = "report") {
  std::string gauges;
  for (int i = 0; i <= 28; ++i) {
    const double x = i == 0 ? 2.3001 : i == 28 ? 3.6999 : 2.3 + 0.05 * i;
    gauges += (i ? ", " : "") + std::string("{name: g") + std::to_string(i) + ", x: " + std::to_string(x) + "}";
  }
  const std::string hull = "    vertices: [[0.0, -0.492], [0.3, -0.432], [0.225, -0.1], [0.225, 0.2], [-0.225, 0.2], "
                           "[-0.225, -0.1], [-0.3, -0.432]]\n    node_grading: 1.5\n    mass: 237.3\n"
                           "    inertia: 20.0\n";
  return "name: airgap_case\ntank: {length: 6.0, depth: 1.0}\nwavemaker: {type: none}\n"
         "mesh: {free_surface_spacing: 0.065, body_spacing: 0.02, body_transition: 0.5, wall_spacing: 0.1, "
         "bottom_spacing: 0.3}\n"
         "time: {dt: 0.01, end: " + std::to_string(end) + ", integrator: abm4}\n"
         "initial: {statics: false}\noutput: {snapshot_every: 0, output_every: 0, plots: false}\n"
         "gauges: [" + gauges + "]\nbodies:\n  - name: hull1\n" + hull +
         "    center_of_mass: [-0.006, -0.304]\n    position: [2.075, 0.0]\n"
         "    motion: {type: heave, amplitude: " + std::to_string(amplitude) + ", frequency: 1.0, ramp: 0.5}\n"
         "  - name: hull2\n" + hull + "    center_of_mass: [0.006, -0.304]\n    position: [3.925, 0.0]\n"
         "beams:\n  - {name: deck, from: hull1, to: hull2, from_point: [0.225, 0.2], to_point: [-0.225, 0.2], "
         "links: 7, rigid: true, wet_deck: {offset: " + std::to_string(offset) + ", on_contact: " + onContact + "}}\n";
}

fs::path writeScenario(const std::string& name, const std::string& text) {
  fs::create_directories(kWork);
  const fs::path f = kWork / (name + ".yaml");
  std::ofstream(f) << text;
  return f;
}

std::string sci(double v) {
  std::ostringstream o;
  o.precision(3);
  o << std::scientific << v;
  return o.str();
}

nlohmann::json summaryOf(const fs::path& run) { return nlohmann::json::parse(slurp(run / "summary.json")); }

// Rows of events.csv after its header.
std::vector<std::string> eventRows(const fs::path& run) {
  std::istringstream in(slurp(run / "events.csv"));
  std::vector<std::string> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) rows.push_back(line);
  return rows;
}

// deck height [m] (a level rigid deck: every link at the same y, from bodies.csv), minus
// the offset, minus the highest gauge over the span: an upper bound of the least clearance
// that the gauges' spacing makes tight.
std::vector<double> gaugeClearance(const fs::path& run, double offset) {
  auto g = readColumns(run / "gauges.csv");
  auto b = readColumns(run / "bodies.csv");
  std::vector<double> out;
  for (size_t i = 0; i < g["t"].size(); ++i) {
    double eta = -INFINITY;
    for (int k = 0; k <= 28; ++k) eta = std::max(eta, g["g" + std::to_string(k)][i]);
    out.push_back(b["deck.link4.y"][i] - offset - eta);
  }
  return out;
}

double prescribedHeave(double t) {  // A sin(2 pi f t) S(t / ramp), bodies/hull_builder.h
  const double s = std::min(t / kRamp, 1.0);
  return kA * std::sin(2 * M_PI * kF * t) * s * s * s * (10 - 15 * s + 6 * s * s);
}

}  // namespace

// Still water under a level deck: the clearance is the deck's height above it, 0.2 m less
// the offset, every step; no velocity, no contact. (The structure is "prescribed" with a
// zero amplitude: a hull with motion.type fixed carrying a rigid beam has no mobility left.)
TEST(AirGap, StillTankClearanceIsTheDecksHeight) {
  for (const double offset : {0.0, 0.05}) {
    const fs::path run = kWork / ("still_" + std::to_string(offset));
    ASSERT_EQ(nwt("run " + writeScenario("still", scenario(0.0, offset, 0.2)).string() + " --out " + run.string() +
                  " --force --quiet"),
              0)
        << err();
    auto a = readColumns(run / "airgap.csv");
    ASSERT_EQ(a["t"].size(), 21u);
    for (size_t i = 0; i < a["t"].size(); ++i) {
      EXPECT_NEAR(a["deck.clearance"][i], kDeckY - offset, 1e-15) << "t = " << a["t"][i];  // 10 digits in the file
      EXPECT_LE(std::abs(a["deck.velocity"][i]), 1e-12);
      EXPECT_GE(a["deck.x"][i], 2.3 - 1e-12);
      EXPECT_LE(a["deck.x"][i], 3.7 + 1e-12);
    }
    // summary.json keeps every digit: the surface moves by round-off only (about 1e-17 m).
    const auto j = summaryOf(run)["air_gap"];
    EXPECT_NEAR(j["min_clearance_m"].get<double>(), kDeckY - offset, 1e-15);
    EXPECT_EQ(j["contacts"], 0);
    EXPECT_EQ(j["beams"]["deck"]["offset_m"].get<double>(), offset);
    EXPECT_TRUE(eventRows(run).empty());
  }
}

// The structure heaves by 20 mm at 1 Hz: the least clearance is the deck's height less the
// highest surface under it (bounded by the gauges 0.05 m apart: at most 1e-4 m above it,
// measured 4.7e-5 m), the deck follows the prescribed heave to the time integrator's error
// (CoupledSimulation integrates the prescribed coordinates: measured 1.2e-6 m, tolerance
// 5e-6 m), and the velocity is the rate at which the gap closes, -d(clearance)/dt by central
// differences wherever the least stays in one place (within 0.02 m): O(dt^2), measured
// 2.8e-4 m/s at dt = 0.01 s and 7.2e-5 m/s at 0.005 s of 0.171 m/s; tolerance 3e-3 of it.
TEST(AirGap, FollowsAPrescribedHeave) {
  const double offset = 0.05;
  const fs::path run = kWork / "heave";
  ASSERT_EQ(nwt("run " + writeScenario("heave", scenario(kA, offset, 1.25)).string() + " --out " + run.string() +
                " --force --quiet"),
            0)
      << err();
  auto a = readColumns(run / "airgap.csv");
  auto b = readColumns(run / "bodies.csv");
  const std::vector<double> bound = gaugeClearance(run, offset);
  const auto& t = a["t"];
  const auto& c = a["deck.clearance"];
  const auto& v = a["deck.velocity"];
  const auto& x = a["deck.x"];
  ASSERT_EQ(t.size(), 126u);
  double worstBound = 0, worstHeave = 0, worstRate = 0, vmax = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_GE(bound[i] - c[i], -1e-9) << "t = " << t[i];
    worstBound = std::max(worstBound, bound[i] - c[i]);
    worstHeave = std::max(worstHeave, std::abs(b["deck.link4.y"][i] - kDeckY - prescribedHeave(t[i])));
    vmax = std::max(vmax, std::abs(v[i]));
    if (i > 0 && i + 1 < t.size() && std::abs(x[i + 1] - x[i - 1]) < 0.02)
      worstRate = std::max(worstRate, std::abs(-(c[i + 1] - c[i - 1]) / (t[i + 1] - t[i - 1]) - v[i]));
  }
  EXPECT_LE(worstBound, 1e-4);
  EXPECT_LE(worstHeave, 5e-6);
  EXPECT_GT(vmax, 0.1);
  EXPECT_LE(worstRate, 3e-3 * vmax);
  RecordProperty("bound_m", sci(worstBound));
  RecordProperty("heave_m", sci(worstHeave));
  RecordProperty("rate_m_s", sci(worstRate));
  RecordProperty("vmax_m_s", sci(vmax));
  EXPECT_EQ(summaryOf(run)["air_gap"]["contacts"], 0);
}

// The deck 12 mm above the still water heaves by 20 mm: one contact about the trough, one
// event whose time is where the clearance crosses 0, between the last step with a gap and
// the first without, and by the gauges too (within 1 ms, a tenth of a step: measured
// -9.3e-5 s against the zero of the gauges' bound, linear between the rows); with
// on_contact: stop the run ends there with exit 3, naming the contact.
TEST(AirGap, AForcedContactIsOneEventAtItsStart) {
  const double offset = 0.188;
  const fs::path run = kWork / "contact";
  ASSERT_EQ(nwt("run " + writeScenario("contact", scenario(kA, offset, 1.25)).string() + " --out " + run.string() +
                " --force --quiet"),
            0)
      << err();
  auto a = readColumns(run / "airgap.csv");
  const auto& t = a["t"];
  const auto& c = a["deck.clearance"];
  size_t n = 0;
  while (n < c.size() && c[n] > 0.0) ++n;
  ASSERT_GT(n, 0u);
  ASSERT_LT(n, c.size());
  size_t wet = 0, episodes = 0;
  for (size_t i = 0; i < c.size(); ++i) {
    wet += c[i] <= 0.0;
    episodes += c[i] <= 0.0 && (i == 0 || c[i - 1] > 0.0);
  }
  ASSERT_EQ(episodes, 1u);
  EXPECT_GT(wet, 5u);  // a contact of several steps, one event
  const std::vector<std::string> rows = eventRows(run);
  ASSERT_EQ(rows.size(), 1u) << slurp(run / "events.csv");
  const double te = std::stod(rows[0].substr(0, rows[0].find(',')));
  EXPECT_NE(rows[0].find(",wet_deck_contact,"), std::string::npos);
  EXPECT_NE(rows[0].find(",deck,"), std::string::npos);
  EXPECT_GT(te, t[n - 1]);
  EXPECT_LE(te, t[n]);
  // By the gauges: the zero of (deck - offset - highest gauge), linear between the rows.
  const std::vector<double> g = gaugeClearance(run, offset);
  size_t m = 0;
  while (g[m] > 0.0) ++m;
  const double tg = t[m - 1] + (t[m] - t[m - 1]) * g[m - 1] / (g[m - 1] - g[m]);
  EXPECT_NEAR(te, tg, 1e-3);
  RecordProperty("t_event_s", sci(te));
  RecordProperty("t_event_minus_gauges_s", sci(te - tg));
  const auto j = summaryOf(run);
  EXPECT_EQ(j["air_gap"]["contacts"], 1);
  EXPECT_LT(j["air_gap"]["min_clearance_m"].get<double>(), 0.0);
  EXPECT_EQ(j["events"]["counts"]["wet_deck_contact"], 1);
  const auto& e = j["events"]["list"][0];
  EXPECT_NEAR(e["t_s"].get<double>(), te, 1e-9);  // events.csv: 10 digits
  EXPECT_GT(e["velocity_m_s"].get<double>(), 0.0);  // closing
  EXPECT_GT(e["span_m"].get<double>(), 0.0);
  EXPECT_LE(e["span_m"].get<double>(), 1.4 + 1e-9);
  EXPECT_GE(e["x_m"].get<double>(), 2.3 - 1e-9);
  EXPECT_LE(e["x_m"].get<double>(), 3.7 + 1e-9);

  // on_contact: stop: exit 3 at the first step in contact, the contact named.
  const fs::path stop = kWork / "contact_stop";
  EXPECT_EQ(nwt("run " + writeScenario("contact_stop", scenario(kA, offset, 1.25, "stop")).string() + " --out " +
                stop.string() + " --force --quiet"),
            3);
  EXPECT_NE(err().find("wet-deck contact"), std::string::npos) << err();
  EXPECT_NE(err().find("beams.0.wet_deck.on_contact: stop"), std::string::npos) << err();
  const auto js = summaryOf(stop);
  EXPECT_EQ(js["status"], "failed");
  EXPECT_EQ(js["exit_code"], 3);
  EXPECT_DOUBLE_EQ(js["failed_at"]["t_s"].get<double>(), e["t_s"].get<double>());
  EXPECT_NEAR(js["simulated_time_s"].get<double>(), t[n], 1e-9);
  ASSERT_EQ(eventRows(stop).size(), 1u);
  EXPECT_EQ(eventRows(stop)[0].substr(0, rows[0].find(',')), rows[0].substr(0, rows[0].find(',')));
}

// A run stopped in the middle of a contact and restarted gives the uninterrupted run's
// airgap.csv and events.csv byte for byte: one event, not two.
TEST(AirGap, ARestartInTheMiddleOfAContactContinuesIt) {
  const fs::path whole = kWork / "restart_whole", part = kWork / "restart_part";
  const std::string file = writeScenario("restart", scenario(kA, 0.188, 1.25)).string();
  ASSERT_EQ(nwt("run " + file + " --out " + whole.string() + " --force --quiet"), 0) << err();
  ASSERT_EQ(nwt("run " + file + " --out " + part.string() + " --force --quiet --set time.end=0.7"), 0) << err();
  auto a = readColumns(part / "airgap.csv");
  ASSERT_LE(a["deck.clearance"].back(), 0.0);  // in contact at the checkpoint
  ASSERT_EQ(nwt("run --restart " + (part / "checkpoint" / "LATEST").string() + " --set time.end=1.25 --quiet"), 0)
      << err();
  EXPECT_EQ(slurp(part / "airgap.csv"), slurp(whole / "airgap.csv"));
  EXPECT_EQ(slurp(part / "events.csv"), slurp(whole / "events.csv"));
  EXPECT_EQ(eventRows(part).size(), 1u);
  EXPECT_EQ(summaryOf(part)["air_gap"], summaryOf(whole)["air_gap"]);
}
