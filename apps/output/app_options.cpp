#include "nwt/output/app_options.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>

#include "nwt/output/plots.h"

namespace nwt::app {

AppOptions parseAppOptions(int argc, char** argv, const std::string& description, AppOptions defaults) {
  AppOptions o = std::move(defaults);
  CLI::App cli{description};
  cli.add_option("--end", o.end, "end time [s] (> 0)")->capture_default_str();
  cli.add_option("--out", o.out, "output folder")->capture_default_str();
  cli.add_option("--plots", o.plots, "plots/: drawn in the background (as nwt run), waited for, or none")
      ->check(CLI::IsMember({"background", "wait", "none"}))
      ->capture_default_str();
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = cli.exit(e);  // prints the help (rc 0) or the error
    o.exit_code = rc == 0 ? 0 : 2;
    return o;
  }
  if (!(o.end > 0.0) || !std::isfinite(o.end)) {
    std::fprintf(stderr, "--end = %g s: must be a finite time > 0\n", o.end);
    o.exit_code = 2;
  }
  return o;
}

bool drawAppPlots(const AppOptions& options) {
  if (options.plots == "none") return true;
  return drawPlots(options.out, options.plots == "wait").ok;
}

}  // namespace nwt::app
