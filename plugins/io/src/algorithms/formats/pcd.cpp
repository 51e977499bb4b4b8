#include "algorithms/formats/pcd.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/io/lzf.h>
#include <pcl/io/pcd_io.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <locale>
#include <sstream>

#include "algorithms/formats/files.h"
#include "algorithms/formats/pcd_header.h"
#include "homesight/atomic_file.h"
#include "homesight/error.h"

namespace homesight::io::pcd {

namespace {

std::uint8_t pcl_datatype(char type, int size) {
  using F = pcl::PCLPointField;
  switch (type) {
    case 'F':
      return size == 4 ? F::FLOAT32 : F::FLOAT64;
    case 'I':
      return size == 1 ? F::INT8 : size == 2 ? F::INT16 : size == 4 ? F::INT32 : F::INT64;
    default:
      return size == 1 ? F::UINT8 : size == 2 ? F::UINT16 : size == 4 ? F::UINT32 : F::UINT64;
  }
}

// The blob's field table, laid out as the file packs a point (PCD has no padding between fields).
pcl::PCLPointCloud2 empty_blob(const Header& h) {
  pcl::PCLPointCloud2 blob;
  std::uint32_t offset = 0;
  for (std::size_t i = 0; i < h.fields.size(); ++i) {
    pcl::PCLPointField f;
    f.name = h.fields[i];
    f.offset = offset;
    f.datatype = pcl_datatype(h.types[i], h.sizes[i]);
    f.count = std::uint32_t(h.counts[i]);
    blob.fields.push_back(f);
    offset += std::uint32_t(h.sizes[i] * h.counts[i]);
  }
  blob.width = std::uint32_t(h.width), blob.height = std::uint32_t(h.height);
  blob.point_step = offset, blob.row_step = offset * blob.width;
  blob.is_bigendian = false;
  blob.is_dense = false;  // set from the decoded points
  return blob;
}

std::vector<std::uint8_t> read_bytes(const std::string& path, std::uint64_t offset, std::uint64_t n) {
  std::vector<std::uint8_t> out(n);
  std::ifstream is(path, std::ios::binary);
  if (!is.seekg(std::streamoff(offset)) || !is.read(reinterpret_cast<char*>(out.data()), std::streamsize(n)))
    throw data_error("cannot read PCD file " + path + " (it changed while being read?)");
  return out;
}

// binary_compressed stores each field's values for all points together (PCL's writer), LZF-packed;
// the blob interleaves them per point.
std::vector<std::uint8_t> unpack(const std::string& path, const Header& h) {
  const auto packed = read_bytes(path, h.data_offset + 8, h.compressed_bytes);
  std::vector<std::uint8_t> by_field(h.raw_bytes());
  const unsigned got =
      pcl::lzfDecompress(packed.data(), h.compressed_bytes, by_field.data(), unsigned(by_field.size()));
  if (got != by_field.size())
    corrupt(path,
            "the compressed block does not unpack to " + std::to_string(by_field.size()) + " bytes (corrupt LZF data)");
  std::vector<std::uint8_t> out(by_field.size());
  const std::size_t step = h.point_bytes();
  std::size_t block = 0, offset = 0;
  for (std::size_t f = 0; f < h.fields.size(); ++f) {
    const std::size_t bytes = std::size_t(h.sizes[f]) * std::size_t(h.counts[f]);
    for (std::uint64_t p = 0; p < h.points; ++p)
      std::memcpy(&out[p * step + offset], &by_field[block + p * bytes], bytes);
    block += bytes * h.points, offset += bytes;
  }
  return out;
}

template <typename T>
void put(std::vector<std::uint8_t>& out, T v) {
  const auto at = out.size();
  out.resize(at + sizeof(T));
  std::memcpy(&out[at], &v, sizeof(T));
}

// One ascii value as its field's element type; false when it is not a number of that type (an
// integer field takes integers only, in range; a float field any finite value it can hold, or nan/inf).
bool put_value(std::vector<std::uint8_t>& out, char type, int size, const std::string& w) {
  if (type == 'F') {
    double d = 0;
    if (!files::parse_double(w, d)) return false;
    if (size == 8) return put(out, d), true;
    if (std::isfinite(d) && std::fabs(d) > double(std::numeric_limits<float>::max())) return false;
    return put(out, float(d)), true;
  }
  if (type == 'I') {
    long long v = 0;
    if (!files::parse_int(w, v)) return false;
    const long long hi = size == 8 ? std::numeric_limits<long long>::max() : (1LL << (8 * size - 1)) - 1;
    if (v > hi || v < -hi - 1) return false;
    switch (size) {
      case 1:
        return put(out, std::int8_t(v)), true;
      case 2:
        return put(out, std::int16_t(v)), true;
      case 4:
        return put(out, std::int32_t(v)), true;
      default:
        return put(out, std::int64_t(v)), true;
    }
  }
  if (w[0] == '-') return false;  // strtoull would wrap it
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(w.c_str(), &end, 10);
  if (end != w.c_str() + w.size() || errno == ERANGE) return false;
  if (size < 8 && v > (1ULL << (8 * size)) - 1) return false;
  switch (size) {
    case 1:
      return put(out, std::uint8_t(v)), true;
    case 2:
      return put(out, std::uint16_t(v)), true;
    case 4:
      return put(out, std::uint32_t(v)), true;
    default:
      return put(out, std::uint64_t(v)), true;
  }
}

// One point a line, its values in field order; blank and '#' lines are skipped. Each bad line is
// an error naming its line number.
std::vector<std::uint8_t> parse_ascii(const std::string& path, const Header& h) {
  std::ifstream is(path, std::ios::binary);
  is.seekg(std::streamoff(h.data_offset));
  std::size_t values = 0;
  for (int c : h.counts) values += std::size_t(c);
  std::vector<std::uint8_t> out;
  out.reserve(h.raw_bytes());  // read_header checked the body is long enough to hold it
  std::uint64_t n = 0;
  std::size_t line_no = std::size_t(h.header_lines);
  std::string line;
  while (std::getline(is, line)) {
    ++line_no;
    const auto t = files::tokens(line);
    if (t.empty()) continue;
    if (++n > h.points) break;
    if (t.size() != values)
      corrupt(path, "line " + std::to_string(line_no) + " has " + std::to_string(t.size()) + " values, " +
                        std::to_string(values) + " expected");
    std::size_t k = 0;
    for (std::size_t f = 0; f < h.fields.size(); ++f)
      for (int c = 0; c < h.counts[f]; ++c, ++k)
        if (!put_value(out, h.types[f], h.sizes[f], t[k]))
          corrupt(path,
                  "line " + std::to_string(line_no) + ": '" + t[k].substr(0, 40) + "' is not a " +
                      (h.types[f] == 'F' ? std::string("number") : std::to_string(8 * h.sizes[f]) + "-bit integer") +
                      " (field '" + h.fields[f].substr(0, 40) + "')");
  }
  if (n != h.points)
    corrupt(path, "it has " + std::string(n > h.points ? "more than " + std::to_string(h.points) : std::to_string(n)) +
                      " points but its header says " + std::to_string(h.points));
  return out;
}

}  // namespace

// The body is decoded here by the header read_header checked, not by pcl::PCDReader: PCL parses
// the header again its own way (keys by prefix, each line acted on as it is read), and every
// disagreement between the two parsers was a crash on a corrupt file (docs/reliability.md,
// fuzz findings). PCL still converts the blob into points.
Frame::Cloud::Ptr load(const std::string& path) {
  const Header header = read_header(path);
  pcl::PCLPointCloud2 blob = empty_blob(header);
  switch (header.data) {
    case Header::Data::Binary:
      blob.data = read_bytes(path, header.data_offset, header.raw_bytes());
      break;
    case Header::Data::BinaryCompressed:
      blob.data = unpack(path, header);
      break;
    case Header::Data::Ascii:
      blob.data = parse_ascii(path, header);
      break;
  }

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
    cloud->width = xyz.width, cloud->height = xyz.height;
  }
  if (cloud->size() != header.points)
    throw data_error("cannot read PCD file " + path + ": it decoded to the wrong number of points");
  // Filters skip their finiteness checks on a dense cloud, so it must be true only when it is so.
  cloud->is_dense = true;
  for (const auto& p : cloud->points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      cloud->is_dense = false;
      break;
    }
  return cloud;
}

Format parse_format(const std::string& name) {
  if (name == "binary_compressed") return Format::BinaryCompressed;
  if (name == "binary") return Format::Binary;
  if (name == "ascii") return Format::Ascii;
  throw config_error("unknown PCD format '" + name + "' (binary_compressed, binary or ascii)");
}

// The file's bytes, made in memory and written by write_bytes, which checks every write: PCL's
// ascii writer ignores a failed write (a full disk left 1,301 of 13,704 points under the final
// name, reported as success). The bytes are PCL's own (its header; its body layout, tested).
std::string encode(const Frame::Cloud& cloud, Format format) {
  if (format == Format::BinaryCompressed) {
    pcl::PCLPointCloud2 blob;
    pcl::toPCLPointCloud2(cloud, blob);
    std::ostringstream os;
    if (pcl::PCDWriter().writeBinaryCompressed(os, blob, cloud.sensor_origin_, cloud.sensor_orientation_) != 0)
      throw data_error("PCL could not compress the cloud");
    return os.str();
  }
  std::string out = pcl::PCDWriter::generateHeader<pcl::PointXYZRGBA>(cloud);
  if (format == Format::Binary) {
    out += "DATA binary\n";
    const std::size_t at = out.size();
    out.resize(at + 16 * cloud.size());
    char* p = &out[at];
    for (const auto& q : cloud.points) {  // x y z rgba, as PCL packs them without padding
      std::memcpy(p, &q.x, 4), std::memcpy(p + 4, &q.y, 4), std::memcpy(p + 8, &q.z, 4),
          std::memcpy(p + 12, &q.rgba, 4);
      p += 16;
    }
    return out;
  }
  std::ostringstream os;
  os.precision(8);  // PCL's default for savePCDFileASCII
  os.imbue(std::locale::classic());
  os << out << "DATA ascii\n";
  for (const auto& q : cloud.points) {
    for (float v : {q.x, q.y, q.z}) {
      if (std::isnan(v))
        os << "nan ";
      else
        os << v << ' ';
    }
    os << q.rgba << '\n';
  }
  return os.str();
}

void save(const std::string& path, const Frame::Cloud& cloud, Format format) {
  if (cloud.empty()) throw data_error("cannot write " + path + ": the cloud is empty");
  const std::string bytes = encode(cloud, format);
  files::write_atomic(path, [&](const std::string& temp) { write_bytes(temp, bytes); });
}

}  // namespace homesight::io::pcd
