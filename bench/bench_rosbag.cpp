// Frames per second ros.bag reads from a bag: BagSource::read (fetch the colour, depth and
// CameraInfo messages, deserialise, back-project to the organized cloud, pose from /tf) on the
// five slambook joinMap views cycled into a 50-frame bag at 10 Hz, on 1 and 2 threads.
//   build-bench/bin/bench_rosbag                       # the benchmark (BENCHMARKS.md, "ROS 1")
//   build-bench/bin/bench_rosbag --write-bag PATH [N]  # only write the N-frame bag (bench/ros/run.sh)
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <string>

#ifndef HOMESIGHT_WITH_ROS
int main() {
  std::printf("bench_rosbag: this build has no ROS 1 support (plugins/ros was not built); nothing to measure\n");
  return 0;
}
#else
#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <tf2_msgs/TFMessage.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <vector>

#include "algorithms/bag/bag_source.h"
#include "algorithms/formats/images.h"

namespace {

const std::string kJoinMap = std::string(HOMESIGHT_SOURCE_DIR) + "/../shared/data/real/slambook/ch5/joinMap";
constexpr const char* kCameraFrame = "camera_rgb_optical_frame";

sensor_msgs::Image image_msg(const cv::Mat& m, const std::string& encoding, ros::Time t) {
  sensor_msgs::Image img;
  img.header.stamp = t;
  img.header.frame_id = kCameraFrame;
  img.width = std::uint32_t(m.cols), img.height = std::uint32_t(m.rows);
  img.encoding = encoding;
  img.step = std::uint32_t(m.cols * m.elemSize());
  img.data.resize(std::size_t(img.step) * img.height);
  for (int v = 0; v < m.rows; ++v) std::memcpy(&img.data[std::size_t(v) * img.step], m.ptr(v), img.step);
  return img;
}

// The joinMap views 1..5, 1..5, ... as `frames` frames 0.1 s apart: colour (bgr8), depth (16UC1,
// mm), CameraInfo and the view's pose on /tf, as tests/plugins/ros/ros_test_util.h writes them.
void write_bag(const std::string& path, int frames) {
  std::ifstream poses(kJoinMap + "/pose.txt");
  std::vector<geometry_msgs::Transform> pose(5);
  std::vector<cv::Mat> color(5), depth(5);
  for (int k = 0; k < 5; ++k) {
    auto& p = pose[std::size_t(k)];
    poses >> p.translation.x >> p.translation.y >> p.translation.z >> p.rotation.x >> p.rotation.y >> p.rotation.z >>
        p.rotation.w;
    color[std::size_t(k)] = homesight::io::images::load_color(kJoinMap + "/color/" + std::to_string(k + 1) + ".png");
    depth[std::size_t(k)] = homesight::io::images::load_depth(kJoinMap + "/depth/" + std::to_string(k + 1) + ".pgm");
  }
  if (!poses) throw std::runtime_error("cannot read " + kJoinMap + "/pose.txt");
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  for (int i = 0; i < frames; ++i) {
    const std::size_t k = std::size_t(i % 5);
    const ros::Time t = ros::Time(1000, 0) + ros::Duration(0.1 * i);
    tf2_msgs::TFMessage tf;
    geometry_msgs::TransformStamped ts;
    ts.header.stamp = t;
    ts.header.frame_id = "world";
    ts.child_frame_id = kCameraFrame;
    ts.transform = pose[k];
    tf.transforms.push_back(ts);
    sensor_msgs::CameraInfo info;
    info.header.stamp = t;
    info.header.frame_id = kCameraFrame;
    info.width = std::uint32_t(color[k].cols), info.height = std::uint32_t(color[k].rows);
    info.K = {518.0, 0, 325.5, 0, 519.0, 253.5, 0, 0, 1};
    bag.write("/tf", t, tf);
    bag.write("/camera/rgb/image_color", t, image_msg(color[k], "bgr8", t));
    bag.write("/camera/depth_registered/image_raw", t, image_msg(depth[k], "16UC1", t));
    bag.write("/camera/rgb/camera_info", t, info);
  }
  bag.close();
}

struct Fixture {
  std::string bag = (std::filesystem::temp_directory_path() / "homesight-bench-rosbag.bag").string();
  std::unique_ptr<homesight::rosio::BagSource> source;
  std::vector<homesight::rosio::BagSample> samples;
  Fixture() {
    write_bag(bag, 50);
    homesight::rosio::BagSourceConfig c;
    c.path = bag;
    c.color_topic = "/camera/rgb/image_color";
    c.depth_topic = "/camera/depth_registered/image_raw";
    c.info_topic = "/camera/rgb/camera_info";
    c.world_frame = "world";
    source = std::make_unique<homesight::rosio::BagSource>(c);
    samples = source->enumerate();
  }
  ~Fixture() { std::filesystem::remove(bag); }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// One frame per iteration; the threads share one BagSource (as ros.bag's samples do) and
// take the frames in turn.
void BM_ReadFrame(benchmark::State& state) {
  Fixture& f = fixture();
  static std::atomic<std::size_t> next{0};
  for (auto _ : state) {
    const auto& s = f.samples[next.fetch_add(1) % f.samples.size()];
    homesight::Frame frame = f.source->read(s);
    benchmark::DoNotOptimize(frame.cloud->size());
  }
  state.counters["frames/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReadFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->Threads(1)->Threads(2);

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 3 && std::string(argv[1]) == "--write-bag") {
    write_bag(argv[2], argc >= 4 ? std::stoi(argv[3]) : 50);
    return 0;
  }
  if (!std::filesystem::is_directory(kJoinMap)) {
    std::printf("bench_rosbag: %s not found; nothing to measure\n", kJoinMap.c_str());
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
#endif
