// io::pcd::load decodes PCD bodies itself (formats/pcd.cpp); on every well-formed file it must give
// exactly the points pcl::PCDReader gives: each encoding, point types with padding, extra fields
// of every element type and count, organized clouds with NaN, and the real scans.
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>

#include "algorithms/formats/pcd.h"
#include "homesight/types/frame.h"
#include "test_support.h"

using namespace homesight;
namespace fs = std::filesystem;

namespace {

bool same_float(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Our cloud against PCL's reading of the same file into XYZRGBA. Colour is compared when the file
// has it; alpha only when it stores rgba (rgb is opaque in ours).
void check_same(const std::string& file) {
  CAPTURE(file);
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);  // "no match for field 'rgba'" on x y z files
  const auto ours = io::pcd::load(file);
  pcl::PCLPointCloud2 header;
  pcl::PCDReader reader;
  REQUIRE(reader.readHeader(file, header) == 0);
  bool rgb = false, rgba = false;
  for (const auto& f : header.fields) rgb |= f.name == "rgb", rgba |= f.name == "rgba";
  pcl::PointCloud<pcl::PointXYZRGBA> pcl_cloud;
  REQUIRE(pcl::io::loadPCDFile(file, pcl_cloud) == 0);

  REQUIRE(ours->size() == pcl_cloud.size());
  CHECK(ours->width == pcl_cloud.width);
  CHECK(ours->height == pcl_cloud.height);
  CHECK(ours->is_dense == pcl_cloud.is_dense);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < ours->size(); ++i) {
    const auto &a = (*ours)[i], &b = pcl_cloud[i];
    bool same = same_float(a.x, b.x) && same_float(a.y, b.y) && same_float(a.z, b.z);
    if (rgb || rgba) same = same && a.r == b.r && a.g == b.g && a.b == b.b;
    if (rgba) same = same && a.a == b.a;
    if (!rgb && !rgba) same = same && a.r == 0 && a.g == 0 && a.b == 0;
    if (!rgba) same = same && a.a == 255;
    differ += !same;
  }
  CHECK(differ == 0);
}

template <typename Cloud>
void write_every_encoding(const fs::path& dir, const std::string& name, const Cloud& cloud) {
  pcl::PCDWriter w;
  REQUIRE(w.writeASCII((dir / (name + "_ascii.pcd")).string(), cloud, 9) == 0);
  REQUIRE(w.writeBinary((dir / (name + "_binary.pcd")).string(), cloud) == 0);
  REQUIRE(w.writeBinaryCompressed((dir / (name + "_compressed.pcd")).string(), cloud) == 0);
}

}  // namespace

TEST_CASE("io::pcd::load agrees with pcl::PCDReader on PCL's point types in every encoding") {
  test::TempDir tmp;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-3, 3);
  std::uniform_int_distribution<int> byte(0, 255);

  pcl::PointCloud<pcl::PointXYZRGBA> organized(8, 6);  // with NaN pixels: not dense
  for (std::size_t i = 0; i < organized.size(); ++i) {
    auto& p = organized[i];
    p.x = u(rng), p.y = u(rng), p.z = u(rng);
    if (i % 7 == 3) p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
    p.r = std::uint8_t(byte(rng)), p.g = std::uint8_t(byte(rng)), p.b = std::uint8_t(byte(rng)),
    p.a = std::uint8_t(byte(rng));
  }
  organized.is_dense = false;
  pcl::PointCloud<pcl::PointXYZRGB> rgb;
  pcl::PointCloud<pcl::PointXYZRGBNormal> normals;  // padding between fields in memory
  pcl::PointCloud<pcl::PointXYZ> xyz;
  for (int i = 0; i < 50; ++i) {
    pcl::PointXYZRGB p;
    p.x = u(rng), p.y = u(rng), p.z = u(rng);
    p.r = std::uint8_t(byte(rng)), p.g = std::uint8_t(byte(rng)), p.b = std::uint8_t(byte(rng));
    rgb.push_back(p);
    pcl::PointXYZRGBNormal n;
    n.x = p.x, n.y = p.y, n.z = p.z, n.rgba = p.rgba, n.normal_x = u(rng), n.normal_y = u(rng), n.normal_z = u(rng);
    n.curvature = u(rng);
    normals.push_back(n);
    xyz.push_back(pcl::PointXYZ(p.x, p.y, p.z));
  }
  write_every_encoding(tmp.path(), "organized", organized);
  write_every_encoding(tmp.path(), "rgb", rgb);
  write_every_encoding(tmp.path(), "normals", normals);
  write_every_encoding(tmp.path(), "xyz", xyz);
  int files = 0;
  for (const auto& e : fs::directory_iterator(tmp.path())) check_same(e.path().string()), ++files;
  CHECK(files == 12);
}

TEST_CASE("io::pcd::load agrees with pcl::PCDReader on fields of every element type and count around x y z") {
  // Fields before, between and after x y z shift their offsets; every TYPE/SIZE PCD defines.
  test::TempDir tmp;
  const std::string fields = "a x b c y d e z rgb f";
  const std::string types = "I F U I F F U F U F";
  const std::string sizes = "1 4 2 8 4 8 8 4 4 4";
  const std::string counts = "3 1 1 2 1 1 1 1 1 2";
  std::mt19937 rng(11);
  std::string ascii;
  for (int i = 0; i < 20; ++i) {
    std::uniform_int_distribution<int> small(-128, 127);
    std::uniform_int_distribution<std::uint32_t> colour(0, 0xffffffffu);
    std::uniform_real_distribution<double> real(-10, 10);
    ascii += std::to_string(small(rng)) + " " + std::to_string(small(rng)) + " " + std::to_string(small(rng)) + " ";
    ascii += std::to_string(float(real(rng))) + " " + std::to_string(i * 1000) + " ";
    ascii += std::to_string(-(1LL << 40) - i) + " " + std::to_string((1LL << 50) + i) + " ";
    ascii += (i == 4 ? std::string("nan") : std::to_string(float(real(rng)))) + " " + std::to_string(real(rng)) + " ";
    ascii += std::to_string(18446744073709551615ULL - unsigned(i)) + " " + std::to_string(float(real(rng))) + " ";
    ascii += std::to_string(colour(rng)) + " 1e-3 -2.5e7\n";
  }
  const std::string file = tmp / "fields.pcd";
  test::write_file(file, "# .PCD v0.7\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + sizes + "\nTYPE " + types +
                             "\nCOUNT " + counts +
                             "\nWIDTH 20\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 20\nDATA ascii\n" + ascii);
  check_same(file);

  // The same cloud written back by PCL as binary and binary_compressed, fields and all.
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0;
  pcl::PCDReader reader;
  REQUIRE(reader.read(file, blob, origin, orientation, version) == 0);
  pcl::PCDWriter w;
  REQUIRE(w.writeBinary((tmp / "fields_binary.pcd"), blob, origin, orientation) == 0);
  REQUIRE(w.writeBinaryCompressed((tmp / "fields_compressed.pcd"), blob, origin, orientation) == 0);
  check_same(tmp / "fields_binary.pcd");
  check_same(tmp / "fields_compressed.pcd");
  CHECK_FALSE(io::pcd::load(file)->is_dense);  // point 4's y is nan
}

TEST_CASE("io::pcd::load agrees with pcl::PCDReader on the real scans in ../shared/data/real/pcl") {
  const std::string real = test::real_data_dir();
  if (real.empty()) {
    MESSAGE("skipped: ../shared/data/real is not on this machine");
    return;
  }
  int files = 0;
  for (const auto& e : fs::directory_iterator(real + "/pcl"))
    if (e.path().extension() == ".pcd") check_same(e.path().string()), ++files;
  CHECK(files == 5);
}
