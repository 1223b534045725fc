// Error helpers.
#include "brume/base/error.hpp"

namespace brume {

Error Error::with_context(std::string_view where) const {
  return Error{code, fmt::format("{}: {}", where, message)};
}

}  // namespace brume
