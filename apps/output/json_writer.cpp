#include "nwt/output/json_writer.h"

#include "nwt/output/atomic_file.h"

namespace nwt::app {

void writeJsonAtomic(const std::string& path, const nlohmann::json& j) {
  writeFileAtomic(path, j.dump(2) + "\n");
}

}  // namespace nwt::app
