// Reads a compute shader's `layout(local_size_x = N, ...) in;` when the ShaderDesc does not give it.
#pragma once

#include <optional>
#include <string_view>

#include "brume/rhi/cpu_kernel.hpp"

namespace brume::rhi::detail {

// nullopt when the layout is missing or uses anything but literal numbers.
std::optional<Uint3> parse_local_size(std::string_view source);

}  // namespace brume::rhi::detail
