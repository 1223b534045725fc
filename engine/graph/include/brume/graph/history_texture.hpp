// HistoryTexture: the two handles (last frame's output, this frame's target) of a ping-ponged temporal texture.
#pragma once

#include "brume/graph/resource_handle.hpp"

namespace brume::graph {

// A temporal resource that persists across frames as two ping-ponged textures: `previous`
// holds what the last frame wrote into its `current` (readable as is), `current` must be
// written this frame (reading it first is kReadBeforeWrite). previous_valid is false on the
// first frame, after a resize, and when last frame's writer did not run: reset the effect.
struct HistoryTexture {
  TextureHandle previous;
  TextureHandle current;
  bool previous_valid = false;
};

}  // namespace brume::graph
