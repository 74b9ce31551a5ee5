// Message building without extra dependencies (nwt::core is header-only, no libraries).
#pragma once

#include <sstream>
#include <string>

namespace nwt::detail {

/// Concatenates the arguments with operator<<, numbers with 6 significant digits.
template <class... A>
std::string cat(const A&... a) {
  std::ostringstream o;
  o.precision(6);
  (o << ... << a);
  return o.str();
}

}  // namespace nwt::detail
