// The capture's frame check: a non-finite radiance pixel fails the frame, naming it and the count,
// while a clean frame passes. The NaN is written into the frame's own SceneColor after the frame,
// where the tone map would have read it (the 8-bit PNG shows neither NaN nor infinity).
#include <catch2/catch.hpp>

#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "brume/jobs/job_system.hpp"
#include "brume/render/blackboard_entries.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "cli_options.hpp"
#include "frame_checks.hpp"
#include "module_setup.hpp"
#include "sandbox_error.hpp"
#include "sandbox_session.hpp"

using namespace brume;

TEST_CASE("A captured frame with a NaN or an infinite radiance pixel fails, naming the frame and the count", "[null]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  sandbox::CliOptions o;
  o.scene = "pavilion";
  o.backend = sandbox::BackendKind::null;
  o.width = 32;
  o.height = 18;
  o.max_shadow_resolution = 128;
  auto s = sandbox::SandboxSession::create(o, *device, jobs, sandbox::make_sandbox_modules({.small_airlight_tables = true}));
  INFO((s ? std::string() : s.error().message));
  REQUIRE(s.ok());
  auto session = std::move(s).value();
  REQUIRE(session->render_frame(0, session->path().path().start_time_s()).ok());
  render::Renderer& renderer = session->renderer();

  auto clean = sandbox::count_nonfinite_pixels(renderer, *device);
  REQUIRE(clean.ok());
  CHECK(*clean == 0);
  CHECK(sandbox::check_frame(7, renderer, *device, false).ok());

  const auto* color = renderer.graph().blackboard().find<render::SceneColor>();
  REQUIRE(color != nullptr);
  const rhi::TextureHandle tex = render::texture_of(renderer.graph().resource(color->color).backend_id);
  auto bytes = device->read_texture(tex);
  REQUIRE(bytes.ok());
  const std::size_t texel = bytes->size() / (std::size_t{32} * 18);
  REQUIRE((texel == 8 || texel == 16));
  std::vector<std::byte> poisoned = *bytes;
  // Pixel 5 gets a NaN in red, pixel 40 an infinity in blue (half: exponent all ones).
  if (texel == 16) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    std::memcpy(poisoned.data() + 5 * 16, &nan, 4);
    std::memcpy(poisoned.data() + 40 * 16 + 8, &inf, 4);
  } else {
    const std::uint16_t nan = 0x7e00, inf = 0x7c00;
    std::memcpy(poisoned.data() + 5 * 8, &nan, 2);
    std::memcpy(poisoned.data() + 40 * 8 + 4, &inf, 2);
  }
  REQUIRE(device->update_texture(tex, {.width = 32, .height = 18, .depth = 1}, poisoned).ok());
  auto bad = sandbox::count_nonfinite_pixels(renderer, *device);
  REQUIRE(bad.ok());
  CHECK(*bad == 2);
  const Status st = sandbox::check_frame(7, renderer, *device, false);
  REQUIRE_FALSE(st.ok());
  CHECK(st.error().code == sandbox::code(sandbox::SandboxErrc::bad_frame));
  CHECK(st.error().message.find("frame 7: 2 pixels") != std::string::npos);
}
