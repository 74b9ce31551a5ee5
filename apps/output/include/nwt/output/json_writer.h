// JSON output helpers (run summary, resolved scenario, ...).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace nwt::app {

/// Writes `j` pretty-printed (2-space indent, trailing newline) to `path`
/// atomically (see writeFileAtomic). Throws std::runtime_error on I/O failure and
/// nlohmann::json::type_error when a string in `j` is not valid UTF-8.
/// Non-finite numbers are written as null (nlohmann's behaviour).
void writeJsonAtomic(const std::string& path, const nlohmann::json& j);

}  // namespace nwt::app
