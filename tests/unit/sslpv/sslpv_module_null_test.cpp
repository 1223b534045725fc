// SslpvModule on the null device: its passes exist only where it applies, its grids are the CPU
// core's (injection against the double-precision inject_point_light, propagation bit-identical to
// LpvPropagator), frames are bit-identical for 1 and 3 worker threads, and it adds light only to
// the translucent pixels inside its grid.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <glm/vector_relational.hpp>

#include "brume/render/gbuffer_surface.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "brume/sslpv/interface_optics.hpp"
#include "brume/sslpv/lpv_injection.hpp"
#include "brume/sslpv/lpv_medium.hpp"
#include "brume/sslpv/lpv_propagator.hpp"
#include "brume/sslpv/sh2.hpp"
#include "brume/sslpv/sslpv_texel_math.hpp"
#include "sslpv_frame.hpp"

using namespace brume;

namespace {

bool has_sslpv_pass(const std::vector<std::string>& names) {
  return std::any_of(names.begin(), names.end(), [](const std::string& n) { return n.rfind("sslpv-", 0) == 0; });
}

// The block's medium as the module builds it: sigma_t = sigma_a, s = 1 - exp(-sigma_s' dx), g = 0.
sslpv::LpvMedium block_medium(sslpv::GridDims d, double cell, int channel) {
  const double sa[3] = {2.0, 1.0, 3.0};
  auto m = sslpv::LpvMedium::homogeneous(d, {.sigma_t = sa[channel], .sigma_s_prime = 1.0 - std::exp(-12.0 * cell), .g = 0.0},
                                         cell);
  REQUIRE(m.ok());
  return std::move(*m);
}

}  // namespace

TEST_CASE("SSLPV adds no pass and changes no pixel where it does not apply", "[sslpv][null]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto dev = rhi::create_null_device({.jobs = &jobs});
  test::SslpvFrame without_module(*dev, jobs, false, true);
  const std::vector<float> ref = without_module.render();

  SECTION("no LpvVolume") {
    test::SslpvFrame f(*dev, jobs, true, false);
    const std::vector<float> img = f.render();
    CHECK_FALSE(has_sslpv_pass(f.pass_names()));
    CHECK_FALSE(f.module().last_frame().active);
    // Bit-identical to the frame without the module.
    REQUIRE(img.size() == ref.size());
    CHECK(std::memcmp(img.data(), ref.data(), img.size() * sizeof(float)) == 0);
  }
  SECTION("sslpv.enabled off") {
    test::SslpvFrame f(*dev, jobs, true, true);
    REQUIRE(f.module().set_parameter("sslpv.enabled", "off").ok());
    const std::vector<float> img = f.render();
    CHECK_FALSE(has_sslpv_pass(f.pass_names()));
    CHECK(std::memcmp(img.data(), ref.data(), img.size() * sizeof(float)) == 0);
  }
  SECTION("with a volume: the four passes, and light only on translucent pixels inside the grid") {
    test::SslpvFrame f(*dev, jobs, true, true);
    const std::vector<float> img = f.render();
    const auto names = f.pass_names();
    for (const char* p : {"sslpv-rsm", "sslpv-inject", "sslpv-propagate", "sslpv-render"})
      CHECK(std::find(names.begin(), names.end(), p) != names.end());
    REQUIRE(f.module().last_frame().active);
    const std::vector<float> nrm = f.normals();
    std::size_t lit = 0, translucent = 0;
    for (std::size_t i = 0; i < std::size_t{test::kSslpvW} * test::kSslpvH; ++i) {
      const bool trans = render::translucent_index_of(nrm[4 * i + 3]) >= 0;
      translucent += trans ? 1 : 0;
      bool more = false;
      for (std::size_t c = 0; c < 3; ++c) {
        const float a = img[4 * i + c], b = ref[4 * i + c];
        if (!trans) {
          REQUIRE(a == b);
        } else {
          REQUIRE(a >= b);
          more = more || a > b;
        }
      }
      lit += more ? 1 : 0;
    }
    // The camera looks at the block's unlit back and side: light that went through reaches every one
    // of their pixels (8 steps cross the 6.4 cells of the block's depth).
    REQUIRE(translucent > 400);
    CHECK(lit == translucent);
  }
}

TEST_CASE("SSLPV injection on the null device equals the double-precision CPU core on the frame's RSM", "[sslpv][null]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto dev = rhi::create_null_device({.jobs = &jobs});
  test::SslpvFrame f(*dev, jobs);
  // One step: g_0 stays in array A.
  REQUIRE(f.module().set_parameter("sslpv.steps", "1").ok());
  (void)f.render();
  const sslpv::SslpvFrameInfo& info = f.module().last_frame();
  REQUIRE(info.active);
  REQUIRE(info.faces == 1);  // the light is outside the block: one face aimed at it
  const auto* rsm = f.renderer().graph().blackboard().find<sslpv::SslpvRsmMaps>();
  REQUIRE(rsm != nullptr);
  const std::size_t n = std::size_t{info.rsm_texels} * info.rsm_texels;
  const auto pos = f.read_floats(f.renderer().graph().resource(rsm->position).backend_id, 4 * n);
  const auto nor = f.read_floats(f.renderer().graph().resource(rsm->normal).backend_id, 4 * n);
  const auto flx = f.read_floats(f.renderer().graph().resource(rsm->flux).backend_id, 4 * n);
  const std::vector<float> buf = f.grids();
  const sslpv::GridPlacement pl{{info.origin_m.x, info.origin_m.y, info.origin_m.z}, info.cell_m};
  const sslpv::Dir3 light{test::kLightPos.x, test::kLightPos.y, test::kLightPos.z};
  std::size_t texels_on_block = 0;
  for (int ch = 0; ch < 3; ++ch) {
    std::vector<sslpv::RsmTexel> texels;
    double entering = 0.0;  // sum of T Phi: the flux that crosses into the block
    for (std::size_t i = 0; i < n; ++i) {
      if (pos[4 * i + 3] < 0.5f) continue;
      sslpv::RsmTexel t;
      t.position = {pos[4 * i], pos[4 * i + 1], pos[4 * i + 2]};
      const double nn = std::sqrt(double{nor[4 * i]} * nor[4 * i] + double{nor[4 * i + 1]} * nor[4 * i + 1] +
                                  double{nor[4 * i + 2]} * nor[4 * i + 2]);
      t.normal = {nor[4 * i] / nn, nor[4 * i + 1] / nn, nor[4 * i + 2] / nn};
      t.flux = flx[4 * i + static_cast<std::size_t>(ch)];
      REQUIRE(nor[4 * i + 3] == Approx(test::kBlockEta));
      texels.push_back(t);
    }
    texels_on_block = texels.size();
    sslpv::LpvGrid ref(info.dims);
    auto st = sslpv::inject_point_light(ref, pl, light, test::kBlockEta, texels);
    REQUIRE(st.ok());
    REQUIRE(st->injected > 100);
    const sslpv::LpvGrid got = test::grid_channel(buf, info.dims, SSLPV_GRID_A, ch);
    double peak = 0.0, worst = 0.0;
    for (int k = 0; k < 4; ++k)
      for (std::uint32_t z = 0; z < info.dims.nz; ++z)
        for (std::uint32_t y = 0; y < info.dims.ny; ++y)
          for (std::uint32_t x = 0; x < info.dims.nx; ++x) peak = std::max(peak, std::fabs(double{ref.at(k, x, y, z)}));
    for (int k = 0; k < 4; ++k)
      for (std::uint32_t z = 0; z < info.dims.nz; ++z)
        for (std::uint32_t y = 0; y < info.dims.ny; ++y)
          for (std::uint32_t x = 0; x < info.dims.nx; ++x)
            worst = std::max(worst, std::fabs(double{got.at(k, x, y, z)} - ref.at(k, x, y, z)));
    // Float texel math (Fresnel, refraction, SH) summed in float against double: 1e-5 of the peak cell.
    INFO("channel " << ch << ": worst cell difference " << worst << " of peak " << peak);
    REQUIRE(peak > 0.0);
    CHECK(worst <= 1e-5 * peak);
    // Energy: the grid's flux 2 sqrt(pi) sum c0 is what crossed the surface, sum T Phi.
    for (const sslpv::RsmTexel& t : texels) {
      const sslpv::Dir3 w{t.position.x - light.x, t.position.y - light.y, t.position.z - light.z};
      const double len = std::sqrt(w.x * w.x + w.y * w.y + w.z * w.z);
      const double ci = -(w.x * t.normal.x + w.y * t.normal.y + w.z * t.normal.z) / len;
      if (ci > 0.0) entering += sslpv::fresnel_transmittance(ci, test::kBlockEta) * t.flux;
    }
    CHECK(2.0 * std::sqrt(M_PI) * got.sum_c0() == Approx(entering).epsilon(1e-5));
  }
  CHECK(texels_on_block > 500);
}

TEST_CASE("A sun straight down injects T(0) E times the block's top area", "[sslpv][null]") {
  // Closed form: every texel of the orthographic face that lands on the top face (0.6 m x 0.4 m,
  // normal incidence) carries E A_texel and crosses with T = 1 - ((eta - 1) / (eta + 1))^2; the sides
  // are grazing (cos_i = 0: nothing enters) and the floor is opaque. Budget: the rasterised top face's
  // texel count against its area, at most half a texel (0.86 mm at 512^2 over the 0.88 m bounding
  // sphere) along the 2 m rim: 2 x 0.86e-3 / 0.24 = 0.72 %; the face's edges run along texel rows,
  // so the error does not average out. Measured +0.237 % in every channel; bound 0.75 %.
  jobs::JobSystem jobs({.worker_threads = 1});
  auto dev = rhi::create_null_device({.jobs = &jobs});
  test::SslpvFrame f(*dev, jobs, true, true, true);
  REQUIRE(f.module().set_parameter("sslpv.steps", "1").ok());
  REQUIRE(f.module().set_parameter("sslpv.rsm_resolution", "512").ok());
  (void)f.render();
  const sslpv::SslpvFrameInfo& info = f.module().last_frame();
  REQUIRE(info.active);
  REQUIRE(info.faces == 1);
  const double r = (test::kBlockEta - 1.0) / (test::kBlockEta + 1.0);
  const double t = 1.0 - r * r;
  const double area = 4.0 * double{test::kBlockHalf.x} * test::kBlockHalf.z;
  const std::vector<float> buf = f.grids();
  for (int ch = 0; ch < 3; ++ch) {
    const double flux = 2.0 * std::sqrt(M_PI) * test::grid_channel(buf, info.dims, SSLPV_GRID_A, ch).sum_c0();
    const double expected = t * double{test::kSunE[ch]} * area;
    INFO("channel " << ch << ": injected " << flux << " W, closed form " << expected << " W");
    CHECK(flux == Approx(expected).epsilon(7.5e-3));
  }
}

TEST_CASE("With more lights than RSM faces, the brightest at the volume are kept: the sun beats nine faint lamps", "[sslpv][null]") {
  // The sun straight down of the case above, plus nine faint lamps listed before it (point lights
  // come first in the FrameView), each far enough to need one face: ten faces for eight slots.
  // Kept in FrameView order, the sun would be dropped and the injected flux would be the lamps'
  // ~1e-9 of it; kept by irradiance at the volume, it is the sun's T(0) E A (to the 0.75 % of the
  // case above) and seven lamps fill the other faces.
  jobs::JobSystem jobs({.worker_threads = 1});
  auto dev = rhi::create_null_device({.jobs = &jobs});
  test::SslpvFrame f(*dev, jobs, true, true, true);
  ecs::Registry& reg = f.registry();
  for (int k = 0; k < 9; ++k) {
    const ecs::Entity lamp = reg.create();
    const float a = 0.7f * static_cast<float>(k);
    reg.emplace<scene::Transform>(lamp, scene::Transform{{2.5f * std::cos(a), 1.5f, 2.5f * std::sin(a)}, glm::quat(1, 0, 0, 0), glm::vec3(1)});
    reg.emplace<scene::PointLight>(lamp, scene::PointLight{glm::vec3(1e-6f), 0.0f, {}});
  }
  REQUIRE(f.module().set_parameter("sslpv.steps", "1").ok());
  REQUIRE(f.module().set_parameter("sslpv.rsm_resolution", "512").ok());
  (void)f.render();
  REQUIRE(f.view().point_lights.size() == 9);
  const sslpv::SslpvFrameInfo& info = f.module().last_frame();
  REQUIRE(info.active);
  CHECK(info.faces == SSLPV_MAX_FACES);
  const double r = (test::kBlockEta - 1.0) / (test::kBlockEta + 1.0);
  const double area = 4.0 * double{test::kBlockHalf.x} * test::kBlockHalf.z;
  const std::vector<float> buf = f.grids();
  for (int ch = 0; ch < 3; ++ch) {
    const double flux = 2.0 * std::sqrt(M_PI) * test::grid_channel(buf, info.dims, SSLPV_GRID_A, ch).sum_c0();
    const double expected = (1.0 - r * r) * double{test::kSunE[ch]} * area;
    INFO("channel " << ch << ": injected " << flux << " W, the sun's closed form " << expected << " W");
    CHECK(flux == Approx(expected).epsilon(7.5e-3));
  }
}

TEST_CASE("SSLPV propagation on the null device is the CPU core's LpvPropagator, bit for bit", "[sslpv][null]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto dev = rhi::create_null_device({.jobs = &jobs});
  test::SslpvFrame f(*dev, jobs);
  // The whole grid one medium, as LpvPropagator's homogeneous one (remove_exiting: the next test).
  REQUIRE(f.module().set_parameter("sslpv.remove_exiting", "off").ok());
  REQUIRE(f.module().set_parameter("sslpv.steps", "1").ok());
  (void)f.render();
  const std::vector<float> g0 = f.grids();
  const sslpv::SslpvFrameInfo info0 = f.module().last_frame();
  for (const int steps : {8, 13}) {
    for (const int skip : {0, 2}) {
      REQUIRE(f.module().set_parameter("sslpv.steps", std::to_string(steps)).ok());
      REQUIRE(f.module().set_parameter("sslpv.skip", std::to_string(skip)).ok());
      (void)f.render();
      const std::vector<float> buf = f.grids();
      const sslpv::SslpvFrameInfo& info = f.module().last_frame();
      REQUIRE(info.steps == static_cast<std::uint32_t>(steps));
      for (int ch = 0; ch < 3; ++ch) {
        auto prop = sslpv::LpvPropagator::create(block_medium(info.dims, info.cell_m, ch),
                                                 {.skip = static_cast<std::uint32_t>(skip)});
        REQUIRE(prop.ok());
        prop->current() = test::grid_channel(g0, info0.dims, SSLPV_GRID_A, ch);
        prop->reset_steps();
        prop->run(static_cast<std::uint32_t>(steps));
        const sslpv::LpvGrid cur = test::grid_channel(buf, info.dims, f.module().current_grid_base(), ch);
        const sslpv::LpvGrid acc = test::grid_channel(buf, info.dims, SSLPV_GRID_ACCUM, ch);
        const std::size_t pc = std::size_t{info.dims.nx + 2} * (info.dims.ny + 2) * (info.dims.nz + 2);
        INFO("steps " << steps << ", skip " << skip << ", channel " << ch);
        for (int k = 0; k < 4; ++k) {
          CHECK(std::memcmp(cur.data(k), prop->current().data(k), pc * sizeof(float)) == 0);
          CHECK(std::memcmp(acc.data(k), prop->accumulated().data(k), pc * sizeof(float)) == 0);
        }
        CHECK(acc.sum_c0() > 0.0);
      }
    }
  }
}

TEST_CASE("sslpv.remove_exiting (default on) zeroes the medium of the cells outside the block, nowhere else",
          "[sslpv][null]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto dev = rhi::create_null_device({.jobs = &jobs});
  test::SslpvFrame f(*dev, jobs);
  CHECK(f.module().parameter_value("sslpv.remove_exiting") == "true");
  REQUIRE(f.module().set_parameter("sslpv.steps", "1").ok());
  (void)f.render();
  const std::vector<float> g0 = f.grids();
  const sslpv::SslpvFrameInfo info = f.module().last_frame();
  const sslpv::GridDims d = info.dims;
  // The cells overlapping the block's box, in double from the scene's constants.
  const glm::dvec3 lo = glm::dvec3(test::kBlockCentre - test::kBlockHalf), hi = glm::dvec3(test::kBlockCentre + test::kBlockHalf);
  const glm::dvec3 origin(-0.5, 0.0, -0.5);
  const double cell = info.cell_m;
  std::vector<std::uint8_t> occ(d.cells());
  std::size_t i = 0, inside = 0;
  for (std::uint32_t z = 0; z < d.nz; ++z)
    for (std::uint32_t y = 0; y < d.ny; ++y)
      for (std::uint32_t x = 0; x < d.nx; ++x, ++i) {
        const glm::dvec3 c0 = origin + cell * glm::dvec3(x, y, z), c1 = c0 + cell;
        occ[i] = glm::all(glm::lessThan(c0, hi)) && glm::all(glm::greaterThan(c1, lo)) ? 1 : 0;
        inside += occ[i];
      }
  REQUIRE(inside > 0);
  REQUIRE(inside < d.cells());
  const std::size_t pc = std::size_t{d.nx + 2} * (d.ny + 2) * (d.nz + 2);
  REQUIRE(f.module().set_parameter("sslpv.steps", "8").ok());
  (void)f.render();
  const std::vector<float> buf = f.grids();
  for (int ch = 0; ch < 3; ++ch) {
    INFO("channel " << ch);
    sslpv::LpvMedium expected = block_medium(d, cell, ch);
    REQUIRE(expected.remove_outside(occ).ok());
    const float* b0 = g0.data() + (SSLPV_GRID_MEDIUM + static_cast<std::size_t>(ch)) * pc;
    const float* b1 = g0.data() + (SSLPV_GRID_MEDIUM + 3 + static_cast<std::size_t>(ch)) * pc;
    CHECK(std::memcmp(b0, expected.band0(), pc * sizeof(float)) == 0);
    CHECK(std::memcmp(b1, expected.band1(), pc * sizeof(float)) == 0);
    // Every cell the injection lit is one the propagation keeps.
    const sslpv::LpvGrid inj = test::grid_channel(g0, d, SSLPV_GRID_A, ch);
    std::size_t lit = 0, j = 0;
    for (std::uint32_t z = 0; z < d.nz; ++z)
      for (std::uint32_t y = 0; y < d.ny; ++y)
        for (std::uint32_t x = 0; x < d.nx; ++x, ++j)
          if (inj.at(0, x, y, z) != 0.0f) {
            ++lit;
            CHECK(occ[j] == 1);
          }
    CHECK(lit > 0);
    // And the frame's propagation is LpvPropagator's over that medium.
    auto prop = sslpv::LpvPropagator::create(std::move(expected));
    REQUIRE(prop.ok());
    prop->current() = inj;
    prop->reset_steps();
    prop->run(8);
    const sslpv::LpvGrid acc = test::grid_channel(buf, d, SSLPV_GRID_ACCUM, ch);
    for (int k = 0; k < 4; ++k) CHECK(std::memcmp(acc.data(k), prop->accumulated().data(k), pc * sizeof(float)) == 0);
  }
}

TEST_CASE("An LpvVolume in follow mode puts the grid around the block's world box on a cell lattice, and moves with it",
          "[sslpv][null]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto dev = rhi::create_null_device({.jobs = &jobs});
  test::SslpvFrame f(*dev, jobs);
  ecs::Registry& reg = f.registry();
  reg.view<scene::LpvVolume>().each([](ecs::Entity, scene::LpvVolume& v) {
    v.bounds_mode = scene::LpvBoundsMode::follow;
    v.follow_margin_cells = 2;
  });
  auto& block = reg.get<scene::Transform>(f.instance().nodes[1]);
  // The block's box is 0.6 x 0.5 x 0.4 m: 16 cells less 2 x 2 of margin over its 0.6 m is 0.05 m,
  // rounded up to the lattice 2^(k/4): 2^(-17/4) = 0.0526 m; origins on multiples of it.
  const float cell = std::exp2(-17.0f / 4.0f);
  REQUIRE(cell >= 2.0f * test::kBlockHalf.x / 12.0f);
  glm::vec3 first_origin{0.0f};
  for (const glm::vec3 shift : {glm::vec3(0.0f), glm::vec3(0.07f, 0.05f, -0.03f), 3.0f * glm::vec3(cell, -cell, 2.0f * cell)}) {
    INFO("shift " << shift.x << " " << shift.y << " " << shift.z);
    const glm::vec3 centre = test::kBlockCentre + shift;
    block.translation_m = centre;
    (void)f.render();
    const sslpv::SslpvFrameInfo& info = f.module().last_frame();
    REQUIRE(info.active);
    CHECK(info.cell_m == Approx(cell).epsilon(1e-6));
    for (int a = 0; a < 3; ++a) {
      const float o = info.origin_m[a];
      // On the lattice, and the block inside the grid with at least one cell of margin.
      CHECK(std::fabs(o / cell - std::round(o / cell)) < 1e-4f);
      CHECK(o + cell <= centre[a] - test::kBlockHalf[a]);
      CHECK(o + 15.0f * cell >= centre[a] + test::kBlockHalf[a]);
    }
    if (shift == glm::vec3(0.0f)) first_origin = info.origin_m;
    // A shift by whole cells moves the grid by exactly those cells.
    if (shift.x > 0.1f)
      for (int a = 0; a < 3; ++a) CHECK(info.origin_m[a] - first_origin[a] == Approx(shift[a]).margin(1e-5));
    const sslpv::LpvGrid acc = test::grid_channel(f.grids(), info.dims, SSLPV_GRID_ACCUM, 1);
    CHECK(acc.sum_c0() > 0.0);
  }
  // Moved out of the volume's region: nothing to follow, no pass.
  block.translation_m = {5.0f, 5.0f, 5.0f};
  (void)f.render();
  CHECK_FALSE(f.module().last_frame().active);
}

TEST_CASE("LpvVolume's follow mode is validated: the margin must leave cells, the mode must be known", "[sslpv][null]") {
  scene::LpvVolume v;
  v.resolution[1] = 8;
  v.bounds_mode = scene::LpvBoundsMode::follow;
  v.follow_margin_cells = 3;
  CHECK(scene::validate(v).ok());
  v.follow_margin_cells = 4;
  const Status st = scene::validate(v);
  REQUIRE_FALSE(st.ok());
  CHECK(st.error().message.find("follow_margin_cells = 4") != std::string::npos);
  CHECK(st.error().message.find("resolution[1] = 8") != std::string::npos);
  v.bounds_mode = scene::LpvBoundsMode::fixed;  // a fixed volume ignores the margin
  CHECK(scene::validate(v).ok());
  v.bounds_mode = static_cast<scene::LpvBoundsMode>(7);
  CHECK(scene::validate(v).error().message.find("bounds_mode = 7") != std::string::npos);
}

TEST_CASE("SSLPV null frames are bit-identical for 1 and 3 worker threads", "[sslpv][null]") {
  std::vector<float> img[2], grid[2];
  for (int r = 0; r < 2; ++r) {
    jobs::JobSystem jobs({.worker_threads = r == 0 ? 1u : 3u});
    auto dev = rhi::create_null_device({.jobs = &jobs});
    test::SslpvFrame f(*dev, jobs);
    img[r] = f.render();
    grid[r] = f.grids();
  }
  REQUIRE(img[0].size() == img[1].size());
  CHECK(std::memcmp(img[0].data(), img[1].data(), img[0].size() * sizeof(float)) == 0);
  REQUIRE(grid[0].size() == grid[1].size());
  CHECK(std::memcmp(grid[0].data(), grid[1].data(), grid[0].size() * sizeof(float)) == 0);
}

TEST_CASE("RSM texel solid angles (float) sum to the square frustum's solid angle", "[sslpv]") {
  // Closed form of a square frustum of half-angle tangent t: 4 asin(t^2 / (1 + t^2)).
  for (const double half_deg : {5.0, 20.0, 30.0, 45.0, 60.0}) {
    const double t = std::tan(half_deg * M_PI / 180.0);
    const double exact = 4.0 * std::asin(t * t / (1.0 + t * t));
    for (const int n : {64, 128, 256}) {
      double sum = 0.0;
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
          sum += sslpv::rsm_texel_solid_angle(static_cast<float>(t), static_cast<float>(n), static_cast<float>(x) + 0.5f,
                                              static_cast<float>(y) + 0.5f);
      INFO("half-angle " << half_deg << " deg, N " << n);
      CHECK(std::fabs(sum - exact) / exact < 1e-4);
    }
  }
}

TEST_CASE("SSLPV parameters are range-checked and named in errors", "[sslpv]") {
  sslpv::SslpvModule m;
  CHECK(m.parameter_value("sslpv.skip") == "2");
  CHECK(m.set_parameter("sslpv.steps", "257").error().message.find("sslpv.steps") != std::string::npos);
  CHECK_FALSE(m.set_parameter("sslpv.skip", "-1").ok());
  CHECK_FALSE(m.set_parameter("sslpv.rsm_resolution", "8").ok());
  CHECK_FALSE(m.set_parameter("sslpv.debug_view", "lobes").ok());
  CHECK(m.set_parameter("sslpv.nope", "1").error().message.find("sslpv.nope") != std::string::npos);
  REQUIRE(m.set_parameter("sslpv.debug_view", "grid").ok());
  CHECK(m.parameter_value("sslpv.debug_view") == "grid");
}
