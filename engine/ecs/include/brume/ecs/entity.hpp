// Entity: an index + generation handle; a handle to a destroyed entity is detected as stale, never aliased.
#pragma once

#include "brume/base/handle.hpp"

namespace brume::ecs {

struct EntityTag {};
using Entity = Handle<EntityTag>;

}  // namespace brume::ecs
