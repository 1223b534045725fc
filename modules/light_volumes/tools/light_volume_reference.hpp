// The light-volume subcommand of brume-reference (args without the technique name; exit 0 done, 1 failed, 2 bad input).
#pragma once

#include <ostream>
#include <span>
#include <string_view>

namespace brume::light_volumes {

int run_light_volume_reference(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

}  // namespace brume::light_volumes
