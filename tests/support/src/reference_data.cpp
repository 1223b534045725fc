// Reference-file loading for tests; BRUME_REFERENCE_DIR overrides where ../shared/reference is.
#include "brume/test/reference_data.hpp"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>

namespace brume::test {

std::filesystem::path source_dir() { return std::filesystem::path(BRUME_SOURCE_DIR); }

std::filesystem::path reference_dir() {
  if (const char* env = std::getenv("BRUME_REFERENCE_DIR")) return env;
  return source_dir().parent_path() / "shared" / "reference";
}

nlohmann::json load_reference(const std::string& name) {
  const auto path = reference_dir() / name;
  std::ifstream in(path);
  if (!in) FAIL("reference file missing: " << path.string() << " (set BRUME_REFERENCE_DIR)");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    FAIL("reference file " << path.string() << " is not valid JSON: " << e.what());
  }
  return j;
}

}  // namespace brume::test
