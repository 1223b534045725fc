// Mesh upload: one vertex and one index buffer per primitive (scenes here are small; batching can come later).
#include "brume/render/gpu_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/common.hpp>

#include "brume/render/gbuffer_surface.hpp"
#include "brume/render/render_error.hpp"

namespace brume::render {

PhongMaterial phong_from_metallic_roughness(const scene::Material& m) {
  PhongMaterial p;
  const glm::vec3 base(m.base_color_factor);
  const float metallic = std::clamp(m.metallic_factor, 0.0f, 1.0f);
  const float rough = std::clamp(m.roughness_factor, 0.02f, 1.0f);
  p.kd = base * (1.0f - metallic);
  p.ks = (glm::vec3(0.04f) * (1.0f - metallic) + base * metallic) * (1.0f - rough);
  p.shininess = std::clamp(2.0f / (rough * rough * rough * rough) - 2.0f, 1.0f, 512.0f);
  p.emission = m.emissive_factor;
  return p;
}

Status GpuScene::upload(rhi::Device& device, const scene::SceneData& scene) {
  release(device);
  // Which translucent entry each material is, so primitives can carry it into the G-buffer.
  std::vector<std::int32_t> translucent_of_material(scene.materials.size(), -1);
  for (std::size_t m = 0; m < scene.materials.size(); ++m) {
    if (!scene.materials[m].translucent) continue;
    if (translucent_.size() >= kMaxTranslucentMaterials)
      return make_error(RenderErrc::invalid_desc, "materials[{}]: more than {} translucent materials (the G-buffer surface id's range)",
                        m, kMaxTranslucentMaterials);
    translucent_of_material[m] = static_cast<std::int32_t>(translucent_.size());
    const scene::TranslucentMaterial& t = *scene.materials[m].translucent;
    scene::DensityGrid density;
    if (t.density_grid >= 0) {
      if (static_cast<std::size_t>(t.density_grid) >= scene.grids.size())
        return make_error(RenderErrc::invalid_desc, "materials[{}].translucent.density_grid = {}: the scene has {} grids", m,
                          t.density_grid, scene.grids.size());
      density = scene.grids[static_cast<std::size_t>(t.density_grid)];
      if (Status v = scene::validate(density); !v)
        return make_error(RenderErrc::invalid_desc, "materials[{}].translucent.density_grid = {}: {}", m, t.density_grid,
                          v.error().message);
    }
    translucent_.push_back({t, static_cast<std::uint32_t>(m), phong_from_metallic_roughness(scene.materials[m]), std::move(density)});
  }
  for (const scene::Material& m : scene.materials) material_phong_.push_back(phong_from_metallic_roughness(m));
  translucent_of_material_ = std::move(translucent_of_material);
  meshes_.reserve(scene.meshes.size());
  for (std::size_t mi = 0; mi < scene.meshes.size(); ++mi) {
    auto mesh = upload_mesh(device, mi, scene.meshes[mi]);
    BRUME_TRY(mesh);
    for (const GpuPrimitive& p : mesh->primitives) triangles_ += p.index_count / 3;
    meshes_.push_back(std::move(mesh).value());
  }
  return {};
}

Result<GpuMesh> GpuScene::upload_mesh(rhi::Device& device, std::size_t mi, const scene::MeshData& src) const {
  GpuMesh mesh;
  bool any_position = false;
  for (std::size_t pi = 0; pi < src.primitives.size(); ++pi) {
    const scene::Primitive& p = src.primitives[pi];
    if (p.indices.empty() || p.positions.empty()) continue;
    std::vector<float> interleaved(p.positions.size() * 6);
    for (std::size_t v = 0; v < p.positions.size(); ++v) {
      const glm::vec3 n = v < p.normals.size() ? p.normals[v] : glm::vec3(0, 1, 0);
      std::memcpy(&interleaved[v * 6], &p.positions[v], 12);
      std::memcpy(&interleaved[v * 6 + 3], &n, 12);
    }
    const std::string name = fmt::format("mesh{}-prim{}", mi, pi);
    auto vb = device.create_buffer({.name = name + "-vertices",
                                    .size = interleaved.size() * sizeof(float),
                                    .usage = rhi::BufferUsage::vertex,
                                    .initial_data = std::as_bytes(std::span(interleaved))});
    if (!vb) {
      destroy_mesh(device, mesh);
      return vb.error().with_context(fmt::format("meshes[{}].primitives[{}]", mi, pi));
    }
    auto ib = device.create_buffer({.name = name + "-indices",
                                    .size = p.indices.size() * sizeof(std::uint32_t),
                                    .usage = rhi::BufferUsage::index,
                                    .initial_data = std::as_bytes(std::span(p.indices))});
    if (!ib) {
      (void)device.destroy(*vb);
      destroy_mesh(device, mesh);
      return ib.error().with_context(fmt::format("meshes[{}].primitives[{}]", mi, pi));
    }
    GpuPrimitive gp;
    gp.vertices = *vb;
    gp.indices = *ib;
    gp.index_count = static_cast<std::uint32_t>(p.indices.size());
    if (p.material >= 0 && static_cast<std::size_t>(p.material) < material_phong_.size()) {
      gp.material = material_phong_[static_cast<std::size_t>(p.material)];
      gp.translucent = translucent_of_material_[static_cast<std::size_t>(p.material)];
    }
    for (const glm::vec3& v : p.positions) {
      mesh.bounds_min_m = any_position ? glm::min(mesh.bounds_min_m, v) : v;
      mesh.bounds_max_m = any_position ? glm::max(mesh.bounds_max_m, v) : v;
      any_position = true;
    }
    mesh.primitives.push_back(gp);
  }
  return mesh;
}

void GpuScene::destroy_mesh(rhi::Device& device, GpuMesh& mesh) {
  for (auto& p : mesh.primitives) {
    (void)device.destroy(p.vertices);
    (void)device.destroy(p.indices);
  }
  mesh.primitives.clear();
}

Status GpuScene::replace_mesh(rhi::Device& device, std::size_t mesh_index, const scene::MeshData& mesh) {
  if (mesh_index >= meshes_.size())
    return make_error(RenderErrc::invalid_desc, "GpuScene::replace_mesh: mesh index {} (the scene has {} meshes)", mesh_index,
                      meshes_.size());
  for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi)
    if (Status v = scene::validate(mesh.primitives[pi]); !v)
      return v.error().with_context(fmt::format("GpuScene::replace_mesh: meshes[{}] ('{}').primitives[{}]", mesh_index, mesh.name, pi));
  auto fresh = upload_mesh(device, mesh_index, mesh);
  BRUME_TRY(fresh);
  GpuMesh& old = meshes_[mesh_index];
  for (const GpuPrimitive& p : old.primitives) triangles_ -= p.index_count / 3;
  destroy_mesh(device, old);
  old = std::move(fresh).value();
  for (const GpuPrimitive& p : old.primitives) triangles_ += p.index_count / 3;
  return {};
}

void GpuScene::release(rhi::Device& device) {
  for (auto& m : meshes_) destroy_mesh(device, m);
  meshes_.clear();
  translucent_.clear();
  material_phong_.clear();
  translucent_of_material_.clear();
  triangles_ = 0;
}

}  // namespace brume::render
