// FNV-1a 64: the hash of traces and of inline data inside them (stable across platforms and runs).
#include "brume/rhi/null/null_device.hpp"

namespace brume::rhi {

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t seed) {
  std::uint64_t h = seed;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

}  // namespace brume::rhi
