// The error-catalogue mechanism every library uses (brume/base/error_catalogue.hpp, error_ranges.hpp).
//
// Facts checked: the ranges table gives each code at most one owner and none to 0; a catalogue
// whose code leaves its library's range, or repeats, is rejected; names and descriptions come from
// the one X-macro; make_error cannot be called without a code.
#include <catch2/catch.hpp>
#include <string_view>

#include "brume/base/error.hpp"
#include "brume/rhi/errors.hpp"

using namespace brume;

namespace {

template <class... Args>
concept MakeErrorWithoutCode = requires(Args... a) { make_error(a...); };

#define BRUME_TEST_ERRORS(X) X(first, 3001, "a") X(second, 3002, "b")
BRUME_ERROR_CATALOGUE(TestErrc, rhi, BRUME_TEST_ERRORS);

}  // namespace

TEST_CASE("Every code belongs to at most one library, and 0 to none", "[null][rhi]") {
  CHECK(error_range_of(0) == nullptr);
  CHECK(error_range_of(-1) == nullptr);
  // Every code of every range maps back to its own row: the rows do not overlap.
  for (const ErrorRange& r : kErrorRanges) {
    INFO(r.name);
    CHECK(r.first > 0);
    CHECK(r.first <= r.last);
    for (int c = r.first; c <= r.last; ++c) {
      const ErrorRange* owner = error_range_of(c);
      REQUIRE(owner != nullptr);
      CHECK(owner->library == r.library);
    }
    CHECK((error_range_of(r.first - 1) == nullptr || error_range_of(r.first - 1)->library != r.library));
    CHECK((error_range_of(r.last + 1) == nullptr || error_range_of(r.last + 1)->library != r.library));
  }
  CHECK(error_range_of(3085)->name == "rhi");
}

TEST_CASE("A catalogue is valid only inside its range and without repeated codes", "[null][rhi]") {
  constexpr ErrorEntry inside[] = {{3001, "a", ""}, {3099, "b", ""}};
  constexpr ErrorEntry below[] = {{2999, "a", ""}};
  constexpr ErrorEntry above[] = {{3100, "a", ""}};
  constexpr ErrorEntry repeated[] = {{3001, "a", ""}, {3001, "b", ""}};
  constexpr ErrorEntry zero[] = {{0, "none", ""}};
  STATIC_REQUIRE(detail::catalogue_valid(ErrorLibrary::rhi, inside));
  STATIC_REQUIRE(!detail::catalogue_valid(ErrorLibrary::rhi, below));
  STATIC_REQUIRE(!detail::catalogue_valid(ErrorLibrary::rhi, above));
  STATIC_REQUIRE(!detail::catalogue_valid(ErrorLibrary::rhi, repeated));
  STATIC_REQUIRE(!detail::catalogue_valid(ErrorLibrary::graph, zero));
  STATIC_REQUIRE(!detail::catalogue_valid(ErrorLibrary::graph, inside));  // 3001 is not the graph's
}

TEST_CASE("A declared catalogue gives names, descriptions and codes from its X-macro", "[null][rhi]") {
  CHECK(static_cast<int>(TestErrc::second) == 3002);
  CHECK(error_name(TestErrc::first) == "first");
  CHECK(error_description(TestErrc::second) == "b");
  CHECK(error_name(static_cast<TestErrc>(3050)) == "unknown");
  CHECK(catalogue_of<TestErrc>().library == ErrorLibrary::rhi);
  CHECK(catalogue_of<TestErrc>().entries.size() == 2);
  // The RHI's own catalogue is declared the same way.
  CHECK(catalogue_of<rhi::ErrorCode>().entries.size() == rhi::all_error_codes().size());
  for (rhi::ErrorCode c : rhi::all_error_codes()) CHECK(error_name(c) == rhi::to_string(c));
}

TEST_CASE("make_error takes a catalogue code; there is no overload without one", "[null][rhi]") {
  const Error e = make_error(TestErrc::second, "field {} = {}", "x", 3);
  CHECK(e.code == 3002);
  CHECK(e.message == "field x = 3");
  STATIC_REQUIRE(!MakeErrorWithoutCode<const char*>);
  STATIC_REQUIRE(!MakeErrorWithoutCode<const char*, int>);
  STATIC_REQUIRE(MakeErrorWithoutCode<TestErrc, const char*>);
}
