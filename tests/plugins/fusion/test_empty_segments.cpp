// Fault isolation (docs/reliability.md): a frame whose segmentation finds nothing costs nothing but its own
// recognitions. The demo pipeline (pipelines/demo.yaml, 2 views per angle, 12 online frames) runs with a node
// that empties every other test frame's candidate set: every feature, classifier, vote,
// multi-view and evaluation node must take the empty set in its stride (the run aborts on any
// error), and those frames still count as frames with no candidate.
#include <string>

#include "homesight/node.h"
#include "homesight/params.h"
#include "homesight/runtime/executor.h"
#include "homesight/runtime/graph.h"
#include "homesight/types/segment.h"
#include "test_support.h"

using namespace homesight;

namespace {

// Forwards the segments, except on test frames with an odd index, where there are none.
class DropSegments : public Node {
 public:
  static void declare(Contract& c) {
    c.doc("test: empties the candidate set of odd online frames");
    c.input<Segments>("segments", "candidates");
    c.output<Segments>("segments", "the same, or none");
  }
  void process(ProcessContext& ctx) override {
    const bool online = !ctx.sample().sequence.empty();  // the simulator's online tour is a sequence
    if (online && ctx.sample().index % 2)
      ctx.out("segments", Segments{});
    else
      ctx.output("segments", ctx.input("segments"));
  }
};

Registry& registry() {
  static Registry& r = []() -> Registry& {
    Registry& reg = test::plugin_registry();
    reg.node<DropSegments>("test.drop_segments");
    return reg;
  }();
  return r;
}

// Replaces every `from` in `text` by `to`; how many.
int replace_all(std::string& text, const std::string& from, const std::string& to) {
  int n = 0;
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()), ++n)
    text.replace(at, from.size(), to);
  return n;
}

RunSummary run_demo(const test::TempDir& tmp, const std::string& name, bool drop) {
  std::string yaml = test::read_file(test::source_dir() + "/pipelines/demo.yaml");
  if (drop) {
    // Everything downstream of the segmentation reads the emptied set.
    REQUIRE(replace_all(yaml, "segments: segment.segments", "segments: drop.segments") > 0);
    REQUIRE(replace_all(
                yaml, "\n  # §3.3.4",
                "\n  drop:\n    type: test.drop_segments\n    inputs: {segments: segment.segments}\n  # §3.3.4") == 1);
  }
  test::write_file(tmp / (name + ".yaml"), yaml);
  LoadOptions load;
  load.vars = {"per_angle=2"};
  load.sets = {"test.frames=12"};  // 12 of the tour's 40 frames, 6 of them emptied
  const Graph g = load_graph(tmp / (name + ".yaml"), registry(), load);
  RunOptions o;
  o.out_dir = tmp / name;
  o.cache_dir = tmp / "cache";
  o.timing_table = false;
  o.threads = 2;
  o.on_error = int(OnError::Abort);
  return run(g, registry(), o);
}

}  // namespace

TEST_CASE("frames whose candidate set is empty pass features, classifiers, fusion and evaluation") {
  test::TempDir tmp;
  const RunSummary full = run_demo(tmp, "full", false);
  const RunSummary dropped = run_demo(tmp, "dropped", true);
  CHECK(dropped.failed == 0);
  CHECK(dropped.samples == full.samples);
  const Json& a = full.results["nodes"]["recognition"];
  const Json& b = dropped.results["nodes"]["recognition"];
  INFO(b.dump());
  // About half the candidates are gone, and so are their views; nothing failed.
  CHECK(b["candidates"].get<int>() < a["candidates"].get<int>());
  CHECK(b["candidates"].get<int>() > 0);
  CHECK(b["views"].get<int>() < a["views"].get<int>());
  CHECK(b["recall"].is_number());
}
