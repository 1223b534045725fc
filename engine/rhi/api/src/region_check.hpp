// Texture region checks shared by the transfer and command validators.
#pragma once

#include <string_view>

#include "brume/rhi/device.hpp"

namespace brume::rhi::detail {

// Checks `region` against texture `h` (alive); on success `out` is the region with zero extents resolved.
Status check_region(const Device& dev, TextureHandle h, const TextureRegion& region, std::string_view where,
                    TextureRegion& out);

}  // namespace brume::rhi::detail
