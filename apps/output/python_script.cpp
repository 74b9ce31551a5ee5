#include "nwt/output/python_script.h"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

extern char** environ;

namespace fs = std::filesystem;

namespace nwt::app {

std::string plotScript(const std::string& name) {
  const fs::path exe = fs::read_symlink("/proc/self/exe");
  for (const fs::path& p : {exe.parent_path().parent_path() / "share" / "multihull-nwt" / name,
                            fs::path(NWT_INSTALL_DATADIR) / name, fs::path(NWT_SOURCE_DIR) / "apps" / "plots" / name})
    if (fs::exists(p)) return p.string();
  return "";
}

std::string pythonExe() { return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3"; }

int runPythonScript(const std::string& script, const std::vector<std::string>& args) {
  std::vector<std::string> all{pythonExe(), script};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (const auto& a : all) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ);
  if (rc != 0) throw std::runtime_error(fmt::format("cannot start `{}`: {}", all[0], std::strerror(rc)));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(fmt::format("waitpid: {}", std::strerror(errno)));
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace nwt::app
