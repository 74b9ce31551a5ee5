// libFuzzer target of the scenario loader (docs/robustness.md): the input is the
// YAML text of a scenario file. The loader's contract is that bad input of any
// kind throws nwt::InputError; leading lines `#set KEY=VALUE` are `--set` overrides; anything else (another exception, a crash, a
// sanitizer report, a hang) is a finding. A scenario that loads must also load
// again from its resolved YAML (resolvedYaml: "loading it again gives the same
// options") to the same tank options.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "nwt/bem/error.h"
#include "nwt/scenario/scenario.h"

namespace {

/// The `--set` overrides of an input: its leading lines `#set KEY=VALUE` (YAML
/// comments, so the whole input still reads as the scenario file).
std::vector<std::string> leadingSets(const std::string& text) {
  std::vector<std::string> sets;
  const std::string tag = "#set ";
  for (std::size_t a = 0; text.compare(a, tag.size(), tag) == 0;) {
    const std::size_t eol = text.find('\n', a);
    sets.push_back(text.substr(a + tag.size(), eol == std::string::npos ? std::string::npos : eol - a - tag.size()));
    if (eol == std::string::npos) break;
    a = eol + 1;
  }
  return sets;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  nwt::app::Scenario sc;
  try {
    sc = nwt::app::loadScenarioFromString(text, "fuzz.yaml", leadingSets(text));
  } catch (const nwt::InputError&) {
    return 0;  // the contract: bad input is an InputError
  }
  const std::string resolved = nwt::app::resolvedYaml(sc);
  try {
    const nwt::app::Scenario again = nwt::app::loadScenarioFromString(resolved, "resolved.yaml");
    const auto &a = sc.tank, &b = again.tank;
    const bool same = a.tank.length == b.tank.length && a.tank.depth == b.tank.depth &&
                      a.time.dt == b.time.dt && sc.run.end == again.run.end &&
                      a.wavemaker.amplitude == b.wavemaker.amplitude &&
                      a.gauges.size() == b.gauges.size() && sc.bodies.size() == again.bodies.size() &&
                      sc.beams.size() == again.beams.size();
    if (!same) {
      std::fprintf(stderr, "resolved YAML loads to other options:\n%s\n", resolved.c_str());
      std::abort();
    }
  } catch (const nwt::InputError& e) {
    std::fprintf(stderr, "resolved YAML does not load again: %s\n%s\n", e.what(), resolved.c_str());
    std::abort();
  }
  return 0;
}
