// Benchmarks of engine/ecs: two-component view and owning group against the same loop over raw arrays.
//
// Every variant computes the same sum over 1M entities (sum += p.x * v.y, a serial float chain
// that no variant can vectorise without reassociating), so the ratios measure per-entity
// iteration overhead only.
#include <benchmark/benchmark.h>

#include <vector>

#include "brume/ecs/registry.hpp"

namespace {

struct Position {
  float x, y, z;
};
struct Velocity {
  float x, y, z;
};
constexpr std::uint32_t kEntities = 1u << 20;

void ecs_raw_soa(benchmark::State& state) {
  std::vector<Position> ps(kEntities);
  std::vector<Velocity> vs(kEntities);
  for (std::uint32_t i = 0; i < kEntities; ++i) {
    ps[i] = {float(i % 7), 1.0f, 2.0f};
    vs[i] = {0.5f, float(i % 3) * 0.25f, 1.0f};
  }
  for (auto _ : state) {
    float sum = 0.0f;
    const Position* p = ps.data();
    const Velocity* v = vs.data();
    benchmark::DoNotOptimize(p);
    benchmark::DoNotOptimize(v);
    for (std::uint32_t i = kEntities; i-- > 0;) sum += p[i].x * v[i].y;  // same order as the views
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * kEntities);
}
BENCHMARK(ecs_raw_soa)->Name("ecs/raw_soa/1M")->Unit(benchmark::kMicrosecond);

void fill(brume::ecs::Registry& r) {
  for (std::uint32_t i = 0; i < kEntities; ++i) {
    auto e = r.create();
    r.emplace<Position>(e, float(i % 7), 1.0f, 2.0f);
    r.emplace<Velocity>(e, 0.5f, float(i % 3) * 0.25f, 1.0f);
  }
}

void ecs_view2(benchmark::State& state) {
  brume::ecs::Registry r;
  fill(r);
  auto view = r.view<const Position, const Velocity>();
  for (auto _ : state) {
    float sum = 0.0f;
    view.each([&](const Position& p, const Velocity& v) { sum += p.x * v.y; });
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * kEntities);
}
BENCHMARK(ecs_view2)->Name("ecs/view2/1M")->Unit(benchmark::kMicrosecond);

// Mutable view (the iteration guard is live) with the entity handed out (reads 8 more bytes each).
void ecs_view2_mutable(benchmark::State& state) {
  brume::ecs::Registry r;
  fill(r);
  auto view = r.view<Position, Velocity>();
  for (auto _ : state) {
    float sum = 0.0f;
    view.each([&](brume::ecs::Entity, Position& p, Velocity& v) { sum += p.x * v.y; });
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * kEntities);
}
BENCHMARK(ecs_view2_mutable)->Name("ecs/view2_mut/1M")->Unit(benchmark::kMicrosecond);

// Half the entities lack Velocity, interleaved: the presence check is taken every other time.
void ecs_view2_sparse(benchmark::State& state) {
  brume::ecs::Registry r;
  for (std::uint32_t i = 0; i < kEntities; ++i) {
    auto e = r.create();
    r.emplace<Position>(e, float(i % 7), 1.0f, 2.0f);
    if (i % 2 == 0) r.emplace<Velocity>(e, 0.5f, float(i % 3) * 0.25f, 1.0f);
  }
  auto view = r.view<const Velocity, const Position>();
  for (auto _ : state) {
    float sum = 0.0f;
    view.each([&](const Velocity& v, const Position& p) { sum += p.x * v.y; });
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * kEntities / 2);
}
BENCHMARK(ecs_view2_sparse)->Name("ecs/view2_half/1M")->Unit(benchmark::kMicrosecond);

void ecs_group2(benchmark::State& state) {
  brume::ecs::Registry r;
  auto group = r.group<Position, Velocity>();
  fill(r);
  for (auto _ : state) {
    float sum = 0.0f;
    group.each([&](Position& p, Velocity& v) { sum += p.x * v.y; });
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * kEntities);
}
BENCHMARK(ecs_group2)->Name("ecs/group2/1M")->Unit(benchmark::kMicrosecond);

void ecs_create_emplace_destroy(benchmark::State& state) {
  brume::ecs::Registry r;
  std::vector<brume::ecs::Entity> es(10000);
  for (auto _ : state) {
    for (auto& e : es) {
      e = r.create();
      r.emplace<Position>(e, 1.0f, 2.0f, 3.0f);
      r.emplace<Velocity>(e, 1.0f, 2.0f, 3.0f);
    }
    for (auto e : es) r.destroy(e);
  }
  state.SetItemsProcessed(state.iterations() * 10000);
}
BENCHMARK(ecs_create_emplace_destroy)->Name("ecs/create_emplace2_destroy/10k")->Unit(benchmark::kMicrosecond);

}  // namespace
