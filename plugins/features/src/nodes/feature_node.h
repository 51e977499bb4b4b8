#pragma once
// What every histogram feature shares: the ports (frame, segments, optional normals →
// histograms), the `spreading` parameter, input checks, and one histogram per segment.
#include <memory>
#include <string>
#include <vector>

#include "algorithms/segment_view.h"
#include "homesight/components/spreading.h"
#include "homesight/contract.h"
#include "homesight/node.h"
#include "homesight/params.h"
#include "homesight/types/frame.h"
#include "homesight/types/geometry.h"
#include "homesight/types/histogram.h"
#include "homesight/types/segment.h"

namespace homesight::features {

// One sample's inputs, checked: the cloud exists, segment indices and normals fit it.
struct FeatureInputs {
  const Frame* frame = nullptr;
  const Segments* segments = nullptr;
  const Normals* normals = nullptr;  // null when the port is not connected
};

class FeatureNode : public Node {
 public:
  void process(ProcessContext& ctx) final;

 protected:
  // `normals_port`: the feature declared the optional normals input (declare_ports(c, true)).
  explicit FeatureNode(bool normals_port) : normals_port_(normals_port) {}

  // Ports every feature has; `normals` adds the optional normals input.
  static void declare_ports(Contract& c, bool normals);
  // The `spreading` parameter (thesis §2.4.2), validated against registered spreading components.
  static void declare_spreading(Contract& c);
  void configure_spreading(const Params& p);
  const HistogramSpreading& spreading() const { return *spreading_; }

  // One segment's histogram (bins L1-normalised, layout and feature set). Runs concurrently
  // for several samples: no mutable state.
  virtual Histogram compute(const SegmentView& s) const = 0;

  // Read and check one sample's inputs (from a run or from a training sample).
  FeatureInputs read_inputs(const ProcessContext& ctx) const;
  static FeatureInputs read_inputs(const PortValues& in, const std::string& node, const std::string& sample);
  static SegmentView view(const FeatureInputs& in, std::size_t segment, std::size_t sample_index);

 private:
  bool normals_port_;
  std::shared_ptr<const HistogramSpreading> spreading_;
};

// L1-normalise in place. An all-zero histogram (no usable points) becomes uniform, so that every
// histogram a feature emits sums to 1 and every metric stays finite.
void normalise_l1(Eigen::VectorXf& bins);

}  // namespace homesight::features
