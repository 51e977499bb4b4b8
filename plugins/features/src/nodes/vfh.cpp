// features.vfh: PCL's viewpoint feature histogram, for comparison with the thesis' features.
#include <pcl/features/vfh.h>
#include <pcl/search/kdtree.h>

#include "algorithms/surface.h"
#include "homesight/registry.h"
#include "nodes/feature_node.h"

namespace homesight::features {
namespace {

// Viewpoint feature histogram (Rusu et al. 2010), computed by pcl::VFHEstimation with PCL's
// defaults (sub-histograms normalised, viewpoint at the camera) and L1-normalised as a whole.
// 308 bins: 45 each for the extended FPFH angles and the distance, 128 for the viewpoint angle.
// Spreading is not offered: PCL bins the samples itself.
class Vfh : public FeatureNode {
 public:
  Vfh() : FeatureNode(true) {}

  static void declare(Contract& c) {
    c.doc(
        "Viewpoint feature histogram (PCL's pcl::VFHEstimation, Rusu et al. 2010): a global shape descriptor PCL "
        "users reach for, for comparison with SPRH (thesis §3.3.7). Layout {308}. No spreading (PCL bins itself).");
    declare_ports(c, true);
    c.cacheable();  // costly enough that sweeps should not recompute it
    declare_normal_radius(c);
  }

  void configure(const Params& p) override { normal_radius_ = p.number("normal_radius"); }

  Histogram compute(const SegmentView& s) const override {
    Histogram h;
    h.feature = "vfh";
    h.layout = {308};
    h.bins = Eigen::VectorXf::Zero(308);
    const SurfacePoints sp = surface_points(s, normal_radius_);
    if (sp.size() >= 2) {
      auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
      auto normals = pcl::make_shared<pcl::PointCloud<pcl::Normal>>();
      cloud->resize(static_cast<std::size_t>(sp.size()));
      normals->resize(static_cast<std::size_t>(sp.size()));
      for (Eigen::Index i = 0; i < sp.size(); ++i) {
        (*cloud)[static_cast<std::size_t>(i)].getVector3fMap() = sp.point(i);
        (*normals)[static_cast<std::size_t>(i)].getNormalVector3fMap() = sp.normal(i);
      }
      pcl::VFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> vfh;
      vfh.setInputCloud(cloud);
      vfh.setInputNormals(normals);
      vfh.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>(false));
      vfh.setViewPoint(0.0f, 0.0f, 0.0f);
      pcl::PointCloud<pcl::VFHSignature308> out;
      vfh.compute(out);
      if (out.size() == 1)
        for (int b = 0; b < 308; ++b) h.bins[b] = std::isfinite(out[0].histogram[b]) ? out[0].histogram[b] : 0.0f;
    }
    normalise_l1(h.bins);
    return h;
  }

 private:
  double normal_radius_ = 0.02;
};

}  // namespace

void register_vfh(Registry& r) { r.node<Vfh>("features.vfh"); }

}  // namespace homesight::features
