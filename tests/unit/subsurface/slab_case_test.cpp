// The small instance of brume-subsurface-compare: the marble slab at normal incidence on a 32x32
// null frame, SSLPV on a 16^3 grid with 8 steps and BRDF-SSS's multiple-scattering term, each
// against the committed Monte Carlo reference (docs/subsurface/mc_reference.json).
//
// The bound is a factor of 2 either way on pi L / T(0) per channel. The models' own errors on this
// case are far inside it (docs/subsurface/compare.md, 192^2: SSLPV 16^3 x 8 -16% with
// sslpv.remove_exiting, +4% without; Lsm -4%; at 32^2 the same) and leave room for the modules'
// changes, while a broken term fails it: zero or NaN output, a missing or doubled 1/pi (x 3.14),
// 10x too bright.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "subsurface_cases.hpp"
#include "subsurface_frame.hpp"

using namespace brume;
using namespace brume::subsurface_cases;

namespace {

nlohmann::json mc_reference() {
  std::ifstream f(std::string(BRUME_SOURCE_DIR) + "/docs/subsurface/mc_reference.json");
  REQUIRE(f.good());
  return nlohmann::json::parse(f);
}

void check_slab(const Technique& t, const char* tally_total, const char* tally_single, bool multiple_only) {
  const nlohmann::json mc = mc_reference().at("materials").at("marble");
  const Result<Readout> r = render_case(Object::slab, "marble", t, {.size = 32, .worker_threads = 1});
  INFO((r.ok() ? std::string() : r.error().message));
  REQUIRE(r.ok());
  REQUIRE(r->pixels[0] > 100);
  const char* ch[] = {"R", "G", "B"};
  for (std::size_t c = 0; c < 3; ++c) {
    const nlohmann::json& s = mc.at(ch[c]).at("slab");
    const double eta = mc.at(ch[c]).at("eta").get<double>();
    const double t0 = 1.0 - (eta - 1.0) * (eta - 1.0) / ((eta + 1.0) * (eta + 1.0));
    const double want = s.at(tally_total).get<double>() - (multiple_only ? s.at(tally_single).get<double>() : 0.0);
    const double got = r->pi_radiance[0][c] / t0;
    INFO(t.label << " channel " << ch[c] << ": pi L / T(0) = " << got << ", Monte Carlo " << want);
    REQUIRE(std::isfinite(got));
    CHECK(got > 0.0);
    CHECK(got / want > 0.5);
    CHECK(got / want < 2.0);
  }
}

}  // namespace

TEST_CASE("Marble slab, SSLPV 16^3 x 8 steps: pi L within a factor 2 of the Monte Carlo reflectance", "[null][subsurface]") {
  Technique t;
  t.kind = Technique::Kind::sslpv;
  t.resolution = 16;
  t.steps = 8;
  t.label = "SSLPV 16^3, 8 steps";
  check_slab(t, "reflectance_cone", "reflectance_cone_single", false);
}

TEST_CASE("Marble slab, BRDF-SSS Lsm: pi L within a factor 2 of the Monte Carlo multiple scattering", "[null][subsurface]") {
  Technique t;
  t.kind = Technique::Kind::brdf_sss;
  t.weights = {0.0, 1.0, 0.0, 0.0, 1.0};  // lambda2 lambda_m Lsm alone
  t.label = "BRDF-SSS Lsm";
  check_slab(t, "reflectance_cone", "reflectance_cone_single", true);
}
