// Step 4, a value type: ladder.Extents (extents.h), made by ladder.extent and read by
// ladder.size_filter. Registering its binary form lets the executor cache ladder.extent.
#include <algorithm>
#include <cmath>
#include <limits>

#include "algorithms/extents.h"
#include "homesight/node.h"
#include "homesight/registry.h"
#include "homesight/serialize.h"
#include "homesight/types/frame.h"
#include "homesight/types/segment.h"

namespace ladder {
namespace {

using namespace homesight;

static_assert(std::is_trivially_copyable_v<Extent>, "bin::write_vector writes Extent as plain bytes");

class ExtentNode : public Node {
 public:
  static void declare(Contract& c) {
    c.doc("The size of each segment: the axis-aligned box of its points, in the map frame when the frame has a pose");
    c.input<Frame>("frame", "the frame whose points the segments index");
    c.input<Segments>("segments", "the candidates");
    c.output<Extents>("extents", "one extent per segment");
    c.cacheable();  // every output type has a binary form: outputs are kept in the disk cache
  }
  void process(ProcessContext& ctx) override {
    const Frame& f = ctx.in<Frame>("frame");
    if (!f.cloud) throw data_error("the frame has no cloud").port("frame");
    const Eigen::Isometry3f pose = f.camera_pose.cast<float>();
    Extents out;
    for (const Segment& s : ctx.in<Segments>("segments")) {
      Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity()), hi = -lo;
      for (int i : s.indices) {
        if (i < 0 || std::size_t(i) >= f.cloud->size()) throw data_error("segment index out of the frame");
        const auto& pt = (*f.cloud)[std::size_t(i)];
        if (!std::isfinite(pt.z)) continue;
        Eigen::Vector3f p(pt.x, pt.y, pt.z);
        if (f.has_pose) p = pose * p;
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      const Eigen::Vector3f size = (hi - lo).cwiseMax(0.0f);  // no point: -inf, clamped to 0
      out.push_back(Extent{size.x(), size.y(), size.z()});
    }
    ctx.out("extents", std::move(out));
  }
};

class SizeFilter : public Node {
 public:
  static void declare(Contract& c) {
    c.doc("Keeps the segments whose largest side is within [min_size, max_size]");
    c.input<Segments>("segments", "the candidates");
    c.input<Extents>("extents", "their sizes (ladder.extent)");
    c.output<Segments>("segments", "the candidates of a plausible size, in their order");
    c.param_float("min_size", 0.0, "smallest largest side kept").min(0.0).unit("m");
    c.param_float("max_size", 2.0, "largest largest side kept").min(0.0).unit("m");
  }
  void configure(const Params& p) override {
    min_size_ = static_cast<float>(p.number("min_size"));
    max_size_ = static_cast<float>(p.number("max_size"));
  }
  void process(ProcessContext& ctx) override {
    const Segments& in = ctx.in<Segments>("segments");
    const Extents& extents = ctx.in<Extents>("extents");
    if (extents.size() != in.size())
      throw data_error(std::to_string(extents.size()) + " extents for " + std::to_string(in.size()) + " segments")
          .port("extents");
    Segments out;
    for (std::size_t k = 0; k < in.size(); ++k) {
      const float side = extents[k].largest();
      if (side >= min_size_ && side <= max_size_) out.push_back(in[k]);
    }
    ctx.report() = {{"kept", out.size()}, {"dropped", in.size() - out.size()}};
    ctx.out("segments", std::move(out));
  }
  void reset() override { kept_ = dropped_ = 0; }
  void add_to_report(const SampleInfo&, const Json& share) override {
    kept_ += share.value("kept", 0L);
    dropped_ += share.value("dropped", 0L);
  }
  Json report() override { return {{"kept", kept_}, {"dropped", dropped_}}; }

 private:
  float min_size_ = 0, max_size_ = 2;
  long kept_ = 0, dropped_ = 0;
};

}  // namespace

void register_step4(Registry& r) {
  r.type<Extents>(
      "per segment, the axis-aligned size of its points (m)",
      [](const Extents& v) {  // JSON: what a tap writes, one line per element (is_list)
        Json a = Json::array();
        for (const Extent& e : v) a.push_back({{"x", e.x}, {"y", e.y}, {"z", e.z}});
        return a;
      },
      [](const Extents& v, std::ostream& os) { bin::write_vector(os, v); },  // binary: the cache
      [](std::istream& is) { return bin::read_vector<Extent>(is); }, /*is_list=*/true);
  r.node<ExtentNode>("ladder.extent");
  r.node<SizeFilter>("ladder.size_filter");
}

}  // namespace ladder
