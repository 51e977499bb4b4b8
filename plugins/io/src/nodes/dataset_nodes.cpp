// io.dataset reads the homesight dataset format (with filters); io.dataset_writer writes it.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <unordered_map>

#include "algorithms/simulator/dataset_format.h"
#include "homesight/error.h"
#include "nodes/simulator_nodes.h"

namespace homesight::io::sim {

namespace {

namespace fs = std::filesystem;
using dataset::IndexEntry;

class DatasetSource : public SourceNode {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Reads a homesight dataset (docs/dataset-format.md) as written by `homesight simulate` or "
        "io.dataset_writer, optionally filtered by object, viewing angle, distance and frame range.");
    c.output<Frame>("frame", "organized cloud, intrinsics, pose and ground truth as recorded");
    c.param_required("path", ParamType::String, "the dataset directory (holding index.jsonl)");
    c.param_list("objects", Json::array(),
                 "keep samples of these objects (ids or names); frames without a single object keep the "
                 "ones in which a listed object is visible; [] = all");
    c.param_list("angles", Json::array(),
                 "keep these viewing-angle indices (0..5 = 0, 60, ..., 300 degrees); [] = all");
    c.param_float("min_distance", 0.0, "keep samples at least this far from their object").min(0).unit("m");
    c.param_float("max_distance", -1.0, "keep samples at most this far from their object (-1 = no limit)").unit("m");
    c.param_int("first_frame", 0, "first frame (view number, or position in the index) to keep").min(0);
    c.param_int("last_frame", -1, "last frame to keep (-1 = to the end)").min(-1);
    c.param_bool("allow_outside", false,
                 "read files the index names outside the dataset directory (absolute paths, '..', symlinks "
                 "leading out); otherwise each such sample is a data error naming its index line");
  }

  void configure(const Params& p) override {
    dir_ = p.string("path");
    for (const Json& o : p.json("objects")) {
      if (o.is_number_integer())
        object_ids_.insert(o.get<int>());
      else if (o.is_string())
        object_names_.insert(o.get<std::string>());
      else
        throw config_error("objects: each item must be an object id or name").node(p.node()).param("objects");
    }
    for (const Json& a : p.json("angles")) {
      if (!a.is_number_integer())
        throw config_error("angles: each item must be an angle index").node(p.node()).param("angles");
      angles_.insert(a.get<int>());
    }
    min_distance_ = p.number("min_distance");
    max_distance_ = p.number("max_distance");
    first_ = p.integer("first_frame");
    last_ = p.integer("last_frame");
    allow_outside_ = p.flag("allow_outside");
  }

  std::vector<SampleInfo> enumerate() override {
    const std::string index = (fs::path(dir_) / dataset::kIndexFile).string();
    std::ifstream in(index);
    if (!in) {
      if (!fs::exists(index))
        throw data_error(index + ": missing" +
                         (fs::is_directory(dir_) ? std::string(" (is '") + dir_ + "' a homesight dataset?)"
                                                 : std::string(" ('") + dir_ + "' is not a directory)"));
      throw data_error(index + ": cannot read");
    }
    entries_.clear();
    std::vector<SampleInfo> out;
    std::set<std::string> seen;
    std::string text;
    for (int line_no = 1; std::getline(in, text); ++line_no) {
      if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
      IndexEntry e;
      e.index_file = index;
      e.line_number = line_no;
      const std::string at = index + ":" + std::to_string(line_no) + ": ";
      try {
        e.line = Json::parse(text);
      } catch (const Json::exception& err) {  // parse_error, or out_of_range for a number past a double
        throw data_error(at + "bad JSON (" + std::string(err.what()) + ")");
      }
      if (!e.line.is_object()) throw data_error(at + "expected a JSON object per line");
      for (const char* key : {"id", "cloud"})
        if (!e.line.contains(key) || !e.line[key].is_string())
          throw data_error(at + "missing \"" + key + "\" (a string)");
      for (const char* key : {"instance", "class", "sequence"})
        if (e.line.contains(key) && !e.line[key].is_string()) throw data_error(at + "\"" + key + "\" must be a string");
      for (const char* key : {"view", "object_id", "width", "height"})
        if (e.line.contains(key) && !e.line[key].is_number_integer())
          throw data_error(at + "\"" + key + "\" must be an integer");
      for (const char* key : {"distance", "viewing_angle", "timestamp"})
        if (e.line.contains(key) && !e.line[key].is_number()) throw data_error(at + "\"" + key + "\" must be a number");
      const std::string id = e.line["id"].get<std::string>();
      if (!seen.insert(id).second) throw data_error(at + "sample id '" + id + "' appears twice");
      const long long position = static_cast<long long>(seen.size()) - 1;
      if (!keep(e.line, position)) continue;

      SampleInfo s;
      s.id = id;
      s.sequence = e.line.value("sequence", std::string());
      s.view = e.line.value("view", -1);
      const fs::path cloud = fs::path(dir_) / e.line["cloud"].get<std::string>();
      std::error_code ec;
      const auto size = fs::file_size(cloud, ec);
      const auto mtime = fs::last_write_time(cloud, ec);
      s.identity = "io.dataset " + fs::absolute(cloud).string() + " " + std::to_string(ec ? 0 : size) + " " +
                   std::to_string(ec ? 0 : mtime.time_since_epoch().count()) + " " + text;
      s.meta = e.line;
      entries_.emplace(id, std::move(e));
      out.push_back(std::move(s));
    }
    return out;
  }

  void process(ProcessContext& ctx) override {
    const auto it = entries_.find(ctx.sample().id);
    if (it == entries_.end()) throw internal_error("io.dataset: unknown sample '" + ctx.sample().id + "'");
    Frame f;
    try {
      f = dataset::read_sample(dir_, it->second, allow_outside_);
    } catch (const Json::exception& err) {
      throw data_error(it->second.index_file + ":" + std::to_string(it->second.line_number) + ": " + err.what())
          .sample(ctx.sample().id);
    }
    ctx.out("frame", std::move(f));
  }

 private:
  bool keep(const Json& l, long long position) const {
    const long long frame = l.value("view", -1) >= 0 ? l["view"].get<long long>() : position;
    if (frame < first_ || (last_ >= 0 && frame > last_)) return false;
    if (!angles_.empty()) {
      const Json* meta = l.contains("meta") && l["meta"].is_object() ? &l["meta"] : nullptr;
      if (!meta || !meta->contains("angle_index") || !angles_.count((*meta)["angle_index"].get<int>())) return false;
    }
    if (min_distance_ > 0 || max_distance_ >= 0) {
      if (!l.contains("distance")) return false;
      const double d = l["distance"].get<double>();
      if (d < min_distance_ || (max_distance_ >= 0 && d > max_distance_)) return false;
    }
    if (!object_ids_.empty() || !object_names_.empty()) {
      if (l.contains("object_id")) {
        const int id = l["object_id"].get<int>();
        const std::string name = l.value("object_label", std::string());
        return object_ids_.count(id) || object_names_.count(name);
      }
      // A scene: keep it when a listed object is visible (instance id = object id + 1).
      if (!l.contains("instances") || !l["instances"].is_object()) return false;
      std::set<int> visible;
      for (auto it = l["instances"].begin(); it != l["instances"].end(); ++it) visible.insert(std::stoi(it.key()) - 1);
      for (int id : object_ids_)
        if (visible.count(id)) return true;
      if (!object_names_.empty() && l.contains("meta") && l["meta"].contains("objects"))
        for (const Json& o : l["meta"]["objects"])
          if (object_names_.count(o.value("name", std::string())) && visible.count(o.value("id", -1))) return true;
      return false;
    }
    return true;
  }

  std::string dir_;
  std::set<int> object_ids_, angles_;
  std::set<std::string> object_names_;
  double min_distance_ = 0, max_distance_ = -1;
  long long first_ = 0, last_ = -1;
  bool allow_outside_ = false;
  std::unordered_map<std::string, IndexEntry> entries_;
};

class DatasetWriter : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Writes frames in the homesight dataset format (docs/dataset-format.md): per sample an organized "
        "PCD, instance and class PNGs and one index.jsonl line (in sample order, whatever the thread "
        "count); optionally colour and depth PNGs with intrinsics.yaml.");
    c.input<Frame>("frame", "the frame to write");
    c.param_required("path", ParamType::String, "output directory (created)");
    c.param_bool("rgbd", false, "also write color/<id>.png, depth/<id>.png (16-bit millimetres) and intrinsics.yaml");
  }

  void configure(const Params& p) override {
    dir_ = p.string("path");
    options_.rgbd = p.flag("rgbd");
    node_ = p.node();
    std::error_code ec;
    fs::create_directories(dir_, ec);
    if (ec) throw data_error("cannot create " + dir_ + ": " + ec.message()).node(node_).param("path");
  }

  void reset() override {
    std::lock_guard<std::mutex> lock(mutex_);
    lines_.clear();
    finished_ = false;
    has_intrinsics_ = false;
    first_meta_ = Json::object();
  }

  void process(ProcessContext& ctx) override {
    const Frame& f = ctx.in<Frame>("frame");
    Json line = dataset::write_sample(dir_, ctx.sample(), f, options_);
    std::lock_guard<std::mutex> lock(mutex_);
    if (!has_intrinsics_) {
      intrinsics_ = f.intrinsics;
      has_intrinsics_ = true;
    }
    if (lines_.empty() || ctx.sample().index < lines_.begin()->first) first_meta_ = ctx.sample().meta;
    lines_[ctx.sample().index] = line.dump();
    finished_ = false;
  }

  void write_artifacts(const std::string&) override { finish(); }

  Json report() override {
    finish();
    std::lock_guard<std::mutex> lock(mutex_);
    return {{"path", dir_}, {"samples", lines_.size()}};
  }

  ~DatasetWriter() override {
    try {
      finish();
    } catch (...) {
      // Destructors must not throw; the run already reported what it could.
    }
  }

 private:
  // index.jsonl in sample order, then dataset.json (and intrinsics.yaml for the RGB-D path).
  void finish() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (finished_ || lines_.empty()) return;
    std::string index;
    for (const auto& [i, text] : lines_) index += text + "\n";
    dataset::write_text_atomic((fs::path(dir_) / dataset::kIndexFile).string(), index);
    Json summary = {{"format", dataset::kFormatName},
                    {"version", dataset::kFormatVersion},
                    {"samples", lines_.size()},
                    {"rgbd", options_.rgbd},
                    {"class_codes", {{"0", "invalid"}, {"1", "floor"}, {"2", "wall"}, {"3", "object"}, {"4", "other"}}},
                    {"instance_ids", "0 = background, object id + 1"}};
    for (const char* key : {"preset", "seed", "scale"})
      if (first_meta_.contains(key)) summary[key] = first_meta_[key];
    dataset::write_text_atomic((fs::path(dir_) / dataset::kDatasetFile).string(), summary.dump(2) + "\n");
    if (options_.rgbd && has_intrinsics_)
      dataset::write_text_atomic((fs::path(dir_) / dataset::kIntrinsicsFile).string(),
                                 dataset::intrinsics_yaml(intrinsics_));
    finished_ = true;
  }

  std::string dir_, node_;
  dataset::WriteOptions options_;
  std::mutex mutex_;
  std::map<std::size_t, std::string> lines_;  // sample index → its index.jsonl line
  Json first_meta_ = Json::object();
  Intrinsics intrinsics_;
  bool has_intrinsics_ = false, finished_ = false;
};

}  // namespace

void register_dataset_nodes(Registry& r) {
  r.node<DatasetSource>("io.dataset");
  r.node<DatasetWriter>("io.dataset_writer");
}

}  // namespace homesight::io::sim
