// eval.scene_picture — thesis figure 4-5 as PNG files.
#include <filesystem>
#include <string>

#include "algorithms/segmentation_picture.h"
#include "homesight/node.h"
#include "homesight/params.h"
#include "homesight/registry.h"

namespace homesight::eval {

namespace {

class ScenePicture : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Writes one PNG per sample, <dir>/<sample id>.png: the scene interpretation picture of thesis figure 4-5 "
        "(style 'interpretation': red floor, blue walls, green objects in one shade per kept candidate, black "
        "rejected candidates, white too far, grey unmeasured) or the label codes themselves (style 'codes': an "
        "8-bit image of 0 invalid, 1 floor, 2 wall, 3 object, 4 rejected, 5 too far).");
    c.input<LabelImage>("labels", "a segmentation's label image");
    c.input<Segments>("segments", "the kept candidates, for one shade each (optional)").optional();
    c.param_enum("style", "interpretation", {"interpretation", "codes"}, "what the PNG shows");
    c.param_string("dir", "",
                   "where the PNGs go: empty = this node's artifact directory; a relative path is taken inside the run "
                   "directory (dir: labels → <run>/labels/<sample>.png); an absolute one as it is");
  }
  void configure(const Params& p) override {
    style_ = p.string("style");
    dir_ = p.string("dir");
  }
  void process(ProcessContext& ctx) override {
    const LabelImage& labels = ctx.in<LabelImage>("labels");
    if (labels.width <= 0 || labels.height <= 0 ||
        labels.labels.size() != std::size_t(labels.width) * std::size_t(labels.height)) {
      if (labels.labels.empty()) return;  // an empty frame: nothing to draw
      throw data_error("label image of " + std::to_string(labels.labels.size()) + " pixels is not " +
                       std::to_string(labels.width) + "x" + std::to_string(labels.height))
          .node(ctx.node())
          .port("labels")
          .sample(ctx.sample().id);
    }
    const Segments* kept = ctx.has("segments") ? &ctx.in<Segments>("segments") : nullptr;
    const cv::Mat img = style_ == "codes" ? label_codes(labels) : scene_picture(labels, kept);
    const std::string dir = output_dir(ctx);
    try {
      write_png(img, dir + "/" + ctx.sample().id + ".png");
    } catch (Error& e) {
      throw e.node(ctx.node()).sample(ctx.sample().id);
    }
  }

 private:
  std::string output_dir(const ProcessContext& ctx) const {
    namespace fs = std::filesystem;
    if (dir_.empty()) return ctx.artifact_dir();
    const fs::path d(dir_);
    if (d.is_absolute()) return dir_;
    // The run directory is the parent of artifacts/<node>; outside a run (a test harness) the
    // artifact directory itself is the base.
    const fs::path art(ctx.artifact_dir());
    const fs::path base = art.parent_path().filename() == "artifacts" ? art.parent_path().parent_path() : art;
    return (base / d).string();
  }

  std::string style_, dir_;
};

}  // namespace

void register_scene_picture(Registry& r) { r.node<ScenePicture>("eval.scene_picture"); }

}  // namespace homesight::eval
