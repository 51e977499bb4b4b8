// ros.live: the source node `homesight ros` puts in place of the pipeline's ros.bag run source.
// Same parameters (the topics to subscribe to); its frames come from the running LiveFeed.
#include "algorithms/bag/bag_params.h"
#include "algorithms/live/live_feed.h"
#include "homesight/error.h"
#include "homesight/params.h"

namespace homesight::rosio {
namespace {

class LiveSource : public SourceNode {
 public:
  static void declare(Contract& c) {
    c.doc(
        "The frames of a running `homesight ros`: ros.bag's parameters name the topics it subscribes to (path is "
        "not read). Only `homesight ros` creates it, in place of the pipeline's ros.bag run source.");
    c.output<Frame>("frame",
                    "organized XYZRGBA cloud, intrinsics from CameraInfo, camera-to-world pose when known, timestamp");
    declare_bag_params(c);
  }
  void configure(const Params&) override {}
  std::vector<SampleInfo> enumerate() override {
    throw internal_error("ros.live has no list of samples: it runs only under `homesight ros`");
  }
  void process(ProcessContext& ctx) override {
    if (!LiveFeed::current) throw internal_error("ros.live without a running feed");
    try {
      ctx.out<Frame>("frame", LiveFeed::current->take(ctx.sample().index));
    } catch (Error& e) {
      throw e.sample(ctx.sample().id).node(ctx.node());
    }
  }
};

}  // namespace

void register_live_source(Registry& r) { r.node<LiveSource>("ros.live"); }

}  // namespace homesight::rosio
