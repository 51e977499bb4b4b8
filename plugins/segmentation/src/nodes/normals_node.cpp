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
#include "homesight/registry.h"
#include "nodes/table41.h"

namespace homesight::seg {
namespace {

// The node's output clouds, recycled with their points: a VGA cloud of pcl::Normal is 9.8 MB,
// and filling it with NaN every frame cost more than the candidates' normals. A recycled cloud
// is NaN but for the points its last frame wrote, which this remembers per cloud; only those
// are reset, and of those only the ones this frame does not write anyway (consecutive frames'
// candidates overlap, and each reset is a cache miss). (Downstream nodes read their inputs,
// they do not write them.)
class RecycledNormals {
 public:
  using Cloud = pcl::PointCloud<pcl::Normal>;

  // A cloud of n points, all NaN but (when `rewritten` is given) maybe the points it marks,
  // which the caller writes.
  std::shared_ptr<Cloud> acquire(std::size_t n, const std::uint8_t* rewritten) {
    auto cloud = pool_.acquire();
    std::vector<int> written;
    bool known = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto it = written_.find(cloud.get());
      if (it != written_.end()) known = true, written = std::move(it->second), written_.erase(it);
    }
    if (known && cloud->points.size() == n) {
      for (int i : written)
        if (!rewritten || !rewritten[i]) cloud->points[std::size_t(i)] = none();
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

  // No normal.
  static pcl::Normal none() {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    pcl::Normal p;
    p.normal_x = p.normal_y = p.normal_z = p.curvature = nan;
    return p;
  }

 private:
  static constexpr std::size_t kKept = 4, kTracked = 4 * kKept;
  CloudPool<pcl::Normal> pool_{kKept, CloudPool<pcl::Normal>::Points::kept};
  std::mutex mutex_;
  std::unordered_map<const Cloud*, std::vector<int>> written_;
};

class NormalsNode : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Integral-image normals by the average 3-D gradient (thesis §3.3.4), robust to NaN holes: each window "
        "averages the neighbour differences that exist, so pixels beside a hole keep their normals (stock PCL "
        "shrinks the window to the distance from the hole and loses them). Normals point towards the camera. "
        "Needs an organized cloud; an unorganized one gets no normals (all NaN), with a warning.");
    c.input<Frame>("frame", "the frame");
    c.input<Indices>("indices",
                     "only these points take part (e.g. the distance filter's); all finite points when unconnected")
        .optional();
    c.input<Segments>("segments",
                      "only these segments' points get normals (e.g. the candidates a shape feature describes): the "
                      "32 x 32 tiles holding their points are scanned, the rest of the frame is not; the normals are "
                      "those of a whole-frame scan, bit for bit. The whole frame when unconnected")
        .optional();
    c.output<Normals>("normals", "one normal per point of the frame, NaN where there is none");
    declare_timing_output(c);
    declare_normals(c);
  }
  void configure(const Params& p) override { s_ = read_normals(p); }
  void process(ProcessContext& ctx) override {
    const StopWatch watch;
    const CloudView view(frame_input(ctx));
    log_.count_frame(ctx);
    std::vector<std::uint8_t> usable;
    if (ctx.has("indices")) {
      usable.assign(view.size, 0);
      for (int i : checked_indices(ctx, "indices", view)) usable[std::size_t(i)] = 1;
    }
    const std::uint8_t* in = usable.empty() ? nullptr : usable.data();
    // With segments: their points, and the spans to scan.
    std::vector<std::uint8_t> wanted;
    std::vector<Span> spans;
    if (ctx.has("segments")) {
      wanted.assign(view.size, 0);
      spans = segment_spans(ctx, view, wanted);
    } else {
      spans.push_back(Span{0, -1, 0, -1});
    }
    const std::uint8_t* want = wanted.empty() ? nullptr : wanted.data();
    const bool scanned = IntegralNormals::can_scan(view);
    // A VGA frame's normals are 9.8 MB: recycled, they cost no fresh pages (~6 ms a frame here)
    // and, with segments, no fill of the whole frame. Every wanted point is written below
    // (a normal or NaN), so the recycled cloud need not reset those.
    static RecycledNormals recycled;
    const auto cloud = recycled.acquire(view.size, scanned ? want : nullptr);
    cloud->width = std::uint32_t(view.width);
    cloud->height = std::uint32_t(view.height);
    cloud->is_dense = false;
    bool organized = true;
    // Per row: the pixels that get a normal listed, their normals computed four at a time.
    const std::size_t W = std::size_t(std::max(0, view.width));
    RowNormals normals(view.width);
    for (const Span& span : spans)
      organized = IntegralNormals::for_this_thread().scan(
                      view, in, s_, span.row_begin, span.row_end, span.col_begin, span.col_end,
                      [&](int v, const NormalRow& sums) {
                        const std::size_t row = std::size_t(v) * W;
                        auto usable = [&](std::size_t i) { return (!in || in[i]) && view.valid(i); };
                        if (want)
                          normals.list(sums.begin(), sums.end(), [&](int u) { return want[row + std::size_t(u)]; });
                        else
                          normals.list(sums.begin(), sums.end(), [&](int u) { return usable(row + std::size_t(u)); });
                        normals.compute(sums, view.points + row);
                        for (int j = 0; j < normals.size(); ++j) {
                          const std::size_t i = row + std::size_t(normals.column(j));
                          auto& o = (*cloud)[i];
                          if (normals.ok(j) && (!want || usable(i)))
                            o.normal_x = normals.nx(j), o.normal_y = normals.ny(j), o.normal_z = normals.nz(j);
                          else if (want)
                            o = RecycledNormals::none();  // it may hold an earlier frame's normal
                        }
                      }) &&
                  organized;
    if (!organized && view.size > 0) log_.add(ctx, "unorganized cloud: no integral-image normals");
    std::vector<int> written;
    if (want)
      for (const Segment& seg : ctx.in<Segments>("segments"))
        written.insert(written.end(), seg.indices.begin(), seg.indices.end());
    recycled.wrote(cloud.get(), std::move(written), !want);
    ctx.out<Normals>("normals", Normals{cloud});
    watch.emit(ctx);
  }
  void reset() override { log_.clear(); }
  void add_to_report(const SampleInfo& sample, const Json& share) override { log_.absorb(sample, share); }

  Json report() override { return log_.report(); }

 private:
  // The rows [row_begin, row_end) and columns [col_begin, col_end) a scan covers (-1: to the end).
  struct Span {
    int row_begin, row_end, col_begin, col_end;
  };

  // Marks the segments' points in `wanted` and returns the spans to scan: the image is cut into
  // tiles of kRestartRows rows by kTileColumns columns, and the tiles holding a wanted point are
  // scanned, neighbouring tiles of a row of tiles together, and a run of tiles with the one
  // below it when both cover the same columns. Candidates are often sparse in their bounding
  // boxes (a cable, the rim of a chair), so boxes would scan mostly empty pixels. A scan's
  // values do not depend on its extent (IntegralNormals::scan), so this is the whole-frame
  // result, bit for bit.
  std::vector<Span> segment_spans(const ProcessContext& ctx, const CloudView& view,
                                  std::vector<std::uint8_t>& wanted) const {
    const auto& segments = ctx.in<Segments>("segments");
    const int W = std::max(1, view.width), H = std::max(1, view.height);
    constexpr int kTileRows = IntegralNormals::kRestartRows, kTileColumns = 32;
    const int bands = (H + kTileRows - 1) / kTileRows, tiles = (W + kTileColumns - 1) / kTileColumns;
    std::vector<std::uint8_t> occupied(std::size_t(bands) * std::size_t(tiles), 0);
    for (std::size_t k = 0; k < segments.size(); ++k) {
      int v = 0, row_start = 0;  // the row of the last index: segments list their points in order
      for (int i : segments[k].indices) {
        if (i < 0 || std::size_t(i) >= view.size)
          throw data_error("segment " + std::to_string(k) + " on port 'segments' holds point " + std::to_string(i) +
                           ", outside the frame's " + std::to_string(view.size) +
                           " points: is it wired to the same frame's segmentation?")
              .node(ctx.node())
              .port("segments")
              .sample(ctx.sample().id);
        wanted[std::size_t(i)] = 1;
        if (i < row_start || i >= row_start + W) v = i / W, row_start = v * W;
        occupied[std::size_t(v / kTileRows) * std::size_t(tiles) + std::size_t((i - row_start) / kTileColumns)] = 1;
      }
    }
    std::vector<Span> spans;
    std::vector<std::size_t> open, next;  // the spans the last band's runs joined, and this band's
    for (int b = 0; b < bands; ++b) {
      next.clear();
      const std::uint8_t* row = occupied.data() + std::size_t(b) * std::size_t(tiles);
      for (int t = 0; t < tiles;) {
        if (!row[t]) {
          ++t;
          continue;
        }
        int e = t;
        while (e < tiles && row[e]) ++e;
        const Span run{b * kTileRows, std::min(H, (b + 1) * kTileRows), t * kTileColumns,
                       std::min(W, e * kTileColumns)};
        std::size_t joined = spans.size();
        for (std::size_t o : open)
          if (spans[o].col_begin == run.col_begin && spans[o].col_end == run.col_end &&
              spans[o].row_end == run.row_begin)
            joined = o;
        if (joined < spans.size())
          spans[joined].row_end = run.row_end;
        else
          spans.push_back(run);
        next.push_back(joined);
        t = e;
      }
      open.swap(next);
    }
    return spans;
  }

  NormalSettings s_;
  WarningLog log_;
};

}  // namespace

void register_normals(Registry& r) { r.node<NormalsNode>("segmentation.normals"); }

}  // namespace homesight::seg
