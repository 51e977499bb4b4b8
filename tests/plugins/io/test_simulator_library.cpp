// The object library: 52 named objects with stable ids, the thesis' mix of shapes and colours,
// sizes in 0.2-1.8 m, and docs/object-library.md in sync with it (through io.object_library, the
// registered way to enumerate the library).
#include <cstdio>
#include <set>
#include <sstream>

#include "test_dataset_support.h"
#include "algorithms/simulator/bvh.h"
#include "algorithms/simulator/geometry.h"
#include "algorithms/simulator/kinect.h"
#include "algorithms/simulator/object_library.h"
#include "algorithms/simulator/presets.h"
#include "algorithms/simulator/room.h"
#include "algorithms/simulator/scene.h"

using namespace homesight;
using namespace homesight::io::sim;

namespace {

std::string fixed2(double v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::stringstream ss(row);
  std::string cell;
  std::getline(ss, cell, '|');  // before the first bar
  while (std::getline(ss, cell, '|')) {
    const auto a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
    out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  if (!out.empty() && out.back().empty()) out.pop_back();
  return out;
}

}  // namespace

TEST_CASE("52 objects with stable ids, unique names and sizes of 0.2-1.8 m") {
  const auto& lib = object_library();
  REQUIRE(lib.size() == 52);
  std::set<std::string> names;
  for (std::size_t i = 0; i < lib.size(); ++i) {
    const ObjectModel& o = lib[i];
    INFO(o.name);
    CHECK(o.id == static_cast<int>(i));
    CHECK(names.insert(o.name).second);
    CHECK(!o.parts.empty());
    const float largest = o.extent.maxCoeff();
    CHECK(largest >= 0.2f);
    CHECK(largest <= 1.85f);
    CHECK(o.centre[2] - 0.5f * o.extent[2] == doctest::Approx(0.0).epsilon(1e-3));  // stands on the floor
    CHECK(find_object(o.name) == o.id);
  }
  // Stable ids of a few (datasets and configs refer to them).
  CHECK(library_object(0).name == "red sofa");
  CHECK(library_object(3).name == "red office chair");
  CHECK(library_object(30).name == "shopping caddie");
  CHECK(library_object(51).name == "yellow toy box");
  // The thesis' mix: same shape in different colours (three sofas, three office chairs).
  for (const char* family : {"sofa", "office chair"}) {
    int n = 0;
    for (const auto& o : lib) n += o.category == family;
    CHECK(n == 3);
  }
  // Presets take diverse subsets from a fixed order.
  const auto small = select_objects(12), room = select_objects(23);
  CHECK(std::set<int>(small.begin(), small.end()).size() == 12);
  CHECK(std::equal(small.begin(), small.end(), room.begin()));
  CHECK(select_objects(52).size() == 52);
}

TEST_CASE("io.object_library enumerates the library, and docs/object-library.md lists it") {
  auto library = test::make_source("io.object_library", Json::object());
  REQUIRE(library.samples.size() == object_library().size());
  const std::string doc = test::read_file(test::source_dir() + "/docs/object-library.md");
  // Table rows keyed by id: | id | name | category | size | colours | texture |
  std::map<int, std::vector<std::string>> rows;
  std::stringstream ss(doc);
  std::string line;
  while (std::getline(ss, line)) {
    const auto c = cells(line);
    if (c.size() == 6 && !c[0].empty() && std::isdigit(static_cast<unsigned char>(c[0][0]))) rows[std::stoi(c[0])] = c;
  }
  CHECK(rows.size() == library.samples.size());
  for (const SampleInfo& s : library.samples) {
    const Json& m = s.meta;
    const int id = m["id"];
    INFO("object " << id << " (" << m["name"].get<std::string>()
                   << "): regenerate the table with "
                      "`homesight simulate --list-objects`");
    REQUIRE(rows.count(id));
    const auto& r = rows[id];
    CHECK(r[1] == m["name"].get<std::string>());
    CHECK(r[2] == m["category"].get<std::string>());
    CHECK(r[3] == fixed2(m["size"][0]) + " × " + fixed2(m["size"][1]) + " × " + fixed2(m["size"][2]));
    CHECK(r[4] == m["colours"].get<std::string>());
    CHECK(r[5] == m["texture"].get<std::string>());
  }
}

TEST_CASE("io.object_library snapshots show their object") {
  auto library = test::make_source("io.object_library", {{"count", 3}});
  REQUIRE(library.samples.size() == 3);
  for (const auto& s : library.samples) {
    const Frame f = library.frame(s);
    const int id = s.meta["id"];
    CHECK(f.object_id == id);
    const auto pixels = std::count(f.instance_labels.begin(), f.instance_labels.end(), id + 1);
    CHECK(pixels > 10000);  // framed to fill a good part of the image
  }
}
