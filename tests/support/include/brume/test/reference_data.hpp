// Loads the reference values in tests/data/reference/*.json. A missing file FAILS the test, loudly.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace brume::test {

// The project's source root (compiled in), and the reference directory: tests/data/reference, or
// BRUME_REFERENCE_DIR when it is set and not empty.
std::filesystem::path source_dir();
std::filesystem::path reference_dir();
// reference_dir() / name: for tools that take the file's path (brume-reference and the like).
std::filesystem::path reference_path(const std::string& name);

// Parses reference_dir()/name; on a missing or malformed file, fails the current test with the path.
nlohmann::json load_reference(const std::string& name);

}  // namespace brume::test
