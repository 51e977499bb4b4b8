// io.pcd_writer: each Frame (or each of its segments) to a PCD file.
#include <pcl/common/io.h>

#include "algorithms/formats/files.h"
#include "algorithms/formats/pcd.h"
#include "homesight/params.h"
#include "homesight/registry.h"
#include "homesight/types/segment.h"
#include "nodes/writer_support.h"

namespace homesight::io {
namespace {

class PcdWriter : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Writes each Frame's cloud to <dir>/<sample id>.pcd, or with segments connected only the segment points, one "
        "file per segment: <dir>/<sample id>_seg<k>.pcd (k from 0; empty segments are skipped). Files are written "
        "atomically (temp file + rename).");
    c.input<Frame>("frame", "the frame to write");
    c.input<Segments>("segments", "write only these segments' points, one file each").optional();
    c.param_string("dir", "", "output directory (created); empty = this node's directory in the run's artifacts");
    c.param_enum("format", "binary_compressed", {"binary_compressed", "binary", "ascii"}, "PCD data encoding");
  }

  void configure(const Params& p) override {
    out_.configure(p.string("dir"));
    format_ = pcd::parse_format(p.string("format"));
  }

  void process(ProcessContext& ctx) override {
    const std::string& id = ctx.sample().id;
    try {
      const Frame& f = ctx.in<Frame>("frame");
      if (!f.cloud) throw data_error("the frame has no cloud");
      const std::string name = files::safe_name(id);
      if (!ctx.has("segments")) {
        pcd::save(out_.path(ctx, name + ".pcd"), *f.cloud, format_);
        out_.count();
        return;
      }
      const Segments& segs = ctx.in<Segments>("segments");
      for (std::size_t k = 0; k < segs.size(); ++k) {
        if (segs[k].indices.empty()) continue;
        for (int i : segs[k].indices)
          if (i < 0 || std::size_t(i) >= f.cloud->size())
            throw data_error("segment " + std::to_string(k) + " has point index " + std::to_string(i) +
                             " outside the cloud (" + std::to_string(f.cloud->size()) + " points)");
        Frame::Cloud part;
        pcl::copyPointCloud(*f.cloud, segs[k].indices, part);
        pcd::save(out_.path(ctx, name + "_seg" + std::to_string(k) + ".pcd"), part, format_);
        out_.count();
      }
    } catch (Error& e) {
      throw e.sample(id).node(ctx.node());
    }
  }

  void reset() override { out_.reset(); }
  Json report() override { return out_.report(); }

 private:
  OutputDir out_;
  pcd::Format format_ = pcd::Format::BinaryCompressed;
};

}  // namespace

void register_pcd_writer(Registry& r) { r.node<PcdWriter>("io.pcd_writer"); }

}  // namespace homesight::io
