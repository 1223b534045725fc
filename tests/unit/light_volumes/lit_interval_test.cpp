// validate_lit_intervals, clip_lit_intervals and lit_length: what a list of lit intervals must be, and cutting it at a surface.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "brume/light_volumes/light_volumes_error.hpp"
#include "brume/light_volumes/lit_interval.hpp"

using namespace brume::light_volumes;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST_CASE("Sorted disjoint intervals pass, touching ones too, b may be inf, [a, a] is allowed", "[null]") {
  const LitInterval ok[] = {{0.0, 0.0}, {0.0, 1.0}, {1.0, 2.5}, {3.0, 3.0}, {4.0, kInf}};
  CHECK(validate_lit_intervals(ok, "test").ok());
  CHECK(validate_lit_intervals({}, "test").ok());
}

TEST_CASE("Bad intervals are rejected naming where, which one and its values", "[null]") {
  const int bad = static_cast<int>(LightVolumesErrc::bad_interval);
  const int overlap = static_cast<int>(LightVolumesErrc::overlapping_intervals);
  struct Case {
    LitInterval l[2];
    int code;
  };
  const Case cases[] = {
      {{{0.0, 1.0}, {kNaN, 2.0}}, bad}, {{{0.0, 1.0}, {1.5, kNaN}}, bad},  {{{-0.5, 1.0}, {2.0, 3.0}}, bad},
      {{{0.0, 1.0}, {3.0, 2.0}}, bad},  {{{kInf, kInf}, {0.0, 1.0}}, bad}, {{{0.0, 2.0}, {1.0, 3.0}}, overlap},
      {{{2.0, 3.0}, {0.0, 1.0}}, overlap}, {{{0.0, kInf}, {5.0, 6.0}}, overlap}};
  for (const Case& c : cases) {
    const auto st = validate_lit_intervals(c.l, "cases[7]");
    REQUIRE_FALSE(st.ok());
    CHECK(st.error().code == c.code);
    CHECK(st.error().message.find("cases[7]: lit[") != std::string::npos);
  }
}

TEST_CASE("Clipping at a surface keeps what lies before it; lit_length sums it", "[null]") {
  const LitInterval lit[] = {{0.0, 1.0}, {2.0, 4.0}, {5.0, kInf}};
  const auto c = clip_lit_intervals(lit, 3.0);
  REQUIRE(c.size() == 2);
  CHECK(c[1].a == 2.0);
  CHECK(c[1].b == 3.0);
  CHECK(lit_length(lit, 3.0) == 2.0);
  CHECK(lit_length(lit, 7.5) == 5.5);
  CHECK(std::isinf(lit_length(lit, kInf)));
  CHECK(clip_lit_intervals(lit, 0.0).empty());  // a surface at the eye: nothing lit
  const LitInterval empty[] = {{1.0, 1.0}};
  CHECK(clip_lit_intervals(empty, 5.0).empty());  // [a, a] holds nothing
}
