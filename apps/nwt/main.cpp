// The `nwt` command line tool (docs/scenario.md; the commands and exit codes: cli.cpp).
#include "nwt/cli.h"

int main(int argc, char** argv) { return nwt::app::runCli(argc, argv); }
