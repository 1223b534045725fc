// The sandbox's name for the figure kit's canvas (tools/figure_kit), which the frame-time plot and PNG capture use.
#pragma once

#include "brume/figure_kit/canvas.hpp"

namespace brume::sandbox {
using figure_kit::Canvas;
using figure_kit::Rgba8;
using figure_kit::write_png_rgba8;
}  // namespace brume::sandbox
