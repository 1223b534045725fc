// Names and descriptions of the RHI error catalogue, expanded from the X-macro.
#include "brume/rhi/errors.hpp"

#include <array>

namespace brume::rhi {

namespace {
constexpr std::array kAllCodes = {
#define BRUME_RHI_X(name, code, description) ErrorCode::name,
    BRUME_RHI_ERRORS(BRUME_RHI_X)
#undef BRUME_RHI_X
};
}  // namespace

std::string_view to_string(ErrorCode code) {
  switch (code) {
#define BRUME_RHI_X(name, value, description) \
  case ErrorCode::name:                       \
    return #name;
    BRUME_RHI_ERRORS(BRUME_RHI_X)
#undef BRUME_RHI_X
  }
  return "unknown";
}

std::string_view description(ErrorCode code) {
  switch (code) {
#define BRUME_RHI_X(name, value, text) \
  case ErrorCode::name:                \
    return text;
    BRUME_RHI_ERRORS(BRUME_RHI_X)
#undef BRUME_RHI_X
  }
  return "unknown RHI error code";
}

std::span<const ErrorCode> all_error_codes() { return kAllCodes; }

}  // namespace brume::rhi
