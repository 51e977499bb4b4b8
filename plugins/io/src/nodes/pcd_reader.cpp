// io.pcd: PCD files (one file, a directory of *.pcd, or a glob) as Frames.
#include <map>

#include "algorithms/formats/files.h"
#include "algorithms/formats/pcd.h"
#include "algorithms/formats/poses.h"
#include "homesight/params.h"
#include "homesight/registry.h"
#include "nodes/sample_table.h"

namespace homesight::io {
namespace {

struct PcdItem {
  std::string path;
  bool has_pose = false;
  poses::Parsed pose;
};

class PcdReader : public SourceNode {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Reads PCD point clouds (organized or not) as Frames: a file, a directory (every *.pcd in it, sorted) "
        "or a glob. Sample id = file stem. Colour comes from an rgb or rgba field (alpha 255 when the file has none).");
    c.output<Frame>("frame", "the cloud as XYZRGBA, with the intrinsics below and the pose from pose_file");
    c.param_required("path", ParamType::String,
                     "a .pcd file, a directory of .pcd files, or a glob such as 'scans/*.pcd'");
    c.param_float("fx", 525.0, "focal length in x of the camera that took the clouds (Kinect v1 default, thesis §3.2)")
        .unit("px")
        .min(1e-6);
    c.param_float("fy", 525.0, "focal length in y (Kinect v1 default, thesis §3.2)").unit("px").min(1e-6);
    c.param_float("cx", 319.5, "principal point x (Kinect v1 default, thesis §3.2)").unit("px");
    c.param_float("cy", 239.5, "principal point y (Kinect v1 default, thesis §3.2)").unit("px");
    c.param_string(
        "pose_file", "",
        "optional camera-to-world poses, one line per sample: 'id tx ty tz qx qy qz qw' (metres; quaternion); "
        "samples without a line have no pose");
  }

  void configure(const Params& p) override {
    path_ = p.string("path");
    pose_file_ = p.string("pose_file");
    k_.fx = p.number("fx"), k_.fy = p.number("fy"), k_.cx = p.number("cx"), k_.cy = p.number("cy");
  }

  std::vector<SampleInfo> enumerate() override {
    const auto paths = files::expand(path_, {".pcd"});
    if (paths.empty())
      throw config_error("no PCD files match '" + path_ + "'" +
                         (files::is_directory(path_) ? " (the directory has no *.pcd files)"
                                                     : (files::exists(path_) ? "" : " (no such file or directory)")))
          .param("path");
    const auto pose_lines = read_pose_file();

    std::vector<SampleInfo> infos;
    std::vector<PcdItem> items;
    std::map<std::string, std::string> seen;  // id -> file, to refuse clashing stems
    for (const auto& path : paths) {
      SampleInfo s;
      s.id = files::stem(path);
      auto [it, fresh] = seen.emplace(s.id, path);
      if (!fresh)
        throw config_error("two PCD files give the same sample id '" + s.id + "': " + it->second + " and " + path +
                           " (sample ids are file stems; narrow the glob)")
            .param("path");
      PcdItem item;
      item.path = path;
      s.identity = files::identity(path);
      if (auto pl = pose_lines.find(s.id); pl != pose_lines.end()) {
        item.has_pose = true;
        item.pose = pl->second.first;
        s.identity += "|pose " + pl->second.second;
      }
      s.meta["path"] = path;
      infos.push_back(std::move(s));
      items.push_back(std::move(item));
    }
    table_.set(infos, std::move(items));
    return infos;
  }

  void process(ProcessContext& ctx) override {
    const std::string& id = ctx.sample().id;
    const PcdItem item = table_.find(ctx.sample(), [this] { enumerate(); });
    if (item.has_pose && !item.pose.ok()) throw data_error(item.pose.error).sample(id).node(ctx.node());
    Frame f;
    try {
      f.cloud = pcd::load(item.path);
    } catch (Error& e) {
      throw e.sample(id).node(ctx.node());
    }
    f.intrinsics = k_;
    f.intrinsics.width = int(f.cloud->width);
    f.intrinsics.height = int(f.cloud->height);
    if (item.has_pose) f.camera_pose = item.pose.pose, f.has_pose = true;
    ctx.out<Frame>("frame", std::move(f));
  }

 private:
  // id -> (pose or its error, the line's text for the sample identity)
  std::map<std::string, std::pair<poses::Parsed, std::string>> read_pose_file() const {
    std::map<std::string, std::pair<poses::Parsed, std::string>> out;
    if (pose_file_.empty()) return out;
    if (!files::exists(pose_file_))
      throw config_error("pose file " + pose_file_ + " does not exist").param("pose_file");
    const auto lines = files::read_lines(pose_file_);
    std::map<std::string, std::size_t> first_line;
    for (std::size_t ln = 0; ln < lines.size(); ++ln) {
      const auto t = files::tokens(lines[ln]);
      if (t.empty()) continue;
      const std::string where = pose_file_ + ":" + std::to_string(ln + 1);
      auto [it, fresh] = first_line.emplace(t[0], ln + 1);
      if (!fresh) {
        poses::Parsed dup;
        dup.error = where + ": sample '" + t[0] + "' already has a pose on line " + std::to_string(it->second);
        out[t[0]] = {dup, lines[ln]};
        continue;
      }
      out[t[0]] = {poses::from_tq(t, 1, where), lines[ln]};
    }
    return out;
  }

  std::string path_, pose_file_;
  Intrinsics k_;
  SampleTable<PcdItem> table_;
};

}  // namespace

void register_pcd_reader(Registry& r) { r.node<PcdReader>("io.pcd"); }

}  // namespace homesight::io
