// Command-line parsing for brume-sandbox, with errors that name the flag and the value.
#include "cli_options.hpp"

#include <charconv>
#include <cstdlib>

#include "sandbox_error.hpp"

namespace brume::sandbox {
namespace {

Result<std::uint32_t> parse_u32(const std::string& flag, const std::string& v, std::uint32_t lo, std::uint32_t hi) {
  std::uint32_t x = 0;
  auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (ec != std::errc{} || p != v.data() + v.size() || x < lo || x > hi)
    return make_error(code(SandboxErrc::usage), "{}: expected an integer in [{}, {}], got '{}'", flag, lo, hi, v);
  return x;
}

}  // namespace

std::string cli_usage(const std::string& parameters) {
  return R"(usage: brume-sandbox [options]
  --scene NAME|FILE    village (all five techniques at once), pavilion, atrium,
                       cathedral, translucent, slime, cloudscape, fan, cage,
                       or a .gltf/.glb file                                [village]
  --backend gl|null    GL renders; null runs the same frame graph on the CPU device and
                       reports a trace hash per frame (no images)          [gl]
  --headless           render through EGL even when a display exists
  --frames N           stop after N frames
  --out DIR            write DIR/frame_0000.png..., DIR/report.json, DIR/frame_times.png
  --size WxH           image size                                          [640x360]
  --dt SECONDS         fixed time step along the camera path               [0.0333]
  --camera-path FILE   camera path JSON (default: the scene's own path)
  --threads N          job-system worker threads                           [2]
  --shadow-cap N       cap every shadow map at N x N texels (the null device
                       rasterises them on the CPU)                         [4096]
  --exposure X         the same as --set view.exposure=X
  --set NAME=VALUE     set a parameter (repeatable; the list below)
  --export FILE.glb    write the scene as binary glTF and exit
  --draco              with --export: compress meshes (KHR_draco_mesh_compression)
  --info               print the scene summary as JSON and exit
  --help               this text

parameters (--set NAME=VALUE; the window's panels show the same):
)" + parameters;
}

Result<CliOptions> parse_cli(const std::vector<std::string>& args) {
  CliOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> Result<std::string> {
      if (i + 1 >= args.size()) return make_error(code(SandboxErrc::usage), "{}: missing value", a);
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (a == "--headless") {
      o.headless = true;
    } else if (a == "--info") {
      o.info = true;
    } else if (a == "--scene") {
      auto v = value();
      BRUME_TRY(v);
      o.scene = *v;
    } else if (a == "--backend") {
      auto v = value();
      BRUME_TRY(v);
      if (*v == "gl") o.backend = BackendKind::gl;
      else if (*v == "null") o.backend = BackendKind::null;
      else return make_error(code(SandboxErrc::usage), "--backend: expected gl or null, got '{}'", *v);
    } else if (a == "--frames") {
      auto v = value();
      BRUME_TRY(v);
      auto n = parse_u32(a, *v, 1, 1000000);
      BRUME_TRY(n);
      o.frames = *n;
    } else if (a == "--out") {
      auto v = value();
      BRUME_TRY(v);
      o.out_dir = *v;
    } else if (a == "--camera-path") {
      auto v = value();
      BRUME_TRY(v);
      o.camera_path = *v;
    } else if (a == "--shadow-cap") {
      auto v = value();
      BRUME_TRY(v);
      auto n = parse_u32(a, *v, 64, 4096);
      BRUME_TRY(n);
      if ((*n & (*n - 1)) != 0)
        return make_error(code(SandboxErrc::usage), "--shadow-cap: '{}' is not a power of two in [64, 4096]", *v);
      o.max_shadow_resolution = *n;
    } else if (a == "--threads") {
      auto v = value();
      BRUME_TRY(v);
      auto n = parse_u32(a, *v, 0, 64);
      BRUME_TRY(n);
      o.threads = *n;
    } else if (a == "--dt") {
      auto v = value();
      BRUME_TRY(v);
      char* end = nullptr;
      const double d = std::strtod(v->c_str(), &end);
      if (end != v->c_str() + v->size() || !(d > 0.0 && d <= 10.0))
        return make_error(code(SandboxErrc::usage), "--dt: expected seconds in (0, 10], got '{}'", *v);
      o.dt = d;
    } else if (a == "--exposure") {
      auto v = value();
      BRUME_TRY(v);
      o.sets.push_back({"view.exposure", *v});
    } else if (a == "--set") {
      auto v = value();
      BRUME_TRY(v);
      auto assignment = parse_assignment(*v);
      BRUME_TRY(assignment);
      o.sets.push_back(std::move(assignment).value());
    } else if (a == "--export") {
      auto v = value();
      BRUME_TRY(v);
      if (v->empty()) return make_error(code(SandboxErrc::usage), "--export: expected a file name");
      o.export_file = *v;
    } else if (a == "--draco") {
      o.draco = true;
    } else if (a == "--size") {
      auto v = value();
      BRUME_TRY(v);
      const auto x = v->find('x');
      if (x == std::string::npos) return make_error(code(SandboxErrc::usage), "--size: expected WxH, got '{}'", *v);
      auto w = parse_u32(a, v->substr(0, x), 16, 8192);
      BRUME_TRY(w);
      auto h = parse_u32(a, v->substr(x + 1), 16, 8192);
      BRUME_TRY(h);
      o.width = *w;
      o.height = *h;
    } else {
      return make_error(code(SandboxErrc::usage), "unknown option '{}' (see --help)", a);
    }
  }
  if (o.draco && o.export_file.empty()) return make_error(code(SandboxErrc::usage), "--draco: only with --export FILE.glb");
  return o;
}

}  // namespace brume::sandbox
