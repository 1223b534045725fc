// FrameGraph::compile(): validate, order (topological, declaration order where free), cull, lifetimes, aliasing, pool.
#include <algorithm>
#include <functional>

#include "brume/graph/frame_graph.hpp"
#include "graph_state.hpp"

namespace brume::graph {

using detail::GraphState;
using detail::kNone;

namespace {

// Readers of every version node, as a CSR table (reader_begin has nodes+1 entries).
void build_reader_table(GraphState& s) {
  const std::size_t n = s.nodes.size();
  s.reader_begin.assign(n + 1, 0);
  for (const detail::Access& a : s.accesses)
    if (!a.write) ++s.reader_begin[a.node + 1];
  for (std::size_t i = 0; i < n; ++i) s.reader_begin[i + 1] += s.reader_begin[i];
  s.readers.resize(s.reader_begin[n]);
  s.in_degree.assign(n, 0);  // fill cursor, reused below as in-degree
  for (std::uint32_t p = 0; p < s.passes.size(); ++p) {
    const detail::PassNode& pass = s.passes[p];
    for (std::uint32_t a = pass.access_begin; a < pass.access_end; ++a) {
      if (s.accesses[a].write) continue;
      const std::uint32_t node = s.accesses[a].node;
      s.readers[s.reader_begin[node] + s.in_degree[node]++] = p;
    }
  }
}

Status resolve_run_after(GraphState& s) {
  s.after_pass.resize(s.after_names.size());
  for (std::uint32_t p = 0; p < s.passes.size(); ++p) {
    const detail::PassNode& pass = s.passes[p];
    for (std::uint32_t i = pass.after_begin; i < pass.after_end; ++i) {
      auto it = s.pass_by_name.find(s.after_names[i]);
      if (it == s.pass_by_name.end()) {
        return make_error(code(GraphErrc::kUnknownPass), "pass '{}': run_after('{}') names no pass of this frame",
                          pass.name, s.after_names[i]);
      }
      s.after_pass[i] = it->second;
    }
  }
  return {};
}

// Edges between passes: read-after-write, write-after-read, write-after-write and run_after.
void build_edges(GraphState& s) {
  s.edge_from.clear();
  s.edge_to.clear();
  auto edge = [&](std::uint32_t from, std::uint32_t to) {
    if (from == kNone || from == to) return;
    s.edge_from.push_back(from);
    s.edge_to.push_back(to);
  };
  for (std::uint32_t p = 0; p < s.passes.size(); ++p) {
    const detail::PassNode& pass = s.passes[p];
    for (std::uint32_t a = pass.access_begin; a < pass.access_end; ++a) {
      const detail::VersionNode& n = s.nodes[s.accesses[a].node];
      if (!s.accesses[a].write) {
        edge(n.producer, p);
        continue;
      }
      const std::uint32_t prev = n.prev;
      edge(s.nodes[prev].producer, p);
      for (std::uint32_t r = s.reader_begin[prev]; r < s.reader_begin[prev + 1]; ++r) edge(s.readers[r], p);
    }
    for (std::uint32_t i = pass.after_begin; i < pass.after_end; ++i) edge(s.after_pass[i], p);
  }
  const std::size_t np = s.passes.size();
  s.adj_begin.assign(np + 1, 0);
  for (std::uint32_t from : s.edge_from) ++s.adj_begin[from + 1];
  for (std::size_t i = 0; i < np; ++i) s.adj_begin[i + 1] += s.adj_begin[i];
  s.adj.resize(s.edge_from.size());
  s.in_degree.assign(np, 0);  // fill cursor
  for (std::size_t e = 0; e < s.edge_from.size(); ++e) {
    const std::uint32_t from = s.edge_from[e];
    s.adj[s.adj_begin[from] + s.in_degree[from]++] = s.edge_to[e];
  }
}

// Names the passes of one cycle among those Kahn's algorithm could not place.
Error cycle_error(GraphState& s) {
  const std::size_t np = s.passes.size();
  // stack holds 0 = unvisited, 1 = on the DFS path, 2 = done; only unplaced passes (in_degree > 0) qualify.
  s.stack.assign(np, 0);
  std::vector<std::uint32_t> path;
  std::function<bool(std::uint32_t)> dfs = [&](std::uint32_t p) -> bool {
    s.stack[p] = 1;
    path.push_back(p);
    for (std::uint32_t e = s.adj_begin[p]; e < s.adj_begin[p + 1]; ++e) {
      const std::uint32_t q = s.adj[e];
      if (s.in_degree[q] == 0) continue;
      if (s.stack[q] == 1) {
        path.erase(path.begin(), std::find(path.begin(), path.end(), q));
        path.push_back(q);
        return true;
      }
      if (s.stack[q] == 0 && dfs(q)) return true;
    }
    s.stack[p] = 2;
    path.pop_back();
    return false;
  };
  for (std::uint32_t p = 0; p < np; ++p) {
    if (s.in_degree[p] == 0 || s.stack[p] != 0) continue;
    if (dfs(p)) break;
  }
  std::string names;
  for (std::uint32_t p : path) names += fmt::format("{}'{}'", names.empty() ? "" : " -> ", s.passes[p].name);
  return make_error(code(GraphErrc::kCycle), "passes form a cycle through run_after and resource dependencies: {}", names);
}

// Kahn's algorithm taking the lowest declaration index first, so the order is declaration
// order wherever dependencies allow (deterministic, and what authors expect).
Status topological_sort(GraphState& s) {
  const std::size_t np = s.passes.size();
  s.in_degree.assign(np, 0);
  for (std::uint32_t to : s.adj) ++s.in_degree[to];
  s.heap.clear();
  for (std::uint32_t p = 0; p < np; ++p)
    if (s.in_degree[p] == 0) s.heap.push_back(p);
  std::make_heap(s.heap.begin(), s.heap.end(), std::greater<>{});
  s.topo.clear();
  while (!s.heap.empty()) {
    std::pop_heap(s.heap.begin(), s.heap.end(), std::greater<>{});
    const std::uint32_t p = s.heap.back();
    s.heap.pop_back();
    s.topo.push_back(p);
    for (std::uint32_t e = s.adj_begin[p]; e < s.adj_begin[p + 1]; ++e) {
      if (--s.in_degree[s.adj[e]] == 0) {
        s.heap.push_back(s.adj[e]);
        std::push_heap(s.heap.begin(), s.heap.end(), std::greater<>{});
      }
    }
  }
  if (s.topo.size() != np) return cycle_error(s);
  return {};
}

// Reference counting from the outputs back: a pass lives while a live pass reads one of its
// versions, or while it has a side effect.
void cull(GraphState& s) {
  for (detail::VersionNode& n : s.nodes) n.refcount = 0;
  for (const detail::Access& a : s.accesses)
    if (!a.write) ++s.nodes[a.node].refcount;
  s.stack.clear();
  auto cull_pass = [&](std::uint32_t p) {
    detail::PassNode& pass = s.passes[p];
    pass.culled = true;
    for (std::uint32_t a = pass.access_begin; a < pass.access_end; ++a) {
      if (s.accesses[a].write) continue;
      const std::uint32_t node = s.accesses[a].node;
      if (--s.nodes[node].refcount == 0 && s.nodes[node].producer != kNone) s.stack.push_back(node);
    }
  };
  for (detail::PassNode& pass : s.passes) {
    pass.culled = false;
    pass.refcount = pass.side_effect || pass.implied_side_effect ? 1u : 0u;
    for (std::uint32_t a = pass.access_begin; a < pass.access_end; ++a) pass.refcount += s.accesses[a].write ? 1u : 0u;
  }
  for (std::uint32_t n = 0; n < s.nodes.size(); ++n)
    if (s.nodes[n].refcount == 0 && s.nodes[n].producer != kNone) s.stack.push_back(n);
  for (std::uint32_t p = 0; p < s.passes.size(); ++p)
    if (s.passes[p].refcount == 0) cull_pass(p);
  while (!s.stack.empty()) {
    const std::uint32_t node = s.stack.back();
    s.stack.pop_back();
    const std::uint32_t p = s.nodes[node].producer;
    if (--s.passes[p].refcount == 0) cull_pass(p);
  }
}

void compute_lifetimes(GraphState& s) {
  for (detail::ResourceNode& r : s.resources) {
    r.first_use = r.last_use = r.physical = kNone;
    r.backend_id = 0;
    r.usage = 0;
  }
  for (detail::HistoryEntry& h : s.histories) h.written = false;
  for (std::uint32_t pos = 0; pos < s.order.size(); ++pos) {
    const detail::PassNode& pass = s.passes[s.order[pos]];
    for (std::uint32_t a = pass.access_begin; a < pass.access_end; ++a) {
      detail::ResourceNode& r = s.resources[s.nodes[s.accesses[a].node].resource];
      if (r.first_use == kNone) r.first_use = pos;
      r.last_use = pos;
      r.usage |= s.accesses[a].usage;
      if (s.accesses[a].write && r.history_current) s.histories[r.history].written = true;
    }
  }
}

// Aliased transients share one backend resource, created with one usage set: only
// transients with the same usage set (and, for textures, the same desc) share.
bool can_alias(const detail::PhysicalSlot& slot, const detail::ResourceNode& r) {
  if (!slot.transient || slot.kind != r.kind || slot.last_use >= r.first_use || slot.usage != r.usage) return false;
  return r.kind == ResourceKind::kBuffer || slot.texture == r.texture;
}

// Greedy interval assignment in order of first use: a transient takes the first slot of its
// desc whose last user ran strictly before the transient's first user.
void assign_physical(GraphState& s) {
  s.physical.clear();
  s.transients.clear();
  for (std::uint32_t i = 0; i < s.resources.size(); ++i) {
    detail::ResourceNode& r = s.resources[i];
    if (r.first_use == kNone) continue;
    if (r.origin == ResourceOrigin::kTransient) {
      s.transients.push_back(i);
      continue;
    }
    // Imports of one backend resource under two names share hazards: one slot per id.
    auto same = std::find_if(s.physical.begin(), s.physical.end(), [&](const detail::PhysicalSlot& p) {
      return !p.transient && p.kind == r.kind && p.backend_id == r.external_id;
    });
    if (same == s.physical.end()) {
      detail::PhysicalSlot slot;
      slot.kind = r.kind;
      slot.transient = false;
      slot.backend_id = r.external_id;
      slot.first_resource = i;
      s.physical.push_back(slot);
      same = std::prev(s.physical.end());
    }
    r.physical = static_cast<std::uint32_t>(same - s.physical.begin());
    r.backend_id = r.external_id;
  }
  std::sort(s.transients.begin(), s.transients.end(), [&](std::uint32_t a, std::uint32_t b) {
    const auto fa = s.resources[a].first_use;
    const auto fb = s.resources[b].first_use;
    return fa != fb ? fa < fb : a < b;
  });
  for (std::uint32_t i : s.transients) {
    detail::ResourceNode& r = s.resources[i];
    std::uint32_t chosen = kNone;
    for (std::uint32_t k = 0; k < s.physical.size(); ++k) {
      if (can_alias(s.physical[k], r)) {
        chosen = k;
        break;
      }
    }
    if (chosen == kNone) {
      chosen = static_cast<std::uint32_t>(s.physical.size());
      detail::PhysicalSlot slot;
      slot.kind = r.kind;
      slot.texture = r.texture;
      slot.buffer = r.buffer;
      slot.usage = r.usage;
      slot.first_resource = i;
      s.physical.push_back(slot);
    }
    detail::PhysicalSlot& slot = s.physical[chosen];
    slot.last_use = r.last_use;
    slot.buffer.size = std::max(slot.buffer.size, r.buffer.size);
    r.physical = chosen;
  }
}

// Backend ids for the transient slots: reuse a free pooled resource (same usage set; same
// texture desc, or at least the size for buffers, smallest first), else create one.
Status acquire_from_pool(GraphState& s) {
  for (detail::PhysicalSlot& slot : s.physical) {
    if (!slot.transient) continue;
    std::size_t best = s.pool.size();
    for (std::size_t e = 0; e < s.pool.size(); ++e) {
      const detail::PoolEntry& p = s.pool[e];
      if (p.in_use || p.kind != slot.kind || p.usage != slot.usage) continue;
      if (slot.kind == ResourceKind::kTexture) {
        if (p.texture == slot.texture) {
          best = e;
          break;
        }
      } else if (p.buffer.size >= slot.buffer.size &&
                 (best == s.pool.size() || p.buffer.size < s.pool[best].buffer.size)) {
        best = e;
      }
    }
    if (best == s.pool.size()) {
      const detail::ResourceNode& r = s.resources[slot.first_resource];
      Result<std::uint64_t> id =
          slot.kind == ResourceKind::kTexture
              ? s.allocator->create_texture(slot.texture, static_cast<TextureUsage>(slot.usage), r.name)
              : s.allocator->create_buffer(slot.buffer, static_cast<BufferUsage>(slot.usage), r.name);
      if (!id.ok()) {
        return make_error(code(GraphErrc::kAllocationFailed), "{} '{}': the allocator failed: {}",
                          detail::kind_name(slot.kind), r.name, id.error().message);
      }
      detail::PoolEntry entry;
      entry.kind = slot.kind;
      entry.texture = slot.texture;
      entry.buffer = slot.buffer;
      entry.usage = slot.usage;
      entry.id = *id;
      s.pool.push_back(entry);
    }
    detail::PoolEntry& entry = s.pool[best];
    entry.in_use = true;
    entry.last_used_frame = s.frame;
    slot.backend_id = entry.id;
  }
  for (detail::ResourceNode& r : s.resources)
    if (r.origin == ResourceOrigin::kTransient && r.physical != kNone) r.backend_id = s.physical[r.physical].backend_id;
  return {};
}

// What each executed pass must wait for before it records: hazards on physical resources
// (aliasing included) and run_after constraints, as positions.
void compute_dependencies(GraphState& s) {
  const auto n = static_cast<std::uint32_t>(s.order.size());
  s.slot_writer.assign(s.physical.size(), kNone);
  if (s.slot_readers.size() < s.physical.size()) s.slot_readers.resize(s.physical.size());
  for (std::size_t k = 0; k < s.physical.size(); ++k) s.slot_readers[k].clear();
  s.dep_mark.assign(n, kNone);
  s.dep_begin.assign(n + 1, 0);
  s.deps.clear();
  for (std::uint32_t pos = 0; pos < n; ++pos) {
    const detail::PassNode& pass = s.passes[s.order[pos]];
    auto dep = [&](std::uint32_t d) {
      if (d == kNone || d == pos || s.dep_mark[d] == pos) return;
      s.dep_mark[d] = pos;
      s.deps.push_back(d);
    };
    for (std::uint32_t a = pass.access_begin; a < pass.access_end; ++a) {
      if (s.accesses[a].write) continue;
      const std::uint32_t slot = s.resources[s.nodes[s.accesses[a].node].resource].physical;
      dep(s.slot_writer[slot]);
      s.slot_readers[slot].push_back(pos);
    }
    for (std::uint32_t a = pass.access_begin; a < pass.access_end; ++a) {
      if (!s.accesses[a].write) continue;
      const std::uint32_t slot = s.resources[s.nodes[s.accesses[a].node].resource].physical;
      dep(s.slot_writer[slot]);
      for (std::uint32_t r : s.slot_readers[slot]) dep(r);
      s.slot_writer[slot] = pos;
      s.slot_readers[slot].clear();
    }
    for (std::uint32_t i = pass.after_begin; i < pass.after_end; ++i) dep(s.passes[s.after_pass[i]].position);
    s.dep_begin[pos + 1] = static_cast<std::uint32_t>(s.deps.size());
  }
}

// An access that stores through an image or a storage buffer: GL does not order it with later
// accesses until a memory barrier names their kind.
bool incoherent_write(ResourceKind kind, const detail::Access& a) {
  if (!a.write) return false;
  return kind == ResourceKind::kTexture ? has_any(static_cast<TextureUsage>(a.usage), TextureUsage::storage_write)
                                        : has_any(static_cast<BufferUsage>(a.usage), BufferUsage::storage_write);
}

BarrierFlags barrier_flags_of(ResourceKind kind, std::uint32_t usage) {
  return kind == ResourceKind::kTexture ? barrier_flags_for(static_cast<TextureUsage>(usage))
                                        : barrier_flags_for(static_cast<BufferUsage>(usage));
}

// Every kind of access the next frame may make of a physical resource: a transient's own usage
// set (the pool reuses it only for the same set), a history texture's registered usage, and
// for an import whatever its kind allows.
BarrierFlags next_frame_flags(const GraphState& s, const detail::PhysicalSlot& slot) {
  if (slot.transient) return barrier_flags_of(slot.kind, slot.usage);
  const detail::ResourceNode& r = s.resources[slot.first_resource];
  if (r.origin == ResourceOrigin::kHistory) return barrier_flags_of(slot.kind, r.allowed_usage);
  return barrier_flags_of(slot.kind, slot.kind == ResourceKind::kTexture ? static_cast<std::uint32_t>(kAllTextureUsages)
                                                                         : static_cast<std::uint32_t>(kAllBufferUsages));
}

// Barriers in execution order. Time runs in half-pass steps: a pass's `before` barrier at
// 2*pos, its commands (and stores) between 2*pos and 2*pos+1. A glMemoryBarrier covers every
// earlier store of every resource, so a slot's store at time t is visible to accesses of kind
// b once some barrier with bit b was issued after t: the last issue time of each bit is all
// the state needed. Every slot starts the frame clean (nothing pending from earlier frames);
// the last pass's `after` barrier makes that true for the next frame.
void derive_barriers(GraphState& s) {
  constexpr std::uint32_t kBits = 7;
  std::uint32_t issued[kBits];
  for (std::uint32_t& t : issued) t = kNone;
  auto pending = [&](std::uint32_t dirty_time, BarrierFlags wanted) {
    std::uint32_t need = 0;
    for (std::uint32_t b = 0; b < kBits; ++b) {
      if ((static_cast<std::uint32_t>(wanted) & (1u << b)) == 0) continue;
      if (issued[b] == kNone || issued[b] < dirty_time) need |= 1u << b;
    }
    return static_cast<BarrierFlags>(need);
  };
  s.slot_dirty_time.assign(s.physical.size(), kNone);
  for (detail::PassNode& p : s.passes) p.barriers = {};
  const auto n = static_cast<std::uint32_t>(s.order.size());
  for (std::uint32_t pos = 0; pos < n; ++pos) {
    detail::PassNode& pass = s.passes[s.order[pos]];
    BarrierFlags before = BarrierFlags::none;
    for (std::uint32_t a = pass.access_begin; a < pass.access_end; ++a) {
      const detail::ResourceNode& r = s.resources[s.nodes[s.accesses[a].node].resource];
      const std::uint32_t dirty = s.slot_dirty_time[r.physical];
      if (dirty != kNone) before |= pending(dirty, barrier_flags_of(r.kind, s.accesses[a].usage));
    }
    pass.barriers.before = before;
    for (std::uint32_t b = 0; b < kBits; ++b)
      if ((static_cast<std::uint32_t>(before) & (1u << b)) != 0) issued[b] = 2 * pos;
    for (std::uint32_t a = pass.access_begin; a < pass.access_end; ++a) {
      const detail::ResourceNode& r = s.resources[s.nodes[s.accesses[a].node].resource];
      if (incoherent_write(r.kind, s.accesses[a])) s.slot_dirty_time[r.physical] = 2 * pos + 1;
    }
  }
  if (n == 0) return;
  BarrierFlags after = BarrierFlags::none;
  for (std::size_t k = 0; k < s.physical.size(); ++k) {
    if (s.slot_dirty_time[k] != kNone) after |= pending(s.slot_dirty_time[k], next_frame_flags(s, s.physical[k]));
  }
  s.passes[s.order[n - 1]].barriers.after = after;
}

}  // namespace

Status FrameGraph::compile() {
  GraphState& s = *state_;
  BRUME_ASSERT(!s.in_setup, "FrameGraph::compile() inside a setup lambda");
  BRUME_ASSERT(!s.executed, "FrameGraph::compile() after execute(): call reset() first");
  s.compiled = false;
  // A repeated compile starts from a pool with nothing of this frame in use.
  for (detail::PoolEntry& e : s.pool)
    if (e.last_used_frame == s.frame) e.in_use = false;
  s.order.clear();
  if (s.first_error) return *s.first_error;
  BRUME_TRY(resolve_run_after(s));
  build_reader_table(s);
  build_edges(s);
  BRUME_TRY(topological_sort(s));
  cull(s);
  for (std::uint32_t p : s.topo) {
    detail::PassNode& pass = s.passes[p];
    pass.position = pass.culled ? kNone : static_cast<std::uint32_t>(s.order.size());
    if (!pass.culled) s.order.push_back(p);
  }
  compute_lifetimes(s);
  assign_physical(s);
  if (Status st = acquire_from_pool(s); !st.ok()) {
    for (detail::PoolEntry& e : s.pool)
      if (e.last_used_frame == s.frame) e.in_use = false;
    s.order.clear();
    return st;
  }
  compute_dependencies(s);
  derive_barriers(s);
  s.compiled = true;
  return {};
}

}  // namespace brume::graph
