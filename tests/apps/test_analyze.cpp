// `nwt analyze RUN` end to end on a short real run (data/floating_box.yaml, 1 s): the three
// tables and the two plots, and exit code 2 for a folder that is not a run and for a bad value.
// The estimates themselves are tested on known signals in tests/plots/test_nwt_analyze.py.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "nwt_cli_util.h"

namespace fs = std::filesystem;

namespace {
const fs::path kWork = fs::path(NWT_BINARY_DIR) / "test_analyze";

int nwt(const std::string& args) { return nwt_test::runNwt(kWork, args); }
using nwt_test::slurp;

/// The first line of `path` (the column names).
std::string columns(const fs::path& path) {
  const std::string s = slurp(path);
  return s.substr(0, s.find('\n'));
}
}  // namespace

TEST(Analyze, ShortRunGivesTablesAndPlots) {
  const fs::path out = kWork / "box";
  fs::remove_all(out);
  ASSERT_EQ(nwt("run " + std::string(NWT_SOURCE_DIR) + "/data/floating_box.yaml --out " + out.string() +
                " --set time.end=1 --set output.plots=false --set output.snapshot_every=0 --quiet"),
            0)
      << slurp(nwt_test::errPath(kWork));
  // The default --from (ramp 2 s + arrival) lies after the 1 s record: exit 2 naming it.
  EXPECT_EQ(nwt("analyze " + out.string()), 2);
  EXPECT_NE(slurp(nwt_test::errPath(kWork)).find("--from 7."), std::string::npos) << slurp(nwt_test::errPath(kWork));
  ASSERT_EQ(nwt("analyze " + out.string() + " --from 0.2 --segment 0.4 --reference g2"), 0)
      << slurp(nwt_test::errPath(kWork));
  EXPECT_EQ(columns(out / "spectra.csv"), "f,g2,box.x,box.y,box.roll");
  EXPECT_EQ(columns(out / "transfer.csv"),
            "f,box.x.mag,box.x.phase_rad,box.x.coherence,box.y.mag,box.y.phase_rad,box.y.coherence,"
            "box.roll.mag,box.roll.phase_rad,box.roll.coherence");
  EXPECT_EQ(columns(out / "extremes.csv"), "signal,unit,max,min,mean,significant,significant_definition,upcrossings,tz_s");
  EXPECT_NE(slurp(out / "analysis.json").find("segment 0.4 s (20 samples"), std::string::npos);
  for (const char* png : {"spectra.png", "transfer.png"}) EXPECT_GT(fs::file_size(out / "plots" / png), 1000u) << png;
}

TEST(Analyze, NoRunOrBadValueExitsTwo) {
  EXPECT_EQ(nwt("analyze " + (kWork / "missing").string()), 2);
  EXPECT_NE(slurp(nwt_test::errPath(kWork)).find("no such folder"), std::string::npos);
  EXPECT_EQ(nwt("analyze " + kWork.string() + " --from abc"), 2);  // CLI11: not a number
}
