// io.dataset (plugins/io/src/nodes/dataset_nodes.cpp, algorithms/simulator/dataset_format.cpp): any index.jsonl
// and files → every listed sample reads into a Frame or fails with a data Error naming a file;
// enumerate fails only with a data Error naming index.jsonl. The input is split at "\n@@\n"
// into index.jsonl, cloud/a.pcd, instance/a.png and class/a.png of a dataset in the scratch
// directory, beside which lies a valid cloud outside the dataset (outside.pcd): a sample that
// reads must have named a file inside the dataset.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <string>

#include "algorithms/formats/pcd.h"
#include "fuzz_util.h"
#include "homesight/error.h"
#include "homesight/registry.h"
#include "homesight/runtime/graph.h"
#include "homesight/runtime/plugin_loader.h"
#include "homesight/types/frame.h"

using namespace homesight;
namespace fs = std::filesystem;

namespace {

Registry& registry() {
  static Registry r = [] {
    Registry reg;
    for (const auto& rec : load_plugins(reg, {(fuzz::build_dir() / "lib" / "homesight" / "plugins").string()}))
      if (!rec.loaded) fuzz::fail("plugin " + rec.file + " refused: " + rec.reason);
    return reg;
  }();
  return r;
}

void check_data_error(const Error& e, const char* stage) {
  if (e.category() != ErrorCategory::Data) fuzz::fail(std::string(stage) + ": not a data error: " + e.describe());
  if (e.message().find(fuzz::scratch().string()) == std::string::npos)
    fuzz::fail(std::string(stage) + ": the error names no file of the dataset: " + e.message());
}

bool inside(const fs::path& root, const fs::path& p) {
  std::error_code ec;
  const fs::path r = fs::weakly_canonical(root, ec), q = fs::weakly_canonical(p, ec);
  auto a = r.begin(), b = q.begin();
  for (; a != r.end() && b != q.end() && *a == *b; ++a, ++b) {}
  return a == r.end();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  registry();
  Frame::Cloud outside(2, 1);
  for (auto& p : outside) p.x = p.y = p.z = 1.0f;
  io::pcd::save((fuzz::scratch() / "outside.pcd").string(), outside, io::pcd::Format::Binary);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 64 * 1024) return -1;
  const auto parts = fuzz::split(std::string(reinterpret_cast<const char*>(data), size), "\n@@\n", 4);
  const fs::path root = fuzz::scratch() / "ds";
  std::error_code ec;
  fs::remove_all(root, ec);
  fuzz::write_scratch("ds/index.jsonl", parts[0]);
  if (!parts[1].empty()) fuzz::write_scratch("ds/cloud/a.pcd", parts[1]);
  if (!parts[2].empty()) fuzz::write_scratch("ds/instance/a.png", parts[2]);
  if (!parts[3].empty()) fuzz::write_scratch("ds/class/a.png", parts[3]);

  Registry& r = registry();
  const NodeType* t = r.find_node("io.dataset");
  if (!t) fuzz::fail("io.dataset is not registered");
  std::vector<Diagnostic> diags;
  const Json params = resolve_params(t->contract, Json{{"path", root.string()}}, r, "io.dataset", {},
                                     SourceLocation{"<fuzz>", 0, 0}, diags);
  if (!diags.empty()) fuzz::fail("params: " + diags.front().str());
  auto node = r.create("io.dataset");
  auto* source = dynamic_cast<SourceNode*>(node.get());
  node->configure(Params("io.dataset", params, &r, &t->contract));
  std::vector<SampleInfo> samples;
  try {
    samples = source->enumerate();
  } catch (const Error& e) {
    check_data_error(e, "enumerate");
    return 0;
  } catch (const std::exception& e) {
    fuzz::fail(std::string("enumerate threw a foreign exception: ") + e.what());
  }
  for (const SampleInfo& s : samples) {
    PortValues in(&t->contract.inputs()), out(&t->contract.outputs());
    const std::string name = "io.dataset", dir = fuzz::scratch().string();
    ProcessContext ctx(s, in, out, name, dir);
    try {
      node->process(ctx);
    } catch (const Error& e) {
      check_data_error(e, "process");
      continue;
    } catch (const std::exception& e) {
      fuzz::fail(std::string("process threw a foreign exception: ") + e.what());
    }
    const Frame& f = out.get<Frame>("frame");
    if (!f.cloud || f.cloud->empty()) fuzz::fail("a sample read without a cloud");
    for (const char* key : {"cloud", "instance", "class"})
      if (s.meta.contains(key) && s.meta[key].is_string() && !inside(root, root / s.meta[key].get<std::string>()))
        fuzz::fail(std::string("read a sample whose \"") + key +
                   "\" leads outside the dataset: " + s.meta[key].get<std::string>());
  }
  return 0;
}
