// Helpers of the tests that run the `nwt` executable (tests/apps/test_run.cpp,
// tests/apps/test_restart.cpp).
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace nwt_test {

/// Runs `nwt ARGS` with stdout in work/out.txt and stderr in work/err.txt; returns its exit code (-1: killed).
inline int runNwt(const std::filesystem::path& work, const std::string& args) {
  const std::string cmd = "'" NWT_EXE "' " + args + " > '" + (work / "out.txt").string() + "' 2> '" +
                          (work / "err.txt").string() + "'";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The whole file ("" when missing).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace nwt_test
