// Two tiers of errors (see docs/architecture.md):
//  * InputError: bad user input (a scenario value, an option). Thrown with the
//    key, the value with its unit and what was expected. The CLI maps it to exit 2.
//  * NWT_ASSERT: a broken internal invariant. Prints file:line and aborts.
//  * RunError: a run that went bad (NaN, crossing nodes, a body leaving the tank).
//    The CLI maps it to exit 3 after writing what it can.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

namespace nwt {

/// A user-input error. `key` is the dotted scenario path (e.g. "tank.depth") or an
/// option name; `what()` is the full human-readable message.
class InputError : public std::runtime_error {
 public:
  InputError(std::string key, const std::string& message)
      : std::runtime_error(message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// A run that went bad: non-finite values, crossing free-surface nodes, a body
/// leaving the tank. `time` [s] is the simulated time at which it was detected;
/// `x` [m] where along the tank, when known (NaN otherwise).
class RunError : public std::runtime_error {
 public:
  RunError(double time, const std::string& message)
      : std::runtime_error(message), time_(time), x_(std::numeric_limits<double>::quiet_NaN()) {}
  RunError(double time, double x, const std::string& message)
      : std::runtime_error(message), time_(time), x_(x) {}
  double time() const { return time_; }
  double x() const { return x_; }

 private:
  double time_, x_;
};

}  // namespace nwt

/// Aborts loudly (in every build type) when an internal invariant is broken.
#define NWT_ASSERT(cond, msg)                                                  \
  do {                                                                         \
    if (!(cond)) {                                                             \
      std::fprintf(stderr, "nwt internal error at %s:%d: %s (%s)\n", __FILE__, \
                   __LINE__, #cond, std::string(msg).c_str());                 \
      std::abort();                                                            \
    }                                                                          \
  } while (0)
