#pragma once
// FLANN kd-trees for the metrics FLANN can search exactly. A kd-tree prunes with per-bin lower
// bounds of the distance (accum_dist), which is exact for any metric that is a sum of per-bin
// terms growing with |a − b|: l2, l1, chi2, squared chord (L2 over square roots) and Jeffreys (our
// functor below). Others (emd, diffusion, third-party metrics) get no kd-tree.
#include <memory>
#include <string>
#include <vector>

#include "mlp_network.h"  // RowMatrix

namespace homesight::classifiers {

class RadiusIndex {
 public:
  virtual ~RadiusIndex() = default;
  // Rows within `radius` (the metric's own units) of `query`, plus possibly a few just outside
  // (the radius is widened slightly so float rounding never loses one), with FLANN's distance to
  // each in the metric's units (its own summation order: within rounding of the metric's value);
  // the caller decides with the metric itself.
  virtual void candidates(const float* query, float radius, std::vector<int>& out,
                          std::vector<float>& distances) const = 0;
};

// A kd-tree over the rows of `models` for the metric registered as `metric`, or null when
// FLANN cannot search that metric (or there are no models).
std::unique_ptr<RadiusIndex> make_flann_index(const std::string& metric, const RowMatrix& models);

// The metric names make_flann_index accepts.
std::vector<std::string> flann_metrics();

}  // namespace homesight::classifiers
