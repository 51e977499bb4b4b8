// A NaN or infinite histogram bin poisons every distance it enters: a model store refuses one
// when it is read and when it is written (a store that grows), naming the file and object.
#include <cmath>
#include <cstring>
#include <functional>
#include <fstream>
#include <limits>

#include "classifier_internals.h"
#include "homesight/error.h"
#include "test_support.h"

using namespace homesight;
using namespace homesight::classifiers;

namespace {

ModelStore two_objects() {
  ModelStore s;
  s.feature = "f";
  s.layout = {2, 3};
  s.metric = "squared_chord";
  for (const char* label : {"mug", "chair"}) {
    StoredObject o;
    o.label = label;
    o.examples = 1;
    o.models.push_back(StoredModel{std::string(label) + "_view", 0.5f, 0, 1.0, 0});
    o.histograms = RowMatrix::Constant(1, 6, 1.0f / 6);
    s.objects.push_back(std::move(o));
  }
  return s;
}

std::string data_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    CHECK(e.category() == ErrorCategory::Data);
    return e.message();
  }
  FAIL("no error");
  return {};
}

}  // namespace

TEST_CASE("a model store with a NaN or infinite bin is refused when read, naming file, histogram and bin") {
  for (const float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    test::TempDir tmp;
    const std::string dir = tmp / "store";
    two_objects().write_directory(dir);
    REQUIRE_NOTHROW(ModelStore::read_directory(dir));
    // The object file ends with the histogram matrix: its last 4 bytes are the last bin.
    const std::string file = dir + "/" + ModelStore::object_file(1);
    std::string bytes = test::read_file(file);
    REQUIRE(bytes.size() > 4);
    std::memcpy(&bytes[bytes.size() - 4], &bad, 4);
    test::write_file(file, bytes);
    const std::string msg = data_error_of([&] { ModelStore::read_directory(dir); });
    CHECK_MESSAGE(msg.find(file) != std::string::npos, msg);
    CHECK_MESSAGE(msg.find("histogram 0 has a non-finite value (" + std::string(std::isnan(bad) ? "nan" : "inf") +
                           ") in bin 5") != std::string::npos,
                  msg);
  }
}

TEST_CASE("a model store that would hold a NaN bin is not written, and what the directory held stays") {
  test::TempDir tmp;
  const std::string dir = tmp / "store";
  ModelStore s = two_objects();
  s.write_directory(dir);
  const std::string manifest = test::read_file(dir + "/manifest.json");
  // It grows by an object with a NaN bin (a feature node that let one through).
  StoredObject o;
  o.label = "lamp";
  o.examples = 1;
  o.models.push_back(StoredModel{"lamp_view", 0.5f, 0, 1.0, 0});
  o.histograms = RowMatrix::Constant(1, 6, 0.1f);
  o.histograms(0, 2) = std::numeric_limits<float>::quiet_NaN();
  s.objects.push_back(std::move(o));
  const std::string msg = data_error_of([&] { s.write_directory(dir); });
  CHECK(msg.find("object 'lamp'") != std::string::npos);
  CHECK(msg.find(ModelStore::object_file(2)) != std::string::npos);
  CHECK(test::read_file(dir + "/manifest.json") == manifest);
  CHECK(ModelStore::read_directory(dir).objects.size() == 2);
}
