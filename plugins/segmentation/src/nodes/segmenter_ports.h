#pragma once
// The ports shared by segmentation.geometric and the stock-PCL baselines, so they are
// interchangeable in a pipeline and compared side by side.
#include "homesight/contract.h"
#include "homesight/node.h"
#include "homesight/types/geometry.h"
#include "homesight/types/segment.h"
#include "nodes/node_support.h"

namespace homesight::seg {

inline void declare_segmenter_ports(Contract& c) {
  c.input<Frame>("frame", "the frame (organized for the border rule and normals)");
  c.input<Plane>("plane", "the calibrated floor plane (segmentation.calibrate_floor)");
  c.output<Segments>("segments", "the kept object candidates: full-resolution indices, centroid, bounding box");
  c.output<Segments>("rejected", "the rejected candidates, alike");
  c.output<Plane>("plane", "the refined floor plane");
  c.output<LabelImage>(
      "labels", "per pixel: 0 invalid, 1 floor, 2 wall, 3 object, 4 rejected (also above the height limit), 5 too far");
  declare_timing_output(c);
}

inline void emit_segmenter_outputs(ProcessContext& ctx, Segments kept, Segments rejected, Plane plane,
                                   LabelImage labels, const StopWatch& watch) {
  ctx.out<Segments>("segments", std::move(kept));
  ctx.out<Segments>("rejected", std::move(rejected));
  ctx.out<Plane>("plane", plane);
  ctx.out<LabelImage>("labels", std::move(labels));
  watch.emit(ctx);
}

}  // namespace homesight::seg
