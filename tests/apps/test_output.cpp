// Tests of the output layer (apps/output) and the plot script (apps/plots).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "nwt/bem/error.h"
#include "nwt/output/atomic_file.h"
#include "nwt/output/checkpoint_file.h"
#include "nwt/output/csv_writer.h"
#include "nwt/output/json_writer.h"
#include "nwt/output/run_recorder.h"
#include "nwt/bem/simulation.h"
#include "nwt/output/vtk_writer.h"

namespace fs = std::filesystem;
using namespace nwt::app;

namespace {

/// A fresh, empty folder for the current test under the build tree.
fs::path testDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path dir = fs::path(NWT_BINARY_DIR) / "test_output_tmp" /
                 (std::string(info->test_suite_name()) + "." + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream s(text);
  for (std::string l; std::getline(s, l);) out.push_back(l);
  return out;
}

/// True when every element opened is closed in order (a minimal well-formedness check).
bool xmlBalanced(const std::string& xml) {
  static const std::regex tag(R"(<(/?)([A-Za-z_][\w.-]*)[^>]*?(/?)>)");
  std::vector<std::string> stack;
  if (xml.rfind("<?xml", 0) != 0) return false;
  for (std::sregex_iterator it(xml.begin(), xml.end(), tag), end; it != end; ++it) {
    const auto& m = *it;
    if (m[3].length()) continue;  // self-closing
    if (!m[1].length()) {
      stack.push_back(m[2]);
    } else {
      if (stack.empty() || stack.back() != m[2]) return false;
      stack.pop_back();
    }
  }
  return stack.empty();
}

/// The integer value of attribute `name` in the first element that has it.
long attr(const std::string& xml, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(xml, m, std::regex(name + "=\"(-?\\d+)\""))) return -1;
  return std::stol(m[1]);
}

/// The whitespace-separated values of the DataArray named `name`.
std::vector<double> arrayValues(const std::string& xml, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(xml, m, std::regex("Name=\"" + name + "\"[^>]*>([^<]*)</DataArray>")))
    return {};
  std::vector<double> v;
  std::istringstream s(m[1].str());
  for (double x; s >> x;) v.push_back(x);
  return v;
}

bool hasTmpFile(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) return true;
  return false;
}

}  // namespace

// ---------------------------------------------------------------- CsvWriter

TEST(CsvWriter, RowsAreOnDiskWhileWriterIsOpen) {
  const auto path = testDir() / "gauges.csv";
  CsvWriter w(path.string(), {"t", "g1", "g2"});
  EXPECT_EQ(slurp(path), "t,g1,g2\n");
  w.writeRow({0.0, 0.001, -0.25});
  w.writeRow({0.05, 1.0 / 3.0, 1e-12});
  EXPECT_EQ(lines(slurp(path)), (std::vector<std::string>{
                                    "t,g1,g2", "0,0.001,-0.25", "0.05,0.3333333333,1e-12"}));
  w.close();
  w.close();  // idempotent
}

TEST(CsvWriter, ExactModeRoundTrips) {
  const auto path = testDir() / "exact.csv";
  const double v = 0.1 + 0.2;
  {
    CsvWriter w(path.string(), {"t", "v"}, false, true);
    w.writeRow({1.0, v});
  }
  const auto l = lines(slurp(path));
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(std::stod(l[1].substr(l[1].find(',') + 1)), v);
}

TEST(CsvWriter, AppendWithMatchingHeaderKeepsRows) {
  const auto path = testDir() / "bodies.csv";
  {
    CsvWriter w(path.string(), {"t", "a.x"});
    w.writeRow({0, 1});
  }
  {
    CsvWriter w(path.string(), {"t", "a.x"}, true);
    w.writeRow({1, 2});
  }
  EXPECT_EQ(lines(slurp(path)), (std::vector<std::string>{"t,a.x", "0,1", "1,2"}));
}

TEST(CsvWriter, AppendToMissingFileWritesHeader) {
  const auto path = testDir() / "new.csv";
  CsvWriter w(path.string(), {"t", "g"}, true);
  w.writeRow({0.5, 2});
  EXPECT_EQ(slurp(path), "t,g\n0.5,2\n");
}

TEST(CsvWriter, AppendAfterTornRowStartsOnNewLine) {
  const auto path = testDir() / "torn.csv";
  std::ofstream(path) << "t,g\n0,1\n0.1,";
  CsvWriter w(path.string(), {"t", "g"}, true);
  w.writeRow({0.2, 3});
  EXPECT_EQ(lines(slurp(path)), (std::vector<std::string>{"t,g", "0,1", "0.1,", "0.2,3"}));
}

TEST(CsvWriter, AppendWithMismatchingHeaderThrows) {
  const auto path = testDir() / "gauges.csv";
  { CsvWriter w(path.string(), {"t", "g1"}); }
  EXPECT_THROW(CsvWriter(path.string(), {"t", "g2"}, true), std::invalid_argument);
  EXPECT_THROW(CsvWriter(path.string(), {"t", "g1", "g2"}, true), std::invalid_argument);
  EXPECT_EQ(slurp(path), "t,g1\n");  // untouched
}

TEST(CsvWriter, ValueCountMismatchThrows) {
  const auto path = testDir() / "g.csv";
  CsvWriter w(path.string(), {"t", "g1"});
  EXPECT_THROW(w.writeRow({1.0}), std::invalid_argument);
  EXPECT_THROW(w.writeRow({1.0, 2.0, 3.0}), std::invalid_argument);
  EXPECT_EQ(slurp(path), "t,g1\n");
}

TEST(CsvWriter, BadColumnsThrow) {
  const auto path = (testDir() / "g.csv").string();
  EXPECT_THROW(CsvWriter(path, {}), std::invalid_argument);
  EXPECT_THROW(CsvWriter(path, {"t", "a,b"}), std::invalid_argument);
  EXPECT_THROW(CsvWriter(path, {"t", ""}), std::invalid_argument);
}

TEST(CsvWriter, UnwritablePathThrowsWithPath) {
  const auto path = (testDir() / "no_such_dir" / "g.csv").string();
  try {
    CsvWriter w(path, {"t"});
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(CsvWriterDeathTest, WriteAfterCloseAborts) {
  const auto path = testDir() / "g.csv";
  CsvWriter w(path.string(), {"t"});
  w.close();
  EXPECT_DEATH(w.writeRow({1.0}), "closed writer");
}

// ---------------------------------------------------------------- atomic files

TEST(AtomicFile, WritesReplacesAndLeavesNoTmp) {
  const auto dir = testDir();
  const auto path = dir / "summary.txt";
  writeFileAtomic(path.string(), "first");
  writeFileAtomic(path.string(), "second\n");
  EXPECT_EQ(slurp(path), "second\n");
  EXPECT_FALSE(hasTmpFile(dir));
}

TEST(AtomicFile, FailureThrowsAndLeavesNoTmp) {
  const auto dir = testDir();
  EXPECT_THROW(writeFileAtomic((dir / "missing" / "x").string(), "x"), std::runtime_error);
  // Renaming onto a non-empty directory fails after the tmp file was written.
  fs::create_directories(dir / "occupied" / "child");
  EXPECT_THROW(writeFileAtomic((dir / "occupied").string(), "x"), std::runtime_error);
  EXPECT_FALSE(hasTmpFile(dir));
}

TEST(JsonWriter, PrettyAndParsesBack) {
  const auto dir = testDir();
  const auto path = dir / "summary.json";
  const nlohmann::json j = {{"name", "flap"}, {"dt", 0.01}, {"gauges", {1, 2}}};
  writeJsonAtomic(path.string(), j);
  const std::string text = slurp(path);
  EXPECT_NE(text.find("\n  \"dt\": 0.01"), std::string::npos) << text;
  EXPECT_EQ(nlohmann::json::parse(text), j);
  EXPECT_FALSE(hasTmpFile(dir));
}

// ---------------------------------------------------------------- VTK

namespace {
Snapshot sampleSnapshot() {
  Snapshot s;
  s.time = 1.25;
  s.points = {{0, 0}, {1, 0}, {2, 0.01}, {2, -1}, {0, -1}};
  s.lines = {{0, 1, 2}, {2, 3, 4, 0}};
  s.point_data = {{"phi", {0, 0.1, 0.2, 0.3, 0.4}}, {"pressure", {1, 2, 3, 4, 5}}};
  s.point_ints = {{"piece", {0, 0, 0, 1, 1}}};
  return s;
}
}  // namespace

TEST(VtkWriter, VtpIsWellFormedWithConsistentCounts) {
  const auto dir = testDir();
  const auto path = dir / "snap_0000.vtp";
  writeVtp(path.string(), sampleSnapshot());
  const std::string xml = slurp(path);
  EXPECT_TRUE(xmlBalanced(xml)) << xml;
  EXPECT_NE(xml.find("<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">"),
            std::string::npos);
  EXPECT_EQ(attr(xml, "NumberOfPoints"), 5);
  EXPECT_EQ(attr(xml, "NumberOfLines"), 2);
  EXPECT_EQ(attr(xml, "NumberOfPolys"), 0);
  EXPECT_EQ(arrayValues(xml, "Points").size(), 15u);
  EXPECT_EQ(arrayValues(xml, "Points")[7], 0.01);
  EXPECT_EQ(arrayValues(xml, "connectivity"), (std::vector<double>{0, 1, 2, 2, 3, 4, 0}));
  EXPECT_EQ(arrayValues(xml, "offsets"), (std::vector<double>{3, 7}));
  EXPECT_EQ(arrayValues(xml, "phi"), (std::vector<double>{0, 0.1, 0.2, 0.3, 0.4}));
  EXPECT_EQ(arrayValues(xml, "piece"), (std::vector<double>{0, 0, 0, 1, 1}));
  EXPECT_EQ(arrayValues(xml, "TimeValue"), (std::vector<double>{1.25}));
  EXPECT_FALSE(hasTmpFile(dir));
}

TEST(VtkWriter, InconsistentSnapshotThrows) {
  const auto path = (testDir() / "bad.vtp").string();
  auto s = sampleSnapshot();
  s.lines.push_back({4, 5});
  EXPECT_THROW(writeVtp(path, s), std::invalid_argument);
  s = sampleSnapshot();
  s.lines.push_back({});
  EXPECT_THROW(writeVtp(path, s), std::invalid_argument);
  s = sampleSnapshot();
  s.point_data[1].second.pop_back();
  EXPECT_THROW(writeVtp(path, s), std::invalid_argument);
  s = sampleSnapshot();
  s.point_ints.push_back({"", {0, 0, 0, 0, 0}});
  EXPECT_THROW(writeVtp(path, s), std::invalid_argument);
  EXPECT_FALSE(fs::exists(path));
}

TEST(VtkWriter, PvdIsValidAfterEveryAdd) {
  const auto dir = testDir();
  const auto path = dir / "run.pvd";
  PvdIndex pvd(path.string());
  EXPECT_TRUE(xmlBalanced(slurp(path)));
  std::vector<std::string> files;
  for (int i = 0; i < 4; ++i) {
    files.push_back("vtk/snap_" + std::to_string(i) + (i == 3 ? "&<x>.vtp" : ".vtp"));
    pvd.add(0.1 * i, files.back());
    const std::string xml = slurp(path);
    ASSERT_TRUE(xmlBalanced(xml)) << xml;
    EXPECT_NE(xml.find("type=\"Collection\""), std::string::npos);
    static const std::regex file_attr("file=\"([^\"]*)\"");
    std::vector<std::string> listed;
    for (std::sregex_iterator it(xml.begin(), xml.end(), file_attr), end; it != end; ++it)
      listed.push_back((*it)[1]);
    ASSERT_EQ(listed.size(), files.size());
    for (std::size_t k = 0; k + 1 < files.size(); ++k) EXPECT_EQ(listed[k], files[k]);
  }
  EXPECT_NE(slurp(path).find("file=\"vtk/snap_3&amp;&lt;x&gt;.vtp\""), std::string::npos);
  EXPECT_NE(slurp(path).find("timestep=\"0.2\""), std::string::npos);
  EXPECT_EQ(pvd.size(), 4u);
  EXPECT_FALSE(hasTmpFile(dir));
}

// ---------------------------------------------------------------- plot script

namespace {
/// The first interpreter (python3 on PATH, then the system one) that has matplotlib.
std::string pythonWithMatplotlib() {
  for (const char* py : {"python3", "/usr/bin/python3"}) {
    const std::string cmd = std::string(py) + " -c \"import matplotlib\" > /dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return py;
  }
  return "";
}
}  // namespace

TEST(PlotScript, WritesGaugeAndBodyPngs) {
  const std::string py = pythonWithMatplotlib();
  if (py.empty()) GTEST_SKIP() << "python3 with matplotlib not available";
  const auto dir = testDir();
  {
    CsvWriter g((dir / "gauges.csv").string(), {"t", "wg1", "wg2"});
    CsvWriter b((dir / "bodies.csv").string(),
                {"t", "hull.x", "hull.y", "hull.roll", "hull.fx", "hull.fy", "hull.mz"});
    for (int i = 0; i < 50; ++i) {
      const double t = 0.02 * i;
      g.writeRow({t, 0.01 * std::sin(6 * t), 0.01 * std::cos(6 * t)});
      b.writeRow({t, 1 + 0.001 * t, -0.1, 0.01 * t, 0, 0, 0});
    }
  }
  std::ofstream(dir / "joints.csv") << "t,j.angle,j.moment,j.rx,j.ry,j.rmz\n";  // header only
  const std::string cmd = py + " \"" + NWT_SOURCE_DIR + "/apps/plots/nwt_plot.py\" \"" +
                          dir.string() + "\" > \"" + (dir / "log.txt").string() + "\" 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(dir / "log.txt");
  for (const char* png : {"gauges.png", "bodies.png"}) {
    const std::string head = slurp(dir / "plots" / png).substr(0, 8);
    EXPECT_EQ(head, std::string("\x89PNG\r\n\x1a\n", 8)) << png;
  }
  EXPECT_FALSE(fs::exists(dir / "plots" / "joints.png"));

  // The same figures drawn by forked processes (--jobs), listed in the same order; a
  // bad --jobs is a usage error (exit status 2).
  const std::string log1 = slurp(dir / "log.txt");
  fs::remove_all(dir / "plots");
  auto plotCommand = [&](const fs::path& run) {
    return py + " \"" + NWT_SOURCE_DIR + "/apps/plots/nwt_plot.py\" \"" + run.string() + "\" ";
  };
  const std::string script = plotCommand(dir);
  ASSERT_EQ(std::system((script + "--jobs 3 > \"" + (dir / "log3.txt").string() + "\" 2>&1").c_str()), 0)
      << slurp(dir / "log3.txt");
  EXPECT_EQ(slurp(dir / "log3.txt"), log1);
  for (const char* png : {"gauges.png", "bodies.png"})
    EXPECT_EQ(slurp(dir / "plots" / png).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << png;
  const int bad = std::system((script + "--jobs 0 > /dev/null 2>&1").c_str());
  EXPECT_TRUE(WIFEXITED(bad) && WEXITSTATUS(bad) == 2) << bad;
  // A figure that fails in a child process fails the script (exit status 1).
  const auto broken = dir / "broken_run";
  fs::create_directories(broken);
  fs::copy_file(dir / "gauges.csv", broken / "gauges.csv");
  std::ofstream(broken / "bodies.csv") << "t,foo\n0,1\n";  // no <body>.x/.y/.roll columns
  const std::string cmd3 = plotCommand(broken) + "--jobs 2 > \"" + (dir / "log4.txt").string() + "\" 2>&1";
  const int rc3 = std::system(cmd3.c_str());
  EXPECT_TRUE(WIFEXITED(rc3) && WEXITSTATUS(rc3) == 1) << rc3 << slurp(dir / "log4.txt");
  EXPECT_NE(slurp(dir / "log4.txt").find("bodies.csv: no <body>.x/.y/.roll columns"), std::string::npos)
      << slurp(dir / "log4.txt");
  EXPECT_TRUE(fs::exists(broken / "plots" / "gauges.png"));

  // No input file at all: exit status 1.
  const auto empty = dir / "empty_run";
  fs::create_directories(empty);
  const std::string cmd2 = py + " \"" + NWT_SOURCE_DIR + "/apps/plots/nwt_plot.py\" \"" +
                           empty.string() + "\" > /dev/null 2>&1";
  const int rc = std::system(cmd2.c_str());
  EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 1) << rc;
}

// Checkpoint files hold doubles exactly (their 8 bytes: -0, denormals, NaN, inf), and a
// damaged file is an InputError naming it, never a wrong state.
TEST(CheckpointFile, RoundTripsExactlyAndRejectsDamage) {
  const fs::path dir = testDir();
  const std::string path = (dir / "c.bin").string();
  const std::vector<double> d{0.1, -0.0, 5e-324, std::nan(""), -INFINITY, 1.0 / 3.0};
  CheckpointFile c;
  c.putDoubles("d", d);
  c.putInts("i", {-1, 1LL << 62});
  c.putString("s", std::string("a\0b\nc", 5));
  c.putDouble("x", 2.5);
  c.write(path);
  const CheckpointFile r = CheckpointFile::read(path);
  ASSERT_EQ(r.getDoubles("d").size(), d.size());
  for (size_t k = 0; k < d.size(); ++k)
    EXPECT_EQ(std::memcmp(&r.getDoubles("d")[k], &d[k], sizeof(double)), 0) << k;
  EXPECT_EQ(r.getInts("i"), std::vector<long long>({-1, 1LL << 62}));
  EXPECT_EQ(r.getString("s"), std::string("a\0b\nc", 5));
  EXPECT_EQ(r.getDouble("x"), 2.5);
  EXPECT_THROW(r.getDouble("d"), nwt::InputError);   // not one value
  EXPECT_THROW(r.getString("x"), nwt::InputError);   // another type
  EXPECT_THROW(r.getInt("missing"), nwt::InputError);
  const std::string bytes = slurp(path);
  for (size_t cut : {size_t(0), size_t(5), bytes.size() / 2, bytes.size() - 1}) {
    std::ofstream(dir / "cut.bin", std::ios::binary) << bytes.substr(0, cut);
    try {
      CheckpointFile::read((dir / "cut.bin").string());
      ADD_FAILURE() << "a file cut at " << cut << " bytes was read";
    } catch (const nwt::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("cut.bin"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(CheckpointFile::read((dir / "none.bin").string()), nwt::InputError);
}

// ---------------------------------------------------------------- events

namespace {
// A still tank (no wavemaker) whose "driver" reports a scripted event list at given steps.
class ScriptedEvents : public RecordedSystem {
 public:
  explicit ScriptedEvents(const nwt::bem::Tank& tank) : sim_(tank) {}
  double time() const override { return sim_.getTime(); }
  const nwt::bem::TankEvaluation& evaluation() override { return sim_.current(true); }
  nwt::bem::FreeSurfaceState surface() const override { return sim_.getSurface(); }
  nwt::bem::EventList takeEvents() override { return std::exchange(next_, {}); }
  std::vector<double> bodyRow() override { return std::vector<double>(12, 0.0); }  // the two names' columns
  void step(nwt::bem::EventList events) {
    sim_.step();
    next_ = std::move(events);
  }

 private:
  nwt::bem::TankSimulation sim_;
  nwt::bem::EventList next_;
};

nwt::bem::TankOptions stillTank() {
  nwt::bem::TankOptions o;
  o.tank.length = 2.0;
  o.tank.depth = 0.5;
  o.wavemaker.type = nwt::bem::WavemakerType::None;
  o.mesh.free_surface_spacing = 0.1;
  o.mesh.wall_spacing = 0.1;
  o.mesh.bottom_spacing = 0.2;
  o.time.dt = 0.05;
  return o;
}
}  // namespace

// Every event reported by the system, and every one added by an output, is one row of
// events.csv in the order reported, with empty cells where a field does not apply; the
// summary counts them by kind and sums the volume and energy removed; a checkpoint
// and a resume keep both the file and the list.
TEST(RunRecorder, EventsGoToEventsCsvAndTheSummaryAndSurviveARestart) {
  using nwt::bem::Event;
  using nwt::bem::EventKind;
  const fs::path dir = testDir();
  const nwt::bem::Tank tank(stillTank());
  RecorderOptions ro;
  ro.bodies = {"hull1", "hull2"};
  ro.beams = {"deck"};
  ScriptedEvents sys(tank);
  CheckpointFile ckpt;
  {
    RunRecorder rec(tank, dir, ro);
    rec.record(0, sys);
    Event cut{EventKind::JetCut, 0.05, 5.9, 0, +1};
    cut.volume = 2e-4;
    cut.runup = 0.12;
    sys.step({cut});
    rec.record(1, sys);
    Event br{EventKind::Breaking, 0.1, 3.25};
    br.energy = 1.5;
    sys.step({br});
    Event touch{EventKind::WetDeckContact, 0.1, 6.5};
    touch.beam = 0;
    touch.velocity = -0.8;
    touch.span = 0.1;
    rec.addEvent(touch);
    rec.record(2, sys);
    rec.save(ckpt);
    Event late{EventKind::Overtopping, 0.15, 6.0, 1, -1};  // after the checkpoint: dropped by the resume
    late.volume = 1.0;
    sys.step({late});
    rec.record(3, sys);
    rec.close();
  }
  EXPECT_EQ(lines(slurp(dir / "events.csv")).size(), 5u);
  RunRecorder rec(tank, dir, ro, &ckpt);
  ASSERT_EQ(rec.events().size(), 3u);
  const std::vector<std::string> l = lines(slurp(dir / "events.csv"));
  ASSERT_EQ(l.size(), 4u);
  EXPECT_EQ(l[0], "t,kind,x,body,side,beam,energy,volume,runup,velocity,span");
  EXPECT_EQ(l[1], "0.05,jet_cut,5.9,hull1,right,,,0.0002,0.12,,");
  EXPECT_EQ(l[2], "0.1,breaking,3.25,,,,1.5,,,,");
  EXPECT_EQ(l[3], "0.1,wet_deck_contact,6.5,,,deck,,,,-0.8,0.1");
  const nlohmann::json j = rec.eventsJson();
  EXPECT_EQ(j["total"], 3);
  EXPECT_EQ(j["counts"]["jet_cut"], 1);
  EXPECT_EQ(j["counts"]["breaking"], 1);
  EXPECT_EQ(j["counts"]["wet_deck_contact"], 1);
  EXPECT_EQ(j["counts"]["overtopping"], 0);
  EXPECT_DOUBLE_EQ(j["volume_removed_m2"].get<double>(), 2e-4);
  EXPECT_DOUBLE_EQ(j["energy_removed_J_per_m"].get<double>(), 1.5);
  EXPECT_EQ(j["list"][0]["body"], "hull1");
  EXPECT_EQ(j["list"][0]["side"], "right");
  EXPECT_EQ(j["list"][2]["beam"], "deck");
}

// An event added after the last record() (a run's end: a breaking still under way,
// bem::Driver::getUnfinishedEvents) is written by finish(), and summary.json counts it.
TEST(RunRecorder, EventsAddedAtTheEndAreWrittenByFinish) {
  using nwt::bem::Event;
  using nwt::bem::EventKind;
  const fs::path dir = testDir();
  const nwt::bem::Tank tank(stillTank());
  ScriptedEvents sys(tank);
  RunRecorder rec(tank, dir, RecorderOptions{});
  rec.record(0, sys);
  Event br{EventKind::Breaking, 0.0, 3.25};
  br.energy = 0.5;
  rec.addEvent(br);
  const nlohmann::json j = rec.finish("completed", 0, 0, 1, 0.0);
  const std::vector<std::string> l = lines(slurp(dir / "events.csv"));
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[1], "0,breaking,3.25,,,,0.5,,,,");
  EXPECT_EQ(j["events"]["total"], 1);
  EXPECT_DOUBLE_EQ(j["events"]["energy_removed_J_per_m"].get<double>(), 0.5);
}
