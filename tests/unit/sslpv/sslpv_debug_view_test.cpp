// sslpv.debug_view = cells | flux | sh_lobes on the null device: the sslpv-debug pass replaces the
// colour of the surfaces inside the grid and nothing else; cells shows a colour per cell from the
// documented hash; flux grows where less is absorbed and is linear in the light; sh_lobes' band-1
// direction points away from the light through the block.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <glm/geometric.hpp>

#include "brume/render/gbuffer_surface.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "sslpv_frame.hpp"

using namespace brume;

namespace {

struct Frames {
  std::vector<float> full, debug, normals;
  std::vector<std::string> passes;
};

Frames render_view(const std::string& view, scene::SceneData s = test::sslpv_scene()) {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto dev = rhi::create_null_device({.jobs = &jobs});
  test::SslpvFrame f(*dev, jobs, std::move(s));
  Frames out;
  out.full = f.render();
  REQUIRE(f.module().set_parameter("sslpv.debug_view", view).ok());
  CHECK(f.module().parameter_value("sslpv.debug_view") == view);
  out.debug = f.render();
  out.normals = f.normals();
  out.passes = f.pass_names();
  return out;
}

bool has_pass(const std::vector<std::string>& names, const std::string& n) {
  return std::find(names.begin(), names.end(), n) != names.end();
}

// Pixels whose colour the view changed; each must be a surface.
std::vector<std::size_t> changed_pixels(const Frames& f) {
  std::vector<std::size_t> px;
  for (std::size_t i = 0; i < f.full.size() / 4; ++i) {
    bool same = true;
    for (int c = 0; c < 4; ++c) same = same && f.full[4 * i + static_cast<std::size_t>(c)] == f.debug[4 * i + static_cast<std::size_t>(c)];
    if (same) continue;
    CHECK(render::is_surface(f.normals[4 * i + 3]));
    px.push_back(i);
  }
  return px;
}

// The cells view's colour of cell (x, y, z), as sslpv_debug.frag documents it.
glm::vec3 cell_colour(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  std::uint32_t h = (x * 73856093u) ^ (y * 19349663u) ^ (z * 83492791u);
  h *= 2654435761u;
  return glm::vec3(static_cast<float>((h >> 8) & 255u), static_cast<float>((h >> 16) & 255u), static_cast<float>((h >> 24) & 255u)) /
             255.0f * 0.75f +
         0.25f;
}

}  // namespace

TEST_CASE("sslpv-debug runs only for the cells, flux and sh_lobes views", "[sslpv][null]") {
  for (const char* v : {"full", "grid"}) {
    INFO(v);
    CHECK_FALSE(has_pass(render_view(v).passes, "sslpv-debug"));
  }
  for (const char* v : {"cells", "flux", "sh_lobes"}) {
    INFO(v);
    const Frames f = render_view(v);
    CHECK(has_pass(f.passes, "sslpv-render"));
    CHECK(has_pass(f.passes, "sslpv-debug"));
  }
  jobs::JobSystem jobs({.worker_threads = 0});
  auto dev = rhi::create_null_device({.jobs = &jobs});
  test::SslpvFrame f(*dev, jobs);
  const Status bad = f.module().set_parameter("sslpv.debug_view", "lobes");
  REQUIRE_FALSE(bad.ok());
  CHECK_THAT(bad.error().message, Catch::Contains("sslpv.debug_view"));
}

TEST_CASE("The cells view paints each surface in the grid with its cell's hash colour, dim where the cell holds no light",
          "[sslpv][null]") {
  const Frames f = render_view("cells");
  const std::vector<std::size_t> px = changed_pixels(f);
  REQUIRE(px.size() > 100);
  // The 16^3 grid's palette, lit and dim (SceneColor is half precision: 1e-3 relative).
  std::vector<glm::vec3> palette;
  for (std::uint32_t z = 0; z < 16; ++z)
    for (std::uint32_t y = 0; y < 16; ++y)
      for (std::uint32_t x = 0; x < 16; ++x) palette.push_back(cell_colour(x, y, z));
  std::size_t lit = 0, dim = 0, outside = 0;
  std::vector<glm::vec3> seen;
  for (const std::size_t i : px) {
    const glm::vec3 c(f.debug[4 * i], f.debug[4 * i + 1], f.debug[4 * i + 2]);
    const auto near = [&](glm::vec3 a) { return glm::all(glm::lessThanEqual(glm::abs(a - c), glm::vec3(2e-3f) * glm::max(a, 0.05f))); };
    if (std::any_of(palette.begin(), palette.end(), near)) ++lit;
    else if (std::any_of(palette.begin(), palette.end(), [&](glm::vec3 a) { return near(0.25f * a); })) ++dim;
    else ++outside;
    if (std::none_of(seen.begin(), seen.end(), [&](glm::vec3 a) { return a == c; })) seen.push_back(c);
  }
  CHECK(outside == 0);
  CHECK(lit > 0);
  CHECK(dim > 0);
  // The block (0.6 x 0.5 x 0.4 m in 1/16 m cells) and the floor under it span many cells.
  CHECK(seen.size() > 20);
}

TEST_CASE("The flux view: more light where less is absorbed, and twice the light for twice the intensity",
          "[sslpv][null]") {
  const Frames f = render_view("flux");
  scene::SceneData bright = test::sslpv_scene();
  std::get<scene::PointLight>(bright.lights[0].value).intensity_w_per_sr = 2.0f * test::kLightI;
  const Frames g = render_view("flux", bright);
  const std::vector<std::size_t> px = changed_pixels(f);
  REQUIRE(px.size() > 100);
  glm::dvec3 sum(0.0);
  std::size_t translucent = 0;
  for (const std::size_t i : px) {
    for (std::size_t c = 0; c < 3; ++c) {
      CHECK(f.debug[4 * i + c] >= 0.0f);
      // Exact in float; SceneColor is half precision, whose subnormal step is 2^-24.
      CHECK(g.debug[4 * i + c] == Approx(2.0f * f.debug[4 * i + c]).epsilon(1e-3).margin(1.2e-7));
    }
    if (render::translucent_index_of(f.normals[4 * i + 3]) < 0) continue;
    ++translucent;
    sum += glm::dvec3(f.debug[4 * i], f.debug[4 * i + 1], f.debug[4 * i + 2]);
  }
  REQUIRE(translucent > 50);
  // Per unit of the light's intensity (3, 2.5, 2): sigma_a is 1/m in green, 2 in red, 3 in blue.
  const glm::dvec3 per_i = sum / glm::dvec3(test::kLightI);
  CHECK(per_i.y > per_i.x);
  CHECK(per_i.x > per_i.z);
}

TEST_CASE("The sh_lobes view: the band-1 direction in the block points away from the light", "[sslpv][null]") {
  const Frames f = render_view("sh_lobes");
  const std::vector<std::size_t> px = changed_pixels(f);
  const glm::vec3 away = glm::normalize(test::kBlockCentre - test::kLightPos);
  std::size_t n = 0, along = 0;
  for (const std::size_t i : px) {
    if (render::translucent_index_of(f.normals[4 * i + 3]) < 0) continue;
    const glm::vec3 c(f.debug[4 * i], f.debug[4 * i + 1], f.debug[4 * i + 2]);
    if (c == glm::vec3(0.0f)) continue;  // a cell without light
    // 0.5 + 0.5 d with d a unit vector (half precision: 1e-3).
    CHECK(glm::length(c - 0.5f) == Approx(0.5f).epsilon(2e-3));
    ++n;
    along += glm::dot(c - 0.5f, away) > 0.0f;
  }
  REQUIRE(n > 50);
  INFO("pixels " << n << ", pointing away from the light " << along);
  CHECK(static_cast<double>(along) >= 0.9 * static_cast<double>(n));
}
