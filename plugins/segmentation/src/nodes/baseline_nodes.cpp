// segmentation.pcl_stock and segmentation.pcl_organized — the baselines of the comparison.
#include "algorithms/pcl_baselines.h"
#include "nodes/node_support.h"
#include "homesight/registry.h"
#include "nodes/segmenter_ports.h"
#include "nodes/table41.h"

namespace homesight::seg {
namespace {

template <GeometricResult (*Segment)(const Frame&, const Plane&, const GeometricSettings&)>
class Baseline : public Node {
 public:
  void configure(const Params& p) override { s_ = read_all(p); }
  void process(ProcessContext& ctx) override {
    const StopWatch watch;
    const Frame& f = frame_input(ctx);
    GeometricResult r;
    try {
      r = Segment(f, ctx.in<Plane>("plane"), s_);
    } catch (Error& e) {
      throw e.node(ctx.node()).sample(ctx.sample().id);
    }
    log_.count_frame(ctx);
    log_.add_all(ctx, r.warnings);
    emit_segmenter_outputs(ctx, std::move(r.candidates.kept), std::move(r.candidates.rejected),
                           to_plane(r.floor_plane, r.floor_valid), std::move(r.labels), watch);
  }
  void reset() override { log_.clear(); }
  void add_to_report(const SampleInfo& sample, const Json& share) override { log_.absorb(sample, share); }
  Json report() override { return log_.report(); }

 private:
  GeometricSettings s_;
  WarningLog log_;
};

struct PclStock : Baseline<segment_pcl_stock> {
  static void declare(Contract& c) {
    c.doc(
        "Baseline: the chapter 4 chain written with stock PCL classes, as the thesis did — PassThrough, "
        "IntegralImageNormalEstimation, SACSegmentation for the floor (Algorithm 1's re-estimate) and the walls "
        "(Algorithm 2), VoxelGrid (its leaf layout as the voxel index), ProjectInliers (eq. 4.1), "
        "EuclideanClusterExtraction, §4.3.6 rejection. Same parameters and outputs as segmentation.geometric.");
    declare_segmenter_ports(c);
    declare_all(c);
  }
};

struct PclOrganized : Baseline<segment_pcl_organized> {
  static void declare(Contract& c) {
    c.doc(
        "Baseline: PCL's organized segmentation — IntegralImageNormalEstimation, OrganizedMultiPlaneSegmentation "
        "(segmentAndRefine, 1000 inliers at least) for the floor (the largest region parallel to and near the "
        "calibrated plane, Algorithm 1's thresholds) and the walls (vertical regions of more than wall_min_points), "
        "then OrganizedConnectedComponentSegmentation with a EuclideanClusterComparator (cluster_tolerance) on the "
        "rest, §4.3.6 rejection counting 2 cm voxels. Same parameters and outputs as segmentation.geometric; needs "
        "an organized cloud. ransac_* and seed are unused.");
    declare_segmenter_ports(c);
    declare_all(c);
  }
};

}  // namespace

void register_pcl_stock(Registry& r) { r.node<PclStock>("segmentation.pcl_stock"); }
void register_pcl_organized(Registry& r) { r.node<PclOrganized>("segmentation.pcl_organized"); }

}  // namespace homesight::seg
