// ImageData and TextureRef: decoded texture images (RGBA8, through stb) and the textures using them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace brume::scene {

struct ImageData {
  std::string name;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint8_t> rgba8;  // width * height * 4, rows top to bottom
};

struct TextureRef {
  std::int32_t image = -1;  // index into SceneData::images
  bool srgb = false;        // base colour and emissive are sRGB-encoded; data textures are linear
};

}  // namespace brume::scene
