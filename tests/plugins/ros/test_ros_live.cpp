// homesight ros end to end: a roscore of the test's own, `homesight ros` on the bag variant of
// pipelines/real_livingroom.yaml, `rosbag play` of the joinMap bag, and a subscriber here. One
// MarkerArray per frame on /homesight/markers and /homesight/objects, each matching what the
// offline `homesight run` on the same bag computed for that frame (its taps).
#include "ros_test_util.h"
#include "test_support.h"

#ifndef HOMESIGHT_WITH_ROS
TEST_CASE("homesight ros (skipped: built without ROS 1)") {
  MESSAGE("ROS 1 packages were not found at configure time; scripts/setup.sh installs them. Skipping the ROS tests.");
}
#else
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <map>
#include <mutex>

#include "algorithms/bag/convert.h"
#include "algorithms/live/messages.h"
#include "ros_master.h"

using namespace homesight;
using namespace rostest;

namespace {

struct Received {
  std::mutex mutex;
  std::vector<visualization_msgs::MarkerArray> markers, objects;
  std::size_t size(bool map) {
    std::lock_guard<std::mutex> lock(mutex);
    return map ? markers.size() : objects.size();
  }
};

template <class F>
bool wait_until(double seconds, F&& ready) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!ready()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

// The tap file's values by sample id, in order.
std::map<std::string, std::vector<Json> > tap_values(const std::string& path) {
  std::map<std::string, std::vector<Json> > out;
  std::istringstream in(test::read_file(path));
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) {
      const Json row = Json::parse(line);
      out[row["sample"].get<std::string>()].push_back(row["value"]);
    }
  return out;
}

std::vector<const visualization_msgs::Marker*> of_ns(const visualization_msgs::MarkerArray& a, const std::string& ns) {
  std::vector<const visualization_msgs::Marker*> out;
  for (const auto& m : a.markers)
    if (m.ns == ns && m.action == visualization_msgs::Marker::ADD) out.push_back(&m);
  return out;
}

}  // namespace

TEST_CASE("homesight ros refuses a pipeline without a ros.bag run source, and says when there is no master") {
  const auto folder = test::run_cli({"ros", test::source_dir() + "/pipelines/real_livingroom.yaml"});
  CHECK(folder.exit_code == 2);
  CHECK(contains(folder.err, "real_livingroom.yaml:"));
  CHECK(contains(folder.err, "needs a ros.bag run source"));
  CHECK(contains(folder.err, "'test' is io.rgbd"));
  if (joinmap().empty()) return;
  test::TempDir tmp("homesight-ros-nomaster");
  write_joinmap_bag(tmp / "joinMap.bag");
  write_livingroom_bag_pipeline(tmp / "joinMap.bag", tmp / "p.yaml");
  // Nobody listens on this port: the node must say so, not hang.
  const std::string env =
      "ROS_MASTER_URI=http://127.0.0.1:" + std::to_string(free_port()) + " ROS_LOG_DIR='" + (tmp / "log") + "'";
  const auto none = test::run_cli({"ros", tmp / "p.yaml", "--out", tmp / "out"}, env);
  CHECK(none.exit_code == 1);
  CHECK(contains(none.err, "no ROS master at http://127.0.0.1:"));
}

TEST_CASE("homesight ros publishes, per frame of a replayed bag, the offline run's candidates and map") {
  if (joinmap().empty()) {
    MESSAGE("real data not found; skipping");
    return;
  }
  for (const char* program : {"roscore", "rosbag"})
    if (!on_path(program)) {
      MESSAGE(program << " is not installed (scripts/setup.sh installs ros-core and python3-rosbag); skipping");
      return;
    }
  test::TempDir tmp("homesight-ros-live");
  const std::string bag = tmp / "joinMap.bag";
  write_joinmap_bag(bag);
  const std::string yaml = tmp / "livingroom_bag.yaml";
  write_livingroom_bag_pipeline(bag, yaml);

  // The offline answer, frame by frame.
  const auto offline = test::run_cli({"run", yaml, "--out", tmp / "offline", "--no-cache", "--on-error", "abort",
                                      "--tap", "segment.segments", "--tap", "views.map"});
  REQUIRE_MESSAGE(offline.exit_code == 0, offline.err);
  const auto segments = tap_values(tmp / "offline/taps/segment.segments.jsonl");
  const auto maps = tap_values(tmp / "offline/taps/views.map.jsonl");
  REQUIRE(maps.size() == 5);

  // Our own master: nothing here talks to a robot's.
  const int port = free_port();
  REQUIRE(port > 0);
  const std::string uri = "http://127.0.0.1:" + std::to_string(port);
  setenv("ROS_MASTER_URI", uri.c_str(), 1);
  setenv("ROS_IP", "127.0.0.1", 1);
  unsetenv("ROS_HOSTNAME");
  setenv("ROS_HOME", (tmp / "ros_home").c_str(), 1);
  setenv("ROS_LOG_DIR", (tmp / "ros_log").c_str(), 1);
  Child master({"roscore", "-p", std::to_string(port)}, tmp / "roscore.log");
  ros::init(ros::M_string(), "homesight_test", ros::init_options::NoSigintHandler | ros::init_options::AnonymousName);
  REQUIRE_MESSAGE(wait_until(30, [] { return ros::master::check(); }),
                  "roscore did not come up: " << test::read_file(tmp / "roscore.log"));

  Received got;
  ros::NodeHandle nh;
  ros::Subscriber markers_sub = nh.subscribe<visualization_msgs::MarkerArray>(
      "/homesight/markers", 100, [&](const visualization_msgs::MarkerArrayConstPtr& m) {
        std::lock_guard<std::mutex> lock(got.mutex);
        got.markers.push_back(*m);
      });
  ros::Subscriber objects_sub = nh.subscribe<visualization_msgs::MarkerArray>(
      "/homesight/objects", 100, [&](const visualization_msgs::MarkerArrayConstPtr& m) {
        std::lock_guard<std::mutex> lock(got.mutex);
        got.objects.push_back(*m);
      });
  ros::AsyncSpinner spinner(1);
  spinner.start();

  // --queue 10: no frame is dropped however slow this machine is, so every frame is compared.
  const std::string live_dir = tmp / "live";
  Child node({test::cli_path(), "ros", yaml, "--out", live_dir, "--no-cache", "--queue", "10", "--threads", "1"},
             tmp / "homesight_ros.log");
  const bool connected = wait_until(30, [&] {
    return (markers_sub.getNumPublishers() > 0 && objects_sub.getNumPublishers() > 0) || !node.running();
  });
  REQUIRE_MESSAGE((connected && node.running()),
                  "homesight ros did not start: " << test::read_file(tmp / "homesight_ros.log"));

  // rosbag play waits until every topic it publishes (images, CameraInfo, /tf) has a subscriber.
  const std::string play =
      "rosbag play --quiet --wait-for-subscribers '" + bag + "' >'" + (tmp / "play.log") + "' 2>&1";
  REQUIRE_MESSAGE(std::system(play.c_str()) == 0, test::read_file(tmp / "play.log"));
  const bool all = wait_until(40, [&] { return got.size(true) >= 5 && got.size(false) >= 5; });
  node.signal(SIGINT);  // how a user stops it: the run directory must be written
  const bool exited = wait_until(30, [&] { return !node.running(); });
  spinner.stop();
  ros::shutdown();
  const std::string log = test::read_file(tmp / "homesight_ros.log");
  CAPTURE(log);
  REQUIRE(all);
  REQUIRE(exited);
  CHECK(node.exit_code() == 0);

  std::lock_guard<std::mutex> lock(got.mutex);
  REQUIRE(got.markers.size() == 5);
  REQUIRE(got.objects.size() == 5);
  std::size_t k = 0;
  for (const auto& [id, map_json] : maps) {  // sample ids are stamps: this is frame order
    CAPTURE(id);
    const auto& markers = got.markers[k];
    const auto& objects = got.objects[k];
    CHECK(rosio::stamp_id(markers.markers.at(0).header.stamp.sec, markers.markers.at(0).header.stamp.nsec) == id);
    CHECK(markers.markers.at(0).action == visualization_msgs::Marker::DELETEALL);
    // The semantic map after this frame: every object, at the offline position.
    const Json& expected = map_json.at(0)["objects"];
    const auto spheres = of_ns(markers, rosio::kMapObjects);
    const auto labels = of_ns(markers, rosio::kMapLabels);
    REQUIRE(spheres.size() == expected.size());
    CHECK(labels.size() == expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
      CAPTURE(i);
      CHECK(spheres[i]->id == expected[i]["id"].get<int>());
      CHECK(spheres[i]->header.frame_id == "world");
      CHECK(spheres[i]->pose.position.x == doctest::Approx(expected[i]["position"][0].get<double>()).epsilon(1e-9));
      CHECK(spheres[i]->pose.position.y == doctest::Approx(expected[i]["position"][1].get<double>()).epsilon(1e-9));
      CHECK(spheres[i]->pose.position.z == doctest::Approx(expected[i]["position"][2].get<double>()).epsilon(1e-9));
      const std::size_t views = expected[i]["views"].get<std::size_t>();
      CHECK(labels[i]->text == "unknown (" + std::to_string(views) + (views == 1 ? " view)" : " views)"));
    }
    // The frame's candidates: one box and one label each, the label at the offline centroid.
    const auto it = segments.find(id);
    const std::vector<Json> none;
    const std::vector<Json>& cands = it == segments.end() ? none : it->second;
    const auto boxes = of_ns(objects, rosio::kObjectBoxes);
    const auto texts = of_ns(objects, rosio::kObjectLabels);
    REQUIRE(boxes.size() == cands.size());
    REQUIRE(texts.size() == cands.size());
    for (std::size_t i = 0; i < cands.size(); ++i) {
      CAPTURE(i);
      CHECK(boxes[i]->header.frame_id == kCameraFrame);
      CHECK(texts[i]->text.rfind("unknown ", 0) == 0);
      for (int d = 0; d < 3; ++d) {
        const double c = d == 0   ? texts[i]->pose.position.x
                         : d == 1 ? texts[i]->pose.position.y
                                  : texts[i]->pose.position.z;
        CHECK(c == doctest::Approx(cands[i]["centroid"][d].get<double>()).epsilon(1e-6));
      }
      CHECK(boxes[i]->scale.x > 0);
    }
    CHECK(cands.size() > 0);
    ++k;
  }

  // The run directory, as `run` writes it, and what the live node adds.
  const Json results = Json::parse(test::read_file(live_dir + "/results.json"));
  CHECK(results["samples"] == 5);
  CHECK(results["failed"] == 0);
  CHECK(results["interrupted"] == false);
  const Json offline_results = Json::parse(test::read_file(tmp / "offline/results.json"));
  // The final map, as results.json has it (positions to rounding: the poses come through tf2_ros here).
  const Json& live_objects = results["nodes"]["views"]["by_sequence"]["live"]["objects"];
  const Json& offline_objects = offline_results["nodes"]["views"]["by_sequence"]["joinMap"]["objects"];
  REQUIRE(live_objects.size() == offline_objects.size());
  for (std::size_t i = 0; i < live_objects.size(); ++i) {
    CHECK(live_objects[i]["views"] == offline_objects[i]["views"]);
    for (int d = 0; d < 3; ++d)
      CHECK(live_objects[i]["position"][d].get<double>() ==
            doctest::Approx(offline_objects[i]["position"][d].get<double>()).epsilon(1e-9));
  }
  CHECK(!test::read_file(live_dir + "/profile.json").empty());
  CHECK(!test::read_file(live_dir + "/artifacts/map/semantic_map.json").empty());
  const Json live = Json::parse(test::read_file(live_dir + "/live.json"));
  CHECK(live["frames_received"] == 5);
  CHECK(live["frames_processed"] == 5);
  CHECK(live["frames_dropped"] == 0);
  CHECK(live["latency_ms"]["frames"] == 5);
}
#endif
