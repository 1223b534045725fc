// libFuzzer target: any bytes into the glTF loader must give a scene or an Error, never a crash.
#include <cstddef>
#include <cstdint>

#include "brume/assets/gltf_loader.hpp"
#include "brume/base/log.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = [] {
    brume::set_log_level(brume::LogLevel::off);
    return true;
  }();
  (void)quiet;
  // No base directory: external URIs are reported missing instead of reading the file system.
  auto scene = brume::assets::load_gltf_from_memory({data, size}, "fuzz", {});
  (void)scene;
  return 0;
}
