#include "dataset_format.h"

#include <pcl/io/pcd_io.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "algorithms/formats/files.h"
#include "algorithms/formats/images.h"
#include "algorithms/formats/pcd.h"
#include "homesight/atomic_file.h"
#include "homesight/error.h"

namespace homesight::io::dataset {

namespace fs = std::filesystem;

namespace {

// Encoded in memory, then written by the one atomic writer (homesight/atomic_file.h), which
// checks every write and syncs before the rename: cv::imwrite's bool said nothing about why.
void write_png(const fs::path& path, const cv::Mat& m) { images::save_png(path.string(), m); }

Json pose_rows(const Eigen::Isometry3d& T) {
  Json rows = Json::array();
  for (int r = 0; r < 4; ++r) {
    Json row = Json::array();
    for (int c = 0; c < 4; ++c) row.push_back(T.matrix()(r, c));
    rows.push_back(row);
  }
  return rows;
}

std::string where(const IndexEntry& e) { return e.index_file + ":" + std::to_string(e.line_number); }

Error sample_error(const IndexEntry& e, const std::string& file, const std::string& what) {
  Error err = data_error(file + ": " + what + " (listed at " + where(e) + ")");
  if (e.line.contains("id") && e.line["id"].is_string()) err.sample(e.line["id"].get<std::string>());
  return err;
}

// `rel` (an index value) resolved against the dataset directory, refused when it leads outside
// it: the index is data, and must not make a run read (and a writer republish) /etc/passwd.
// Resolved with symlinks followed, so a link inside the dataset cannot lead out either.
fs::path inside(const IndexEntry& e, const fs::path& root, const std::string& key, bool allow_outside) {
  const std::string rel = e.line.at(key).get<std::string>();
  const fs::path path = root / rel;
  if (allow_outside) return path;
  std::error_code ec;
  const fs::path real_root = fs::weakly_canonical(fs::absolute(root, ec), ec);
  const fs::path real = fs::weakly_canonical(fs::absolute(path, ec), ec);
  auto r = real_root.begin(), p = real.begin();
  for (; r != real_root.end() && p != real.end() && *r == *p; ++r, ++p) {}
  // weakly_canonical keeps a trailing separator as an empty last element.
  const bool within = (r == real_root.end() || (std::next(r) == real_root.end() && r->empty())) && !ec;
  if (!within)
    throw sample_error(e, path.string(),
                       "\"" + key + "\" leads outside the dataset directory " + real_root.string() +
                           (real.empty() ? std::string() : " (to " + real.string() + ")") +
                           "; set allow_outside: true to read it");
  return path;
}

cv::Mat read_png(const IndexEntry& e, const fs::path& path, int type, int width, int height) {
  if (const std::string why = files::not_a_regular_file(path.string()); !why.empty())
    throw sample_error(e, path.string(), why == "missing" ? why : "unreadable PNG: it " + why);
  cv::Mat m = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (m.empty()) throw sample_error(e, path.string(), "unreadable PNG");
  if (m.type() != type)
    throw sample_error(e, path.string(),
                       std::string("expected a ") + (type == CV_16UC1 ? "16-bit" : "8-bit") + " single-channel PNG");
  if (m.cols != width || m.rows != height)
    throw sample_error(e, path.string(),
                       "image is " + std::to_string(m.cols) + "x" + std::to_string(m.rows) + ", the cloud " +
                           std::to_string(width) + "x" + std::to_string(height));
  return m;
}

}  // namespace

void write_text_atomic(const std::string& path, const std::string& text) { homesight::write_file_atomic(path, text); }

std::string intrinsics_yaml(const Intrinsics& k) {
  std::ostringstream os;
  os.precision(17);
  os << "# Pinhole intrinsics of every colour/depth PNG in this dataset (registered depth).\n"
     << "width: " << k.width << "\nheight: " << k.height << "\nfx: " << k.fx << "\nfy: " << k.fy << "\ncx: " << k.cx
     << "\ncy: " << k.cy << "\ndepth_scale: 1000  # depth PNG units per metre (millimetres); 0 = no depth\n";
  return os.str();
}

Json write_sample(const std::string& dir, const SampleInfo& info, const Frame& frame, const WriteOptions& options) {
  if (!frame.cloud) throw data_error("frame has no cloud").sample(info.id);
  if (info.id.empty() || info.id.find('/') != std::string::npos || info.id.find("..") != std::string::npos)
    throw data_error("sample id '" + info.id + "' cannot name a file").sample(info.id);
  const fs::path root(dir);
  const auto& cloud = *frame.cloud;
  const int W = static_cast<int>(cloud.width), H = static_cast<int>(cloud.height);
  const std::size_t n = cloud.points.size();

  Json line = Json::object();
  line["id"] = info.id;
  line["index"] = info.index;
  if (!info.sequence.empty()) line["sequence"] = info.sequence;
  if (info.view >= 0) line["view"] = info.view;
  line["timestamp"] = frame.timestamp;

  const std::string cloud_rel = "cloud/" + info.id + ".pcd";
  pcd::save((root / cloud_rel).string(), cloud, pcd::Format::BinaryCompressed);
  line["cloud"] = cloud_rel;

  std::map<int, std::size_t> instance_pixels;
  if (frame.instance_labels.size() == n && H > 1) {
    const std::string rel = "instance/" + info.id + ".png";
    cv::Mat m(H, W, CV_16UC1, const_cast<std::uint16_t*>(frame.instance_labels.data()));
    write_png(root / rel, m);
    line["instance"] = rel;
    for (std::uint16_t k : frame.instance_labels)
      if (k) ++instance_pixels[k];
  }
  if (frame.class_labels.size() == n && H > 1) {
    const std::string rel = "class/" + info.id + ".png";
    cv::Mat m(H, W, CV_8UC1, const_cast<std::uint8_t*>(frame.class_labels.data()));
    write_png(root / rel, m);
    line["class"] = rel;
  }
  if (options.rgbd && H > 1) {
    cv::Mat colour(H, W, CV_8UC3), depth(H, W, CV_16UC1);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& p = cloud.points[i];
      colour.data[3 * i] = p.b, colour.data[3 * i + 1] = p.g, colour.data[3 * i + 2] = p.r;
      const float z = p.z;
      reinterpret_cast<std::uint16_t*>(depth.data)[i] =
          std::isfinite(z) && z > 0 ? static_cast<std::uint16_t>(std::min(65535.0f, std::round(z * 1000.0f))) : 0;
    }
    const std::string crel = "color/" + info.id + ".png", drel = "depth/" + info.id + ".png";
    write_png(root / crel, colour);
    write_png(root / drel, depth);
    line["color"] = crel;
    line["depth"] = drel;
  }

  line["width"] = W;
  line["height"] = H;
  const Intrinsics& k = frame.intrinsics;
  line["intrinsics"] = {{"fx", k.fx}, {"fy", k.fy}, {"cx", k.cx}, {"cy", k.cy}};
  if (frame.has_pose) line["camera_pose"] = pose_rows(frame.camera_pose);
  if (frame.object_id >= 0) line["object_id"] = frame.object_id;
  if (!frame.object_label.empty()) line["object_label"] = frame.object_label;
  if (std::isfinite(frame.viewing_angle)) line["viewing_angle"] = frame.viewing_angle;
  if (std::isfinite(frame.distance)) line["distance"] = frame.distance;
  std::size_t valid = 0;
  for (const auto& p : cloud.points) valid += std::isfinite(p.z);
  line["valid_points"] = valid;
  if (!instance_pixels.empty()) {
    Json inst = Json::object();
    for (const auto& [id, count] : instance_pixels) inst[std::to_string(id)] = count;
    line["instances"] = inst;
  }
  line["meta"] = info.meta;
  return line;
}

Frame read_sample(const std::string& dir, const IndexEntry& e, bool allow_outside) {
  const Json& l = e.line;
  Frame f;
  const fs::path root(dir);
  const fs::path cloud_path = inside(e, root, "cloud", allow_outside);
  // The hardened reader every cloud goes through (formats/pcd.cpp): sizes checked against the
  // file before anything is allocated, directories and special files refused. PCL's own reader
  // segfaulted on a 105-byte header and spun forever on a directory.
  if (const std::string why = files::not_a_regular_file(cloud_path.string()); !why.empty())
    throw sample_error(e, cloud_path.string(), why == "missing" ? why : "unreadable PCD: it " + why);
  Frame::Cloud::Ptr cloud;
  try {
    cloud = pcd::load(cloud_path.string());
  } catch (const Error& err) {
    std::string why = err.message();
    for (std::size_t at; (at = why.find(" " + cloud_path.string())) != std::string::npos;)
      why.erase(at, cloud_path.string().size() + 1);
    throw sample_error(e, cloud_path.string(), "unreadable PCD (" + why + ")");
  }
  const int W = static_cast<int>(cloud->width), H = static_cast<int>(cloud->height);
  if (l.contains("width") && l.contains("height") && (l["width"].get<int>() != W || l["height"].get<int>() != H))
    throw sample_error(e, cloud_path.string(),
                       "cloud is " + std::to_string(W) + "x" + std::to_string(H) + ", the index says " +
                           std::to_string(l["width"].get<int>()) + "x" + std::to_string(l["height"].get<int>()));
  f.cloud = cloud;
  f.intrinsics.width = W;
  f.intrinsics.height = H;
  if (l.contains("intrinsics")) {
    const Json& k = l["intrinsics"];
    f.intrinsics.fx = k.value("fx", f.intrinsics.fx);
    f.intrinsics.fy = k.value("fy", f.intrinsics.fy);
    f.intrinsics.cx = k.value("cx", f.intrinsics.cx);
    f.intrinsics.cy = k.value("cy", f.intrinsics.cy);
  }
  if (l.contains("camera_pose")) {
    const Json& rows = l["camera_pose"];
    if (!rows.is_array() || rows.size() != 4)
      throw sample_error(e, where(e), "camera_pose must be 4 rows of 4 numbers");
    Eigen::Matrix4d M;
    for (int r = 0; r < 4; ++r) {
      if (!rows[r].is_array() || rows[r].size() != 4)
        throw sample_error(e, where(e), "camera_pose must be 4 rows of 4 numbers");
      for (int c = 0; c < 4; ++c) M(r, c) = rows[r][c].get<double>();
    }
    // A pose is a rigid transform in metres: all zeros, 1e30 or NaN would silently place every
    // point of the frame nowhere (or everywhere) on the map.
    const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
    if (!M.allFinite() || !M.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1)) ||
        !(R.transpose() * R).isApprox(Eigen::Matrix3d::Identity(), 1e-4) || R.determinant() <= 0 ||
        M.topRightCorner<3, 1>().norm() > 1e6)
      throw sample_error(e, where(e),
                         "camera_pose is not a rigid transform (finite, a rotation, a translation under 1e6 m, "
                         "last row 0 0 0 1)");
    f.camera_pose.matrix() = M;
    f.has_pose = true;
  }
  f.timestamp = l.value("timestamp", 0.0);
  f.object_id = l.value("object_id", -1);
  f.object_label = l.value("object_label", std::string());
  if (l.contains("viewing_angle")) f.viewing_angle = l["viewing_angle"].get<double>();
  if (l.contains("distance")) f.distance = l["distance"].get<double>();
  if (l.contains("instance")) {
    const cv::Mat m = read_png(e, inside(e, root, "instance", allow_outside), CV_16UC1, W, H);
    const auto* p = reinterpret_cast<const std::uint16_t*>(m.data);
    f.instance_labels.assign(p, p + static_cast<std::size_t>(W) * H);
  }
  if (l.contains("class")) {
    const cv::Mat m = read_png(e, inside(e, root, "class", allow_outside), CV_8UC1, W, H);
    f.class_labels.assign(m.data, m.data + static_cast<std::size_t>(W) * H);
  }
  return f;
}

}  // namespace homesight::io::dataset
