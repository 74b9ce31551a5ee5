// Helpers of the tests that run the `nwt` executable (tests/apps/test_run.cpp,
// tests/apps/test_restart.cpp).
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace nwt_test {

/// work/<suite.test>.<what>: a file of the current test, apart from those of tests running beside it.
inline std::filesystem::path testFile(const std::filesystem::path& work, const std::string& what) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string tag = info ? std::string(info->test_suite_name()) + "." + info->name() : "main";
  return work / (tag + "." + what);
}
inline std::filesystem::path outPath(const std::filesystem::path& work) { return testFile(work, "out.txt"); }
inline std::filesystem::path errPath(const std::filesystem::path& work) { return testFile(work, "err.txt"); }

/// Runs `nwt ARGS` with stdout in outPath(work) and stderr in errPath(work); returns its exit code (-1: killed).
inline int runNwt(const std::filesystem::path& work, const std::string& args) {
  std::filesystem::create_directories(work);
  const std::string cmd = "'" NWT_EXE "' " + args + " > '" + outPath(work).string() + "' 2> '" +
                          errPath(work).string() + "'";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// work/name, removed first (a run's fresh output folder).
inline std::filesystem::path freshDir(const std::filesystem::path& work, const std::string& name) {
  std::filesystem::create_directories(work);
  std::filesystem::remove_all(work / name);
  return work / name;
}

/// The whole file ("" when missing).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A validation run: `nwt run SCENARIO ARGS --out work/TAG` (exit code 0 expected), or, with
/// NWT_VALIDATION_REUSE set, the folder work/TAG as it is when its run completed
/// (summary.json), to analyse it again without running it.
inline std::filesystem::path runValidation(const std::filesystem::path& work, const std::string& scenario,
                                           const std::string& args, const std::string& tag) {
  const std::filesystem::path out = work / tag;
  if (std::getenv("NWT_VALIDATION_REUSE") && slurp(out / "summary.json").find("\"completed\"") != std::string::npos)
    return out;
  std::filesystem::remove_all(out);
  EXPECT_EQ(runNwt(work, "run " + scenario + args + " --out " + out.string()), 0) << slurp(errPath(work));
  return out;
}

/// The columns of a CSV file by header name.
inline std::map<std::string, std::vector<double>> readColumns(const std::filesystem::path& p) {
  std::istringstream in(slurp(p));
  std::string line, cell;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::istringstream h(line); std::getline(h, cell, ',');) names.push_back(cell);
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    for (size_t j = 0; j < names.size() && std::getline(ls, cell, ','); ++j) cols[names[j]].push_back(std::stod(cell));
  }
  return cols;
}

}  // namespace nwt_test
