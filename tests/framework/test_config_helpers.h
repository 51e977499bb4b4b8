#pragma once
// Shared by the test_config_* files: load a pipeline from text and get its diagnostics.
#include <string>
#include <vector>

#include "homesight/runtime/graph.h"
#include "test_support.h"

namespace homesight::test {

// Every diagnostic of loading `text` (as "FILE:LINE:COL: error: message"); empty when it loads.
inline std::vector<std::string> config_errors(const std::string& text, const LoadOptions& options = {},
                                              const std::string& path = "pipe.yaml") {
  try {
    load_graph_text(text, path, test_registry(), options);
  } catch (const ConfigErrors& e) {
    std::vector<std::string> out;
    for (const auto& d : e.diagnostics()) out.push_back(d.str());
    return out;
  }
  return {};
}

// The one diagnostic of loading `text`; fails the test if there is not exactly one.
inline std::string only_error(const std::string& text, const LoadOptions& options = {},
                              const std::string& path = "pipe.yaml") {
  auto errors = config_errors(text, options, path);
  if (errors.size() != 1)
    for (const auto& e : errors) MESSAGE(e);
  REQUIRE(errors.size() == 1);
  return errors.front();
}

inline Graph load_text(const std::string& text, const LoadOptions& options = {},
                       const std::string& path = "pipe.yaml") {
  try {
    return load_graph_text(text, path, test_registry(), options);
  } catch (const ConfigErrors& e) {
    const std::string errors = std::string("unexpected config errors:\n") + e.what();
    FAIL(errors);
    throw;
  }
}

// A minimal valid pipeline head: one source named `test`.
inline const char* kOneSource = "sources:\n  test: {type: test.counter}\n";

}  // namespace homesight::test
