// homesight ros PIPELINE: the pipeline as a live ROS 1 node. It subscribes to the topics the
// pipeline's ros.bag run source names, runs each frame through the run phase (trained state as
// `run` gets it: --state DIR, else the cache, else a fit) and publishes the candidates, the
// semantic map and the candidates' points. SIGINT / SIGTERM end it cleanly: the frames in flight
// finish and the run directory is written as `run` writes it, plus live.json.
#include <ros/ros.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <thread>

#include "algorithms/bag/bag_params.h"
#include "algorithms/live/live_feed.h"
#include "algorithms/live/messages.h"
#include "cli/cli.h"
#include "executor/files.h"
#include "homesight/error.h"
#include "homesight/runtime/executor.h"
#include "homesight/runtime/graph.h"

namespace homesight::cli {

namespace {

const char* kRosUsage = R"(usage: homesight ros PIPELINE [options]

Runs PIPELINE as a live ROS 1 node on the master at $ROS_MASTER_URI. Its run source must be an
ros.bag source: the live node subscribes to the topics that source names (color_topic +
depth_topic + info_topic, or cloud_topic; poses from /tf with world_frame / camera_frame, or
odom_topic + mounting), converts each frame exactly as ros.bag does and runs it through the
pipeline. Publishes per frame (docs/ros.md has the conventions):
  /homesight/objects   visualization_msgs/MarkerArray  each candidate: box, label, score, centroid
  /homesight/markers   visualization_msgs/MarkerArray  the semantic map's objects with labels
  /homesight/segments  sensor_msgs/PointCloud2         the candidates' points, coloured (only
                                                       while someone subscribes)
options:
  --state DIR          trained state of the trainable nodes: DIR/<node>.bin or DIR/state/<node>.bin
                       (a run directory); default: from the cache, fitting what is missing, as `run`
  --set node.param=v   override a parameter (repeatable)
  --var name=value     override a pipeline variable (repeatable)
  --out DIR            run directory (default runs/<pipeline>-<timestamp>)
  --threads N          frames in parallel (default: the pipeline's settings.threads)
  --cache DIR, --no-cache   where trained state is looked up (live frames are never cached)
  --queue N            frames waiting for the pipeline; when a newer one arrives the oldest is
                       dropped and counted (default 1)
  --pose-timeout S     how long a frame waits for its transform or odometry (default 0.5 s)
  --frames N           stop after N frames (default 0: until SIGINT or SIGTERM)
  --map-frame ID       frame id of /homesight/markers (default: the source's world_frame, else map)
  --sequence NAME      the sequence the live frames form, one map per sequence (default live)
  --candidates N.P     the Segments output published as objects (default: the first node output
                       named segments of type Segments)
  --detections N.P     their labels and scores, a Detections output (default: the last one; none
                       = every candidate unknown)
  --map N.P            the SemanticMap output for /homesight/markers (default: the last one)
  --on-error skip|abort  per-frame failure policy (default: the pipeline's)
Writes config.resolved.yaml, plugins.json, profile.json, errors.json, results.json and live.json
(frames received, processed, dropped; latency from message receipt to published markers).
Exit 0 ok, 2 config error, 3 some frames failed, 1 otherwise (no master, ...).
)";

std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop.store(true); }

// The output `flag` names, or the first / last node output of `type` (named `name` when given).
std::string pick_port(const Graph& g, const std::string& given, const std::string& type, const std::string& name,
                      bool last) {
  if (!given.empty()) return given == "none" ? "" : given;
  std::string found;
  for (const auto& n : g.nodes) {
    if (!n.node_type) continue;
    for (const auto& o : n.node_type->contract.outputs()) {
      if (o.type != type || (!name.empty() && o.name != name)) continue;
      if (!last && found.empty()) found = n.name + "." + o.name;
      if (last) found = n.name + "." + o.name;
    }
  }
  return found;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double at = q * double(v.size() - 1);
  const std::size_t lo = std::size_t(at);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (at - double(lo));
}

std::size_t parse_count(const std::string& flag, const std::string& value, std::size_t min) {
  std::size_t used = 0;
  long long n = -1;
  try {
    n = std::stoll(value, &used);
  } catch (const std::exception&) {}
  if (used != value.size() || n < (long long)min)
    throw config_error(flag + " expects a whole number >= " + std::to_string(min) + ", got '" + value + "'");
  return std::size_t(n);
}

}  // namespace

int cmd_ros(Args& args, const std::vector<std::string>& plugin_dirs) {
  if (args.help()) {
    std::cout << kRosUsage;
    return kExitOk;
  }
  LoadOptions load;
  load.sets = args.options("--set");
  load.vars = args.options("--var");
  RunOptions opt;
  read_execution_options(args, opt);
  opt.progress = false;  // a live run has no known length to draw a bar of
  args.option("--out", opt.out_dir);
  args.option("--state", opt.state_dir);
  std::string value, map_frame, sequence = "live", candidates_flag, detections_flag, map_flag;
  std::size_t queue = 1, max_frames = 0;
  double pose_timeout = 0.5;
  if (args.option("--queue", value)) queue = parse_count("--queue", value, 1);
  if (args.option("--frames", value)) max_frames = parse_count("--frames", value, 0);
  if (args.option("--pose-timeout", value)) {
    try {
      pose_timeout = std::stod(value);
    } catch (const std::exception&) {
      pose_timeout = -1;
    }
    if (!(pose_timeout >= 0)) throw config_error("--pose-timeout expects seconds >= 0, got '" + value + "'");
  }
  args.option("--map-frame", map_frame);
  args.option("--sequence", sequence);
  args.option("--candidates", candidates_flag);
  args.option("--detections", detections_flag);
  args.option("--map", map_flag);
  if (args.option("--on-error", value)) {
    if (value == "skip")
      opt.on_error = int(OnError::Skip);
    else if (value == "abort")
      opt.on_error = int(OnError::Abort);
    else
      throw config_error("--on-error expects skip or abort, got '" + value + "'");
  }
  const auto pos = args.positional();
  if (pos.size() != 1) throw config_error("homesight ros takes one PIPELINE file (see --help)");
  if (!opt.state_dir.empty() && !std::filesystem::is_directory(opt.state_dir))
    throw config_error("--state " + opt.state_dir + " is not a directory");

  Environment env;
  load_environment(env, plugin_dirs);
  warn_refused(env);
  for (const auto& rec : env.plugins)
    if (rec.conflict) return kExitConfig;
  rosio::register_live_source(env.registry);
  Graph g = load_graph(pos[0], env.registry, load);

  // The run source names the topics; the live source takes its place (a copy, so a fit source
  // of the same name still reads its bag).
  const SourceConfig* bag_source = g.find_source(g.settings.run_source);
  if (!bag_source) throw config_error("no run source '" + g.settings.run_source + "' in " + pos[0]);
  if (bag_source->type != "ros.bag")
    throw config_error("homesight ros needs a ros.bag run source (its parameters name the topics to subscribe to); '" +
                       bag_source->name + "' is " + bag_source->type)
        .at(bag_source->location);
  SourceConfig live = *bag_source;
  live.name = bag_source->name + "_live";
  live.type = "ros.live";
  live.node_type = env.registry.find_node("ros.live");
  rosio::BagSourceConfig config;
  try {
    config = rosio::bag_config(Params(bag_source->name, bag_source->params, &env.registry));
  } catch (Error& e) {
    throw e.node(bag_source->name).at(bag_source->location);
  }
  g.sources.push_back(live);
  g.settings.run_source = live.name;
  if (map_frame.empty()) map_frame = config.world_frame.empty() ? "map" : config.world_frame;

  const std::string candidates = pick_port(g, candidates_flag, "Segments", "segments", false);
  const std::string detections = pick_port(g, detections_flag, "Detections", "", true);
  const std::string map_port = pick_port(g, map_flag, "SemanticMap", "", true);
  if (candidates.empty())
    throw config_error("no node output of type Segments named segments to publish in " + pos[0] +
                       "; name one with --candidates NODE.PORT");
  opt.observe = {std::string(kSourceRef) + ".frame", candidates};
  if (!detections.empty()) opt.observe.push_back(detections);
  if (!map_port.empty()) opt.observe.push_back(map_port);
  const std::size_t det_slot = detections.empty() ? 0 : 2, map_slot = map_port.empty() ? 0 : opt.observe.size() - 1;

  claim_run_dir(opt.out_dir, g, false);
  if (opt.out_dir.empty()) opt.out_dir = default_run_dir(g);

  // ROS: our own signal handling (the run must end cleanly, not be killed by roscpp's).
  ros::init(ros::M_string(), "homesight", ros::init_options::NoSigintHandler | ros::init_options::AnonymousName);
  if (!ros::master::check()) {
    std::cerr << "error: no ROS master at " << ros::master::getURI() << " (start roscore, or set ROS_MASTER_URI)\n";
    return kExitFailure;
  }
  ros::NodeHandle nh;
  ros::Publisher objects_pub = nh.advertise<visualization_msgs::MarkerArray>("/homesight/objects", 10);
  ros::Publisher markers_pub = nh.advertise<visualization_msgs::MarkerArray>("/homesight/markers", 10);
  ros::Publisher segments_pub = nh.advertise<sensor_msgs::PointCloud2>("/homesight/segments", 2);
  rosio::LiveFeed feed(nh, config, queue, pose_timeout, sequence);
  rosio::LiveFeed::current = &feed;
  ros::AsyncSpinner spinner(2);
  spinner.start();

  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  std::atomic<bool> done{false};
  // A stop before the first live frame was asked for stops the fit (the run is then interrupted);
  // after it, stopping is how a live run ends: the frames in flight finish.
  std::atomic<bool> live_started{false}, stop_fit{false};
  opt.stop = &stop_fit;
  std::thread watcher([&] {
    while (!done.load()) {
      if (g_stop.load()) {
        if (!live_started.load()) stop_fit = true;
        feed.shutdown();
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });

  std::vector<double> latency_ms;
  std::size_t published = 0;
  opt.live_next = [&](std::size_t i, SampleInfo& s) {
    live_started = true;
    return !stop_fit.load() && feed.next(i, s);
  };
  opt.on_sample = [&](const SampleInfo& s, const std::vector<Value>& v, bool /*failed*/) {
    const ros::Time receipt = feed.receipt(s.index);
    std_msgs::Header camera, world;
    camera.stamp = world.stamp = ros::Time(s.meta.value("timestamp", 0.0));
    camera.frame_id = s.meta.value("frame_id", std::string());
    camera.seq = world.seq = std::uint32_t(s.index);
    world.frame_id = map_frame;
    // A frame that failed still gets its (empty) messages: one per frame, whatever happened.
    static const Frame no_frame;
    static const Segments no_segments;
    static const SemanticMap no_map;
    const Frame& frame = v[0].empty() ? no_frame : v[0].get<Frame>();
    const Segments& segs = v[1].empty() ? no_segments : v[1].get<Segments>();
    const Detections* dets = det_slot && !v[det_slot].empty() ? &v[det_slot].get<Detections>() : nullptr;
    objects_pub.publish(rosio::object_markers(frame, segs, dets, camera));
    if (map_slot)
      markers_pub.publish(rosio::map_markers(v[map_slot].empty() ? no_map : v[map_slot].get<SemanticMap>(), world));
    if (segments_pub.getNumSubscribers() > 0) segments_pub.publish(rosio::segments_cloud(frame, segs, dets, camera));
    if (!receipt.isZero()) latency_ms.push_back((ros::Time::now() - receipt).toSec() * 1e3);
    if (max_frames && ++published >= max_frames) feed.shutdown();
  };
  std::cerr << "homesight ros: " << g.name << " on " << ros::master::getURI() << ", "
            << (config.cloud_topic.empty() ? config.color_topic + " + " + config.depth_topic + " + " + config.info_topic
                                           : config.cloud_topic)
            << ", poses: " << feed.pose_mode()
            << "; publishing /homesight/objects, /homesight/markers, /homesight/segments" << std::endl;

  RunSummary summary;
  std::exception_ptr failure;
  try {
    summary = run(g, env.registry, opt);
  } catch (...) {
    failure = std::current_exception();
  }
  done = true;
  feed.shutdown();
  watcher.join();
  spinner.stop();
  rosio::LiveFeed::current = nullptr;
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  ros::shutdown();
  if (failure) return report_exception(failure);

  const rosio::LiveStats st = feed.stats();
  const Json live_json = {
      {"master", ros::master::getURI()},
      {"frames_received", st.received},
      {"frames_processed", summary.samples},
      {"frames_dropped", st.dropped},
      {"frames_unpaired", st.unpaired},
      {"queue", queue},
      {"threads", opt.threads},
      {"latency_ms",
       {{"median", percentile(latency_ms, 0.5)},
        {"p95", percentile(latency_ms, 0.95)},
        {"max", latency_ms.empty() ? 0.0 : *std::max_element(latency_ms.begin(), latency_ms.end())},
        {"frames", latency_ms.size()}}},
      {"published", {{"objects", candidates}, {"labels", detections}, {"map", map_port}, {"map_frame", map_frame}}}};
  exec::write_file_atomic(opt.out_dir + "/live.json", live_json.dump(2) + "\n");
  std::cerr << "homesight ros: " << st.received << " frames received, " << summary.samples << " processed, "
            << st.dropped << " dropped (pipeline behind), " << st.unpaired
            << " without a depth partner; latency median " << percentile(latency_ms, 0.5) << " ms, p95 "
            << percentile(latency_ms, 0.95) << " ms\n";
  // Stopping is how a live run ends: not an interruption (unless it stopped the fit).
  if (!stop_fit.load()) summary.interrupted = false;
  return report_run(summary);
}

}  // namespace homesight::cli
