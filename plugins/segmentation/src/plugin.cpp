// The segmentation plugin: thesis chapter 4 as a chain of nodes, the same chain as one composite
// node, two stock-PCL baselines, and the mask of a frame that shows one object.
#include "homesight/plugin.h"
#include "homesight/serialize.h"
#include "homesight/types/timing.h"
#include "nodes/registration.h"

namespace homesight::seg {

void register_timing_type(Registry& r) {
  r.type<Timing>(
      "how long a node took on one sample (node name, milliseconds)",
      [](const Timing& t) { return Json{{"node", t.node}, {"ms", t.ms}}; },
      [](const Timing& t, std::ostream& os) {
        bin::write_string(os, t.node);
        bin::write(os, t.ms);
      },
      [](std::istream& is) {
        Timing t;
        t.node = bin::read_string(is);
        t.ms = bin::read<double>(is);
        return t;
      });
}

}  // namespace homesight::seg

namespace {
void register_segmentation(homesight::Registry& r) {
  using namespace homesight::seg;
  register_timing_type(r);
  register_calibrate_floor(r);
  register_distance_filter(r);
  register_normals(r);
  register_floor_removal(r);
  register_wall_removal(r);
  register_voxel_grid(r);
  register_project_to_floor(r);
  register_cluster(r);
  register_reject(r);
  register_geometric(r);
  register_mask(r);
  register_partial_views(r);
  register_pcl_stock(r);
  register_pcl_organized(r);
}
}  // namespace

// 0.3.0: integral-image normals restart their prefix sums along a row every 32 columns (values
// changed in the last bits), so a cache holds no normals, nor anything computed from them, of
// 0.1.0 (nor of 0.2.0, whose 64-column blocks were reverted).
HOMESIGHT_PLUGIN("segmentation", "0.3.0", register_segmentation)
