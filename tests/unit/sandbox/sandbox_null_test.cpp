// `brume-sandbox --backend null`: the frame graph's command trace is the same on every run and for
// every thread count (the null backend's determinism invariant, seen from the app).
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::vector<std::string> trace_hashes(const std::string& name, const std::string& extra) {
  const fs::path out = fs::path(BRUME_TEST_WORK_DIR) / name;
  fs::remove_all(out);
  const std::string cmd = std::string(BRUME_SANDBOX_EXE) + " --backend null --frames 6 --size 160x90 --out " +
                          out.string() + " " + extra;
  INFO(cmd);
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream in(out / "report.json");
  REQUIRE(in);
  const auto report = nlohmann::json::parse(in);
  CHECK(report["backend"] == "null");
  std::vector<std::string> hashes;
  for (const auto& f : report["frames"]) hashes.push_back(f["trace_hash"].get<std::string>());
  return hashes;
}

}  // namespace

TEST_CASE("The null backend gives identical trace hashes run after run and for 1 and 2 threads", "[null]") {
  const auto a = trace_hashes("run-a", "--threads 2");
  const auto b = trace_hashes("run-b", "--threads 2");
  const auto c = trace_hashes("run-c", "--threads 1");
  const auto d = trace_hashes("run-d", "--threads 0");
  REQUIRE(a.size() == 6);
  CHECK(a == b);
  CHECK(a == c);
  CHECK(a == d);
  // The camera moves along the path, so frames differ: a hash that ignored the frame's content
  // would make every entry equal and the checks above vacuous.
  CHECK(std::set<std::string>(a.begin() + 1, a.end()).size() > 1);
}
