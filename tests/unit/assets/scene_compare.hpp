// Field-by-field exact comparison of two SceneData (round-trip tests: floats must match bit for bit).
#pragma once

#include <catch2/catch.hpp>

#include "brume/scene/scene_data.hpp"

namespace brume::test {

inline void check_same_translucent(const scene::TranslucentMaterial& a, const scene::TranslucentMaterial& b) {
  CHECK(a.transmission == b.transmission);
  CHECK(a.ior == b.ior);
  CHECK(a.thickness_m == b.thickness_m);
  CHECK(a.attenuation_distance_m == b.attenuation_distance_m);
  CHECK(a.attenuation_color == b.attenuation_color);
  CHECK(a.sigma_a_per_m == b.sigma_a_per_m);
  CHECK(a.sigma_s_reduced_per_m == b.sigma_s_reduced_per_m);
  CHECK(a.g == b.g);
  CHECK(a.density_grid == b.density_grid);
}

inline void check_same_scene(const scene::SceneData& a, const scene::SceneData& b) {
  using namespace brume::scene;
  CHECK(a.name == b.name);
  REQUIRE(a.meshes.size() == b.meshes.size());
  for (std::size_t m = 0; m < a.meshes.size(); ++m) {
    INFO("mesh " << m);
    CHECK(a.meshes[m].name == b.meshes[m].name);
    REQUIRE(a.meshes[m].primitives.size() == b.meshes[m].primitives.size());
    for (std::size_t p = 0; p < a.meshes[m].primitives.size(); ++p) {
      const Primitive& x = a.meshes[m].primitives[p];
      const Primitive& y = b.meshes[m].primitives[p];
      CHECK(x.positions == y.positions);
      CHECK(x.normals == y.normals);
      CHECK(x.tangents == y.tangents);
      CHECK(x.uvs == y.uvs);
      CHECK(x.indices == y.indices);
      CHECK(x.material == y.material);
    }
  }
  REQUIRE(a.materials.size() == b.materials.size());
  for (std::size_t i = 0; i < a.materials.size(); ++i) {
    INFO("material " << i);
    const Material& x = a.materials[i];
    const Material& y = b.materials[i];
    CHECK(x.name == y.name);
    CHECK(x.base_color_factor == y.base_color_factor);
    CHECK(x.metallic_factor == y.metallic_factor);
    CHECK(x.roughness_factor == y.roughness_factor);
    CHECK(x.emissive_factor == y.emissive_factor);
    CHECK(x.base_color_texture == y.base_color_texture);
    CHECK(x.metallic_roughness_texture == y.metallic_roughness_texture);
    CHECK(x.normal_texture == y.normal_texture);
    CHECK(x.occlusion_texture == y.occlusion_texture);
    CHECK(x.emissive_texture == y.emissive_texture);
    CHECK(x.alpha_mode == y.alpha_mode);
    // glTF gives alphaCutoff a meaning only in MASK mode, and the writer stores it only there.
    if (x.alpha_mode == scene::AlphaMode::mask) CHECK(x.alpha_cutoff == y.alpha_cutoff);
    CHECK(x.double_sided == y.double_sided);
    REQUIRE(x.translucent.has_value() == y.translucent.has_value());
    if (x.translucent) check_same_translucent(*x.translucent, *y.translucent);
  }
  REQUIRE(a.textures.size() == b.textures.size());
  for (std::size_t i = 0; i < a.textures.size(); ++i) {
    CHECK(a.textures[i].image == b.textures[i].image);
    CHECK(a.textures[i].srgb == b.textures[i].srgb);
  }
  REQUIRE(a.images.size() == b.images.size());
  for (std::size_t i = 0; i < a.images.size(); ++i) {
    CHECK(a.images[i].name == b.images[i].name);
    CHECK(a.images[i].width == b.images[i].width);
    CHECK(a.images[i].height == b.images[i].height);
    CHECK(a.images[i].rgba8 == b.images[i].rgba8);
  }
  REQUIRE(a.lights.size() == b.lights.size());
  for (std::size_t i = 0; i < a.lights.size(); ++i) {
    INFO("light " << i);
    CHECK(a.lights[i].name == b.lights[i].name);
    REQUIRE(a.lights[i].value.index() == b.lights[i].value.index());
    const auto shadow = [](const scene::Light& l) { return std::visit([](const auto& x) { return x.shadow; }, l.value); };
    CHECK(shadow(a.lights[i]).enabled == shadow(b.lights[i]).enabled);
    if (shadow(a.lights[i]).enabled) CHECK(shadow(a.lights[i]).resolution == shadow(b.lights[i]).resolution);
    if (const auto* p = std::get_if<PointLight>(&a.lights[i].value)) {
      const auto& q = std::get<PointLight>(b.lights[i].value);
      CHECK(p->intensity_w_per_sr == q.intensity_w_per_sr);
      CHECK(p->range_m == q.range_m);
    } else if (const auto* s = std::get_if<SpotLight>(&a.lights[i].value)) {
      const auto& t = std::get<SpotLight>(b.lights[i].value);
      CHECK(s->intensity_w_per_sr == t.intensity_w_per_sr);
      CHECK(s->range_m == t.range_m);
      CHECK(s->inner_cone_rad == t.inner_cone_rad);
      CHECK(s->outer_cone_rad == t.outer_cone_rad);
    } else {
      const auto& d = std::get<DirectionalLight>(a.lights[i].value);
      const auto& e = std::get<DirectionalLight>(b.lights[i].value);
      CHECK(d.irradiance_w_per_m2 == e.irradiance_w_per_m2);
      CHECK(d.angular_radius_rad == e.angular_radius_rad);
    }
  }
  REQUIRE(a.cameras.size() == b.cameras.size());
  for (std::size_t i = 0; i < a.cameras.size(); ++i) {
    CHECK(a.cameras[i].vertical_fov_rad == b.cameras[i].vertical_fov_rad);
    CHECK(a.cameras[i].near_m == b.cameras[i].near_m);
    CHECK(a.cameras[i].far_m == b.cameras[i].far_m);
    CHECK(a.cameras[i].aspect_ratio == b.cameras[i].aspect_ratio);
  }
  REQUIRE(a.media.size() == b.media.size());
  for (std::size_t i = 0; i < a.media.size(); ++i) {
    const auto& x = a.media[i];
    const auto& y = b.media[i];
    CHECK(x.extinction_per_m == y.extinction_per_m);
    CHECK(x.albedo == y.albedo);
    CHECK(x.g == y.g);
    CHECK(x.phase_mode == y.phase_mode);
    CHECK(x.legendre_order == y.legendre_order);
    CHECK(x.bounded == y.bounded);
    if (x.bounded) {
      CHECK(x.bounds_min_m == y.bounds_min_m);
      CHECK(x.bounds_max_m == y.bounds_max_m);
    }
  }
  REQUIRE(a.lpv_volumes.size() == b.lpv_volumes.size());
  for (std::size_t i = 0; i < a.lpv_volumes.size(); ++i) {
    CHECK(a.lpv_volumes[i].bounds_min_m == b.lpv_volumes[i].bounds_min_m);
    CHECK(a.lpv_volumes[i].bounds_max_m == b.lpv_volumes[i].bounds_max_m);
    for (int k = 0; k < 3; ++k) CHECK(a.lpv_volumes[i].resolution[k] == b.lpv_volumes[i].resolution[k]);
    CHECK(a.lpv_volumes[i].propagation_iterations == b.lpv_volumes[i].propagation_iterations);
    CHECK(a.lpv_volumes[i].bounds_mode == b.lpv_volumes[i].bounds_mode);
    CHECK(a.lpv_volumes[i].follow_margin_cells == b.lpv_volumes[i].follow_margin_cells);
  }
  REQUIRE(a.cloud_volumes.size() == b.cloud_volumes.size());
  for (std::size_t i = 0; i < a.cloud_volumes.size(); ++i) {
    CHECK(a.cloud_volumes[i].bounds_min_m == b.cloud_volumes[i].bounds_min_m);
    CHECK(a.cloud_volumes[i].bounds_max_m == b.cloud_volumes[i].bounds_max_m);
    CHECK(a.cloud_volumes[i].density_grid == b.cloud_volumes[i].density_grid);
    CHECK(a.cloud_volumes[i].extinction_per_m == b.cloud_volumes[i].extinction_per_m);
    CHECK(a.cloud_volumes[i].albedo == b.cloud_volumes[i].albedo);
    CHECK(a.cloud_volumes[i].g == b.cloud_volumes[i].g);
  }
  REQUIRE(a.grids.size() == b.grids.size());
  for (std::size_t i = 0; i < a.grids.size(); ++i) {
    CHECK(a.grids[i].name == b.grids[i].name);
    for (int k = 0; k < 3; ++k) CHECK(a.grids[i].size[k] == b.grids[i].size[k]);
    CHECK(a.grids[i].values == b.grids[i].values);
  }
  REQUIRE(a.sky.has_value() == b.sky.has_value());
  if (a.sky) {
    CHECK(a.sky->zenith_radiance_w_per_m2_sr == b.sky->zenith_radiance_w_per_m2_sr);
    CHECK(a.sky->horizon_radiance_w_per_m2_sr == b.sky->horizon_radiance_w_per_m2_sr);
  }
  REQUIRE(a.nodes.size() == b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    INFO("node " << i);
    const Node& x = a.nodes[i];
    const Node& y = b.nodes[i];
    CHECK(x.name == y.name);
    CHECK(x.parent == y.parent);
    CHECK(x.local.translation_m == y.local.translation_m);
    CHECK(x.local.rotation == y.local.rotation);
    CHECK(x.local.scale == y.local.scale);
    CHECK(x.mesh == y.mesh);
    CHECK(x.camera == y.camera);
    CHECK(x.light == y.light);
  }
}

}  // namespace brume::test
