// segmentation.normals — integral-image normals, average 3-D gradient (thesis §3.3.4).
#include <algorithm>
#include <limits>
#include <memory>
#include <mutex>
#include <unordered_map>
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

// The node's output clouds, recycled with their points: a VGA cloud of pcl::Normal is 9.8 MB,
// and filling it with NaN every frame cost more than the candidates' normals. A recycled cloud
// is NaN but for the points its last frame wrote, which this remembers per cloud; only those
// are reset. (Downstream nodes read their inputs, they do not write them.)
class RecycledNormals {
 public:
  using Cloud = pcl::PointCloud<pcl::Normal>;

  // A cloud of n points, all NaN.
  std::shared_ptr<Cloud> acquire(std::size_t n) {
    auto cloud = pool_.acquire();
    std::vector<int> written;
    bool known = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto it = written_.find(cloud.get());
      if (it != written_.end()) known = true, written = std::move(it->second), written_.erase(it);
    }
    if (known && cloud->points.size() == n) {
      for (int i : written) cloud->points[std::size_t(i)] = none();
    } else {
      cloud->points.assign(n, none());
    }
    return cloud;
  }
  // What `cloud` (from acquire) holds besides NaN: at most the points `written`, or anything
  // (`everywhere`: it is filled afresh next time). Clouds the pool frees instead of keeping
  // leave stale entries; past a few, the list is dropped (a cloud it does not know is filled).
  void wrote(const Cloud* cloud, std::vector<int> written, bool everywhere) {
    if (everywhere) return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (written_.size() >= kTracked) written_.clear();
    written_[cloud] = std::move(written);
  }

 private:
  static pcl::Normal none() {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    pcl::Normal p;
    p.normal_x = p.normal_y = p.normal_z = p.curvature = nan;
    return p;
  }
  static constexpr std::size_t kKept = 4, kTracked = 4 * kKept;
  CloudPool<pcl::Normal> pool_{kKept, CloudPool<pcl::Normal>::Points::kept};
  std::mutex mutex_;
  std::unordered_map<const Cloud*, std::vector<int>> written_;
};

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
                      "rows and columns they span are scanned, the rest of the frame is not; the normals are those "
                      "of a whole-frame scan, bit for bit. The whole frame when unconnected")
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
    // A VGA frame's normals are 9.8 MB: recycled, they cost no fresh pages (~6 ms a frame here)
    // and, with segments, no fill of the whole frame.
    static RecycledNormals recycled;
    const auto cloud = recycled.acquire(view.size);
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
      spans.push_back(Span{0, -1, 0, -1});
    }
    const std::uint8_t* want = wanted.empty() ? nullptr : wanted.data();
    bool organized = true;
    // Per row: the pixels that get a normal listed, their normals computed four at a time.
    const std::size_t W = std::size_t(std::max(0, view.width));
    std::vector<float> row_buffer(3 * W);
    std::vector<int> columns(W + 1);  // a spare slot for the branch-free listing
    std::vector<std::uint8_t> ok(W);
    float *nx = row_buffer.data(), *ny = nx + W, *nz = ny + W;
    for (const Span& span : spans)
      organized = IntegralNormals::for_this_thread().scan(view, in, s_, span.row_begin, span.row_end, span.col_begin, span.col_end,
                                                          [&](int v, const NormalRow& sums) {
        const std::size_t row = std::size_t(v) * W;
        int n = 0;
        for (int u = sums.begin(); u < sums.end(); ++u) {
          const std::size_t i = row + std::size_t(u);
          columns[std::size_t(n)] = u;
          n += (!want || want[i]) && (!in || in[i]) && view.valid(i);
        }
        IntegralNormals::row_normals(sums, view.points + row, n, columns.data(), nx, ny, nz, ok.data());
        for (std::size_t j = 0; j < std::size_t(n); ++j) {
          if (!ok[j]) continue;
          auto& o = (*cloud)[row + std::size_t(columns[j])];
          o.normal_x = nx[j], o.normal_y = ny[j], o.normal_z = nz[j];
        }
      }) && organized;
    if (!organized && view.size > 0) log_.add(ctx.sample().id, "unorganized cloud: no integral-image normals");
    std::vector<int> written;
    if (want)
      for (const Segment& seg : ctx.in<Segments>("segments")) written.insert(written.end(), seg.indices.begin(), seg.indices.end());
    recycled.wrote(cloud.get(), std::move(written), !want);
    ctx.out<Normals>("normals", Normals{cloud});
    watch.emit(ctx);
  }
  void reset() override { log_.clear(); }

  Json report() override { return log_.report(); }

 private:
  // The rows [row_begin, row_end) and columns [col_begin, col_end) a scan covers (-1: to the end).
  struct Span {
    int row_begin, row_end, col_begin, col_end;
  };

  // Marks the segments' points in `wanted` and returns the spans to scan: each segment's rows
  // and columns, merged with the next span where the gap between their rows is less than a
  // scan's lead-in (each scan starts its running sums up to kRestartRows + smoothing rows before
  // its first row). A scan computes only the columns its windows reach, so the normals of
  // narrow candidates cost a fraction of their rows.
  std::vector<Span> segment_spans(const ProcessContext& ctx, const CloudView& view, std::vector<std::uint8_t>& wanted) const {
    const auto& segments = ctx.in<Segments>("segments");
    const int W = std::max(1, view.width);
    std::vector<Span> boxes;
    for (std::size_t k = 0; k < segments.size(); ++k) {
      int lo = view.height, hi = -1, left = view.width, right = -1;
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
        Span& s = spans.back();
        s.row_end = std::max(s.row_end, b.row_end);
        s.col_begin = std::min(s.col_begin, b.col_begin), s.col_end = std::max(s.col_end, b.col_end);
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
