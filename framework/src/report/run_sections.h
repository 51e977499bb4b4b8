#pragma once
// The sections of a run directory's report, one function each; each returns "" when the run
// has nothing for it (so a pipeline without eval nodes gets no measures tables, a run without a
// semantic map no map picture).
#include <map>
#include <string>
#include <vector>

#include "homesight/json.h"
#include "pipeline_graph.h"

namespace homesight::report {

struct RunData {
  std::string dir;
  Json results;                              // results.json (an object)
  Json profile, errors, plugins;             // null when absent or unreadable
  std::string config_text;                   // config.resolved.yaml, "" when absent
  PipelineGraph graph;                       // read from it; no nodes when absent or unreadable
  std::map<std::string, std::string> types;  // node → type (profile.json, else the config)
  std::vector<std::string> trainable;        // nodes with fitted state (profile.json)
  std::string type_of(const std::string& node) const;
  const Json& node_results(const std::string& node) const;
};

std::string graph_section(const RunData& run);
std::string recognition_section(const RunData& run);   // eval.recognition nodes
std::string segmentation_section(const RunData& run);  // eval.segmentation nodes
std::string measures_section(const RunData& run);      // every node's results (depth 1-2)
std::string semantic_map_section(const RunData& run);
std::string pictures_section(const RunData& run);  // other pictures in artifacts/
std::string artifact_tables_section(const RunData& run);
std::string timings_section(const RunData& run);
std::string failures_section(const RunData& run);

// Shared by the sections: the results' nodes in order, the node's heading.
std::vector<std::string> result_nodes(const RunData& run);
std::string node_heading(const RunData& run, const std::string& node);

}  // namespace homesight::report
