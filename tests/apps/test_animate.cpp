// nwt animate and output.animation (apps/plots/nwt_animate.py): one frame per snapshot in
// the window, 960 x 540 pixels, counted by ffprobe in the MP4; a GIF (Pillow) when ffmpeg is
// not on the PATH; bad arguments exit 2. The MP4 checks are skipped, with the reason, where
// Debian's ffmpeg (ffprobe) is not installed.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "nwt_cli_util.h"

namespace fs = std::filesystem;
using nwt_test::slurp;

namespace {

const fs::path kWork = fs::path(NWT_BINARY_DIR) / "test_animate";
int nwt(const std::string& args) { return nwt_test::runNwt(kWork, args); }
std::string err() { return slurp(nwt_test::errPath(kWork)); }

int shell(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool haveFfprobe() { return shell("command -v ffprobe > /dev/null 2>&1") == 0; }
constexpr const char* kNoFfmpeg =
    "ffprobe not found: Debian's ffmpeg is not installed (apt-get install ffmpeg), so the MP4 is neither "
    "written nor counted; the GIF fallback is tested by Animate.WithoutFfmpegAGif";

/// "codec,width,height,frames" of the first video stream of `file`, by ffprobe.
std::string probe(const fs::path& file) {
  const fs::path txt = nwt_test::testFile(kWork, file.filename().string() + ".probe.txt");
  shell("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
        "stream=codec_name,width,height,nb_read_frames -of csv=p=0 '" + file.string() + "' > '" + txt.string() + "'");
  std::string s = slurp(txt);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ',')) s.pop_back();
  return s;
}

/// The catamaran's first 0.5 s, a snapshot every 0.05 s (11: t = 0, 0.05, ..., 0.5), in a
/// folder of its own for each test (ctest runs them side by side).
fs::path catamaranRun() {
  const fs::path run = nwt_test::testFile(kWork, "catamaran");
  EXPECT_EQ(nwt("run " + std::string(NWT_SOURCE_DIR) + "/data/catamaran.yaml --out " + run.string() +
                " --force --quiet --set time.end=0.5 --set output.snapshot_every=0.05 --set output.plots=false"),
            0)
      << err();
  return run;
}

}  // namespace

// --from 0.1 --to 0.4: the 7 snapshots 0.1, 0.15, ..., 0.4, at 10 frames a second.
TEST(Animate, OneFramePerSnapshotInTheWindow) {
  if (!haveFfprobe()) GTEST_SKIP() << kNoFfmpeg;
  const fs::path run = catamaranRun();
  ASSERT_EQ(nwt("animate " + run.string() + " --fps 10 --from 0.1 --to 0.4"), 0) << err();
  EXPECT_EQ(probe(run / "plots" / "tank.mp4"), "h264,960,540,7");
  EXPECT_NE(slurp(nwt_test::outPath(kWork)).find("7 frames"), std::string::npos);
  // --out and --exaggerate: the whole run, 11 frames.
  ASSERT_EQ(nwt("animate " + run.string() + " --out " + (kWork / "all.mp4").string() + " --exaggerate 20"), 0)
      << err();
  EXPECT_EQ(probe(kWork / "all.mp4"), "h264,960,540,11");
  EXPECT_NE(slurp(nwt_test::outPath(kWork)).find("beam deflection x20"), std::string::npos);
}

// output.animation: true makes RUN/plots/tank.mp4 after the run (--wait-plots: before nwt exits).
TEST(Animate, AfterTheRunWithOutputAnimation) {
  if (!haveFfprobe()) GTEST_SKIP() << kNoFfmpeg;
  const fs::path run = kWork / "after_run";
  ASSERT_EQ(nwt("run " + std::string(NWT_SOURCE_DIR) + "/data/catamaran.yaml --out " + run.string() +
                " --force --wait-plots --set time.end=0.2 --set output.snapshot_every=0.05 --set output.plots=false "
                "--set output.animation=true"),
            0)
      << err();
  EXPECT_EQ(probe(run / "plots" / "tank.mp4"), "h264,960,540,5");
  EXPECT_NE(err().find("tank.mp4 (the film"), std::string::npos) << err();
}

// Without ffmpeg on the PATH a GIF of the same frames (Pillow), said on stdout.
TEST(Animate, WithoutFfmpegAGif) {
  const fs::path run = catamaranRun();
  const fs::path out = kWork / "gif.txt";
  fs::remove(run / "plots" / "tank.gif");
  ASSERT_EQ(shell("PATH=/nonexistent '" NWT_EXE "' animate '" + run.string() + "' --from 0.1 --to 0.4 > '" +
                  out.string() + "' 2>&1"),
            0)
      << slurp(out);
  EXPECT_NE(slurp(out).find("ffmpeg not found"), std::string::npos) << slurp(out);
  ASSERT_TRUE(fs::exists(run / "plots" / "tank.gif"));
  const fs::path n = kWork / "gif_frames.txt";
  ASSERT_EQ(shell("/usr/bin/python3 -c \"from PIL import Image; im = Image.open('" + (run / "plots" / "tank.gif").string() +
                  "'); print(im.n_frames, *im.size)\" > '" + n.string() + "'"),
            0);
  EXPECT_EQ(slurp(n), "7 960 540\n");
}

TEST(Animate, BadArgumentsExit2) {
  EXPECT_EQ(nwt("animate " + (kWork / "no_such_run").string()), 2);
  EXPECT_NE(err().find("no tank.pvd"), std::string::npos) << err();
  const fs::path run = catamaranRun();
  EXPECT_EQ(nwt("animate " + run.string() + " --fps 0"), 2);
  EXPECT_NE(err().find("--fps 0"), std::string::npos) << err();
  EXPECT_EQ(nwt("animate " + run.string() + " --from 5"), 2);
  EXPECT_NE(err().find("no snapshot in [5"), std::string::npos) << err();
  EXPECT_EQ(nwt("animate " + run.string() + " --exaggerate 0.5"), 2);
}
