// Inputs found by fuzz/fuzz_model_store.cpp (scripts/fuzz.sh), minimised: each once crashed,
// hung or exhausted memory in a classifier-file loader and must now be a data Error, cheaply.
#include <sys/resource.h>

#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>

#include "classifier_internals.h"
#include "homesight/error.h"
#include "test_support.h"

using namespace homesight;
using namespace homesight::classifiers;

namespace {

std::string u32(std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); }
std::string u64(std::uint64_t v) { return std::string(reinterpret_cast<const char*>(&v), 8); }
std::string i32(std::int32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); }
const std::string kKnnState("HSKNNST\0", 8), kKnnObject("HSKNNOB\0", 8), kMlp("HSMLP\0\0\0", 8);

long peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024;
}

// The data Error reading `bytes` gives; fails when it gives none or something else.
template <class Read>
std::string data_error_of(const std::string& bytes, Read read) {
  std::istringstream is(bytes);
  try {
    read(is);
  } catch (const Error& e) {
    CHECK(e.category() == ErrorCategory::Data);
    return e.message();
  }
  FAIL("no error");
  return {};
}

const std::string kManifest =
    R"({"format":"homesight-knn-models","version":1,"feature":"f","layout":[2,3],"metric":"squared_chord",)"
    R"("physical_threshold":0.1,"viewing_angles":6,"objects":[{"label":"mug","examples":1,"models":[)"
    R"({"sample":"s","threshold":0.5,"angle":0,"distance":1.0,"covered":0}]}]})";

}  // namespace

TEST_CASE("fuzz: a knn state whose manifest length says 1 GB is refused without allocating it") {
  // timeout-ea3ad8ba: read_string allocated (and zeroed) the claimed length before reading.
  const long before = peak_rss_mb();
  for (std::uint64_t n : {std::uint64_t(0x4100029b), (std::uint64_t(1) << 31) - 1}) {
    const auto msg = data_error_of(kKnnState + u32(1) + u64(n) + R"({"format": "homesight-knn-m)",
                                   [](std::istream& is) { ModelStore::read_state(is, "knn state"); });
    CHECK(msg.find("truncated") != std::string::npos);
  }
  CHECK(peak_rss_mb() - before < 256);
}

TEST_CASE("fuzz: an mlp state whose vectors claim 2^31 floats is refused without allocating them") {
  const long before = peak_rss_mb();
  const std::string head = kMlp + u32(1) + u64(1) + u64(1) + "a" + u64(1) + u64(1) + "f" + i32(4);
  const auto msg = data_error_of(head + u64((std::uint64_t(1) << 31) - 1) + std::string(64, '\0'),
                                 [](std::istream& is) { MlpModel::read(is, 0, "mlp state"); });
  CHECK(msg.find("truncated") != std::string::npos);
  CHECK(peak_rss_mb() - before < 256);
}

TEST_CASE("fuzz: an mlp input layout whose block sizes overflow an int is refused") {
  const std::string two_blocks =
      kMlp + u32(1) + u64(0) + u64(2) + u64(1) + "a" + i32(0x7fffffff) + u64(1) + "b" + i32(0x7fffffff);
  const auto msg = data_error_of(two_blocks, [](std::istream& is) { MlpModel::read(is, 0, "mlp state"); });
  CHECK(msg.find("corrupt input layout") != std::string::npos);
}

TEST_CASE("fuzz: a model store layout whose bins overflow an int is refused") {
  std::string manifest = kManifest;
  manifest.replace(manifest.find("[2,3]"), 5, "[65536,65536,65536]");
  const auto msg = data_error_of(kKnnState + u32(1) + u64(manifest.size()) + manifest,
                                 [](std::istream& is) { ModelStore::read_state(is, "knn state"); });
  CHECK(msg.find("bins in all") != std::string::npos);
}

TEST_CASE("fuzz: a knn state whose histograms are cut short is refused") {
  const long before = peak_rss_mb();
  std::string manifest = kManifest;
  manifest.replace(manifest.find("[2,3]"), 5, "[4096,4096]");  // 16 M bins: 64 MB per model
  const auto msg = data_error_of(kKnnState + u32(1) + u64(manifest.size()) + manifest + u64(1) + u64(4096 * 4096),
                                 [](std::istream& is) { ModelStore::read_state(is, "knn state"); });
  CHECK(msg.find("truncated") != std::string::npos);
  CHECK(peak_rss_mb() - before < 48);
}

TEST_CASE("fuzz: a model store manifest with a number too big for a double is a data error naming the file") {
  // CI's fuzz_model_store (crash-9a6c36fe, foreign exception): nlohmann throws out_of_range 406,
  // not parse_error, for '222...e222222222222', and only parse_error was caught.
  test::TempDir tmp;
  test::write_file(tmp / "store/manifest.json", "2222222222222222222222222e222222222222\n");
  try {
    ModelStore::read_directory(tmp / "store");
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.category() == ErrorCategory::Data);
    CHECK(e.message().find("manifest.json: bad JSON") != std::string::npos);
  }
  const auto msg = data_error_of(kKnnState + u32(1) + u64(9) + "1e9999999",
                                 [](std::istream& is) { ModelStore::read_state(is, "knn state"); });
  CHECK(msg.find("corrupt manifest") != std::string::npos);
}
