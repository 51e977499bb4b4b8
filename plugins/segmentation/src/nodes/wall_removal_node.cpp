// segmentation.wall_removal — thesis §4.3.3, Algorithm 2.
#include "algorithms/wall_removal.h"
#include "nodes/node_support.h"
#include "homesight/registry.h"
#include "nodes/table41.h"

namespace homesight::seg {
namespace {

class WallRemovalNode : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Algorithm 2 (thesis §4.3.3): iterative RANSAC on a temporary copy of the points; a plane of more than "
        "wall_min_points inliers leaves the temporary cloud, and is removed from the result when it is vertical "
        "(|normal · floor normal| < wall_max_dot). Stops when no plane is found, the plane is not larger than "
        "wall_min_points, or fewer than wall_min_points points remain (the thesis' rule, its typo corrected).");
    c.input<Frame>("frame", "the frame");
    c.input<Indices>("indices", "the points left after floor removal");
    c.input<Plane>("plane", "the floor plane (the refined one from floor removal)");
    c.output<Indices>("indices", "the points left, ascending");
    c.output<Indices>("walls", "the wall points");
    declare_timing_output(c);
    declare_walls(c);
  }
  void configure(const Params& p) override { s_ = read_walls(p); }
  void process(ProcessContext& ctx) override {
    const StopWatch watch;
    const CloudView view(frame_input(ctx));
    WallRemoval w = remove_walls(view, gather(view, checked_indices(ctx, "indices", view)),
                                 ctx.in<Plane>("plane").coefficients, s_);
    ctx.out<Indices>("indices", Indices{std::vector<int>(w.remaining.index.begin(), w.remaining.index.end())});
    ctx.out<Indices>("walls", Indices{std::move(w.walls)});
    watch.emit(ctx);
  }

 private:
  WallSettings s_;
};

}  // namespace

void register_wall_removal(Registry& r) { r.node<WallRemovalNode>("segmentation.wall_removal"); }

}  // namespace homesight::seg
