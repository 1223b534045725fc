// AirlightModule as a render::ParameterSet and its medium validation: every parameter set and read
// back (and seen in the frame: the pass the graph runs), every rejection naming parameter and value,
// and the medium checked by scene::validate (the one validation path of the component).
#include <catch2/catch.hpp>
#include <memory>

#include "brume/airlight/airlight_module.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "brume/scene/pavilion.hpp"

using namespace brume;

namespace {

// Small tables: these tests are about parameters and validation, not the tables' accuracy.
constexpr airlight::AirlightModuleDesc kSmall{.h_size_a = 16, .h_size_b = 16, .j_size_a = 8, .j_size_b = 8, .j_layers = 3};

struct Frame {
  jobs::JobSystem jobs{};
  std::unique_ptr<rhi::NullDevice> device = rhi::create_null_device({.jobs = &jobs});
  scene::SceneData scene = scene::build_pavilion(1);
  render::GpuScene gpu;
  ecs::Registry registry;
  render::SceneInstance inst;
  std::unique_ptr<render::Renderer> renderer;
  airlight::AirlightModule* module = nullptr;

  Frame() {
    REQUIRE(gpu.upload(*device, scene).ok());
    auto i = render::spawn_scene(scene, registry);
    REQUIRE(i.ok());
    inst = *i;
    auto r = render::Renderer::create(*device, jobs, gpu, {.width = 32, .height = 18});
    REQUIRE(r.ok());
    renderer = std::move(*r);
    auto m = std::make_unique<airlight::AirlightModule>(kSmall);
    module = m.get();
    REQUIRE(renderer->add_module(std::move(m)).ok());
  }
  Status render() {
    render::FrameView view;
    BRUME_TRY(render::update_world_transforms(registry));
    BRUME_TRY(render::extract_frame(registry, {inst.camera, 32, 18, 0, 0.0}, view));
    return renderer->render(registry, view);
  }
  bool ran(std::string_view pass) const {
    for (std::uint32_t i : renderer->graph().execution_order())
      if (renderer->graph().pass(i).name == pass) return true;
    return false;
  }
  scene::ParticipatingMedium& medium() { return registry.get<scene::ParticipatingMedium>(inst.media.front()); }
};

}  // namespace

TEST_CASE("AirlightModule lists its parameters through RenderModule::parameters()", "[null]") {
  airlight::AirlightModule m(kSmall);
  render::RenderModule& as_module = m;
  render::ParameterSet* p = as_module.parameters();
  REQUIRE(p != nullptr);
  const auto infos = p->parameter_infos();
  REQUIRE(infos.size() == 4);
  const render::ParameterInfo* method = render::find_parameter(infos, "airlight.method");
  REQUIRE(method != nullptr);
  CHECK(method->kind == render::ParameterInfo::Kind::choice);
  CHECK(method->choices == std::vector<std::string>{"analytic", "raymarch"});
  const render::ParameterInfo* samples = render::find_parameter(infos, "airlight.raymarch_samples");
  REQUIRE(samples != nullptr);
  CHECK(samples->kind == render::ParameterInfo::Kind::integer);
  CHECK((samples->min == 1 && samples->max == 4096));
  const render::ParameterInfo* view = render::find_parameter(infos, "airlight.debug_view");
  REQUIRE(view != nullptr);
  CHECK(view->choices == std::vector<std::string>{"full", "airlight-only"});
  const render::ParameterInfo* cutoff = render::find_parameter(infos, "airlight.inscatter_cutoff");
  REQUIRE(cutoff != nullptr);
  CHECK(cutoff->kind == render::ParameterInfo::Kind::number);
  CHECK((cutoff->min == 0.0 && cutoff->max == 1.0));
  for (const auto& i : infos) {
    CHECK_FALSE(i.help.empty());
    // Every default value is valid for its own description.
    CHECK(render::validate_parameter_value(i, p->parameter_value(i.name)).ok());
  }
  CHECK(p->parameter_value("airlight.method") == "analytic");
  CHECK(p->parameter_value("airlight.raymarch_samples") == "64");
  CHECK(p->parameter_value("airlight.debug_view") == "full");
}

TEST_CASE("Setting airlight parameters changes the module and the next frame", "[null]") {
  Frame f;
  render::ParameterSet& p = *f.module->parameters();
  REQUIRE(f.render().ok());
  CHECK(f.ran("airlight-resolve"));

  REQUIRE(p.set_parameter("airlight.method", "raymarch").ok());
  CHECK(p.parameter_value("airlight.method") == "raymarch");
  CHECK(f.module->desc().method == airlight::AirlightMethod::raymarch);
  REQUIRE(f.render().ok());
  CHECK(f.ran("airlight-raymarch"));
  CHECK_FALSE(f.ran("airlight-resolve"));

  // The whole range, ends included.
  for (const char* v : {"1", "2", "1024", "4096"}) {
    REQUIRE(p.set_parameter("airlight.raymarch_samples", v).ok());
    CHECK(p.parameter_value("airlight.raymarch_samples") == v);
  }
  CHECK(f.module->desc().raymarch_samples == 4096);

  REQUIRE(p.set_parameter("airlight.debug_view", "airlight-only").ok());
  CHECK(f.module->airlight_only());
  CHECK(p.parameter_value("airlight.debug_view") == "airlight-only");
  REQUIRE(p.set_parameter("airlight.debug_view", "full").ok());
  CHECK_FALSE(f.module->airlight_only());

  REQUIRE(p.set_parameter("airlight.method", "analytic").ok());
  REQUIRE(f.render().ok());
  CHECK(f.ran("airlight-resolve"));
}

TEST_CASE("Bad airlight parameter names and values are rejected by name and value, nothing changes", "[null]") {
  airlight::AirlightModule m(kSmall);
  render::ParameterSet& p = *m.parameters();
  const auto rejects = [&](std::string_view name, std::string_view value, std::string_view says) {
    const std::string before = p.parameter_value(name);
    Status s = p.set_parameter(name, value);
    REQUIRE_FALSE(s.ok());
    CHECK_THAT(s.error().message, Catch::Contains(std::string(name)) && Catch::Contains(std::string(says)));
    CHECK(p.parameter_value(name) == before);
  };
  rejects("airlight.method", "analytical", "analytical");
  rejects("airlight.method", "", "");
  rejects("airlight.raymarch_samples", "0", "0");
  rejects("airlight.raymarch_samples", "4097", "4097");
  rejects("airlight.raymarch_samples", "-3", "-3");
  rejects("airlight.raymarch_samples", "12.5", "12.5");
  rejects("airlight.raymarch_samples", "many", "many");
  rejects("airlight.debug_view", "la", "la");
  rejects("airlight.inscatter_cutoff", "-1e-5", "-1e-5");
  rejects("airlight.inscatter_cutoff", "2", "2");
  Status s = p.set_parameter("airlight.samples", "8");
  REQUIRE_FALSE(s.ok());
  CHECK_THAT(s.error().message, Catch::Contains("airlight.samples") && Catch::Contains("no such"));
}

TEST_CASE("The medium is validated by scene::validate, the component's one validation path", "[null]") {
  Frame f;
  // Albedo above 1 (more light scattered than removed) was accepted by a check of the literal 1.0.
  f.medium().albedo = glm::vec3(1.0f, 1.5f, 1.0f);
  Status s = f.render();
  REQUIRE_FALSE(s.ok());
  CHECK_THAT(s.error().message, Catch::Contains("ParticipatingMedium.albedo") && Catch::Contains("1.5"));
  const int scene_code = scene::validate(f.medium()).error().code;
  CHECK(s.error().code == scene_code);

  f.medium().albedo = glm::vec3(0.9f);
  f.medium().g = 1.0f;
  s = f.render();
  REQUIRE_FALSE(s.ok());
  CHECK_THAT(s.error().message, Catch::Contains("ParticipatingMedium.g"));

  f.medium().g = 0.3f;
  f.medium().extinction_per_m = glm::vec3(0.05f, -0.01f, 0.05f);
  s = f.render();
  REQUIRE_FALSE(s.ok());
  CHECK_THAT(s.error().message, Catch::Contains("ParticipatingMedium.extinction_per_m"));

  // Valid for the component (orders up to 15) but beyond the tables' order 7.
  f.medium().extinction_per_m = glm::vec3(0.05f);
  f.medium().legendre_order = 9;
  s = f.render();
  REQUIRE_FALSE(s.ok());
  CHECK_THAT(s.error().message, Catch::Contains("legendre_order = 9") && Catch::Contains("0..7"));

  f.medium().legendre_order = 7;
  CHECK(f.render().ok());
}
