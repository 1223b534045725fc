// The shared parameter parsers (engine/render module_parameters): inclusive ranges to the last
// representable value, nothing but the whole text accepted, and text forms that read back
// exactly.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>

#include "brume/render/module_parameters.hpp"

using namespace brume;
using render::ParameterInfo;
using Kind = ParameterInfo::Kind;

namespace {

const ParameterInfo kNumber{"t.x", Kind::number, -0.5, 2.0, {}, "n"};
const ParameterInfo kInteger{"t.n", Kind::integer, 1, 64, {}, "i"};
const ParameterInfo kBoolean{"t.b", Kind::boolean, 0, 0, {}, "b"};
const ParameterInfo kChoice{"t.c", Kind::choice, 0, 0, {"analytic", "raymarch"}, "c"};

}  // namespace

TEST_CASE("Numbers: the range is inclusive, one ulp outside is rejected", "[null]") {
  CHECK(render::parse_number_parameter(kNumber, "-0.5").value() == -0.5);
  CHECK(render::parse_number_parameter(kNumber, "2").value() == 2.0);
  CHECK(render::parse_number_parameter(kNumber, "+1.25").value() == 1.25);
  CHECK(render::parse_number_parameter(kNumber, "1e-3").value() == 1e-3);
  const double above = std::nextafter(2.0, 3.0), below = std::nextafter(-0.5, -1.0);
  CHECK_FALSE(render::parse_number_parameter(kNumber, render::format_number_parameter(above)).ok());
  CHECK_FALSE(render::parse_number_parameter(kNumber, render::format_number_parameter(below)).ok());
}

TEST_CASE("Numbers: anything but one whole finite number is rejected with the standard message", "[null]") {
  for (const char* bad : {"", " 1", "1 ", "1x", "0x1p0", "nan", "inf", "-inf", "+-1", "+", "1,5", "--1"}) {
    INFO("'" << bad << "'");
    auto r = render::parse_number_parameter(kNumber, bad);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().message == std::string("t.x: '") + bad + "' is not a number in [-0.5, 2]");
  }
}

TEST_CASE("Integers: inclusive range, no fractions or exponents", "[null]") {
  CHECK(render::parse_integer_parameter(kInteger, "1").value() == 1);
  CHECK(render::parse_integer_parameter(kInteger, "64").value() == 64);
  CHECK(render::parse_integer_parameter(kInteger, "+7").value() == 7);
  for (const char* bad : {"0", "65", "1.0", "1e1", "", "-1", "99999999999999999999"}) {
    INFO("'" << bad << "'");
    auto r = render::parse_integer_parameter(kInteger, bad);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().message == std::string("t.n: '") + bad + "' is not an integer in [1, 64]");
  }
}

TEST_CASE("Booleans: true/false, 1/0, on/off, yes/no and nothing else", "[null]") {
  for (const char* t : {"true", "1", "on", "yes"}) CHECK(render::parse_boolean_parameter(kBoolean, t).value());
  for (const char* f : {"false", "0", "off", "no"}) CHECK_FALSE(render::parse_boolean_parameter(kBoolean, f).value());
  for (const char* bad : {"True", "2", "", "y"}) {
    auto r = render::parse_boolean_parameter(kBoolean, bad);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().message == std::string("t.b: '") + bad + "' is not a boolean (true|false)");
  }
}

TEST_CASE("Choices: exact, case-sensitive names; the index in the list", "[null]") {
  CHECK(render::parse_choice_parameter(kChoice, "analytic").value() == 0);
  CHECK(render::parse_choice_parameter(kChoice, "raymarch").value() == 1);
  auto r = render::parse_choice_parameter(kChoice, "Raymarch");
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message == "t.c: 'Raymarch' is not one of analytic|raymarch");
}

TEST_CASE("validate_parameter_value agrees with the parser of each kind", "[null]") {
  CHECK(render::validate_parameter_value(kNumber, "0.25").ok());
  CHECK_FALSE(render::validate_parameter_value(kNumber, "3").ok());
  CHECK(render::validate_parameter_value(kInteger, "3").ok());
  CHECK_FALSE(render::validate_parameter_value(kInteger, "3.5").ok());
  CHECK(render::validate_parameter_value(kBoolean, "off").ok());
  CHECK_FALSE(render::validate_parameter_value(kBoolean, "of").ok());
  CHECK(render::validate_parameter_value(kChoice, "analytic").ok());
  CHECK_FALSE(render::validate_parameter_value(kChoice, "").ok());
}

TEST_CASE("Formatted numbers read back bit for bit", "[null]") {
  // Seeded: the same 10,000 doubles every run, spread over many binades.
  std::mt19937_64 rng(20261215);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  const ParameterInfo any{"t.any", Kind::number, -std::numeric_limits<double>::max(),
                          std::numeric_limits<double>::max(), {}, ""};
  for (int k = 0; k < 10000; ++k) {
    const double x = std::ldexp(mantissa(rng), exponent(rng));
    const std::string text = render::format_number_parameter(x);
    auto back = render::parse_number_parameter(any, text);
    REQUIRE(back.ok());
    REQUIRE(*back == x);
  }
  CHECK(render::format_boolean_parameter(true) == "true");
  CHECK(render::parse_boolean_parameter(kBoolean, render::format_boolean_parameter(false)).value() == false);
}

TEST_CASE("Range descriptions for --help", "[null]") {
  CHECK(render::describe_parameter_range(kNumber) == "a number in [-0.5, 2]");
  CHECK(render::describe_parameter_range(kInteger) == "an integer in [1, 64]");
  CHECK(render::describe_parameter_range(kBoolean) == "a boolean (true|false)");
  CHECK(render::describe_parameter_range(kChoice) == "one of analytic|raymarch");
  const std::vector<ParameterInfo> infos{kNumber, kChoice};
  CHECK(render::find_parameter(infos, "t.c") == &infos[1]);
  CHECK(render::find_parameter(infos, "t.z") == nullptr);
}
