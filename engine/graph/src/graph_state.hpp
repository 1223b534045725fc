// GraphState: the frame graph's private data (declarations, compile results, pool, history, timings).
#pragma once

#include <cstdint>
#include <deque>
#include <unordered_map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/graph/blackboard.hpp"
#include "brume/graph/buffer_desc.hpp"
#include "brume/graph/frame_graph.hpp"
#include "brume/graph/frame_timings.hpp"
#include "brume/graph/graph_info.hpp"
#include "brume/graph/resource_allocator.hpp"
#include "brume/graph/texture_desc.hpp"

namespace brume::graph::detail {

inline constexpr std::uint32_t kNone = 0xffffffffu;

struct ResourceNode {
  std::string name;
  ResourceKind kind = ResourceKind::kTexture;
  ResourceOrigin origin = ResourceOrigin::kTransient;
  bool needs_write = true;  // version 0 has no contents (transient, or a history's `current`)
  TextureDesc texture;
  BufferDesc buffer;
  std::uint64_t external_id = 0;  // imported and history resources
  std::uint32_t history = kNone;  // index into GraphState::histories
  bool history_current = false;
  std::uint32_t allowed_usage = ~0u;  // history textures: the usage they were created with
  std::uint32_t latest_node = kNone;
  // compile results
  std::uint32_t first_use = kNone;
  std::uint32_t last_use = kNone;
  std::uint32_t physical = kNone;
  std::uint64_t backend_id = 0;
  std::uint32_t usage = 0;  // union over executed passes (TextureUsage or BufferUsage bits)
};

// One version of one resource: what a handle names.
struct VersionNode {
  std::uint32_t resource = kNone;
  std::uint32_t version = 0;
  std::uint32_t producer = kNone;  // the pass whose write made it
  std::uint32_t prev = kNone;      // the version it superseded
  std::uint32_t refcount = 0;      // compile scratch: live readers
};

// A read names the version read; a write names the version it produced. `usage` holds
// TextureUsage or BufferUsage bits, by the resource's kind.
struct Access {
  std::uint32_t node = kNone;
  bool write = false;
  std::uint32_t usage = 0;
};

struct PassNode {
  std::string name;
  std::unique_ptr<PassCallback> callback;
  std::uint32_t access_begin = 0;
  std::uint32_t access_end = 0;
  std::uint32_t after_begin = 0;  // range in GraphState::after_names
  std::uint32_t after_end = 0;
  bool side_effect = false;          // declared
  bool implied_side_effect = false;  // wrote an imported or history resource
  // compile results
  bool culled = false;
  std::uint32_t position = kNone;
  std::uint32_t refcount = 0;
  PassBarriers barriers;
};

struct HistoryEntry {
  std::string name;
  TextureDesc desc;
  TextureUsage usage = TextureUsage::none;
  std::uint64_t ids[2] = {0, 0};
  std::uint32_t write_index = 0;        // ids[write_index] is `current` this frame
  bool contents_valid = false;          // ids[1 - write_index] holds last frame's output
  bool registered = false;              // this frame
  bool written = false;                 // this frame, by an executed pass (set by compile)
  std::uint64_t last_registered_frame = 0;
  HistoryTexture handles;
};

struct PoolEntry {
  ResourceKind kind = ResourceKind::kTexture;
  TextureDesc texture;
  BufferDesc buffer;
  std::uint32_t usage = 0;
  std::uint64_t id = 0;
  std::uint64_t last_used_frame = 0;
  bool in_use = false;
};

struct PhysicalSlot {
  ResourceKind kind = ResourceKind::kTexture;
  bool transient = true;
  TextureDesc texture;
  BufferDesc buffer;  // transient buffers: the largest size among the aliased resources
  std::uint32_t usage = 0;  // transients: the usage set every aliased resource has
  std::uint32_t last_use = 0;
  std::uint32_t first_resource = kNone;  // for the debug name
  std::uint64_t backend_id = 0;
};

struct GraphState {
  explicit GraphState(ResourceAllocator& a) : allocator(&a) {}

  ResourceAllocator* allocator;
  std::uint64_t frame = 0;
  std::uint32_t epoch = 1;

  // declarations
  std::vector<PassNode> passes;
  std::vector<ResourceNode> resources;
  std::vector<VersionNode> nodes;
  std::vector<Access> accesses;
  std::vector<std::string> after_names;
  std::unordered_map<std::string, std::uint32_t> pass_by_name;
  std::optional<Error> first_error;
  bool in_setup = false;
  Blackboard blackboard;

  // persistent across frames
  std::vector<HistoryEntry> histories;
  std::vector<PoolEntry> pool;
  std::deque<FrameTimings> timings;

  // compile results
  bool compiled = false;
  bool executed = false;
  std::vector<std::uint32_t> order;  // executed pass indices
  std::vector<PhysicalSlot> physical;
  std::vector<std::uint32_t> dep_begin;  // per position, into deps (size order+1)
  std::vector<std::uint32_t> deps;       // positions each position waits for

  // compile scratch, kept for its capacity
  std::vector<std::uint32_t> after_pass;  // run_after resolved, parallel to after_names
  std::vector<std::uint32_t> reader_begin;
  std::vector<std::uint32_t> readers;
  std::vector<std::uint32_t> edge_from;
  std::vector<std::uint32_t> edge_to;
  std::vector<std::uint32_t> adj_begin;
  std::vector<std::uint32_t> adj;
  std::vector<std::uint32_t> in_degree;
  std::vector<std::uint32_t> heap;
  std::vector<std::uint32_t> topo;
  std::vector<std::uint32_t> stack;
  std::vector<std::uint32_t> transients;
  std::vector<std::uint32_t> slot_writer;
  std::vector<std::vector<std::uint32_t>> slot_readers;
  std::vector<std::uint32_t> dep_mark;
  std::vector<std::uint32_t> slot_dirty_time;  // barrier derivation: when a slot was last stored to

  void fail(Error e) {
    if (!first_error) first_error = std::move(e);
  }
};

// Checks names and descs. A desc error names the field and value; callers add where it was
// declared with Error::with_context (only on failure: formatting costs more than checking).
[[nodiscard]] bool is_kebab_case_name(std::string_view name);
[[nodiscard]] std::optional<Error> validate_texture_desc(const TextureDesc& d);
[[nodiscard]] std::optional<Error> validate_buffer_desc(const BufferDesc& d);
[[nodiscard]] std::string_view kind_name(ResourceKind k);

}  // namespace brume::graph::detail
