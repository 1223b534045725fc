// GpuScene: the scene's meshes and materials uploaded once to the device, addressed by mesh index.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/rhi/device.hpp"
#include "brume/scene/scene_data.hpp"

namespace brume::render {

// Phong parameters the airlight technique's surface model uses (Hong et al. Eq. 7: kd cos + ks cos^n),
// derived from glTF metallic-roughness: kd = base (1 - metallic), ks = mix(0.04, base, metallic)
// scaled by (1 - roughness), n = 2 / roughness^4 - 2 (the Blinn-Phong exponent of GGX's alpha =
// roughness^2), clamped to [1, 512].
struct PhongMaterial {
  glm::vec3 kd{0.8f};
  glm::vec3 ks{0.0f};
  float shininess = 1.0f;
  glm::vec3 emission{0.0f};  // W/(sr m^2): glTF's emissive factor read as radiance
};
[[nodiscard]] PhongMaterial phong_from_metallic_roughness(const scene::Material& m);

struct GpuPrimitive {
  rhi::BufferHandle vertices;  // interleaved position (float3) + normal (float3), 24 B per vertex
  rhi::BufferHandle indices;   // uint32
  std::uint32_t index_count = 0;
  PhongMaterial material;
  std::int32_t translucent = -1;  // index into GpuScene::translucent_materials(), -1 = opaque
};

struct GpuMesh {
  std::vector<GpuPrimitive> primitives;
  // Object-space bounds of every primitive's positions (metres; min > max when the mesh is empty),
  // for modules whose volumes follow an object (LpvVolume) without reading SceneData.
  glm::vec3 bounds_min_m{0.0f};
  glm::vec3 bounds_max_m{-1.0f};
};

// A material with subsurface parameters, as the G-buffer's surface id names it (gbuffer_surface.hpp).
struct GpuTranslucentMaterial {
  scene::TranslucentMaterial params;
  std::uint32_t scene_material = 0;  // index into SceneData::materials
  PhongMaterial surface;             // the same material's Phong terms (what the G-buffer holds)
  // A copy of SceneData::grids[params.density_grid], the per-position scale of sigma_a and sigma_s'
  // over the box of each object drawn with this material; empty (size 0) when homogeneous.
  scene::DensityGrid density;
};

class GpuScene {
 public:
  static constexpr std::uint32_t kVertexStride = 24;

  // Uploads every mesh of `scene`; the device must outlive the GpuScene's release().
  [[nodiscard]] Status upload(rhi::Device& device, const scene::SceneData& scene);
  void release(rhi::Device& device);
  // Swaps mesh `mesh_index` for `mesh` (an animated surface rebuilt for this frame): its buffers,
  // bounds and triangle count, with the materials upload() saw. The new buffers are made before the
  // old are destroyed, so on an error the scene is unchanged. The old buffers may be destroyed while
  // a frame still reads them: GL keeps a deleted buffer alive until its draws finish, and the null
  // device has finished every frame by the time render() returns.
  [[nodiscard]] Status replace_mesh(rhi::Device& device, std::size_t mesh_index, const scene::MeshData& mesh);

  [[nodiscard]] const std::vector<GpuMesh>& meshes() const { return meshes_; }
  [[nodiscard]] std::uint64_t triangle_count() const { return triangles_; }
  // One entry per SceneData material that has `translucent`, in material order.
  [[nodiscard]] const std::vector<GpuTranslucentMaterial>& translucent_materials() const { return translucent_; }

 private:
  Result<GpuMesh> upload_mesh(rhi::Device& device, std::size_t mesh_index, const scene::MeshData& src) const;
  static void destroy_mesh(rhi::Device& device, GpuMesh& mesh);

  std::vector<GpuMesh> meshes_;
  std::vector<GpuTranslucentMaterial> translucent_;
  // Per SceneData material, kept for replace_mesh: its Phong terms and translucent entry (-1 = none).
  std::vector<PhongMaterial> material_phong_;
  std::vector<std::int32_t> translucent_of_material_;
  std::uint64_t triangles_ = 0;
};

}  // namespace brume::render
