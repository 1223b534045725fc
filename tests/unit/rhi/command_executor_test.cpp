// Command executors are exhaustive: visit_command accepts only an executor with its own handler
// for every alternative of rhi::Command and no catch-all.
//
// The validation layer and both backends execute through visit_command, so adding a command to
// the variant without handling it in one of them fails that file's compilation with
//   "rhi command executor: an operator() is missing for some alternative of rhi::Command".
// The ctest entry rhi/executor_missing_handler compiles executor_missing_handler.cpp (an executor
// without a Barrier handler) and passes only when the compiler prints that message;
// rhi/executor_complete compiles the same file with the handler and must succeed.
#include <catch2/catch.hpp>
#include <variant>
#include <vector>

#include "brume/rhi/commands.hpp"

using namespace brume::rhi;

namespace {

// An overload set with one handler per type in Cs; each records which alternative it got.
template <class C>
struct One {
  int* hit;
  std::size_t id;
  void operator()(const C&) const { *hit = static_cast<int>(id); }
};
// Handlers for every alternative but `Skip`, written out through the variant's own list.
template <class Skip, class Variant = Command>
struct AllBut;
template <class Skip, class... Cs>
struct AllBut<Skip, std::variant<Cs...>> : One<std::conditional_t<std::is_same_v<Cs, Skip>, std::monostate, Cs>>... {
  using One<std::conditional_t<std::is_same_v<Cs, Skip>, std::monostate, Cs>>::operator()...;
};
using All = AllBut<std::monostate>;

struct CatchAll {
  void operator()(const auto&) const {}
};

}  // namespace

TEST_CASE("visit_command's checks accept exactly the exhaustive executors", "[null][rhi]") {
  STATIC_REQUIRE(handles_every_command<All>);
  STATIC_REQUIRE(!has_catch_all_handler<All>);
  // One missing handler, for the first, a middle and the last alternative.
  STATIC_REQUIRE(!handles_every_command<AllBut<cmd::BeginRenderPass>>);
  STATIC_REQUIRE(!handles_every_command<AllBut<cmd::Barrier>>);
  STATIC_REQUIRE(!handles_every_command<AllBut<cmd::EndTimer>>);
  // A generic handler handles everything and is refused for that reason.
  STATIC_REQUIRE(handles_every_command<CatchAll>);
  STATIC_REQUIRE(has_catch_all_handler<CatchAll>);
}

TEST_CASE("visit_command routes every alternative to its own handler", "[null][rhi]") {
  int hit = -1;
  const auto make = [&]<std::size_t... I>(std::index_sequence<I...>) {
    return All{One<std::variant_alternative_t<I, Command>>{&hit, I}...};
  };
  All exec = make(std::make_index_sequence<std::variant_size_v<Command>>{});
  std::vector<int> hits;
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((hit = -1, visit_command(exec, Command(std::in_place_index<I>)), hits.push_back(hit)), ...);
  }(std::make_index_sequence<std::variant_size_v<Command>>{});
  REQUIRE(hits.size() == std::variant_size_v<Command>);
  for (std::size_t i = 0; i < hits.size(); ++i) CHECK(hits[i] == static_cast<int>(i));
}
