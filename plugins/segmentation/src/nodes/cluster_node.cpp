// segmentation.cluster — thesis §4.3.5.
#include "algorithms/euclidean_clustering.h"
#include "homesight/types/segment.h"
#include "nodes/node_support.h"
#include "homesight/registry.h"
#include "nodes/table41.h"

namespace homesight::seg {
namespace {

class ClusterNode : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Euclidean clustering (thesis §4.3.5) of the floor-projected voxels with cluster_tolerance: single "
        "linkage, as pcl::EuclideanClusterExtraction; the groups so formed are groups of the unprojected voxels.");
    c.input<Segments>("projected", "the floor-projected voxels (segmentation.project_to_floor)");
    c.input<Plane>("plane", "the floor plane the voxels were projected on");
    c.output<Segments>(
        "clusters",
        "one Segment per cluster whose indices are VOXEL NUMBERS (positions in the voxel list), not frame "
        "indices — segmentation.reject restores full resolution; centroid: mean of the projected voxels");
    declare_timing_output(c);
    declare_cluster(c);
  }
  void configure(const Params& p) override { s_ = read_cluster(p); }
  void process(ProcessContext& ctx) override {
    const StopWatch watch;
    const Segments& voxels = ctx.in<Segments>("projected");
    std::vector<Eigen::Vector3f> pts;
    pts.reserve(voxels.size());
    for (const auto& v : voxels) pts.push_back(v.centroid);
    const auto groups = euclidean_clusters(pts, usable_plane(ctx.in<Plane>("plane").coefficients), s_.tolerance);
    Segments out(groups.size());
    for (std::size_t g = 0; g < groups.size(); ++g) {
      out[g].indices = groups[g];
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (int v : groups[g]) sum += pts[std::size_t(v)];
      out[g].centroid = sum / float(groups[g].size());
    }
    ctx.out<Segments>("clusters", std::move(out));
    watch.emit(ctx);
  }

 private:
  ClusterSettings s_;
};

}  // namespace

void register_cluster(Registry& r) { r.node<ClusterNode>("segmentation.cluster"); }

}  // namespace homesight::seg
