// Message building without extra dependencies (nwt::core is header-only, no libraries).
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace nwt::detail {

/// Concatenates the arguments with operator<<, numbers with 6 significant digits.
template <class... A>
std::string cat(const A&... a) {
  std::ostringstream o;
  o.precision(6);
  (o << ... << a);
  return o.str();
}

/// "1, 2, 3"
inline std::string joined(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += (s.empty() ? "" : ", ") + std::to_string(x);
  return s;
}

}  // namespace nwt::detail
