#include "algorithms/formats/pcd_header.h"

#include <sys/resource.h>
#include <unistd.h>

#include <fstream>
#include <set>
#include <sstream>

#include "algorithms/formats/files.h"
#include "homesight/error.h"

namespace homesight::io::pcd {

namespace {

// More points than any depth sensor produces in one frame: a header asking for more is corrupt.
constexpr std::uint64_t kMaxPoints = std::uint64_t(1) << 28;
// Bytes per point: far more than any real field list (and points x bytes stays in 64 bits).
constexpr std::size_t kMaxPointBytes = std::size_t(1) << 16;

std::uint64_t header_count(const std::string& path, const std::string& key, const std::vector<std::string>& t) {
  long long v = 0;
  if (t.size() != 2 || !files::parse_int(t[1], v) || v < 0) corrupt(path, key + " is not a non-negative integer");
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
// left is refused before decoding starts, with the sizes, rather than by a std::bad_alloc half-way.
void check_fits(const std::string& path, const Header& h) {
  rlimit lim{};
  if (getrlimit(RLIMIT_AS, &lim) != 0 || lim.rlim_cur == RLIM_INFINITY) return;
  // The decoded blob, the XYZRGBA cloud (32 B a point) and an XYZ detour (16 B); a compressed
  // block is read whole and unpacked into a second buffer before it is interleaved.
  std::uint64_t need = h.points * (h.point_bytes() + 48);
  if (h.data == Header::Data::BinaryCompressed) need += h.compressed_bytes + h.raw_bytes();
  const std::uint64_t used = address_space_in_use();
  const std::uint64_t left = lim.rlim_cur > used ? lim.rlim_cur - used : 0;
  if (need > left)
    throw data_error("PCD file " + path + " holds " + std::to_string(h.points) + " points: loading it needs about " +
                     std::to_string(need >> 20) + " MB, more than the " + std::to_string(left >> 20) +
                     " MB left under the memory limit (" + std::to_string(lim.rlim_cur >> 20) + " MB, --max-memory)");
}

// The element sizes PCD defines for each TYPE (PCL's PCLPointField datatypes).
bool valid_element(char type, int size) {
  if (type == 'F') return size == 4 || size == 8;
  return size == 1 || size == 2 || size == 4 || size == 8;
}

}  // namespace

void corrupt(const std::string& path, const std::string& why) {
  throw data_error("corrupt PCD file " + path + ": " + why);
}

std::size_t Header::point_bytes() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < sizes.size(); ++i) n += std::size_t(sizes[i]) * std::size_t(counts[i]);
  return n;
}

int Header::field(const std::string& name) const {
  for (std::size_t i = 0; i < fields.size(); ++i)
    if (fields[i] == name) return int(i);
  return -1;
}

Header read_header(const std::string& path) {
  if (const std::string why = files::not_a_regular_file(path); !why.empty()) {
    if (why == "missing") throw data_error("missing PCD file " + path);
    throw data_error("cannot read PCD file " + path + ": it " + why);
  }
  std::ifstream is(path, std::ios::binary);
  if (!is) throw data_error(files::exists(path) ? "cannot read PCD file " + path : "missing PCD file " + path);
  is.seekg(0, std::ios::end);
  Header h;
  h.file_size = std::uint64_t(is.tellg());
  is.seekg(0);
  if (h.file_size == 0) corrupt(path, "the file is empty");

  bool have_width = false, have_height = false, have_points = false, have_data = false;
  std::string line;
  std::set<std::string> seen;
  while (!have_data) {
    // A last line without its newline is cut off: a truncated header, or no PCD file at all.
    if (!std::getline(is, line) || is.eof())
      corrupt(path, h.header_lines == 0 ? "it does not start with a PCD header (not a PCD file?)"
                                        : "the header ends before its DATA line");
    if (++h.header_lines > 64) corrupt(path, "no DATA line in the first 64 lines (not a PCD file?)");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::vector<std::string> t;
    for (std::string w; ls >> w;) t.push_back(w);
    if (t.empty()) continue;
    const std::string& key = t[0];
    if (!seen.insert(key).second) corrupt(path, "the header has two " + key.substr(0, 40) + " lines");
    if (key == "VERSION" || key == "VIEWPOINT") continue;
    if (key == "FIELDS") {
      h.fields.assign(t.begin() + 1, t.end());
    } else if (key == "SIZE" || key == "COUNT") {
      std::vector<int>& dst = key == "SIZE" ? h.sizes : h.counts;
      for (std::size_t i = 1; i < t.size(); ++i) {
        long long v = 0;
        if (!files::parse_int(t[i], v) || v <= 0 || v > (key == "SIZE" ? 8 : 1 << 16))
          corrupt(path, "bad " + key + " entry '" + t[i].substr(0, 40) + "'");
        dst.push_back(int(v));
      }
    } else if (key == "TYPE") {
      for (std::size_t i = 1; i < t.size(); ++i) {
        if (t[i].size() != 1 || std::string("IUF").find(t[i][0]) == std::string::npos)
          corrupt(path, "bad TYPE entry '" + t[i].substr(0, 40) + "'");
        h.types.push_back(t[i][0]);
      }
    } else if (key == "WIDTH") {
      h.width = header_count(path, key, t), have_width = true;
    } else if (key == "HEIGHT") {
      h.height = header_count(path, key, t), have_height = true;
    } else if (key == "POINTS") {
      h.points = header_count(path, key, t), have_points = true;
    } else if (key == "DATA") {
      if (t.size() != 2) corrupt(path, "DATA must be ascii, binary or binary_compressed");
      if (t[1] == "ascii")
        h.data = Header::Data::Ascii;
      else if (t[1] == "binary")
        h.data = Header::Data::Binary;
      else if (t[1] == "binary_compressed")
        h.data = Header::Data::BinaryCompressed;
      else
        corrupt(path, "DATA must be ascii, binary or binary_compressed");
      have_data = true;
    } else {
      corrupt(path, "unknown header line '" + line.substr(0, 40) + "' (not a PCD file?)");
    }
  }
  h.data_offset = std::uint64_t(is.tellg());
  if (h.fields.empty()) corrupt(path, "no FIELDS line");
  if (h.counts.empty()) h.counts.assign(h.fields.size(), 1);  // COUNT is optional
  if (h.sizes.size() != h.fields.size() || h.types.size() != h.fields.size() || h.counts.size() != h.fields.size())
    corrupt(path, "FIELDS, SIZE, TYPE and COUNT list different numbers of entries");
  for (std::size_t i = 0; i < h.fields.size(); ++i)
    if (!valid_element(h.types[i], h.sizes[i]))
      corrupt(path, "field '" + h.fields[i].substr(0, 40) + "' has TYPE " + h.types[i] + " and SIZE " +
                        std::to_string(h.sizes[i]) + ", which PCD does not define");
  if (!have_width) corrupt(path, "no WIDTH line");
  if (!have_height) h.height = 1;
  if (!have_points) h.points = h.width * h.height;
  if (h.width > kMaxPoints || h.height > kMaxPoints || h.points > kMaxPoints)
    corrupt(path, "WIDTH " + std::to_string(h.width) + ", HEIGHT " + std::to_string(h.height) + ", POINTS " +
                      std::to_string(h.points) + " is implausibly large");
  if (h.width * h.height != h.points)
    corrupt(path, "WIDTH x HEIGHT (" + std::to_string(h.width) + " x " + std::to_string(h.height) +
                      ") does not equal POINTS (" + std::to_string(h.points) + ")");
  if (h.points == 0) corrupt(path, "it holds no points");
  if (h.point_bytes() > kMaxPointBytes)
    corrupt(path, "a point of " + std::to_string(h.point_bytes()) + " bytes is implausibly large");
  for (const char* axis : {"x", "y", "z"}) {
    int i = h.field(axis);
    if (i < 0) corrupt(path, std::string("no '") + axis + "' field");
    if (h.types[i] != 'F' || h.sizes[i] != 4 || h.counts[i] != 1)
      corrupt(path, std::string("field '") + axis + "' is not a 32-bit float");
  }
  for (const char* colour : {"rgb", "rgba"}) {
    int i = h.field(colour);
    if (i >= 0 && (h.sizes[i] != 4 || h.counts[i] != 1 || h.types[i] == 'I'))
      corrupt(path, std::string("field '") + colour + "' is not a 4-byte float or unsigned integer");
  }

  const std::uint64_t body = h.file_size - h.data_offset;
  const std::uint64_t raw = h.raw_bytes();
  if (h.data == Header::Data::Binary) {
    if (body < raw)
      corrupt(path,
              "the file is truncated (" + std::to_string(body) + " data bytes, " + std::to_string(raw) + " expected)");
  } else if (h.data == Header::Data::BinaryCompressed) {
    std::uint32_t sizes[2] = {0, 0};
    if (body < 8 || !is.read(reinterpret_cast<char*>(sizes), 8))
      corrupt(path, "the file is truncated (no compressed block)");
    if (sizes[1] != raw)
      corrupt(path, "the compressed block unpacks to " + std::to_string(sizes[1]) + " bytes but the header needs " +
                        std::to_string(raw));
    // PCL's lzfDecompress reads its first control byte before it looks at the input length.
    if (sizes[0] == 0 && raw > 0)
      corrupt(path, "the compressed block is empty but must unpack to " + std::to_string(raw) + " bytes");
    // The unpacked buffer is allocated before unpacking: refuse a size no LZF block this short can
    // reach (an LZF back-reference of 3 bytes yields at most 264), so a tiny file cannot ask for GBs.
    if (std::uint64_t(sizes[1]) > (std::uint64_t(sizes[0]) / 3 + 1) * 264)
      corrupt(path, "the compressed block of " + std::to_string(sizes[0]) + " bytes cannot unpack to " +
                        std::to_string(sizes[1]) + " bytes");
    if (8 + std::uint64_t(sizes[0]) > body)
      corrupt(path, "the file is truncated (" + std::to_string(body - 8) + " compressed bytes, " +
                        std::to_string(sizes[0]) + " expected)");
    h.compressed_bytes = sizes[0];
  } else {
    // Every value of an ascii point takes at least one character and a separator.
    std::uint64_t values = 0;
    for (int c : h.counts) values += std::uint64_t(c);
    if (body < h.points * values)
      corrupt(path, "the file is truncated (" + std::to_string(body) + " data bytes cannot hold " +
                        std::to_string(h.points) + " points of " + std::to_string(values) + " values)");
  }
  check_fits(path, h);
  return h;
}

}  // namespace homesight::io::pcd
