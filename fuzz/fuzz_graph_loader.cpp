// The graph loader: YAML text → a validated graph, or ConfigErrors whose every diagnostic is
// located in a file. Goes through parse → resolve (vars, includes, --set) → validate → plan
// against a registry with every real plugin of the build and the test fixture plugin loaded.
// Leading lines "#!set node.param=value" / "#!var name=value" become LoadOptions.
// A graph that loads must load again from its resolved YAML (config.resolved.yaml is re-runnable)
// and print as DOT.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "fuzz_util.h"
#include "homesight/error.h"
#include "homesight/registry.h"
#include "homesight/runtime/graph.h"
#include "homesight/runtime/plugin_loader.h"

using namespace homesight;

namespace {

const Registry& registry() {
  static Registry r = [] {
    Registry reg;
    const auto lib = fuzz::build_dir() / "lib" / "homesight";
    for (const auto& rec : load_plugins(reg, {(lib / "plugins").string(), (lib / "test-plugins").string()}))
      if (!rec.loaded) fuzz::fail("plugin " + rec.file + " refused: " + rec.reason);
    return reg;
  }();
  return r;
}

void check_located(const ConfigErrors& e, const char* stage) {
  if (e.diagnostics().empty()) fuzz::fail(std::string(stage) + ": ConfigErrors without a diagnostic");
  for (const auto& d : e.diagnostics())
    if (d.location.file.empty() || d.message.empty())
      fuzz::fail(std::string(stage) + ": unlocated or empty diagnostic '" + d.str() + "'");
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  registry();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 64 * 1024) return -1;  // pipelines are small; keep executions fast
  std::string text(reinterpret_cast<const char*>(data), size);
  LoadOptions options;
  while (text.rfind("#!set ", 0) == 0 || text.rfind("#!var ", 0) == 0) {
    const auto eol = text.find('\n');
    const std::string arg = text.substr(6, eol == std::string::npos ? std::string::npos : eol - 6);
    (text[2] == 's' ? options.sets : options.vars).push_back(arg);
    text = eol == std::string::npos ? std::string() : text.substr(eol + 1);
  }
  // Includes are resolved against the scratch directory (empty: they are missing).
  const std::string path = (fuzz::scratch() / "pipeline.yaml").string();
  Graph g;
  try {
    g = load_graph_text(text, path, registry(), options);
  } catch (const ConfigErrors& e) {
    check_located(e, "load");
    return 0;
  } catch (const Error& e) {
    fuzz::fail("load threw a non-config homesight::Error: " + e.describe());
  } catch (const std::exception& e) {
    fuzz::fail(std::string("load threw a foreign exception: ") + e.what());
  }
  (void)to_dot(g);
  try {
    (void)load_graph_text(g.resolved_yaml, path, registry());
  } catch (const ConfigErrors& e) {
    fuzz::fail("the resolved YAML of a graph that loaded does not load again:\n" + e.describe() + "\n--- resolved:\n" +
               g.resolved_yaml);
  } catch (const std::exception& e) {
    fuzz::fail(std::string("reloading the resolved YAML threw: ") + e.what());
  }
  return 0;
}
