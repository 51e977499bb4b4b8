#include "algorithms/formats/rgbd_layouts.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "algorithms/formats/files.h"
#include "homesight/error.h"

namespace fs = std::filesystem;

namespace homesight::io::rgbd {

const char* layout_name(Layout l) {
  switch (l) {
    case Layout::Tum:
      return "tum";
    case Layout::Slambook:
      return "slambook";
    case Layout::SevenScenes:
      return "sevenscenes";
    case Layout::Pairs:
      return "pairs";
  }
  return "?";
}

double default_depth_scale(Layout l) { return l == Layout::Tum ? 5000.0 : 1000.0; }

namespace {

std::vector<std::string> sorted_entries(const std::string& dir, bool dirs) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (dirs ? e.is_directory(ec) : e.is_regular_file(ec)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string dir_name(const std::string& dir) {
  fs::path p = fs::path(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

std::string first_existing(const std::vector<std::string>& candidates) {
  for (const auto& c : candidates)
    if (files::exists(c)) return c;
  return "";
}

bool is_sevenscenes_dir(const std::string& dir) {
  for (const auto& f : sorted_entries(dir, false))
    if (starts_with(f, "frame-") && (ends_with(f, ".color.png") || ends_with(f, ".color.jpg"))) return true;
  return false;
}

// A TUM list file: "timestamp filename" per line.
struct Stamped {
  double t;
  std::string token, file;
};
std::vector<Stamped> read_tum_list(const std::string& path, const std::string& dir) {
  if (!files::exists(path)) throw config_error("TUM layout: missing " + path).param("path");
  std::vector<Stamped> out;
  const auto lines = files::read_lines(path);
  for (std::size_t ln = 0; ln < lines.size(); ++ln) {
    const auto t = files::tokens(lines[ln]);
    if (t.empty()) continue;
    Stamped s;
    if (t.size() != 2 || !files::parse_double(t[0], s.t))
      throw config_error(path + ":" + std::to_string(ln + 1) + ": expected 'timestamp filename', found '" + lines[ln] +
                         "'")
          .param("path");
    s.token = t[0];
    s.file = files::join(dir, t[1]);
    out.push_back(std::move(s));
  }
  std::sort(out.begin(), out.end(), [](const Stamped& a, const Stamped& b) { return a.t < b.t; });
  return out;
}

struct GroundTruth {
  double t;
  poses::Parsed pose;
  std::string text;
};

}  // namespace

Layout detect(const std::string& dir) {
  if (files::exists(files::join(dir, "rgb.txt")) && files::exists(files::join(dir, "depth.txt"))) return Layout::Tum;
  if (files::is_directory(files::join(dir, "color")) && files::is_directory(files::join(dir, "depth")))
    return Layout::Slambook;
  if (is_sevenscenes_dir(dir)) return Layout::SevenScenes;
  for (const auto& d : sorted_entries(dir, true))
    if (starts_with(d, "seq-") && is_sevenscenes_dir(files::join(dir, d))) return Layout::SevenScenes;
  return Layout::Pairs;
}

std::vector<Entry> list_tum(const std::string& dir, double max_dt) {
  const auto rgb = read_tum_list(files::join(dir, "rgb.txt"), dir);
  const auto depth = read_tum_list(files::join(dir, "depth.txt"), dir);

  // associate.py: every (colour, depth) pair closer than max_dt, closest first, each image used once.
  struct Candidate {
    double diff;
    std::size_t c, d;
  };
  std::vector<Candidate> cands;
  for (std::size_t c = 0; c < rgb.size(); ++c) {
    auto lo = std::lower_bound(depth.begin(), depth.end(), rgb[c].t - max_dt,
                               [](const Stamped& s, double t) { return s.t < t; });
    for (auto it = lo; it != depth.end() && it->t <= rgb[c].t + max_dt; ++it) {
      const double diff = std::abs(it->t - rgb[c].t);
      if (diff < max_dt) cands.push_back({diff, c, std::size_t(it - depth.begin())});
    }
  }
  std::sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) {
    return a.diff != b.diff ? a.diff < b.diff : (a.c != b.c ? a.c < b.c : a.d < b.d);
  });
  std::vector<long> depth_of(rgb.size(), -1);
  std::vector<bool> depth_used(depth.size(), false);
  for (const auto& k : cands)
    if (depth_of[k.c] < 0 && !depth_used[k.d]) depth_of[k.c] = long(k.d), depth_used[k.d] = true;

  std::vector<GroundTruth> gt;
  const std::string gt_path = files::join(dir, "groundtruth.txt");
  if (files::exists(gt_path)) {
    const auto lines = files::read_lines(gt_path);
    for (std::size_t ln = 0; ln < lines.size(); ++ln) {
      const auto t = files::tokens(lines[ln]);
      if (t.empty()) continue;
      GroundTruth g;
      const std::string where = gt_path + ":" + std::to_string(ln + 1);
      if (!files::parse_double(t[0], g.t))
        throw config_error(where + ": '" + t[0] + "' is not a timestamp").param("path");
      g.pose = poses::from_tq(t, 1, where);
      g.text = lines[ln];
      gt.push_back(std::move(g));
    }
    std::stable_sort(gt.begin(), gt.end(), [](const GroundTruth& a, const GroundTruth& b) { return a.t < b.t; });
  }

  std::vector<Entry> out;
  const std::string seq = dir_name(dir);
  for (std::size_t c = 0; c < rgb.size(); ++c) {
    if (depth_of[c] < 0) continue;  // no depth image close enough in time: not a pair
    Entry e;
    e.id = rgb[c].token;
    e.sequence = seq;
    e.view = int(out.size());
    e.color = rgb[c].file;
    e.depth = depth[std::size_t(depth_of[c])].file;
    e.timestamp = rgb[c].t;
    if (!gt.empty()) {
      // Interpolate between the ground-truth poses around the colour time stamp when both are
      // within max_dt; else take the nearest within max_dt; else the frame has no pose.
      auto hi =
          std::lower_bound(gt.begin(), gt.end(), e.timestamp, [](const GroundTruth& g, double t) { return g.t < t; });
      const GroundTruth* next = hi != gt.end() ? &*hi : nullptr;
      const GroundTruth* prev = hi != gt.begin() ? &*(hi - 1) : nullptr;
      const bool prev_ok = prev && e.timestamp - prev->t <= max_dt;
      const bool next_ok = next && next->t - e.timestamp <= max_dt;
      std::vector<const GroundTruth*> used;
      if (prev_ok) used.push_back(prev);
      if (next_ok) used.push_back(next);
      for (const auto* g : used)
        if (!g->pose.ok() && e.pose.ok()) e.pose.error = g->pose.error;
      if (!used.empty()) {
        e.has_pose = true;
        if (e.pose.ok()) {
          if (used.size() == 2 && next->t > prev->t)
            e.pose.pose =
                poses::interpolate(prev->pose.pose, next->pose.pose, (e.timestamp - prev->t) / (next->t - prev->t));
          else
            e.pose.pose = used.front()->pose.pose;
        }
        for (const auto* g : used) e.pose_text += g->text + ";";
      }
    }
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<Entry> list_slambook(const std::string& dir) {
  const std::string cdir = files::join(dir, "color"), ddir = files::join(dir, "depth");
  std::vector<std::string> colors;
  for (const auto& f : sorted_entries(cdir, false)) {
    const std::string ext = lower(fs::path(f).extension().string());
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") colors.push_back(f);
  }
  if (colors.empty()) throw config_error("slambook layout: no colour images in " + cdir).param("path");
  // Frames are numbered: sort 2 before 10.
  auto key = [](const std::string& f) {
    long long n = 0;
    return files::parse_int(files::stem(f), n) ? std::make_pair(n, f) : std::make_pair((long long)1 << 62, f);
  };
  std::sort(colors.begin(), colors.end(), [&](const std::string& a, const std::string& b) { return key(a) < key(b); });

  const std::string pose_path = files::join(dir, "pose.txt");
  const bool have_poses = files::exists(pose_path);
  std::vector<poses::Parsed> pose_lines;
  std::vector<std::string> pose_texts;
  if (have_poses) {
    pose_lines = poses::read_tq_lines(pose_path);
    for (const auto& l : files::read_lines(pose_path))
      if (!files::tokens(l).empty()) pose_texts.push_back(l);
  }

  std::vector<Entry> out;
  for (std::size_t k = 0; k < colors.size(); ++k) {
    Entry e;
    e.id = files::stem(colors[k]);
    e.sequence = dir_name(dir);
    long long n = 0;
    e.view = files::parse_int(e.id, n) ? int(n) : int(k);
    e.color = files::join(cdir, colors[k]);
    const std::string pgm = files::join(ddir, e.id + ".pgm"), png = files::join(ddir, e.id + ".png");
    e.depth = files::exists(pgm) || !files::exists(png) ? pgm : png;
    if (have_poses) {
      e.has_pose = true;
      if (k < pose_lines.size()) {
        e.pose = pose_lines[k];
        e.pose_text = pose_texts[k];
      } else {
        e.pose.error = pose_path + " has " + std::to_string(pose_lines.size()) + " pose lines, so frame " + e.id +
                       " (number " + std::to_string(k + 1) + " in order) has no pose";
      }
    }
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<Entry> list_sevenscenes(const std::string& dir) {
  std::vector<std::pair<std::string, std::string>> seqs;  // (subdir or "", its path)
  if (is_sevenscenes_dir(dir)) seqs.emplace_back("", dir);
  for (const auto& d : sorted_entries(dir, true))
    if (starts_with(d, "seq-") && is_sevenscenes_dir(files::join(dir, d))) seqs.emplace_back(d, files::join(dir, d));
  if (seqs.empty())
    throw config_error("7-Scenes layout: no frame-XXXXXX.color.png files in " + dir + " or its seq-* folders")
        .param("path");

  std::vector<Entry> out;
  for (const auto& [seq, sdir] : seqs) {
    for (const auto& f : sorted_entries(sdir, false)) {
      if (!starts_with(f, "frame-")) continue;
      std::string ext;
      if (ends_with(f, ".color.png"))
        ext = ".color.png";
      else if (ends_with(f, ".color.jpg"))
        ext = ".color.jpg";
      else
        continue;
      const std::string base = f.substr(0, f.size() - ext.size());  // frame-000000
      Entry e;
      e.id = seq.empty() ? base : seq + "_" + base;
      e.sequence = seq.empty() ? dir_name(dir) : seq;
      long long n = 0;
      e.view = files::parse_int(base.substr(6), n) ? int(n) : int(out.size());
      e.color = files::join(sdir, f);
      e.depth = files::join(sdir, base + ".depth.png");
      const std::string pose = files::join(sdir, base + ".pose.txt");
      if (files::exists(pose)) e.pose_file = pose;
      out.push_back(std::move(e));
    }
  }
  return out;
}

std::vector<Entry> list_pairs(const std::string& dir) {
  static const std::vector<std::string> depth_suffixes = {"_depth", ".depth", "-depth"};
  static const std::vector<std::string> depth_exts = {".png", ".pgm", ".tif", ".tiff"};
  static const std::vector<std::string> color_suffixes = {"", "_color", "_rgb", ".color", "-color", "_colour"};
  static const std::vector<std::string> color_exts = {".png", ".jpg", ".jpeg"};
  std::vector<Entry> out;
  std::set<std::string> ids;
  for (const auto& f : sorted_entries(dir, false)) {
    const std::string ext = lower(fs::path(f).extension().string());
    if (std::find(depth_exts.begin(), depth_exts.end(), ext) == depth_exts.end()) continue;
    const std::string st = fs::path(f).stem().string();
    std::string base;
    for (const auto& s : depth_suffixes)
      if (ends_with(lower(st), s)) base = st.substr(0, st.size() - s.size());
    if (base.empty() || !ids.insert(base).second) continue;
    Entry e;
    e.id = base;
    e.sequence = dir_name(dir);
    e.view = int(out.size());
    e.depth = files::join(dir, f);
    std::vector<std::string> candidates;
    for (const auto& s : color_suffixes)
      for (const auto& x : color_exts) candidates.push_back(files::join(dir, base + s + x));
    e.color = first_existing(candidates);
    if (e.color.empty()) {
      e.color = candidates.front();
      e.error = "no colour image for depth image " + e.depth + " (looked for " + files::filename(candidates[0]) + ", " +
                files::filename(candidates[3]) + ", " + files::filename(candidates[6]) + ", ...)";
    }
    out.push_back(std::move(e));
  }
  if (out.empty())
    throw config_error("no colour + depth pairs in " + dir +
                       " (expected X.png with X_depth.png; or set layout, or color and depth for one pair)")
        .param("path");
  return out;
}

Entry single_pair(const std::string& color, const std::string& depth) {
  Entry e;
  std::string st = files::stem(color);
  for (const std::string s : {"_color", "_rgb", ".color", "-color", "_colour"})
    if (ends_with(st, s) && st.size() > s.size()) {
      st = st.substr(0, st.size() - s.size());
      break;
    }
  e.id = st;
  e.view = 0;
  e.color = color;
  e.depth = depth;
  return e;
}

}  // namespace homesight::io::rgbd
