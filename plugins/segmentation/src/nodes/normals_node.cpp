// segmentation.normals — integral-image normals, average 3-D gradient (thesis §3.3.4).
#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

#include "algorithms/integral_normals.h"
#include "homesight/cloud_pool.h"
#include "homesight/types/segment.h"
#include "nodes/node_support.h"
#include "nodes/registration.h"
#include "nodes/table41.h"

namespace homesight::seg {
namespace {

class NormalsNode : public Node {
 public:
  static void declare(Contract& c) {
    c.doc("Integral-image normals by the average 3-D gradient (thesis §3.3.4), robust to NaN holes: each window "
          "averages the neighbour differences that exist, so pixels beside a hole keep their normals (stock PCL "
          "shrinks the window to the distance from the hole and loses them). Normals point towards the camera. "
          "Needs an organized cloud; an unorganized one gets no normals (all NaN), with a warning.");
    c.input<Frame>("frame", "the frame");
    c.input<Indices>("indices", "only these points take part (e.g. the distance filter's); all finite points when unconnected")
        .optional();
    c.input<Segments>("segments",
                      "only these segments' points get normals (e.g. the candidates a shape feature describes): the "
                      "rows they span are scanned, the rest of the frame is not; the normals are those of a "
                      "whole-frame scan, bit for bit. The whole frame when unconnected")
        .optional();
    c.output<Normals>("normals", "one normal per point of the frame, NaN where there is none");
    declare_timing_output(c);
    declare_normals(c);
  }
  void configure(const Params& p) override { s_ = read_normals(p); }
  void process(ProcessContext& ctx) override {
    const StopWatch watch;
    const CloudView view(frame_input(ctx));
    log_.count_frame();
    std::vector<std::uint8_t> usable;
    if (ctx.has("indices")) {
      usable.assign(view.size, 0);
      for (int i : checked_indices(ctx, "indices", view)) usable[std::size_t(i)] = 1;
    }
    // A VGA frame's normals are 4.9 MB: recycled, they cost no fresh pages (~3 ms a frame here).
    static CloudPool<pcl::Normal> pool(4);
    const auto cloud = pool.acquire();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    pcl::Normal none;
    none.normal_x = none.normal_y = none.normal_z = none.curvature = nan;
    cloud->points.assign(view.size, none);
    cloud->width = std::uint32_t(view.width);
    cloud->height = std::uint32_t(view.height);
    cloud->is_dense = false;
    const std::uint8_t* in = usable.empty() ? nullptr : usable.data();
    // With segments: their points, and the row spans to scan.
    std::vector<std::uint8_t> wanted;
    std::vector<Span> spans;
    if (ctx.has("segments")) {
      wanted.assign(view.size, 0);
      spans = segment_spans(ctx, view, wanted);
    } else {
      spans.push_back(Span{0, -1, 0, view.width});
    }
    const std::uint8_t* want = wanted.empty() ? nullptr : wanted.data();
    bool organized = true;
    for (const Span& span : spans)
      organized = IntegralNormals::for_this_thread().scan(view, in, s_, span.row_begin, span.row_end, span.col_begin,
                                                          span.col_end, [&](int v, const NormalRow& sums) {
        const std::size_t row = std::size_t(v) * std::size_t(view.width);
        Eigen::Vector3f n;
        for (int u = span.col_begin; u < span.col_end; ++u) {
          const std::size_t i = row + std::size_t(u);
          if ((want && !want[i]) || (in && !in[i]) || !view.valid(i) || !IntegralNormals::normal(sums.at(u), view.points[i], n))
            continue;
          auto& o = (*cloud)[i];
          o.normal_x = n[0], o.normal_y = n[1], o.normal_z = n[2];
        }
      }) && organized;
    if (!organized && view.size > 0) log_.add(ctx.sample().id, "unorganized cloud: no integral-image normals");
    ctx.out<Normals>("normals", Normals{cloud});
    watch.emit(ctx);
  }
  void reset() override { log_.clear(); }

  Json report() override { return log_.report(); }

 private:
  // Rows [row_begin, row_end) and columns [col_begin, col_end) to scan.
  struct Span {
    int row_begin, row_end, col_begin, col_end;
  };

  // Marks the segments' points in `wanted` and returns the spans to scan: each segment's rows
  // and columns, merged where the gap between the rows is less than a scan's lead-in (each scan
  // starts its running sums up to kRestartRows + smoothing rows before its first row); a merged
  // span covers its segments' columns.
  std::vector<Span> segment_spans(const ProcessContext& ctx, const CloudView& view, std::vector<std::uint8_t>& wanted) const {
    const auto& segments = ctx.in<Segments>("segments");
    const int W = std::max(1, view.width);
    std::vector<Span> boxes;
    for (std::size_t k = 0; k < segments.size(); ++k) {
      int lo = view.height, hi = -1, left = W, right = -1;
      for (int i : segments[k].indices) {
        if (i < 0 || std::size_t(i) >= view.size)
          throw data_error("segment " + std::to_string(k) + " on port 'segments' holds point " + std::to_string(i) +
                           ", outside the frame's " + std::to_string(view.size) +
                           " points: is it wired to the same frame's segmentation?")
              .node(ctx.node())
              .port("segments")
              .sample(ctx.sample().id);
        wanted[std::size_t(i)] = 1;
        const int v = i / W, u = i - v * W;
        lo = std::min(lo, v), hi = std::max(hi, v), left = std::min(left, u), right = std::max(right, u);
      }
      if (hi >= lo) boxes.push_back(Span{lo, hi + 1, left, right + 1});
    }
    std::sort(boxes.begin(), boxes.end(), [](const Span& a, const Span& b) { return a.row_begin < b.row_begin; });
    std::vector<Span> spans;
    const int lead_in = IntegralNormals::kRestartRows + int(s_.smoothing);
    for (const Span& b : boxes) {
      if (!spans.empty() && b.row_begin <= spans.back().row_end + lead_in) {
        Span& m = spans.back();
        m.row_end = std::max(m.row_end, b.row_end);
        m.col_begin = std::min(m.col_begin, b.col_begin), m.col_end = std::max(m.col_end, b.col_end);
      } else {
        spans.push_back(b);
      }
    }
    return spans;
  }

  NormalSettings s_;
  WarningLog log_;
};

}  // namespace

void register_normals(Registry& r) { r.node<NormalsNode>("segmentation.normals"); }

}  // namespace homesight::seg
