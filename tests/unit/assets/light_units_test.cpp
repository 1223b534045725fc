// KHR_lights_punctual units: 683 cd of white light is 1 W/sr, and export/import of any float
// radiometric triple is exact (the converter's documented guarantee).
#include <catch2/catch.hpp>
#include <cstdint>

#include "brume/assets/light_units.hpp"

using namespace brume::assets;

TEST_CASE("683 lm/W links candela and W/sr", "[null][assets]") {
  const double white[3] = {1.0, 1.0, 1.0};
  CHECK(gltf_to_radiometric(white, 683.0) == glm::vec3(1.0f));
  const double warm[3] = {1.0, 0.5, 0.25};
  // 1366 cd = 2 W/sr at full colour; the other channels scale with the colour.
  CHECK(gltf_to_radiometric(warm, 1366.0) == glm::vec3(2.0f, 1.0f, 0.5f));
}

TEST_CASE("radiometric -> glTF -> radiometric is the identity on floats", "[null][assets]") {
  std::uint64_t state = 12345;
  auto next = [&]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<float>(state >> 40) / 16777216.0f;
  };
  for (int i = 0; i < 100000; ++i) {
    const glm::vec3 v(next() * 50.0f, next() * 1e-3f, next() * 7.0f);
    double colour[3], photometric = 0.0;
    radiometric_to_gltf(v, colour, &photometric);
    CHECK(std::max({colour[0], colour[1], colour[2]}) == 1.0);  // glTF colours are normalised
    REQUIRE(gltf_to_radiometric(colour, photometric) == v);
  }
  double colour[3], photometric = 1.0;
  radiometric_to_gltf(glm::vec3(0.0f), colour, &photometric);
  CHECK(photometric == 0.0);
  CHECK(gltf_to_radiometric(colour, photometric) == glm::vec3(0.0f));
}
