// Forwarding header: the message helper lives in nwt::core (nwt/core/detail/str.h).
#pragma once

#include "nwt/core/detail/str.h"

namespace nwt::bem::detail {
using nwt::detail::cat;
using nwt::detail::joined;
}  // namespace nwt::bem::detail
