// The PCD reader (plugins/io/src/algorithms/formats/pcd.cpp): any bytes → an XYZRGBA cloud with as many
// points as its header says, or a data Error naming the file. A cloud that loads is written
// back (binary) and must load again with the same size.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "algorithms/formats/pcd.h"
#include "fuzz_util.h"
#include "homesight/error.h"

using namespace homesight;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::write_scratch("in.pcd", reinterpret_cast<const char*>(data), size);
  Frame::Cloud::Ptr cloud;
  try {
    cloud = io::pcd::load(path);
  } catch (const Error& e) {
    if (e.category() != ErrorCategory::Data) fuzz::fail("not a data error: " + e.describe());
    if (e.message().find(path) == std::string::npos) fuzz::fail("the error does not name the file: " + e.message());
    return 0;
  } catch (const std::exception& e) {
    fuzz::fail(std::string("foreign exception: ") + e.what());
  }
  if (!cloud || cloud->empty()) fuzz::fail("loaded an empty cloud");
  if (std::size_t(cloud->width) * cloud->height != cloud->size()) fuzz::fail("width x height != points");
  const std::string out = (fuzz::scratch() / "out.pcd").string();
  io::pcd::save(out, *cloud, io::pcd::Format::Binary);
  const auto again = io::pcd::load(out);
  if (again->size() != cloud->size() || again->width != cloud->width)
    fuzz::fail("binary round trip changed the cloud's size");
  return 0;
}
