#include "formats/pcd.h"

#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "formats/files.h"
#include "homesight/error.h"

namespace homesight::io::pcd {

namespace {

// More points than any depth sensor produces in one frame: a header asking for more is corrupt.
constexpr std::uint64_t kMaxPoints = std::uint64_t(1) << 28;
// Bytes per point: far more than any real field list (and points x bytes stays in 64 bits).
constexpr std::size_t kMaxPointBytes = std::size_t(1) << 16;

struct Header {
  std::vector<std::string> fields;
  std::vector<int> sizes, counts;
  std::vector<char> types;
  std::uint64_t width = 0, height = 0, points = 0;
  std::string data;
  std::size_t data_offset = 0;  // first byte after the DATA line
  std::size_t point_bytes() const {
    std::size_t n = 0;
    for (std::size_t i = 0; i < sizes.size(); ++i) n += std::size_t(sizes[i]) * std::size_t(counts[i]);
    return n;
  }
  int field(const std::string& name) const {
    for (std::size_t i = 0; i < fields.size(); ++i)
      if (fields[i] == name) return int(i);
    return -1;
  }
};

[[noreturn]] void bad(const std::string& path, const std::string& why) {
  throw data_error("corrupt PCD file " + path + ": " + why);
}

std::uint64_t header_count(const std::string& path, const std::string& key, const std::vector<std::string>& t) {
  long long v = 0;
  if (t.size() != 2 || !files::parse_int(t[1], v) || v < 0) bad(path, key + " is not a non-negative integer");
  return std::uint64_t(v);
}

// The address space this process uses now (bytes), from /proc/self/statm.
std::uint64_t address_space_in_use() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t pages = 0;
  statm >> pages;
  return pages * std::uint64_t(sysconf(_SC_PAGESIZE));
}

// Under an address-space limit (`homesight run --max-memory`) a cloud that cannot fit in what is
// left is refused before PCL starts, with the sizes, rather than by a std::bad_alloc half-way.
void check_fits(const std::string& path, const Header& h, std::uint64_t file_size) {
  rlimit lim{};
  if (getrlimit(RLIMIT_AS, &lim) != 0 || lim.rlim_cur == RLIM_INFINITY) return;
  // PCL's blob, the XYZRGBA cloud (32 B a point) and an XYZ detour (16 B); a binary file is mapped whole.
  const std::uint64_t need = h.points * (h.point_bytes() + 48) + (h.data == "binary" ? file_size : 0);
  const std::uint64_t used = address_space_in_use();
  const std::uint64_t left = lim.rlim_cur > used ? lim.rlim_cur - used : 0;
  if (need > left)
    throw data_error("PCD file " + path + " holds " + std::to_string(h.points) + " points: loading it needs about " +
                     std::to_string(need >> 20) + " MB, more than the " + std::to_string(left >> 20) +
                     " MB left under the memory limit (" + std::to_string(lim.rlim_cur >> 20) + " MB, --max-memory)");
}

// Parses and checks the header and that the file holds as much data as the header promises.
Header read_header(const std::string& path) {
  std::ifstream is(path, std::ios::binary);
  if (!is) throw data_error(files::exists(path) ? "cannot read PCD file " + path : "missing PCD file " + path);
  is.seekg(0, std::ios::end);
  const std::uint64_t file_size = std::uint64_t(is.tellg());
  is.seekg(0);
  if (file_size == 0) bad(path, "the file is empty");

  Header h;
  bool have_width = false, have_height = false, have_points = false;
  std::string line;
  std::set<std::string> seen;
  int lines = 0;
  while (h.data.empty()) {
    // A last line without its newline is cut off: a truncated header, or no PCD file at all.
    if (!std::getline(is, line) || is.eof())
      bad(path, lines == 0 ? "it does not start with a PCD header (not a PCD file?)" : "the header ends before its DATA line");
    if (++lines > 64) bad(path, "no DATA line in the first 64 lines (not a PCD file?)");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::vector<std::string> t;
    for (std::string w; ls >> w;) t.push_back(w);
    if (t.empty()) continue;
    const std::string& key = t[0];
    // PCL acts on every header line as it reads it (each POINTS line resizes its buffer), so a
    // repeated line would let an early value we never check through: each key appears once.
    if (!seen.insert(key).second) bad(path, "the header has two " + key.substr(0, 40) + " lines");
    if (key == "VERSION" || key == "VIEWPOINT") continue;
    if (key == "FIELDS") {
      h.fields.assign(t.begin() + 1, t.end());
    } else if (key == "SIZE" || key == "COUNT") {
      std::vector<int>& dst = key == "SIZE" ? h.sizes : h.counts;
      for (std::size_t i = 1; i < t.size(); ++i) {
        long long v = 0;
        if (!files::parse_int(t[i], v) || v <= 0 || v > (key == "SIZE" ? 8 : 1 << 16)) bad(path, "bad " + key + " entry '" + t[i] + "'");
        dst.push_back(int(v));
      }
    } else if (key == "TYPE") {
      for (std::size_t i = 1; i < t.size(); ++i) {
        if (t[i].size() != 1 || std::string("IUF").find(t[i][0]) == std::string::npos) bad(path, "bad TYPE entry '" + t[i] + "'");
        h.types.push_back(t[i][0]);
      }
    } else if (key == "WIDTH") {
      h.width = header_count(path, key, t), have_width = true;
    } else if (key == "HEIGHT") {
      h.height = header_count(path, key, t), have_height = true;
    } else if (key == "POINTS") {
      h.points = header_count(path, key, t), have_points = true;
    } else if (key == "DATA") {
      if (t.size() != 2 || (t[1] != "ascii" && t[1] != "binary" && t[1] != "binary_compressed"))
        bad(path, "DATA must be ascii, binary or binary_compressed");
      h.data = t[1];
    } else {
      bad(path, "unknown header line '" + line.substr(0, 40) + "' (not a PCD file?)");
    }
  }
  h.data_offset = std::size_t(is.tellg());
  if (h.fields.empty()) bad(path, "no FIELDS line");
  if (h.counts.empty()) h.counts.assign(h.fields.size(), 1);  // COUNT is optional
  if (h.sizes.size() != h.fields.size() || h.types.size() != h.fields.size() || h.counts.size() != h.fields.size())
    bad(path, "FIELDS, SIZE, TYPE and COUNT list different numbers of entries");
  if (!have_width) bad(path, "no WIDTH line");
  if (!have_height) h.height = 1;
  if (!have_points) h.points = h.width * h.height;
  if (h.width > kMaxPoints || h.height > kMaxPoints || h.points > kMaxPoints)
    bad(path, "WIDTH " + std::to_string(h.width) + ", HEIGHT " + std::to_string(h.height) + ", POINTS " + std::to_string(h.points) +
                  " is implausibly large");
  if (h.width * h.height != h.points)
    bad(path, "WIDTH x HEIGHT (" + std::to_string(h.width) + " x " + std::to_string(h.height) + ") does not equal POINTS (" +
                  std::to_string(h.points) + ")");
  if (h.points == 0) bad(path, "it holds no points");
  if (h.point_bytes() > kMaxPointBytes)
    bad(path, "a point of " + std::to_string(h.point_bytes()) + " bytes is implausibly large");
  for (const char* axis : {"x", "y", "z"}) {
    int i = h.field(axis);
    if (i < 0) bad(path, std::string("no '") + axis + "' field");
    if (h.types[i] != 'F' || h.sizes[i] != 4 || h.counts[i] != 1) bad(path, std::string("field '") + axis + "' is not a 32-bit float");
  }
  for (const char* colour : {"rgb", "rgba"}) {
    int i = h.field(colour);
    if (i >= 0 && (h.sizes[i] != 4 || h.counts[i] != 1)) bad(path, std::string("field '") + colour + "' is not 4 bytes");
  }

  const std::uint64_t body = file_size - h.data_offset;
  const std::uint64_t raw = h.points * h.point_bytes();
  if (h.data == "binary") {
    if (body < raw) bad(path, "the file is truncated (" + std::to_string(body) + " data bytes, " + std::to_string(raw) + " expected)");
  } else if (h.data == "binary_compressed") {
    std::uint32_t sizes[2] = {0, 0};
    if (body < 8 || !is.read(reinterpret_cast<char*>(sizes), 8)) bad(path, "the file is truncated (no compressed block)");
    if (sizes[1] != raw)
      bad(path, "the compressed block unpacks to " + std::to_string(sizes[1]) + " bytes but the header needs " + std::to_string(raw));
    // PCL allocates the unpacked size before unpacking: refuse a size no LZF block this short can
    // reach (an LZF back-reference of 3 bytes yields at most 264), so a tiny file cannot ask for GBs.
    if (std::uint64_t(sizes[1]) > (std::uint64_t(sizes[0]) / 3 + 1) * 264)
      bad(path, "the compressed block of " + std::to_string(sizes[0]) + " bytes cannot unpack to " + std::to_string(sizes[1]) +
                    " bytes");
    if (8 + std::uint64_t(sizes[0]) > body)
      bad(path, "the file is truncated (" + std::to_string(body - 8) + " compressed bytes, " + std::to_string(sizes[0]) + " expected)");
  } else {  // ascii: PCL only warns on short or non-numeric lines, so count them here
    std::size_t values = 0;
    for (int c : h.counts) values += std::size_t(c);
    std::uint64_t n = 0;
    std::size_t line_no = std::size_t(lines);
    while (std::getline(is, line)) {
      ++line_no;
      auto t = files::tokens(line);
      if (t.empty()) continue;
      if (t.size() != values)
        bad(path, "line " + std::to_string(line_no) + " has " + std::to_string(t.size()) + " values, " + std::to_string(values) + " expected");
      for (const auto& w : t) {
        double d;
        if (!files::parse_double(w, d)) bad(path, "line " + std::to_string(line_no) + ": '" + w + "' is not a number");
      }
      if (++n > h.points) break;
    }
    if (n != h.points) bad(path, "it has " + std::to_string(n) + " points but its header says " + std::to_string(h.points));
  }
  check_fits(path, h, file_size);
  return h;
}

}  // namespace

Frame::Cloud::Ptr load(const std::string& path) {
  const Header header = read_header(path);
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0;
  pcl::PCDReader reader;
  int rc = -1;
  try {
    rc = reader.read(path, blob, origin, orientation, version);
  } catch (const std::exception& e) {
    throw data_error("cannot read PCD file " + path + ": " + e.what());
  }
  if (rc != 0) throw data_error("cannot read PCD file " + path + " (PCL reader failed, code " + std::to_string(rc) + ")");

  auto cloud = pcl::make_shared<Frame::Cloud>();
  const bool has_rgba = header.field("rgba") >= 0, has_rgb = header.field("rgb") >= 0;
  if (has_rgba || has_rgb) {
    pcl::fromPCLPointCloud2(blob, *cloud);  // PCL maps an "rgb" field onto rgba
    if (!has_rgba)
      for (auto& p : cloud->points) p.a = 255;  // rgb packs no alpha: opaque
  } else {
    pcl::PointCloud<pcl::PointXYZ> xyz;
    pcl::fromPCLPointCloud2(blob, xyz);
    cloud->resize(xyz.size());
    for (std::size_t i = 0; i < xyz.size(); ++i) {
      auto& p = (*cloud)[i];
      p.x = xyz[i].x, p.y = xyz[i].y, p.z = xyz[i].z;
      p.r = p.g = p.b = 0, p.a = 255;
    }
    cloud->width = xyz.width, cloud->height = xyz.height, cloud->is_dense = xyz.is_dense;
  }
  if (cloud->size() != header.points) throw data_error("cannot read PCD file " + path + ": it decoded to the wrong number of points");
  return cloud;
}

Format parse_format(const std::string& name) {
  if (name == "binary_compressed") return Format::BinaryCompressed;
  if (name == "binary") return Format::Binary;
  if (name == "ascii") return Format::Ascii;
  throw config_error("unknown PCD format '" + name + "' (binary_compressed, binary or ascii)");
}

void save(const std::string& path, const Frame::Cloud& cloud, Format format) {
  if (cloud.empty()) throw data_error("cannot write " + path + ": the cloud is empty");
  files::write_atomic(path, [&](const std::string& temp) {
    pcl::PCDWriter writer;
    int rc = -1;
    switch (format) {
      case Format::BinaryCompressed: rc = writer.writeBinaryCompressed(temp, cloud); break;
      case Format::Binary: rc = writer.writeBinary(temp, cloud); break;
      case Format::Ascii: rc = writer.writeASCII(temp, cloud, 8); break;
    }
    if (rc != 0) throw data_error("cannot write " + path + " (PCL writer failed, code " + std::to_string(rc) + ")");
  });
}

}  // namespace homesight::io::pcd
