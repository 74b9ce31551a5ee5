// Forwarding header: the error types live in nwt::core (core/include/nwt/core/error.h),
// which bem, bodies and the apps share (docs/architecture.md).
#pragma once

#include "nwt/core/error.h"
