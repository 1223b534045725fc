// FrameGraph declaration side: frames, passes, PassBuilder, imports, history textures, introspection.
#include "brume/graph/frame_graph.hpp"

#include <algorithm>

#include "graph_state.hpp"

namespace brume::graph {

using detail::GraphState;
using detail::kNone;
using detail::ResourceNode;
using detail::VersionNode;

namespace {

std::string where_pass(const GraphState& s, std::uint32_t pass) {
  return pass == kNone ? std::string("graph") : fmt::format("pass '{}'", s.passes[pass].name);
}

template <class Tag>
constexpr ResourceKind kind_of() {
  return std::is_same_v<Tag, TextureTag> ? ResourceKind::kTexture : ResourceKind::kBuffer;
}

// A new resource with its version 0 node; returns the node.
std::uint32_t add_resource(GraphState& s, ResourceNode r) {
  const auto res = static_cast<std::uint32_t>(s.resources.size());
  const auto node = static_cast<std::uint32_t>(s.nodes.size());
  r.latest_node = node;
  s.resources.push_back(std::move(r));
  s.nodes.push_back(VersionNode{res, 0, kNone, kNone, 0});
  return node;
}

template <class Tag>
ResourceHandle<Tag> handle_of(const GraphState& s, std::uint32_t node) {
  return ResourceHandle<Tag>{node, s.nodes[node].version, s.epoch};
}

// The node a handle names, or kNone after recording kUnknownHandle.
template <class Tag>
std::uint32_t resolve(GraphState& s, std::uint32_t pass, ResourceHandle<Tag> h, std::string_view verb) {
  const ResourceKind kind = kind_of<Tag>();
  if (!h.valid()) {
    s.fail(make_error(code(GraphErrc::kUnknownHandle), "{}: {} of an invalid {} handle", where_pass(s, pass),
                      verb, detail::kind_name(kind)));
    return kNone;
  }
  if (h.epoch != s.epoch || h.node >= s.nodes.size() || s.nodes[h.node].version != h.version ||
      s.resources[s.nodes[h.node].resource].kind != kind) {
    s.fail(make_error(code(GraphErrc::kUnknownHandle),
                      "{}: {} of {} handle (node {}, v{}, epoch {}) that this frame (epoch {}) never made",
                      where_pass(s, pass), verb, detail::kind_name(kind), h.node, h.version, h.epoch, s.epoch));
    return kNone;
  }
  return h.node;
}

template <class Tag, class Desc>
ResourceHandle<Tag> create(GraphState& s, std::uint32_t pass, std::string_view name, const Desc& desc,
                           ResourceOrigin origin, std::uint64_t external_id) {
  const ResourceKind kind = kind_of<Tag>();
  if (!detail::is_kebab_case_name(name)) {
    s.fail(make_error(code(GraphErrc::kInvalidName), "{}: {} name '{}' is not kebab-case with a module prefix",
                      where_pass(s, pass), detail::kind_name(kind), name));
    return {};
  }
  std::optional<Error> bad;
  if constexpr (std::is_same_v<Desc, TextureDesc>) {
    bad = detail::validate_texture_desc(desc);
  } else {
    bad = detail::validate_buffer_desc(desc);
  }
  if (!bad && origin == ResourceOrigin::kImported && external_id == 0) {
    bad = make_error(code(GraphErrc::kInvalidDesc), "backend_id = 0 (not a resource)");
  }
  if (bad) {
    s.fail(bad->with_context(fmt::format("{}: {} '{}'", where_pass(s, pass), detail::kind_name(kind), name)));
    return {};
  }
  ResourceNode r;
  r.name = std::string(name);
  r.kind = kind;
  r.origin = origin;
  r.needs_write = origin == ResourceOrigin::kTransient;
  if constexpr (std::is_same_v<Desc, TextureDesc>) {
    r.texture = desc;
  } else {
    r.buffer = desc;
  }
  r.external_id = external_id;
  return handle_of<Tag>(s, add_resource(s, std::move(r)));
}

template <class Tag>
using UsageOf = std::conditional_t<std::is_same_v<Tag, TextureTag>, TextureUsage, BufferUsage>;

template <class Usage>
std::uint32_t bits_of(Usage u) {
  return static_cast<std::uint32_t>(u);
}

// The first thing wrong with `usage` for this access, or nothing. Checked per call: the
// checks are a few bit operations, the messages are formatted only on failure.
template <class Tag>
std::optional<Error> usage_error(const GraphState& s, std::uint32_t pass, std::uint32_t node, UsageOf<Tag> usage,
                                 bool write) {
  using Usage = UsageOf<Tag>;
  constexpr bool kTexture = std::is_same_v<Tag, TextureTag>;
  const ResourceNode& r = s.resources[s.nodes[node].resource];
  const std::string_view verb = write ? "write" : "read";
  const std::uint32_t all = kTexture ? bits_of(kAllTextureUsages) : bits_of(kAllBufferUsages);
  const std::uint32_t u = bits_of(usage);
  if (u == 0 || (u & ~all) != 0) {
    return make_error(code(GraphErrc::kInvalidUsage), "pass '{}': {} of {} '{}' with usage {} (must be a non-empty set of {} bits)",
                      s.passes[pass].name, verb, detail::kind_name(r.kind), r.name, u,
                      kTexture ? "TextureUsage" : "BufferUsage");
  }
  std::uint32_t allowed = 0;
  if (write) {
    allowed = kTexture ? bits_of(kTextureWriteUsages) : bits_of(kBufferWriteUsages);
    // storage_read with storage_write: a read-modify-write of the version written over.
    if (has_any(usage, Usage::storage_write)) allowed |= bits_of(Usage::storage_read);
  } else {
    allowed = kTexture ? bits_of(kTextureReadUsages) : bits_of(kBufferReadUsages);
  }
  if ((u & ~allowed) != 0) {
    return make_error(code(GraphErrc::kUsageDirection), "pass '{}': {} of {} '{}' as {}: {} is not a {} usage{}",
                      s.passes[pass].name, verb, detail::kind_name(r.kind), r.name, to_string(usage),
                      to_string(static_cast<Usage>(u & ~allowed)), write ? "writing" : "reading",
                      write ? " (declare it with read())" : " (declare it with write())");
  }
  if constexpr (kTexture) {
    const bool depth = is_depth_format(r.texture.format);
    const Usage bad = depth ? usage & (Usage::storage_read | Usage::storage_write | Usage::color_target)
                            : usage & Usage::depth_target;
    if (bad != Usage::none) {
      return make_error(code(GraphErrc::kUsageFormat), "pass '{}': {} of texture '{}' as {}: a {} format cannot be {}",
                        s.passes[pass].name, verb, r.name, to_string(usage), depth ? "depth" : "color",
                        to_string(bad));
    }
  }
  if ((u & ~r.allowed_usage) != 0) {
    return make_error(code(GraphErrc::kHistoryUsage),
                      "pass '{}': {} of history texture '{}' as {}, but it was registered with usage {}",
                      s.passes[pass].name, verb, r.name, to_string(usage),
                      to_string(static_cast<Usage>(r.allowed_usage)));
  }
  return std::nullopt;
}

// Records that `pass` reads version `node` as `usage` (bits); false after recording why not.
bool declare_read(GraphState& s, std::uint32_t pass, std::uint32_t node, std::uint32_t usage) {
  const VersionNode& n = s.nodes[node];
  const ResourceNode& r = s.resources[n.resource];
  if (r.latest_node != node) {
    const VersionNode& latest = s.nodes[r.latest_node];
    s.fail(make_error(code(GraphErrc::kStaleVersion),
                      "pass '{}': reads {} '{}' v{}, but pass '{}' already wrote v{} (use the handle write() returned)",
                      s.passes[pass].name, detail::kind_name(r.kind), r.name, n.version,
                      s.passes[latest.producer].name, latest.version));
    return false;
  }
  if (n.producer == kNone && r.needs_write) {
    s.fail(make_error(code(GraphErrc::kReadBeforeWrite), "pass '{}': reads {} '{}' before any pass wrote it",
                      s.passes[pass].name, detail::kind_name(r.kind), r.name));
    return false;
  }
  // Reading what this pass itself wrote, or a version it already reads, adds no dependency,
  // only the usage.
  const bool own = n.producer == pass;
  const detail::PassNode& p = s.passes[pass];
  for (std::uint32_t a = p.access_begin; a < static_cast<std::uint32_t>(s.accesses.size()); ++a) {
    if (s.accesses[a].node == node && s.accesses[a].write == own) {
      s.accesses[a].usage |= usage;
      return true;
    }
  }
  s.accesses.push_back(detail::Access{node, false, usage});
  return true;
}

template <class Tag>
ResourceHandle<Tag> read(GraphState& s, std::uint32_t pass, ResourceHandle<Tag> h, UsageOf<Tag> usage) {
  const std::uint32_t node = resolve(s, pass, h, "read");
  if (node == kNone) return h;
  if (auto bad = usage_error<Tag>(s, pass, node, usage, false)) {
    s.fail(std::move(*bad));
    return h;
  }
  (void)declare_read(s, pass, node, bits_of(usage));
  return h;
}

template <class Tag>
ResourceHandle<Tag> write(GraphState& s, std::uint32_t pass, ResourceHandle<Tag> h, UsageOf<Tag> usage) {
  using Usage = UsageOf<Tag>;
  const std::uint32_t node = resolve(s, pass, h, "write");
  if (node == kNone) return {};
  if (auto bad = usage_error<Tag>(s, pass, node, usage, true)) {
    s.fail(std::move(*bad));
    return {};
  }
  const std::uint32_t res = s.nodes[node].resource;
  ResourceNode& r = s.resources[res];
  if (r.latest_node != node) {
    // The version after `node` was made by the first writer; find it for the message.
    std::uint32_t later = r.latest_node;
    while (s.nodes[later].prev != node) later = s.nodes[later].prev;
    s.fail(make_error(code(GraphErrc::kDuplicateWriter),
                      "pass '{}': writes {} '{}' v{}, but pass '{}' already wrote that version (two writers of one version)",
                      s.passes[pass].name, detail::kind_name(r.kind), r.name, s.nodes[node].version,
                      s.passes[s.nodes[later].producer].name));
    return {};
  }
  if (has_any(usage, Usage::storage_read) && !declare_read(s, pass, node, bits_of(Usage::storage_read))) return {};
  const auto new_node = static_cast<std::uint32_t>(s.nodes.size());
  s.nodes.push_back(VersionNode{res, s.nodes[node].version + 1, pass, node, 0});
  s.resources[res].latest_node = new_node;
  if (s.resources[res].origin != ResourceOrigin::kTransient) s.passes[pass].implied_side_effect = true;
  s.accesses.push_back(detail::Access{new_node, true, bits_of(usage)});
  return handle_of<Tag>(s, new_node);
}

ResourceInfo info_of(const GraphState& s, std::uint32_t res) {
  const ResourceNode& r = s.resources[res];
  ResourceInfo i;
  i.name = r.name;
  i.kind = r.kind;
  i.origin = r.origin;
  i.used = r.first_use != kNone;
  i.first_use = r.first_use;
  i.last_use = r.last_use;
  i.physical = r.physical;
  i.backend_id = r.backend_id;
  if (r.kind == ResourceKind::kTexture) {
    i.texture_usage = static_cast<TextureUsage>(r.usage);
  } else {
    i.buffer_usage = static_cast<BufferUsage>(r.usage);
  }
  return i;
}

}  // namespace

// --- PassBuilder --------------------------------------------------------------------------

TextureHandle PassBuilder::create_texture(std::string_view name, const TextureDesc& desc) {
  return create<TextureTag>(*state_, pass_, name, desc, ResourceOrigin::kTransient, 0);
}
BufferHandle PassBuilder::create_buffer(std::string_view name, const BufferDesc& desc) {
  return create<BufferTag>(*state_, pass_, name, desc, ResourceOrigin::kTransient, 0);
}
TextureHandle PassBuilder::import_texture(std::string_view name, const TextureDesc& desc, std::uint64_t id) {
  return create<TextureTag>(*state_, pass_, name, desc, ResourceOrigin::kImported, id);
}
BufferHandle PassBuilder::import_buffer(std::string_view name, const BufferDesc& desc, std::uint64_t id) {
  return create<BufferTag>(*state_, pass_, name, desc, ResourceOrigin::kImported, id);
}
TextureHandle PassBuilder::read(TextureHandle h, TextureUsage usage) { return graph::read(*state_, pass_, h, usage); }
BufferHandle PassBuilder::read(BufferHandle h, BufferUsage usage) { return graph::read(*state_, pass_, h, usage); }
TextureHandle PassBuilder::write(TextureHandle h, TextureUsage usage) { return graph::write(*state_, pass_, h, usage); }
BufferHandle PassBuilder::write(BufferHandle h, BufferUsage usage) { return graph::write(*state_, pass_, h, usage); }
void PassBuilder::side_effect() { state_->passes[pass_].side_effect = true; }
void PassBuilder::run_after(std::string_view pass_name) {
  state_->after_names.emplace_back(pass_name);
  state_->passes[pass_].after_end = static_cast<std::uint32_t>(state_->after_names.size());
}

// --- PassResources ------------------------------------------------------------------------

std::uint32_t PassResources::declared_resource(std::uint32_t node, int kind) const {
  const GraphState& s = *state_;
  BRUME_ASSERT(node < s.nodes.size(), "PassResources: handle not from this frame");
  const std::uint32_t res = s.nodes[node].resource;
  BRUME_ASSERT(static_cast<int>(s.resources[res].kind) == kind, "PassResources: handle of the wrong kind");
  const detail::PassNode& p = s.passes[pass_];
  for (std::uint32_t a = p.access_begin; a < p.access_end; ++a)
    if (s.nodes[s.accesses[a].node].resource == res) return res;
  BRUME_ASSERT(false, "PassResources: the pass did not declare this resource in setup");
  return kNone;
}
std::uint64_t PassResources::texture(TextureHandle h) const {
  return state_->resources[declared_resource(h.node, static_cast<int>(ResourceKind::kTexture))].backend_id;
}
std::uint64_t PassResources::buffer(BufferHandle h) const {
  return state_->resources[declared_resource(h.node, static_cast<int>(ResourceKind::kBuffer))].backend_id;
}
const TextureDesc& PassResources::desc(TextureHandle h) const {
  return state_->resources[declared_resource(h.node, static_cast<int>(ResourceKind::kTexture))].texture;
}
const BufferDesc& PassResources::desc(BufferHandle h) const {
  return state_->resources[declared_resource(h.node, static_cast<int>(ResourceKind::kBuffer))].buffer;
}
std::string_view PassResources::pass_name() const { return state_->passes[pass_].name; }

// --- FrameGraph ---------------------------------------------------------------------------

FrameGraph::FrameGraph(ResourceAllocator& allocator) : state_(std::make_unique<GraphState>(allocator)) {}

FrameGraph::~FrameGraph() {
  GraphState& s = *state_;
  for (const detail::PoolEntry& e : s.pool) {
    if (e.kind == ResourceKind::kTexture) {
      s.allocator->destroy_texture(e.id);
    } else {
      s.allocator->destroy_buffer(e.id);
    }
  }
  for (const detail::HistoryEntry& h : s.histories)
    for (std::uint64_t id : h.ids)
      if (id != 0) s.allocator->destroy_texture(id);
}

void FrameGraph::reset() {
  GraphState& s = *state_;
  BRUME_ASSERT(!s.in_setup, "FrameGraph::reset() inside a setup lambda");
  // History: what this frame wrote into `current` becomes next frame's `previous`.
  for (detail::HistoryEntry& h : s.histories) {
    if (h.registered) {
      h.contents_valid = h.written && s.executed;
      h.write_index = 1 - h.write_index;
    } else {
      h.contents_valid = false;  // skipped a frame: its contents are older than one frame
    }
    h.registered = false;
    h.written = false;
  }
  ++s.frame;
  ++s.epoch;
  std::erase_if(s.histories, [&](const detail::HistoryEntry& h) {
    if (s.frame - h.last_registered_frame <= kPoolIdleFrames) return false;
    for (std::uint64_t id : h.ids)
      if (id != 0) s.allocator->destroy_texture(id);
    return true;
  });
  for (detail::PoolEntry& e : s.pool) e.in_use = false;
  std::erase_if(s.pool, [&](const detail::PoolEntry& e) {
    if (s.frame - e.last_used_frame <= kPoolIdleFrames) return false;
    if (e.kind == ResourceKind::kTexture) {
      s.allocator->destroy_texture(e.id);
    } else {
      s.allocator->destroy_buffer(e.id);
    }
    return true;
  });
  s.passes.clear();
  s.resources.clear();
  s.nodes.clear();
  s.accesses.clear();
  s.after_names.clear();
  s.pass_by_name.clear();
  s.first_error.reset();
  s.blackboard.clear();
  s.compiled = false;
  s.executed = false;
  s.order.clear();
  s.physical.clear();
}

PassBuilder FrameGraph::begin_pass(std::string_view name, std::unique_ptr<detail::PassCallback> callback) {
  GraphState& s = *state_;
  BRUME_ASSERT(!s.in_setup, "FrameGraph::add_pass() inside another pass's setup");
  BRUME_ASSERT(!s.compiled && !s.executed, "FrameGraph::add_pass() after compile(): call reset() first");
  const auto index = static_cast<std::uint32_t>(s.passes.size());
  detail::PassNode p;
  p.name = std::string(name);
  p.callback = std::move(callback);
  p.access_begin = p.access_end = static_cast<std::uint32_t>(s.accesses.size());
  p.after_begin = p.after_end = static_cast<std::uint32_t>(s.after_names.size());
  s.passes.push_back(std::move(p));
  if (!detail::is_kebab_case_name(name)) {
    s.fail(make_error(code(GraphErrc::kInvalidName), "pass name '{}' is not kebab-case with a module prefix", name));
  } else if (!s.pass_by_name.try_emplace(std::string(name), index).second) {
    s.fail(make_error(code(GraphErrc::kDuplicatePassName), "pass '{}' added twice (pass names must be unique)", name));
  }
  s.in_setup = true;
  return PassBuilder(s, index);
}

void FrameGraph::end_pass() {
  GraphState& s = *state_;
  s.in_setup = false;
  s.passes.back().access_end = static_cast<std::uint32_t>(s.accesses.size());
}

TextureHandle FrameGraph::import_texture(std::string_view name, const TextureDesc& desc, std::uint64_t id) {
  BRUME_ASSERT(!state_->in_setup, "FrameGraph::import_texture() inside setup: use PassBuilder::import_texture()");
  return create<TextureTag>(*state_, kNone, name, desc, ResourceOrigin::kImported, id);
}
BufferHandle FrameGraph::import_buffer(std::string_view name, const BufferDesc& desc, std::uint64_t id) {
  BRUME_ASSERT(!state_->in_setup, "FrameGraph::import_buffer() inside setup: use PassBuilder::import_buffer()");
  return create<BufferTag>(*state_, kNone, name, desc, ResourceOrigin::kImported, id);
}

HistoryTexture FrameGraph::history_texture(std::string_view name, const TextureDesc& desc, TextureUsage usage) {
  GraphState& s = *state_;
  BRUME_ASSERT(!s.in_setup, "FrameGraph::history_texture() inside a setup lambda");
  BRUME_ASSERT(!s.compiled, "FrameGraph::history_texture() after compile()");
  if (!detail::is_kebab_case_name(name)) {
    s.fail(make_error(code(GraphErrc::kInvalidName), "history texture name '{}' is not kebab-case with a module prefix", name));
    return {};
  }
  const std::string where = fmt::format("history texture '{}'", name);
  if (auto bad = detail::validate_texture_desc(desc)) {
    s.fail(bad->with_context(where));
    return {};
  }
  const auto u = static_cast<std::uint32_t>(usage);
  if (u == 0 || (u & ~static_cast<std::uint32_t>(kAllTextureUsages)) != 0) {
    s.fail(make_error(code(GraphErrc::kInvalidUsage), "{}: usage {} (must be a non-empty set of TextureUsage bits)",
                      where, u));
    return {};
  }
  auto it = std::find_if(s.histories.begin(), s.histories.end(), [&](const detail::HistoryEntry& h) { return h.name == name; });
  if (it != s.histories.end() && it->registered) {
    if (it->desc == desc && it->usage == usage) return it->handles;
    s.fail(make_error(code(GraphErrc::kHistoryMismatch),
                      "{}: registered twice this frame with different descs or usages ({}x{}x{} {} vs {}x{}x{} {})",
                      where, it->desc.width, it->desc.height, it->desc.depth, to_string(it->usage), desc.width,
                      desc.height, desc.depth, to_string(usage)));
    return {};
  }
  if (it != s.histories.end() && (!(it->desc == desc) || it->usage != usage)) {
    // Resized, reformatted or used differently: the textures are made anew, without contents.
    for (std::uint64_t& id : it->ids) {
      if (id != 0) s.allocator->destroy_texture(id);
      id = 0;
    }
    it->desc = desc;
    it->usage = usage;
    it->contents_valid = false;
  }
  if (it == s.histories.end()) {
    detail::HistoryEntry h;
    h.name = std::string(name);
    h.desc = desc;
    h.usage = usage;
    s.histories.push_back(std::move(h));
    it = std::prev(s.histories.end());
  }
  for (std::uint32_t k = 0; k < 2; ++k) {
    if (it->ids[k] != 0) continue;
    Result<std::uint64_t> id = s.allocator->create_texture(desc, usage, it->name);
    if (!id.ok()) {
      s.fail(make_error(code(GraphErrc::kAllocationFailed), "{}: the allocator failed: {}", where, id.error().message));
      return {};
    }
    it->ids[k] = *id;
    it->contents_valid = false;
  }
  it->registered = true;
  it->last_registered_frame = s.frame;
  const auto history_index = static_cast<std::uint32_t>(it - s.histories.begin());
  auto make = [&](bool current) {
    ResourceNode r;
    r.name = current ? it->name : it->name + "-previous";
    r.kind = ResourceKind::kTexture;
    r.origin = ResourceOrigin::kHistory;
    r.needs_write = current;
    r.texture = desc;
    r.external_id = it->ids[current ? it->write_index : 1 - it->write_index];
    r.history = history_index;
    r.history_current = current;
    r.allowed_usage = u;
    return handle_of<TextureTag>(s, add_resource(s, std::move(r)));
  };
  it->handles.previous = make(false);
  it->handles.current = make(true);
  it->handles.previous_valid = it->contents_valid;
  return it->handles;
}

Blackboard& FrameGraph::blackboard() { return state_->blackboard; }
const Blackboard& FrameGraph::blackboard() const { return state_->blackboard; }

std::uint64_t FrameGraph::frame() const { return state_->frame; }
std::uint32_t FrameGraph::pass_count() const { return static_cast<std::uint32_t>(state_->passes.size()); }

PassInfo FrameGraph::pass(std::uint32_t index) const {
  const GraphState& s = *state_;
  BRUME_ASSERT(index < s.passes.size(), "FrameGraph::pass(): index out of range");
  const detail::PassNode& p = s.passes[index];
  return PassInfo{p.name, s.compiled ? p.culled : false, p.side_effect || p.implied_side_effect,
                  s.compiled ? p.position : kNotExecuted, s.compiled ? p.barriers : PassBarriers{}};
}

std::span<const std::uint32_t> FrameGraph::execution_order() const { return state_->order; }
std::uint32_t FrameGraph::resource_count() const { return static_cast<std::uint32_t>(state_->resources.size()); }

ResourceInfo FrameGraph::resource(std::uint32_t index) const {
  BRUME_ASSERT(index < state_->resources.size(), "FrameGraph::resource(): index out of range");
  return info_of(*state_, index);
}
ResourceInfo FrameGraph::resource(TextureHandle h) const {
  BRUME_ASSERT(h.valid() && h.epoch == state_->epoch && h.node < state_->nodes.size(), "FrameGraph::resource(): stale handle");
  return info_of(*state_, state_->nodes[h.node].resource);
}
ResourceInfo FrameGraph::resource(BufferHandle h) const {
  BRUME_ASSERT(h.valid() && h.epoch == state_->epoch && h.node < state_->nodes.size(), "FrameGraph::resource(): stale handle");
  return info_of(*state_, state_->nodes[h.node].resource);
}

std::size_t FrameGraph::pooled_resource_count() const { return state_->pool.size(); }

const FrameTimings* FrameGraph::timings(std::uint64_t frame_index) const {
  for (const FrameTimings& t : state_->timings)
    if (t.frame == frame_index) return &t;
  return nullptr;
}

}  // namespace brume::graph
