#include "nodes/feature_node.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "homesight/kernels/finite.h"

namespace homesight::features {

void FeatureNode::declare_ports(Contract& c, bool normals) {
  c.input<Frame>("frame", "the frame whose cloud the segments index");
  c.input<Segments>("segments", "object candidates: one histogram is computed per segment");
  if (normals)
    c.input<Normals>("normals",
                     "per-point normals of the frame's cloud; when unconnected, normals are estimated "
                     "on each segment (parameter normal_radius)")
        .optional();
  c.output<Histograms>("histograms", "one L1-normalised histogram per segment, in segment order");
}

void FeatureNode::declare_spreading(Contract& c) {
  c.param_component("spreading", "spreading", "none",
                    "histogram spreading (thesis §2.4.2): 'none' adds each sample to its bin; 'linear' also adds to "
                    "the neighbouring bins along each dimension in proportion to the sample's position in its bin");
}

void FeatureNode::configure_spreading(const Params& p) { spreading_ = p.component<HistogramSpreading>("spreading"); }

namespace {
// The checks both paths share: the cloud exists, every index is inside it, normals match it.
void check(const FeatureInputs& in, const std::string& node, const std::string& sample) {
  if (!in.frame->cloud) throw data_error("the frame has no cloud").node(node).sample(sample).port("frame");
  const std::size_t n = in.frame->cloud->size();
  for (std::size_t s = 0; s < in.segments->size(); ++s) {
    // The range first (a loop that vectorises), the offending index only when there is one.
    const auto& indices = (*in.segments)[s].indices;
    int lo = 0, hi = 0;
    for (int i : indices) lo = std::min(lo, i), hi = std::max(hi, i);
    if (lo >= 0 && static_cast<std::size_t>(hi) < n) continue;
    for (int i : indices)
      if (i < 0 || static_cast<std::size_t>(i) >= n)
        throw data_error("segment " + std::to_string(s) + " has point index " + std::to_string(i) +
                         " outside the frame's cloud of " + std::to_string(n) + " points")
            .node(node)
            .sample(sample)
            .port("segments");
  }
  if (in.normals && (!in.normals->normals || in.normals->normals->size() != n))
    throw data_error("the normals have " + std::to_string(in.normals->normals ? in.normals->normals->size() : 0) +
                     " entries but the frame's cloud has " + std::to_string(n) + " points")
        .node(node)
        .sample(sample)
        .port("normals");
}

bool has_port(const std::vector<PortSpec>& ports, const std::string& name) {
  for (const auto& p : ports)
    if (p.name == name) return true;
  return false;
}
}  // namespace

FeatureInputs FeatureNode::read_inputs(const ProcessContext& ctx) const {
  FeatureInputs in;
  in.frame = &ctx.in<Frame>("frame");
  in.segments = &ctx.in<Segments>("segments");
  if (normals_port_ && ctx.has("normals")) in.normals = &ctx.in<Normals>("normals");
  check(in, ctx.node(), ctx.sample().id);
  return in;
}

FeatureInputs FeatureNode::read_inputs(const PortValues& values, const std::string& node, const std::string& sample) {
  for (const char* port : {"frame", "segments"})
    if (!values.has(port))
      throw data_error(std::string("sample has no '") + port + "' input").node(node).sample(sample).port(port);
  FeatureInputs in;
  in.frame = &values.get<Frame>("frame");
  in.segments = &values.get<Segments>("segments");
  if (has_port(values.ports(), "normals") && values.has("normals")) in.normals = &values.get<Normals>("normals");
  check(in, node, sample);
  return in;
}

SegmentView FeatureNode::view(const FeatureInputs& in, std::size_t segment, std::size_t sample_index) {
  const Segment& seg = (*in.segments)[segment];
  SegmentView v{*in.frame, seg, in.normals, {}, sample_index, segment};
  // Every index written, the next one written over it unless the point is finite: no branch to
  // mispredict on the holes of a real frame.
  v.points.resize(seg.indices.size());
  const auto& cloud = *in.frame->cloud;
  std::size_t kept = 0;
  // The first feature node to read a candidate's points takes their cache misses: the loads
  // are asked for a few points ahead (sparse candidates defeat the hardware prefetcher).
  const int* idx = seg.indices.data();
  const std::size_t n = seg.indices.size();
  constexpr std::size_t kAhead = 16;
  for (std::size_t k = 0; k < n; ++k) {
    if (k + kAhead < n) __builtin_prefetch(&cloud[static_cast<std::size_t>(idx[k + kAhead])]);
    const int i = idx[k];
    const auto& p = cloud[static_cast<std::size_t>(i)];
    v.points[kept] = i;
    kept += kernels::finite3(p.x, p.y, p.z);
  }
  v.points.resize(kept);
  return v;
}

void FeatureNode::process(ProcessContext& ctx) {
  const FeatureInputs in = read_inputs(ctx);
  Histograms out;
  out.reserve(in.segments->size());
  for (std::size_t s = 0; s < in.segments->size(); ++s) {
    try {
      out.push_back(compute(view(in, s, ctx.sample().index)));
    } catch (Error& e) {
      if (e.node().empty()) e.node(ctx.node());
      if (e.sample().empty()) e.sample(ctx.sample().id);
      throw;
    }
  }
  ctx.out<Histograms>("histograms", std::move(out));
}

void normalise_l1(Eigen::VectorXf& bins) {
  if (bins.size() == 0) return;
  const double sum = bins.cast<double>().sum();
  if (sum > 0 && std::isfinite(sum))
    bins /= static_cast<float>(sum);
  else
    bins.setConstant(1.0f / static_cast<float>(bins.size()));
}

}  // namespace homesight::features
