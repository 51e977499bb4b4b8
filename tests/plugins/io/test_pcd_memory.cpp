// Resource bounds for point clouds (docs/reliability.md): under an address-space limit (`homesight run
// --max-memory`) a PCD file that cannot fit is refused up front with the sizes, naming the file,
// and costs its sample only; clouds that fit load as usual. The 100 M-point file is sparse, so
// it takes no disk. Sanitizer builds cannot limit their address space (the shadow is in it).
#include <sys/resource.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "algorithms/formats/pcd.h"
#include "homesight/error.h"
#include "homesight/json.h"
#include "test_support.h"

using namespace homesight;
namespace fs = std::filesystem;

#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)

namespace {

// A binary x y z PCD of `points` points, all zero; sparse beyond its header.
void write_sparse_pcd(const std::string& path, std::uint64_t points) {
  {
    std::ofstream f(path, std::ios::binary);
    f << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " << points << "\nHEIGHT 1\nPOINTS "
      << points << "\nDATA binary\n";
  }
  fs::resize_file(path, fs::file_size(path) + points * 12);
}

std::uint64_t address_space_in_use() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t pages = 0;
  statm >> pages;
  return pages * std::uint64_t(sysconf(_SC_PAGESIZE));
}

// Lowers the soft address-space limit for the scope (the hard limit stays, so it can be undone).
class SoftAddressLimit {
 public:
  explicit SoftAddressLimit(std::uint64_t bytes) {
    getrlimit(RLIMIT_AS, &saved_);
    rlimit lim = saved_;
    lim.rlim_cur = bytes;
    REQUIRE(setrlimit(RLIMIT_AS, &lim) == 0);
  }
  ~SoftAddressLimit() { setrlimit(RLIMIT_AS, &saved_); }

 private:
  rlimit saved_{};
};

}  // namespace

TEST_CASE("under a memory limit a 100 M-point PCD is refused with its sizes; a small one still loads") {
  test::TempDir tmp;
  const std::string big = tmp / "big.pcd", small = tmp / "small.pcd";
  write_sparse_pcd(big, 100'000'000);
  write_sparse_pcd(small, 1'000);
  SoftAddressLimit limit(address_space_in_use() + (std::uint64_t(512) << 20));
  try {
    io::pcd::load(big);
    FAIL("the 100 M-point file loaded under a 512 MB margin");
  } catch (const Error& e) {
    CHECK(e.category() == ErrorCategory::Data);
    CHECK(e.message().find(big + " holds 100000000 points: loading it needs about") != std::string::npos);
    CHECK(e.message().find("--max-memory") != std::string::npos);
  }
  CHECK(io::pcd::load(small)->size() == 1'000);
}

TEST_CASE("homesight run --max-memory: the 100 M-point PCD costs its sample; the run finishes") {
  test::TempDir tmp;
  fs::create_directories(tmp / "scans");
  write_sparse_pcd(tmp / "scans/big.pcd", 100'000'000);
  write_sparse_pcd(tmp / "scans/small.pcd", 1'000);
  test::write_file(tmp / "p.yaml",
                   "pipeline: huge\nsources:\n  test: {type: io.pcd, params: {path: '" + tmp / "scans" +
                       "'}}\nnodes:\n  range: {type: segmentation.distance_filter, inputs: {frame: source.frame}}\n");
  const auto r = test::run_cli({"run", tmp / "p.yaml", "--out", tmp / "run", "--no-cache", "--max-memory", "1G"});
  CHECK_MESSAGE(r.exit_code == 3, r.err);
  const Json errors = Json::parse(test::read_file(tmp / "run/errors.json"));
  REQUIRE(errors.size() == 1);
  CHECK(errors[0]["sample"] == "big");
  CHECK(errors[0]["message"].get<std::string>().find("holds 100000000 points") != std::string::npos);
  CHECK(Json::parse(test::read_file(tmp / "run/results.json"))["samples"] == 2);
}

#else
TEST_CASE("memory limits are not testable in a sanitizer build") { MESSAGE("skipped: sanitizer build"); }
#endif
