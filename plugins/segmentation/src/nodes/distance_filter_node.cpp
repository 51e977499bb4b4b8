// segmentation.distance_filter — thesis §4.3.2.
#include "algorithms/distance_filter.h"
#include "nodes/node_support.h"
#include "homesight/registry.h"
#include "nodes/table41.h"

namespace homesight::seg {
namespace {

class DistanceFilter : public Node {
 public:
  static void declare(Contract& c) {
    c.doc("Keeps the measured points no farther than max_distance along the optical axis (thesis §4.3.2).");
    c.input<Frame>("frame", "the frame");
    c.output<Indices>("indices", "the points in range, ascending");
    declare_timing_output(c);
    declare_distance(c);
  }
  void configure(const Params& p) override { s_ = read_distance(p); }
  void process(ProcessContext& ctx) override {
    const StopWatch watch;
    const CloudView view(frame_input(ctx));
    ctx.out<Indices>("indices", Indices{points_in_range(view, s_.max_distance)});
    watch.emit(ctx);
  }

 private:
  DistanceSettings s_;
};

}  // namespace

void register_distance_filter(Registry& r) { r.node<DistanceFilter>("segmentation.distance_filter"); }

}  // namespace homesight::seg
