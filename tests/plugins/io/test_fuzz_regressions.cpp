// Inputs found fuzzing the io readers (fuzz/fuzz_pcd_reader.cpp, fuzz/fuzz_rgbd_readers.cpp),
// minimised: each once crashed, hung or exhausted memory and must now be a data Error naming the
// file, cheaply. They call the readers of homesight_io_internals directly.
#include <sys/resource.h>

#include <cstdint>
#include <cstring>
#include <string>

#include "algorithms/formats/pcd.h"
#include "homesight/error.h"
#include "test_support.h"

using namespace homesight;

namespace {

long peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024;
}

std::string u32(std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); }

// The data Error loading `bytes` as a PCD file gives (it must name the file).
std::string pcd_error(const std::string& bytes) {
  test::TempDir tmp;
  const std::string file = tmp / "fuzz.pcd";
  test::write_file(file, bytes);
  try {
    io::pcd::load(file);
  } catch (const Error& e) {
    CHECK(e.category() == ErrorCategory::Data);
    CHECK(e.message().find(file) != std::string::npos);
    return e.message();
  }
  FAIL("no error");
  return {};
}

std::string header(std::uint64_t points, const std::string& data) {
  return "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " + std::to_string(points) +
         "\nHEIGHT 1\nPOINTS " + std::to_string(points) + "\nDATA " + data + "\n";
}

}  // namespace

TEST_CASE("fuzz: a 130-byte binary_compressed PCD claiming 2^28 points is refused without allocating 3 GB") {
  // PCL allocated the unpacked size (3,221,225,472 bytes) from the block header before unpacking.
  const long before = peak_rss_mb();
  const std::uint32_t raw = (1u << 28) * 12u;
  const auto msg = pcd_error(header(1u << 28, "binary_compressed") + u32(4) + u32(raw) + std::string(4, '\0'));
  CHECK(msg.find("cannot unpack to 3221225472 bytes") != std::string::npos);
  CHECK(peak_rss_mb() - before < 256);
}

TEST_CASE("fuzz: a PCD point of more than 64 KiB is refused") {
  std::string h =
      "VERSION 0.7\nFIELDS x y z big\nSIZE 4 4 4 8\nTYPE F F F F\nCOUNT 1 1 1 65536\nWIDTH 1\nPOINTS 1\nDATA binary\n";
  CHECK(pcd_error(h + std::string(16, '\0')).find("implausibly large") != std::string::npos);
}

TEST_CASE("fuzz: a PCD header with a second POINTS line is refused before PCL sizes its buffer by the first") {
  // CI's fuzz_pcd_reader (crash-846bd615, allocation-size-too-big): PCL resizes its data buffer on
  // every POINTS line as it reads it, and only the last one was checked here. Every key may now
  // appear once.
  const long before = peak_rss_mb();
  const std::string h =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\n"
      "POINTS 8000000000000\nPOINTS 1\nDATA ascii\n1 2 3\n";
  CHECK(pcd_error(h).find("two POINTS lines") != std::string::npos);
  CHECK(peak_rss_mb() - before < 256);
  for (const std::string key : {"FIELDS x y z", "SIZE 4 4 4", "WIDTH 1", "VERSION 0.7"}) {
    CAPTURE(key);
    const std::string twice =
        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\n" + key +
        "\nDATA ascii\n1 2 3\n";
    CHECK(pcd_error(twice).find("two " + key.substr(0, key.find(' ')) + " lines") != std::string::npos);
  }
}

TEST_CASE("fuzz: a binary PCD whose body starts with a header keyword decodes from just after its DATA line") {
  // CI's fuzz_pcd_reader (crash-0c274527, allocation-size-too-big inside pcl::PCDReader::read, and
  // a SEGV there the run after): a header ours accepted, a body starting with "COLUMNS" (PCL's old
  // name for FIELDS). The body is decoded by our own header now, so PCL's parser never sees it.
  const std::string h =
      "# .PC@ v5.77\nFIELDS x y z rgb[\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\nWIDTH 6\nHEIGHT 1\n"
      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 6\nDATA binary\n";
  const std::string body(
      "\x43\x4f\x4c\x55\x4d\x4e\x53\x00\x00\x00\x00\x00\x00\x00\x80\x00\x00\x80\x3f\x40\x80\xff\x00\xcd\xcc\xcc\x3d\xcd"
      "\xcc\x4c\xbe\x80\x81\x47\xae\x41\x3f\xff\x00\xcd\xcc\x4c\x3e\xcd\xcc\xcc\xbe\x5c\x8f\x82\x3f\x00\x42\x80\xff\x9a"
      "\x99\x99\x3e\x9a\x99\x19\xbf\x0a\xd7\x83\x3f\x43\x80\xff\x00\xcd\xcc\xcc\x3e\xcd\xcc\x4c\xbf\xb8\x1e\x85\x3f\x44"
      "\x80\xff\x00\x00\x00\x00\x3f\x00\x00\x80\xbf\x66\x66\x86\x3f\x45\x80\xff\x00",
      103);
  test::TempDir tmp;
  const std::string file = tmp / "crash-0c274527.pcd";
  test::write_file(file, h + body);
  const auto cloud = io::pcd::load(file);
  REQUIRE(cloud->size() == 6);
  for (std::size_t i = 0; i < 6; ++i) {
    float xyz[3];
    std::memcpy(xyz, body.data() + 16 * i, sizeof xyz);
    CHECK(std::memcmp(&(*cloud)[i].x, &xyz[0], 4) == 0);
    CHECK(std::memcmp(&(*cloud)[i].z, &xyz[2], 4) == 0);
    CHECK((*cloud)[i].r == 0);  // "rgb[" is not a colour field
  }
}

TEST_CASE("fuzz: an empty binary_compressed block is refused") {
  // CI's fuzz_pcd_reader (crash-aa5cfb37, SEGV in pcl::lzfDecompress): PCL's unpacker reads a
  // control byte before it checks the input length, so an empty block dereferenced a null buffer.
  CHECK(pcd_error(header(1, "binary_compressed") + u32(0) + u32(12)).find("compressed block is empty") !=
        std::string::npos);
  CHECK(pcd_error(header(0, "binary_compressed") + u32(0) + u32(0)).find("holds no points") != std::string::npos);
}
