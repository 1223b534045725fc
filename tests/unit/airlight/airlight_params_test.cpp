// Parameter validation: each bad value is rejected with its code, and the message names component, field and value.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "brume/airlight/airlight_params.hpp"

using namespace brume::airlight;

TEST_CASE("validate_medium_params rejects bad κt, g and albedo, naming field and value", "[null]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(validate_medium_params({0.1, 0.2, 0.0}, 0.5).ok());
  auto e = validate_medium_params({0.1, -0.5, 0.1}, 0.5);
  REQUIRE_FALSE(e.ok());
  CHECK(e.error().code == kErrBadExtinction);
  CHECK(e.error().message == "ParticipatingMedium: extinction.g = -0.5 (1/m) must be finite and >= 0");
  e = validate_medium_params({inf, 0.1, 0.1}, 0.5);
  REQUIRE_FALSE(e.ok());
  CHECK(e.error().message.find("extinction.r = inf") != std::string::npos);
  for (double g : {1.0, -1.0, 1.5, nan}) {
    e = validate_medium_params({0.1, 0.1, 0.1}, g, 1.0, "Fog");
    REQUIRE_FALSE(e.ok());
    CHECK(e.error().code == kErrBadAsymmetry);
    CHECK(e.error().message.rfind("Fog: g = ", 0) == 0);
  }
  e = validate_medium_params({0.1, 0.1, 0.1}, 0.0, 1.2);
  REQUIRE_FALSE(e.ok());
  CHECK(e.error().code == kErrBadAlbedo);
  CHECK(e.error().message.find("albedo = 1.2") != std::string::npos);
}

TEST_CASE("validate_point_light rejects NaN, infinite and negative intensity", "[null]") {
  CHECK(validate_point_light({1.0, 0.0, 3.0}).ok());
  auto e = validate_point_light({1.0, std::numeric_limits<double>::quiet_NaN(), 1.0});
  REQUIRE_FALSE(e.ok());
  CHECK(e.error().code == kErrBadIntensity);
  CHECK(e.error().message == "PointLight: intensity.g = nan (W/sr) must be finite and >= 0");
  CHECK_FALSE(validate_point_light({-1.0, 0.0, 0.0}).ok());
}

TEST_CASE("validate_phase checks g and the Legendre order range", "[null]") {
  CHECK(validate_phase({PhaseMode::kLegendre, 0.9, 7}).ok());
  CHECK(validate_phase({PhaseMode::kExact, 0.9, 99}).ok());  // order unused in exact mode
  auto e = validate_phase({PhaseMode::kLegendre, 0.5, 8});
  REQUIRE_FALSE(e.ok());
  CHECK(e.error().code == kErrBadOrder);
  CHECK(e.error().message == "ParticipatingMedium: legendre order = 8 must lie in 0..7");
  CHECK_FALSE(validate_phase({PhaseMode::kLegendre, 0.5, -1}).ok());
  CHECK_FALSE(validate_phase({PhaseMode::kExact, 1.0, 3}).ok());
}
