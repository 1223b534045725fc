// validate_frame_view: the boundary check of a FrameView that a host filled from its own ECS.
//
// extract_frame validates each component as it copies it; a host that fills the columns itself
// bypasses that, so the renderer runs this check on every FrameView it is given. Each column row
// is checked as the component it stands for (the same scene::validate and the same messages),
// prefixed with the column and row ("FrameView.spot_lights[2]: SpotLight.range_m = -1: ...").
// Columns stored in another form than the component (cosines, unit directions, matrices) get
// their own messages naming the column.
#pragma once

#include <cstddef>

#include "brume/base/error.hpp"
#include "brume/render/frame_view.hpp"

namespace brume::render {

// `mesh_count` is the GpuScene's mesh count: every draw must name one of its meshes.
[[nodiscard]] Status validate_frame_view(const FrameView& view, std::size_t mesh_count);

}  // namespace brume::render
