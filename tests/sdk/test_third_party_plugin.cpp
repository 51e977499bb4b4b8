// Installs the SDK into a temp prefix, builds examples/third_party_plugin out of tree against
// it, runs the example's own test, and loads the example with --plugin-path; then the same for
// examples/authoring (docs/plugin-authoring.md).
#include <sys/wait.h>

#include <cstdlib>

#include "test_support.h"

using namespace homesight;

static int sh(const std::string& cmd) {
  int rc = std::system((cmd + " >/dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST_CASE("an out-of-tree plugin builds against the installed SDK and loads with --plugin-path") {
  test::TempDir tmp("homesight-sdk");
  const std::string prefix = tmp / "prefix", build = tmp / "example-build";
  REQUIRE(sh("cmake --install '" + test::binary_dir() + "' --prefix '" + prefix + "'") == 0);
  // The SDK headers expose neither Boost.DLL nor yaml-cpp.
  CHECK(sh("grep -rqE '#include *.(boost/dll|yaml-cpp)' '" + prefix + "/include/homesight'") != 0);
  REQUIRE(sh("cmake -S '" + test::source_dir() + "/examples/third_party_plugin' -B '" + build +
             "' -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH='" + prefix + "' -DCMAKE_CXX_COMPILER='" +
             HOMESIGHT_NESTED_CXX_COMPILER + "' -DCMAKE_CXX_FLAGS='" + HOMESIGHT_NESTED_CXX_FLAGS + "'") == 0);
  REQUIRE(sh("ninja -C '" + build + "'") == 0);
  CHECK(sh("ctest --test-dir '" + build + "'") == 0);

  auto r = test::run_cli({"--plugin-path", build + "/plugins", "inspect", "example.power_normalize", "--json"});
  REQUIRE(r.exit_code == 0);
  Json j = Json::parse(r.out);
  REQUIRE(j.size() == 1);
  CHECK(j[0]["plugin"] == "example");
  CHECK(j[0]["params"][0]["name"] == "alpha");
  // The installed homesight finds it too.
  int rc = sh("'" + prefix + "/bin/homesight' --plugin-path '" + build + "/plugins' inspect example.power_normalize");
  CHECK(rc == 0);
}

TEST_CASE("the plugin-authoring ladder builds against the installed SDK too") {
  test::TempDir tmp("homesight-sdk");
  const std::string prefix = tmp / "prefix", build = tmp / "ladder-build";
  REQUIRE(sh("cmake --install '" + test::binary_dir() + "' --prefix '" + prefix + "'") == 0);
  // The in-tree build of examples/authoring is not part of the SDK.
  CHECK(sh("test -e '" + prefix + "/lib/homesight/plugins/libhomesight_ladder.so'") != 0);
  REQUIRE(sh("cmake -S '" + test::source_dir() + "/examples/authoring' -B '" + build +
             "' -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH='" + prefix + "' -DCMAKE_CXX_COMPILER='" +
             HOMESIGHT_NESTED_CXX_COMPILER + "' -DCMAKE_CXX_FLAGS='" + HOMESIGHT_NESTED_CXX_FLAGS + "'") == 0);
  REQUIRE(sh("ninja -C '" + build + "'") == 0);
  auto nodes = test::run_cli({"--plugin-path", build + "/plugins", "inspect", "ladder.nearest_centroid", "--json"});
  REQUIRE(nodes.exit_code == 0);
  Json j = Json::parse(nodes.out);
  REQUIRE(j.size() == 1);
  CHECK(j[0]["plugin"] == "ladder");
  CHECK(j[0]["trainable"] == true);
}
