// FrameGraph::to_dot(): Graphviz of the compiled graph; culled passes and unused versions drawn dashed.
#include <string>

#include "brume/graph/frame_graph.hpp"
#include "graph_state.hpp"

namespace brume::graph {

std::string FrameGraph::to_dot() const {
  const detail::GraphState& s = *state_;
  BRUME_ASSERT(s.compiled, "FrameGraph::to_dot() without a successful compile()");
  std::string out = fmt::format("digraph \"frame-{}\" {{\n  rankdir=LR;\n  node [fontname=\"Helvetica\"];\n", s.frame);
  for (std::uint32_t p = 0; p < s.passes.size(); ++p) {
    const detail::PassNode& pass = s.passes[p];
    if (pass.culled) {
      out += fmt::format("  p{} [shape=box, style=dashed, color=gray50, fontcolor=gray50, label=\"{}\\n(culled)\"];\n",
                         p, pass.name);
    } else {
      std::string barriers;
      if (pass.barriers.before != BarrierFlags::none)
        barriers += fmt::format("\\nbarrier before: {}", to_string(pass.barriers.before));
      if (pass.barriers.after != BarrierFlags::none)
        barriers += fmt::format("\\nbarrier after: {}", to_string(pass.barriers.after));
      out += fmt::format("  p{} [shape=box, style=\"rounded,filled\", fillcolor={}, label=\"{}\\n#{}{}\"];\n", p,
                         pass.side_effect || pass.implied_side_effect ? "salmon" : "orange", pass.name,
                         pass.position, barriers);
    }
  }
  // Only versions some pass touched: version 0 of a transient exists only to be written.
  std::vector<bool> shown(s.nodes.size(), false);
  for (const detail::Access& a : s.accesses) shown[a.node] = true;
  for (std::uint32_t v = 0; v < s.nodes.size(); ++v) {
    if (!shown[v]) continue;
    const detail::VersionNode& node = s.nodes[v];
    const detail::ResourceNode& r = s.resources[node.resource];
    const char* fill = r.origin == ResourceOrigin::kImported  ? "lightblue"
                       : r.origin == ResourceOrigin::kHistory ? "khaki"
                                                              : "palegreen";
    const bool used = r.first_use != detail::kNone;
    std::string where = used ? fmt::format("slot {} id {}", r.physical, r.backend_id) : std::string("unused");
    out += fmt::format("  r{} [shape=ellipse, style=\"{}\", fillcolor={}, label=\"{} v{}\\n{} {}\"];\n", v,
                       used ? "filled" : "dashed", fill, r.name, node.version, detail::kind_name(r.kind), where);
  }
  for (std::uint32_t p = 0; p < s.passes.size(); ++p) {
    const detail::PassNode& pass = s.passes[p];
    const char* style = pass.culled ? ", style=dashed, color=gray50" : "";
    for (std::uint32_t a = pass.access_begin; a < pass.access_end; ++a) {
      const detail::Access& access = s.accesses[a];
      const std::string usage = s.resources[s.nodes[access.node].resource].kind == ResourceKind::kTexture
                                    ? to_string(static_cast<TextureUsage>(access.usage))
                                    : to_string(static_cast<BufferUsage>(access.usage));
      if (access.write) {
        out += fmt::format("  p{} -> r{} [label=\"{}\"{}];\n", p, access.node, usage, style);
      } else {
        out += fmt::format("  r{} -> p{} [label=\"{}\"{}];\n", access.node, p, usage, style);
      }
    }
  }
  out += "}\n";
  return out;
}

}  // namespace brume::graph
