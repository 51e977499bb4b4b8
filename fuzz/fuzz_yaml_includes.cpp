// The YAML loader's alias and include handling (framework/src/config/yaml_tree.cpp, loader.cpp):
// a main file and two include files (the input split at "\n@@\n" into main.yaml, a.yaml and
// b.yaml in the scratch directory; each may include the others, itself, or /dev/zero) either
// load or throw ConfigErrors whose every diagnostic is located in a file — within the fuzzer's
// memory limit, whatever the aliases and includes multiply to. yaml_to_json, which reads other
// YAML (sweeps' spaces), gets the main text too.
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
    for (const auto& rec : load_plugins(reg, {(fuzz::build_dir() / "lib" / "homesight" / "test-plugins").string()}))
      if (!rec.loaded) fuzz::fail("plugin " + rec.file + " refused: " + rec.reason);
    return reg;
  }();
  return r;
}

void check_located(const ConfigErrors& e, const char* stage) {
  if (e.diagnostics().empty()) fuzz::fail(std::string(stage) + ": ConfigErrors without a diagnostic");
  for (const auto& d : e.diagnostics())
    if (d.location.file.empty() || d.message.empty())
      fuzz::fail(std::string(stage) + ": unlocated diagnostic '" + d.str() + "'");
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  registry();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 64 * 1024) return -1;
  const auto parts = fuzz::split(std::string(reinterpret_cast<const char*>(data), size), "\n@@\n", 3);
  const std::string main = fuzz::write_scratch("main.yaml", parts[0]);
  fuzz::write_scratch("a.yaml", parts[1]);
  fuzz::write_scratch("b.yaml", parts[2]);
  try {
    (void)load_graph(main, registry(), {});
  } catch (const ConfigErrors& e) {
    check_located(e, "load_graph");
  } catch (const std::exception& e) {
    fuzz::fail(std::string("load_graph threw a foreign exception: ") + e.what());
  }
  try {
    (void)yaml_to_json(parts[0], "main.yaml");
  } catch (const ConfigErrors& e) {
    check_located(e, "yaml_to_json");
  } catch (const std::exception& e) {
    fuzz::fail(std::string("yaml_to_json threw a foreign exception: ") + e.what());
  }
  return 0;
}
