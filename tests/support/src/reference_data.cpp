// Reference-file loading for tests: tests/data/reference in the source tree, unless BRUME_REFERENCE_DIR
// names another copy (to run the suites against a newer or a held-back set).
#include "brume/test/reference_data.hpp"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>

namespace brume::test {

std::filesystem::path source_dir() { return std::filesystem::path(BRUME_SOURCE_DIR); }

std::filesystem::path reference_dir() {
  if (const char* env = std::getenv("BRUME_REFERENCE_DIR"); env != nullptr && *env != '\0') return env;
  return source_dir() / "tests" / "data" / "reference";
}

std::filesystem::path reference_path(const std::string& name) { return reference_dir() / name; }

nlohmann::json load_reference(const std::string& name) {
  const auto path = reference_path(name);
  std::ifstream in(path);
  if (!in) FAIL("reference file missing: " << path.string()
                                    << " (tests/data/reference, or the directory BRUME_REFERENCE_DIR names)");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    FAIL("reference file " << path.string() << " is not valid JSON: " << e.what());
  }
  return j;
}

}  // namespace brume::test
