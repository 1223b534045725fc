// The clear-air iteration of three colour channels at once (one viewing cube per border voxel for
// all channels) against each channel iterated on its own (a cube per channel): the channels'
// arithmetic is the same operations on the same numbers, so every field must match bit for bit,
// for any thread count; and channels whose masks differ cannot share cubes.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <array>
#include <vector>

#include "brume/clouds/cloud_clear_air.hpp"
#include "brume/clouds/incident_radiance.hpp"
#include "brume/jobs/job_system.hpp"

using namespace brume::clouds;

namespace {

// Two slabs across x facing each other over a gap of clear voxels (y = 2..5), lit from above
// at a slant so the border cubes see both slabs' faces and the sides.
CloudMedium facing_slabs() {
  CloudMedium m;
  m.size = {8, 10, 6};
  m.spacing_m = glm::dvec3(1.0);
  m.extinction.assign(m.voxel_count(), 0.0f);
  for (std::uint32_t z = 0; z < m.size[2]; ++z)
    for (std::uint32_t y = 0; y < m.size[1]; ++y)
      for (std::uint32_t x = 0; x < m.size[0]; ++x)
        if ((y >= 6 && y < 8) || y < 2) m.extinction[m.index(x, y, z)] = 2.0f + 0.25f * static_cast<float>(x % 3);
  m.albedo = 0.95;
  m.g = 0.8;
  return m;
}

// Three channels that differ in sun and sky (a reddish sun, a bluish sky).
std::array<CloudLighting, 3> rgb_lighting() {
  std::array<CloudLighting, 3> l{};
  const double sun[3] = {1.2, 1.0, 0.7}, zenith[3] = {0.05, 0.1, 0.3}, horizon[3] = {0.1, 0.15, 0.2};
  for (std::size_t c = 0; c < 3; ++c) {
    l[c].sun_travel = glm::normalize(glm::dvec3(0.3, -1.0, 0.2));
    l[c].sun_irradiance = sun[c];
    l[c].sky_zenith = zenith[c];
    l[c].sky_horizon = horizon[c];
  }
  return l;
}

CloudBakeSettings two_iterations() {
  CloudBakeSettings s;
  s.clear_air_iterations = 2;
  s.clear_air_cube_subcells = 2;
  return s;
}

// The first solve of each channel from one shared walk (as bake_cloud_frame does it).
struct FirstSolves {
  std::vector<IncidentRadiance> direct;
  std::vector<CloudBake> bakes;
};

FirstSolves first_solves(const CloudMedium& m, const std::array<CloudLighting, 3>& l, const CloudBakeSettings& s) {
  auto incident = compute_incident_radiance_channels(transport_medium(m, s), l, s.incident, {});
  REQUIRE(incident.ok());
  FirstSolves f;
  for (std::size_t c = 0; c < 3; ++c) {
    f.direct.push_back((*incident)[c]);
    auto bake = bake_cloud_from_incident(m, std::move((*incident)[c]), s, nullptr);
    REQUIRE(bake.ok());
    f.bakes.push_back(std::move(*bake));
  }
  return f;
}

// Each channel iterated on its own: its own cubes, rendered once per channel.
std::vector<CloudBake> per_channel(const CloudMedium& m, const std::array<CloudLighting, 3>& l, const FirstSolves& f,
                                   const CloudBakeSettings& s) {
  std::vector<CloudBake> out;
  for (std::size_t c = 0; c < 3; ++c) {
    auto iterated = iterate_clear_air(m, l[c], f.direct[c], f.bakes[c], s, nullptr);
    REQUIRE(iterated.ok());
    out.push_back(std::move(*iterated));
  }
  return out;
}

bool same_vec3(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].z != b[i].z) return false;
  return true;
}

}  // namespace

TEST_CASE("Clouds clear air: one cube per border voxel for three channels equals a cube per channel, bit for bit", "[null]") {
  const CloudMedium m = facing_slabs();
  const auto l = rgb_lighting();
  const CloudBakeSettings s = two_iterations();
  const FirstSolves first = first_solves(m, l, s);
  const std::vector<CloudBake> old = per_channel(m, l, first, s);
  // The iteration must do something here, or the comparison proves nothing: the cloud gains
  // light across the gap, and the channels differ.
  double gained = 0.0;
  for (std::size_t i = 0; i < m.voxel_count(); ++i) gained += old[0].i0[i] - first.bakes[0].i0[i];
  CHECK(gained > 0.0);
  CHECK(old[0].i0 != old[2].i0);
  REQUIRE(old[0].border_voxels > 0);

  for (const std::uint32_t workers : {0u, 1u, 3u}) {
    INFO("workers " << workers);
    brume::jobs::JobSystem js({.worker_threads = workers});
    auto joint = iterate_clear_air_channels(m, l, first.direct, first.bakes, s, workers ? &js : nullptr);
    REQUIRE(joint.ok());
    REQUIRE(joint->size() == 3);
    for (std::size_t c = 0; c < 3; ++c) {
      INFO("channel " << c);
      const CloudBake& b = (*joint)[c];
      CHECK(b.border_voxels == old[c].border_voxels);
      CHECK(b.i0 == old[c].i0);
      CHECK(same_vec3(b.flux, old[c].flux));
      CHECK(b.incident.q0 == old[c].incident.q0);
      CHECK(same_vec3(b.incident.q1, old[c].incident.q1));
      CHECK(b.clear_air_cycles == old[c].clear_air_cycles);
    }
  }
}

TEST_CASE("Clouds clear air: the shared-cube sources equal each channel's own, and mismatched channels are refused", "[null]") {
  const CloudMedium m = facing_slabs();
  const auto l = rgb_lighting();
  const std::vector<CloudBake> bakes = first_solves(m, l, CloudBakeSettings{}).bakes;
  auto shared = clear_air_sources(m, l, bakes, 1);
  REQUIRE(shared.ok());
  REQUIRE(shared->size() == 3);
  for (std::size_t c = 0; c < 3; ++c) {
    auto own = clear_air_source(m, l[c], bakes[c], 1);
    REQUIRE(own.ok());
    CHECK((*shared)[c].q0 == own->q0);
    CHECK(same_vec3((*shared)[c].q1, own->q1));
  }

  std::vector<CloudBake> odd = bakes;
  odd[2].dense[0] = odd[2].dense[0] ? 0 : 1;
  CHECK_THAT(clear_air_sources(m, l, odd, 1).error().message, Catch::Contains("channel 2"));
  CHECK_THAT(clear_air_sources(m, std::span<const CloudLighting>(l.data(), 2), bakes, 1).error().message,
             Catch::Contains("lightings"));
  CHECK_THAT(clear_air_sources(m, {}, std::span<const CloudBake>(), 1).error().message, Catch::Contains("1..3"));
}
