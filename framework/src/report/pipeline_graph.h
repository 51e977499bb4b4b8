#pragma once
// The pipeline of a run, read back from its config.resolved.yaml (no plugin needs to be
// loaded), and drawn as an SVG: a layered layout by topological depth, top to bottom, the
// nodes' name and type in their boxes, output port names under a box and input port names above
// it. Graphviz is not needed.
#include <string>
#include <vector>

namespace homesight::report {

struct GraphNode {
  std::string name, type;
  std::string detail;      // a third line (the source node lists the named sources)
  bool trainable = false;  // drawn with a double border
};
struct GraphEdge {
  std::size_t from = 0, to = 0;  // indices into nodes
  std::string from_port, to_port;
};
struct PipelineGraph {
  std::string name, doc;
  std::vector<GraphNode> nodes;  // nodes[0] is "source", the current source
  std::vector<GraphEdge> edges;
};

// Throws Error(Data) naming `file` when the text is not a pipeline.
PipelineGraph read_pipeline_graph(const std::string& yaml_text, const std::string& file);
std::string graph_svg(const PipelineGraph& g, const std::string& id);

}  // namespace homesight::report
