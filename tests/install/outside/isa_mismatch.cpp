// Compiled for other instruction sets than the installed nwt::bem: must not compile
// (nwt/bem/detail/isa_check.h; tests/install/install_test.sh).
#include "nwt/bem/geometry/body.h"

int main() { return 0; }
