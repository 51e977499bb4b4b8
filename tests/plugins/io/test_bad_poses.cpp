// A camera pose that is not a rigid transform in metres (1e30 m away, NaN, a zero quaternion,
// all zeros) is a data error of its sample, whichever reader made it: the executor checks every
// frame a node outputs (framework/src/executor/evaluator.cpp), and the pose readers refuse what
// they can name by line.
#include <pcl/io/pcd_io.h>

#include "algorithms/formats/poses.h"
#include "homesight/runtime/executor.h"
#include "homesight/runtime/graph.h"
#include "io_test_util.h"

using namespace homesight;
using namespace iotest;

namespace {

Frame::Cloud small_cloud() {
  Frame::Cloud c(4, 3);
  for (std::size_t i = 0; i < c.size(); ++i) {
    auto& p = c[i];
    p.x = float(i) * 0.1f, p.y = -float(i) * 0.05f, p.z = 1.0f + float(i) / 10;
    p.r = p.g = p.b = 100, p.a = 255;
  }
  return c;
}

}  // namespace

TEST_CASE("a camera pose that is not a rigid transform fails its sample only, naming why") {
  test::TempDir tmp;
  for (const char* n : {"a", "far", "nan", "zero", "z"})
    REQUIRE(pcl::io::savePCDFileBinary(tmp / (std::string(n) + ".pcd"), small_cloud()) == 0);
  const std::string poses = tmp / "poses.txt";
  test::write_file(poses,
                   "a 1 2 3 0 0 0 1\n"
                   "far 1e30 0 0 0 0 0 1\n"
                   "nan nan 0 0 0 0 0 1\n"
                   "zero 0 0 0 0 0 0 0\n"
                   "z 0 0 1 0 0 0.7071068 0.7071068\n");
  const std::string yaml = "pipeline: poses\nsources:\n  src: {type: io.pcd, params: {path: " + q(tmp / "*.pcd") +
                           ", pose_file: " + q(poses) +
                           "}}\nnodes:\n  normals: {type: segmentation.normals, inputs: {frame: source.frame}}\n";
  const Graph g = load_graph_text(yaml, tmp / "p.yaml", registry());
  RunOptions o;
  o.out_dir = tmp / "run";
  o.use_cache = false;
  o.progress = false;
  o.timing_table = false;
  const RunSummary s = run(g, registry(), o);
  CHECK(s.samples == 5);
  CHECK(s.failed == 3);
  const Json errors = Json::parse(test::read_file(tmp / "run/errors.json"));
  std::map<std::string, std::string> why;
  for (const auto& e : errors)
    why[e["sample"].get<std::string>()] = e["message"].get<std::string>() + " @" + e["node"].get<std::string>();
  REQUIRE(why.size() == 3);
  CHECK_MESSAGE(contains(why["far"], "camera pose is more than 1e6 m from the origin"), why["far"]);
  CHECK_MESSAGE(contains(why["far"], "@src"), why["far"]);  // the reader's sample, not a later node's
  CHECK_MESSAGE(contains(why["nan"], poses + ":3"), why["nan"]);
  CHECK_MESSAGE(contains(why["zero"], "the quaternion is zero"), why["zero"]);
}

TEST_CASE("a 4x4 pose file holding a reflection or all zeros is refused, not turned into some rotation") {
  test::TempDir tmp;
  const std::string good = tmp / "good.txt", mirror = tmp / "mirror.txt", zeros = tmp / "zeros.txt";
  test::write_file(good, "1 0 0 1\n0 1 0 2\n0 0 1 3\n0 0 0 1\n");
  test::write_file(mirror, "1 0 0 1\n0 1 0 2\n0 0 -1 3\n0 0 0 1\n");  // orthonormal, determinant -1
  test::write_file(zeros, "0 0 0 0\n0 0 0 0\n0 0 0 0\n0 0 0 1\n");
  CHECK(io::poses::from_matrix_file(good).ok());
  for (const std::string& f : {mirror, zeros}) {
    const auto p = io::poses::from_matrix_file(f);
    CHECK_FALSE(p.ok());
    CHECK_MESSAGE(contains(p.error, f + ": not a rigid transform"), p.error);
  }
}
