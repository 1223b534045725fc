// --set and the panels' parameters, seen from the frame: every kind of parameter (number,
// integer, boolean, choice) of the medium, the view, the module switches and a module's own
// ParameterSet reaches the next frame's inputs; every rejected value leaves the state as it was
// and gets a message naming the parameter and the value.
#include <catch2/catch.hpp>
#include <set>
#include <string>

#include "brume/scene/participating_medium.hpp"
#include "parameter_help.hpp"
#include "sandbox_error.hpp"
#include "sandbox_fixture.hpp"
#include "sandbox_parameters.hpp"

using namespace brume;
using sandbox::ParameterAssignment;

namespace {

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// The message scene::validate gives for the pavilion's medium with one field changed: the
// sandbox must report the component check's own words.
std::string component_message(void (*change)(scene::ParticipatingMedium&)) {
  scene::ParticipatingMedium m;
  change(m);
  const Status s = scene::validate(m);
  REQUIRE_FALSE(s.ok());
  return s.error().message;
}

}  // namespace

TEST_CASE("Medium numbers set by --set arrive in the frame's medium, over their whole range", "[null]") {
  // Both ends of each offered range and a point inside.
  const auto [g, kt, albedo] = GENERATE(table<std::string, std::string, std::string>({
      {"-0.99", "0", "0"}, {"0", "0.05", "0.5"}, {"0.99", "10", "1"}}));
  test::SandboxFixture f;
  REQUIRE(f.open("pavilion", {{"medium.g", g}, {"medium.kappa_t", kt}, {"medium.albedo", albedo}}).ok());
  f.render(0);
  const render::MediumView& m = f.session->frame_view().medium;
  REQUIRE(m.present);
  CHECK(m.medium.g == std::stof(g));
  CHECK(m.medium.extinction_per_m == glm::vec3(std::stof(kt)));
  CHECK(m.medium.albedo == glm::vec3(std::stof(albedo)));
  // And the module saw the same medium in its add_passes.
  REQUIRE(f.probe->last);
  CHECK(f.probe->last->medium_g == std::stof(g));
}

TEST_CASE("The medium's integer and choice parameters arrive in the frame", "[null]") {
  const int order = GENERATE(0, 3, 7);  // the airlight tables' orders
  const std::string phase = GENERATE("legendre", "exact");
  test::SandboxFixture f;
  REQUIRE(f.open("pavilion", {{"medium.legendre_order", std::to_string(order)}, {"medium.phase", phase}}).ok());
  f.render(0);
  const render::MediumView& m = f.session->frame_view().medium;
  REQUIRE(m.present);
  CHECK(m.medium.legendre_order == order);
  CHECK(m.medium.phase_mode == (phase == "exact" ? scene::PhaseMode::exact : scene::PhaseMode::legendre));
}

TEST_CASE("A sunlit scene opens at its own exposure, which view.exposure overrides", "[null]") {
  // The cathedral's sun puts ~100 W/(sr m^2) on a lit floor: at the lamp-lit scenes' exposure of
  // 8 every lit pixel would clip to white.
  test::SandboxFixture f;
  REQUIRE(f.open("cathedral", {}).ok());
  CHECK(f.session->renderer().exposure() == 0.02f);
  CHECK(f.session->settings().exposure == 0.02f);
  test::SandboxFixture g;
  REQUIRE(g.open("cathedral", {{"view.exposure", "3"}}).ok());
  CHECK(g.session->settings().exposure == 3.0f);  // the renderer takes it at the next frame
  test::SandboxFixture h;
  REQUIRE(h.open("pavilion", {}).ok());
  CHECK(h.session->renderer().exposure() == 8.0f);
}

TEST_CASE("View parameters reach the renderer at the next frame", "[null]") {
  test::SandboxFixture f;
  REQUIRE(f.open("pavilion", {{"view.exposure", "2.5"}, {"view.wireframe", "true"}}).ok());
  f.render(0);
  CHECK(f.session->renderer().exposure() == 2.5f);
  CHECK(f.session->renderer().wireframe());
  // Through the catalogue, as the panels change them, between frames.
  REQUIRE(f.session->parameters().set("view.exposure", "0.001").ok());
  REQUIRE(f.session->parameters().set("view.wireframe", "off").ok());
  f.render(1);
  CHECK(f.session->renderer().exposure() == 0.001f);
  CHECK_FALSE(f.session->renderer().wireframe());
}

TEST_CASE("A module switch removes the module's passes from the frame and stops its add_passes", "[null]") {
  test::SandboxFixture f;
  REQUIRE(f.open("pavilion", {{"airlight.enabled", "false"}, {"probe.enabled", "false"}}).ok());
  f.render(0);
  auto passes = f.executed_passes();
  CHECK_FALSE(contains(passes, "airlight-resolve"));
  CHECK(contains(passes, "scene-lighting"));  // clear-air lighting: no fog on the surfaces
  CHECK(f.probe->frames_seen == 0);
  CHECK_FALSE(f.session->renderer().module_enabled("airlight"));

  REQUIRE(f.session->parameters().set("airlight.enabled", "true").ok());
  REQUIRE(f.session->parameters().set("probe.enabled", "1").ok());
  f.render(1);
  passes = f.executed_passes();
  CHECK(contains(passes, "airlight-resolve"));
  CHECK(contains(passes, "airlight-surface"));
  CHECK(contains(passes, "scene-lighting"));  // the direct light the fog attenuates
  CHECK(f.probe->frames_seen == 1);
}

TEST_CASE("A module's own parameters of every kind arrive in its add_passes", "[null]") {
  const auto [gain, steps, mirror, mode] = GENERATE(table<std::string, int, std::string, std::string>({
      {"0.5", 1, "false", "flat"}, {"2.25", 17, "true", "ramp"}, {"4", 64, "yes", "wave"}}));
  test::SandboxFixture f;
  REQUIRE(f.open("pavilion", {{"probe.gain", gain},
                              {"probe.steps", std::to_string(steps)},
                              {"probe.mirror", mirror},
                              {"probe.mode", mode}})
              .ok());
  f.render(0);
  REQUIRE(f.probe->last);
  CHECK(f.probe->last->gain == std::stod(gain));
  CHECK(f.probe->last->steps == steps);
  CHECK(f.probe->last->mirror == (mirror != "false"));
  CHECK(f.probe->last->mode == mode);
  // The catalogue reads back the module's own text form.
  CHECK(f.session->parameters().value("probe.mode").value() == mode);
}

TEST_CASE("Rejected --set values name the parameter and the value, with the component's own message", "[null]") {
  struct Case {
    ParameterAssignment set;
    std::string expected;  // the whole message
    sandbox::SandboxErrc code;
  };
  const std::string g_msg = component_message([](scene::ParticipatingMedium& m) { m.g = 1.0f; });
  const std::string kt_msg = component_message([](scene::ParticipatingMedium& m) { m.extinction_per_m = glm::vec3(-1.0f); });
  const std::string albedo_msg = component_message([](scene::ParticipatingMedium& m) { m.albedo = glm::vec3(1.5f); });
  const std::string order_msg = component_message([](scene::ParticipatingMedium& m) { m.legendre_order = 16; });
  using E = sandbox::SandboxErrc;
  const std::vector<Case> cases = {
      {{"medium.gg", "1"}, "--set medium.gg=1: unknown parameter 'medium.gg' (--help lists them)", E::unknown_parameter},
      {{"medium.g", "1"}, "--set medium.g: '1': " + g_msg, E::bad_parameter_value},
      {{"medium.g", "0.995"}, "--set medium.g: '0.995' is not a number in [-0.99, 0.99]", E::bad_parameter_value},
      {{"medium.g", "abc"}, "--set medium.g: 'abc': not a number", E::bad_parameter_value},
      {{"medium.g", "nan"}, "--set medium.g: 'nan': not a number", E::bad_parameter_value},
      {{"medium.kappa_t", "-1"}, "--set medium.kappa_t: '-1': " + kt_msg, E::bad_parameter_value},
      {{"medium.kappa_t", "11"}, "--set medium.kappa_t: '11' is not a number in [0, 10]", E::bad_parameter_value},
      {{"medium.albedo", "1.5"}, "--set medium.albedo: '1.5': " + albedo_msg, E::bad_parameter_value},
      {{"medium.legendre_order", "16"}, "--set medium.legendre_order: '16': " + order_msg, E::bad_parameter_value},
      {{"medium.legendre_order", "8"}, "--set medium.legendre_order: '8' is not an integer in [0, 7]", E::bad_parameter_value},
      {{"medium.legendre_order", "2.5"}, "--set medium.legendre_order: '2.5': not an integer", E::bad_parameter_value},
      {{"medium.phase", "hg"}, "--set medium.phase: 'hg': not one of legendre|exact", E::bad_parameter_value},
      {{"view.exposure", "0"}, "--set view.exposure: '0' is not a number in [0.001, 1e+06]", E::bad_parameter_value},
      {{"view.wireframe", "maybe"}, "--set view.wireframe: 'maybe' is not a boolean (true|false)", E::bad_parameter_value},
      {{"airlight.enabled", ""}, "--set airlight.enabled: '' is not a boolean (true|false)", E::bad_parameter_value},
      {{"probe.steps", "0"}, "--set probe.steps: '0' is not an integer in [1, 64]", E::bad_parameter_value},
      {{"probe.mode", "Flat"}, "--set probe.mode: 'Flat' is not one of flat|ramp|wave", E::bad_parameter_value},
  };
  test::SandboxFixture f;
  REQUIRE(f.open("pavilion").ok());
  auto& params = f.session->parameters();
  std::vector<std::string> before;
  const auto infos = params.infos();
  for (const auto& info : infos) before.push_back(params.value(info.name).value());
  for (const Case& c : cases) {
    INFO(c.set.name << "=" << c.set.value);
    const Status s = params.set(c.set.name, c.set.value);
    REQUIRE_FALSE(s.ok());
    CHECK(s.error().message == c.expected);
    CHECK(s.error().code == sandbox::code(c.code));
    CHECK(sandbox::is_usage_error(s.error().code));
  }
  // Nothing was half-applied.
  for (std::size_t i = 0; i < infos.size(); ++i) CHECK(params.value(infos[i].name).value() == before[i]);
}

TEST_CASE("A bad --set fails the session's creation with the same message", "[null]") {
  test::SandboxFixture f;
  const Status s = f.open("pavilion", {{"medium.g", "0.2"}, {"probe.gain", "5"}});
  REQUIRE_FALSE(s.ok());
  CHECK(s.error().message == "--set probe.gain: '5' is not a number in [0.5, 4]");
}

TEST_CASE("Medium parameters on a scene without a medium are rejected, naming the scene", "[null]") {
  test::SandboxFixture f;
  REQUIRE(f.open("atrium").ok());
  CHECK(f.session->medium() == nullptr);
  const Status s = f.session->parameters().set("medium.g", "0.3");
  REQUIRE_FALSE(s.ok());
  CHECK(s.error().message == "--set medium.g: '0.3': scene 'atrium' has no participating medium");
  CHECK(s.error().code == sandbox::code(sandbox::SandboxErrc::no_parameter_target));
  // The rest still works there.
  CHECK(f.session->parameters().set("view.exposure", "3").ok());
}

TEST_CASE("The --set parsing: NAME=VALUE, the value may be empty or contain '='", "[null]") {
  auto a = sandbox::parse_assignment("probe.mode=ramp");
  REQUIRE(a.ok());
  CHECK(a->name == "probe.mode");
  CHECK(a->value == "ramp");
  auto b = sandbox::parse_assignment("x.y=a=b");
  REQUIRE(b.ok());
  CHECK(b->name == "x.y");
  CHECK(b->value == "a=b");
  for (const char* bad : {"medium.g", "=0.3", ""}) {
    INFO(bad);
    auto r = sandbox::parse_assignment(bad);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().message == std::string("--set: expected NAME=VALUE, got '") + bad + "'");
  }
}

TEST_CASE("The --help list and a session's catalogue are the same parameters", "[null]") {
  auto detached = sandbox::DetachedParameters::create(8.0f);
  REQUIRE(detached.ok());
  test::SandboxFixture f;
  REQUIRE(f.open("pavilion").ok());
  std::set<std::string> from_help, from_session;
  for (const auto& i : (*detached)->catalog().infos()) from_help.insert(i.name);
  for (const auto& i : f.session->parameters().infos()) from_session.insert(i.name);
  // The fixture adds the probe module; the rest must match name for name.
  for (const auto& i : f.probe->parameter_infos()) from_session.erase(i.name);
  from_session.erase("probe.enabled");
  CHECK(from_help == from_session);
  for (const char* n : {"view.exposure", "view.wireframe", "medium.kappa_t", "medium.albedo", "medium.g", "medium.phase",
                        "medium.legendre_order", "airlight.enabled"})
    CHECK(from_help.count(n) == 1);

  // Every parameter appears in the help text with its range and its help line.
  const std::string help = sandbox::parameter_help(f.session->parameters(), {"medium"}, "the scene's");
  for (const auto& i : f.session->parameters().infos()) {
    INFO(i.name);
    CHECK(help.find(i.name + " ") != std::string::npos);
    CHECK(help.find(render::describe_parameter_range(i) + "; " + i.help) != std::string::npos);
  }
  CHECK(help.find("probe.mode") != std::string::npos);
  CHECK(help.find("one of flat|ramp|wave; a choice [flat]") != std::string::npos);
  CHECK(help.find("(legendre mode) [the scene's]") != std::string::npos);
}

TEST_CASE("A module's parameter outside its name prefix or listed twice is refused", "[null]") {
  struct Odd final : render::ParameterSet {
    std::vector<render::ParameterInfo> infos;
    std::vector<render::ParameterInfo> parameter_infos() const override { return infos; }
    std::string parameter_value(std::string_view) const override { return "0"; }
    Status set_parameter(std::string_view, std::string_view) override { return {}; }
  };
  sandbox::ParameterCatalog c;
  Odd a, b;
  a.infos = {{"probe.x", render::ParameterInfo::Kind::number, 0, 1, {}, ""}};
  b.infos = {{"other.y", render::ParameterInfo::Kind::number, 0, 1, {}, ""}};
  REQUIRE(c.add("probe", a, "probe.").ok());
  const Status outside = c.add("probe", b, "probe.");
  REQUIRE_FALSE(outside.ok());
  CHECK(outside.error().message == "parameter 'other.y' of 'probe' does not start with 'probe.'");
  const Status twice = c.add("again", a);
  REQUIRE_FALSE(twice.ok());
  CHECK(twice.error().message == "parameter 'probe.x' of 'again' is listed twice");
  // A module's mistake, not the user's: not a command-line exit.
  CHECK_FALSE(sandbox::is_usage_error(twice.error().code));
}

TEST_CASE("A --set value changes the null device's commands; the same values give the same commands", "[null]") {
  auto frame_hash = [](const std::vector<ParameterAssignment>& sets) {
    test::SandboxFixture f;
    REQUIRE(f.open("pavilion", sets).ok());
    f.device->clear_trace();
    f.render(0);
    return f.device->trace_hash();
  };
  const std::uint64_t plain = frame_hash({});
  const std::uint64_t g = frame_hash({{"medium.g", "0.6"}});
  CHECK(g == frame_hash({{"medium.g", "0.6"}}));
  CHECK(g != plain);
  CHECK(frame_hash({{"view.exposure", "2"}}) != plain);
  CHECK(frame_hash({{"airlight.enabled", "false"}}) != plain);
}
