// `brume-sandbox` as a user runs it, on the null backend: the frame graph's command trace is the
// same on every run and for every thread count (the null backend's determinism invariant, seen
// from the app); --set changes it; command-line errors exit 2 with one message; --help lists
// the parameters; --export writes a file.
#include <sys/wait.h>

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
  const std::string cmd = std::string(BRUME_SANDBOX_EXE) + " --scene pavilion --backend null --frames 6 --size 160x90 --out " +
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

namespace {

struct Run {
  int exit_code = -1;
  std::string out, err;
};

Run run_sandbox(const std::string& args, const std::string& tag) {
  const fs::path dir = fs::path(BRUME_TEST_WORK_DIR) / "cli";
  fs::create_directories(dir);
  const fs::path out = dir / (tag + ".out"), err = dir / (tag + ".err");
  const std::string cmd =
      std::string(BRUME_SANDBOX_EXE) + " " + args + " >" + out.string() + " 2>" + err.string();
  INFO(cmd);
  const int status = std::system(cmd.c_str());
  Run r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace

TEST_CASE("Bad --set names and values exit 2 with one message naming the parameter and the value", "[null]") {
  struct Case {
    const char* args;
    const char* message;
  };
  const Case cases[] = {
      {"--set medium.gg=0.3", "brume-sandbox: --set medium.gg=0.3: unknown parameter 'medium.gg' (--help lists them)\n"},
      {"--set medium.g=0.995", "brume-sandbox: --set medium.g: '0.995' is not a number in [-0.99, 0.99]\n"},
      {"--set airlight.enabled=perhaps", "brume-sandbox: --set airlight.enabled: 'perhaps' is not a boolean (true|false)\n"},
      {"--set medium.g", "brume-sandbox: --set: expected NAME=VALUE, got 'medium.g'\n"},
      {"--exposure 0", "brume-sandbox: --set view.exposure: '0' is not a number in [0.001, 1e+06]\n"},
      {"--draco", "brume-sandbox: --draco: only with --export FILE.glb\n"},
  };
  int k = 0;
  for (const Case& c : cases) {
    const Run r = run_sandbox(std::string("--scene pavilion --backend null --frames 1 --size 160x90 ") + c.args, "bad-" + std::to_string(k++));
    INFO(c.args);
    CHECK(r.exit_code == 2);
    CHECK(r.err == c.message);
  }
}

TEST_CASE("A medium parameter on a scene without a medium exits 2 once the scene is loaded", "[null]") {
  const Run r = run_sandbox("--backend null --frames 1 --size 160x90 --scene atrium --set medium.g=0.3", "no-medium");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("brume-sandbox: --set medium.g: '0.3': scene 'atrium' has no participating medium\n") !=
        std::string::npos);
}

TEST_CASE("The --help text lists every parameter with its range and help line", "[null]") {
  const Run r = run_sandbox("--help", "help");
  CHECK(r.exit_code == 0);
  for (const char* line : {"medium.g", "a number in [-0.99, 0.99]; Henyey-Greenstein asymmetry g",
                           "medium.phase", "one of legendre|exact", "medium.legendre_order", "an integer in [0, 7]",
                           "medium.kappa_t", "medium.albedo", "view.exposure", "view.wireframe",
                           "airlight.enabled", "a boolean (true|false); run the airlight module's passes [true]",
                           "every channel [the scene's]",
                           "--set NAME=VALUE", "--export FILE.glb", "--draco"})
    CHECK(r.out.find(line) != std::string::npos);
}

TEST_CASE("The --export flag writes the scene and exits 0; the file loads as glTF", "[null]") {
  const fs::path file = fs::path(BRUME_TEST_WORK_DIR) / "cli" / "cathedral.glb";
  fs::remove(file);
  const Run r = run_sandbox("--scene cathedral --export " + file.string() + " --draco", "export");
  CHECK(r.exit_code == 0);
  CHECK(r.out == "brume-sandbox: wrote 'cathedral' to " + file.string() + " (Draco)\n");
  REQUIRE(fs::exists(file));
  // A GLB starts with the magic "glTF" and declares its total length.
  std::ifstream in(file, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  CHECK(std::string(magic, 4) == "glTF");
}
