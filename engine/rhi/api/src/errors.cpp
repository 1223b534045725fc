// Names and descriptions of the RHI error catalogue, read from the catalogue's entries.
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

std::string_view to_string(ErrorCode code) { return error_name(code); }
std::string_view description(ErrorCode code) { return error_description(code); }
std::span<const ErrorCode> all_error_codes() { return kAllCodes; }

}  // namespace brume::rhi
