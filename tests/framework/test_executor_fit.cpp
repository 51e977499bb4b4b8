// The fit phase streams the fit source through each trainable node's upstream, fits it and keeps
// its state; a second run loads the state from the cache instead of fitting again.
#include <filesystem>

#include "executor_helpers.h"

using namespace homesight;
using namespace homesight::test;
namespace fs = std::filesystem;

namespace {

// Train on 0..9 scaled by 2 (mean 9); run on 100..104 scaled by 2.
const char* kPipeline = R"(
pipeline: fit
sources:
  train: {type: test.counter, params: {count: 10}}
  test: {type: test.counter, params: {count: 5, offset: 100}}
nodes:
  scaled: {type: test.scale, inputs: {x: source.value}, params: {factor: 2}}
  model: {type: test.mean_model, inputs: {x: scaled.y}}
  collect: {type: test.collect, inputs: {x: model.y}}
)";

RunSummary run_in(const TempDir& tmp, const std::string& name, const LoadOptions& load = {}, int threads = 1) {
  RunOptions o = quiet_options(tmp / name, tmp / "cache", threads);
  return run(pipeline(kPipeline, load), test_registry(), o);
}

}  // namespace

TEST_CASE("fit uses the train source, and the run uses the fitted state") {
  TempDir tmp("homesight-exec-fit");
  const RunSummary s = run_in(tmp, "first");
  const Json& nodes = s.results["nodes"];
  CHECK(nodes["model"]["fits"] == 1);
  CHECK(nodes["model"]["mean"].get<double>() == doctest::Approx(9.0));
  // The run streams the test source: (200..208 step 2) - 9.
  CHECK(nodes["collect"]["count"] == 5);
  CHECK(nodes["collect"]["values"][0].get<double>() == doctest::Approx(191.0));
  CHECK(nodes["collect"]["sum"].get<double>() == doctest::Approx(5 * 204.0 - 5 * 9.0));
  // The fit pass ran `scaled` over the 10 training samples, the run over the 5 test samples.
  CHECK(calls(tmp / "first", "train") == 10);
  CHECK(calls(tmp / "first", "test") == 5);
  CHECK(calls(tmp / "first", "scaled") == 15);
  CHECK(profile_row(tmp / "first", "model")["state"] == "fit");
  CHECK(fs::file_size(tmp / "first/state/model.bin") == sizeof(double));
}

TEST_CASE("a second run loads the state from the cache and does not fit") {
  TempDir tmp("homesight-exec-fit-cache");
  run_in(tmp, "first");
  const RunSummary s = run_in(tmp, "second");
  CHECK(s.results["nodes"]["model"]["fits"] == 0);
  CHECK(s.results["nodes"]["model"]["mean"].get<double>() == doctest::Approx(9.0));
  CHECK(profile_row(tmp / "second", "model")["state"] == "cache");
  CHECK(calls(tmp / "second", "train") == 0);
  CHECK(calls(tmp / "second", "scaled") == 0);
  CHECK(calls(tmp / "second", "model") == 0);  // its outputs are cached too
  CHECK(s.results["nodes"]["collect"]["sum"].get<double>() == doctest::Approx(5 * 204.0 - 5 * 9.0));
  CHECK(read_file(tmp / "first/state/model.bin") == read_file(tmp / "second/state/model.bin"));
}

TEST_CASE("changing the training data or an upstream parameter fits again") {
  TempDir tmp("homesight-exec-fit-change");
  run_in(tmp, "first");

  LoadOptions more;
  more.sets = {"train.count=11"};
  const RunSummary bigger = run_in(tmp, "bigger", more);
  CHECK(bigger.results["nodes"]["model"]["fits"] == 1);
  CHECK(bigger.results["nodes"]["model"]["mean"].get<double>() == doctest::Approx(10.0));

  LoadOptions factor;
  factor.sets = {"scaled.factor=4"};
  const RunSummary scaled = run_in(tmp, "scaled", factor);
  CHECK(scaled.results["nodes"]["model"]["fits"] == 1);
  CHECK(scaled.results["nodes"]["model"]["mean"].get<double>() == doctest::Approx(18.0));

  // A test-source change does not touch the trained state.
  LoadOptions test_count;
  test_count.sets = {"test.count=3"};
  const RunSummary fewer = run_in(tmp, "fewer", test_count);
  CHECK(fewer.results["nodes"]["model"]["fits"] == 0);
  CHECK(fewer.results["nodes"]["collect"]["count"] == 3);
}

TEST_CASE("trainable nodes are fitted in dependency order, each on its upstream's fitted output") {
  TempDir tmp("homesight-exec-fit-chain");
  const std::string yaml = R"(
pipeline: chain
sources:
  train: {type: test.counter, params: {count: 4}}
  test: {type: test.counter, params: {count: 3}}
nodes:
  first: {type: test.mean_model, inputs: {x: source.value}}
  shifted: {type: test.add, inputs: {a: first.y}, params: {offset: 3}}
  second: {type: test.mean_model, inputs: {x: shifted.sum}}
  collect: {type: test.collect, inputs: {x: second.y}}
)";
  for (int threads : {1, 2}) {
    const std::string out = tmp / ("t" + std::to_string(threads));
    RunOptions o = quiet_options(out, tmp / ("cache" + std::to_string(threads)), threads);
    const RunSummary s = run(pipeline(yaml), test_registry(), o);
    const Json& nodes = s.results["nodes"];
    CHECK(nodes["first"]["mean"].get<double>() == doctest::Approx(1.5));
    // `second` saw first's output (mean 0) plus 3.
    CHECK(nodes["second"]["mean"].get<double>() == doctest::Approx(3.0));
    CHECK(nodes["collect"]["sum"].get<double>() == doctest::Approx(3 * 1.0 - 3 * 1.5));
    CHECK(fs::exists(out + "/state/first.bin"));
    CHECK(fs::exists(out + "/state/second.bin"));
  }
}

TEST_CASE("a corrupt cached state is fitted again") {
  TempDir tmp("homesight-exec-fit-corrupt");
  run_in(tmp, "first");
  for (const auto& e : fs::directory_iterator(tmp / "cache/state")) write_file(e.path().string(), "garbage");
  const RunSummary s = run_in(tmp, "second");
  CHECK(s.results["nodes"]["model"]["fits"] == 1);
  CHECK(s.results["nodes"]["model"]["mean"].get<double>() == doctest::Approx(9.0));
  const RunSummary t = run_in(tmp, "third");
  CHECK(t.results["nodes"]["model"]["fits"] == 0);
}

TEST_CASE("a training sample that fails is left out of the fit under on_error: skip") {
  TempDir tmp("homesight-exec-fit-skip");
  const std::string yaml = R"(
pipeline: fit_skip
sources:
  train: {type: test.counter, params: {count: 5}}
  test: {type: test.counter, params: {count: 2}}
nodes:
  failer: {type: test.fail_on, inputs: {x: source.value}, params: {sample: s0004}}
  model: {type: test.mean_model, inputs: {x: failer.y}}
  collect: {type: test.collect, inputs: {x: model.y}}
)";
  RunOptions o = quiet_options(tmp / "run", tmp / "cache");
  const RunSummary s = run(pipeline(yaml), test_registry(), o);
  CHECK(s.results["nodes"]["model"]["mean"].get<double>() == doctest::Approx(1.5));  // mean of 0..3
  const Json errors = read_json(tmp / "run/errors.json");
  REQUIRE(errors.size() == 1);
  CHECK(errors[0]["sample"] == "s0004");
  CHECK(errors[0]["phase"] == "fit model");
  CHECK(s.exit_code() == 3);
}

TEST_CASE("a streaming node gets every training sample in sample order, one at a time") {
  const std::string yaml = R"(
pipeline: fit_streaming
sources:
  train: {type: test.counter, params: {count: 40}}
  test: {type: test.counter, params: {count: 3, offset: 100}}
nodes:
  scaled: {type: test.scale, inputs: {x: source.value}, params: {factor: 2}}
  model: {type: test.streaming_mean, inputs: {x: scaled.y}}
  collect: {type: test.collect, inputs: {x: model.y}}
)";
  for (int threads : {1, 2}) {
    CAPTURE(threads);
    TempDir tmp("homesight-exec-fit-stream");
    RunOptions o = quiet_options(tmp / "run", tmp / "cache", threads);
    const RunSummary s = run(pipeline(yaml), test_registry(), o);
    const Json& m = s.results["nodes"]["model"];
    CHECK(m["samples"] == 40);
    CHECK(m["in_order"] == true);
    CHECK(m["starts"] == 1);
    CHECK(m["finishes"] == 1);
    CHECK(m["mean"].get<double>() == doctest::Approx(39.0));  // mean of 0, 2, ..., 78
    CHECK(s.results["nodes"]["collect"]["values"][0].get<double>() == doctest::Approx(200.0 - 39.0));
    CHECK(profile_row(tmp / "run", "model")["state"] == "fit");
  }
}

TEST_CASE("an error in a streaming fit stops the run and names the node and the sample") {
  const std::string yaml = R"(
pipeline: fit_streaming_error
sources:
  train: {type: test.counter, params: {count: 10}}
  test: {type: test.counter, params: {count: 3}}
nodes:
  model: {type: test.streaming_mean, params: {fail_at: 4}, inputs: {x: source.value}}
  collect: {type: test.collect, inputs: {x: model.y}}
)";
  TempDir tmp("homesight-exec-fit-stream-error");
  RunOptions o = quiet_options(tmp / "run", tmp / "cache");
  try {
    run(pipeline(yaml), test_registry(), o);
    FAIL("the run should have thrown");
  } catch (const Error& e) {
    CHECK(e.node() == "model");
    CHECK(std::string(e.what()).find("fit_sample failed on purpose") != std::string::npos);
    CHECK(e.sample() == "s0004");
  }
  CHECK(fs::exists(tmp / "run/results.json"));  // what finished is kept
}

TEST_CASE("independent trainable nodes are fitted together in one pass over the fit source") {
  // Three models on the same input (like three classifiers on one segmentation), and a fourth
  // fed by one of them, which must wait for a second pass.
  const std::string yaml = R"(
pipeline: fit_wave
sources:
  train: {type: test.counter, params: {count: 6}}
  test: {type: test.counter, params: {count: 2}}
nodes:
  scaled: {type: test.scale, inputs: {x: source.value}, params: {factor: 2}}
  a: {type: test.mean_model, inputs: {x: scaled.y}}
  b: {type: test.streaming_mean, inputs: {x: scaled.y}}
  c: {type: test.streaming_mean, inputs: {x: source.value}}
  after_a: {type: test.streaming_mean, inputs: {x: a.y}}
  sum: {type: test.add, inputs: {a: b.y, b: c.y}}
  collect: {type: test.collect, inputs: {x: sum.sum}}
  collect_after: {type: test.collect, inputs: {x: after_a.y}}
)";
  TempDir tmp("homesight-exec-fit-wave");
  RunOptions o = quiet_options(tmp / "run", tmp / "cache", 2);
  const RunSummary s = run(pipeline(yaml), test_registry(), o);
  const Json& nodes = s.results["nodes"];
  CHECK(nodes["a"]["mean"].get<double>() == doctest::Approx(5.0));  // 0, 2, ..., 10
  CHECK(nodes["b"]["mean"].get<double>() == doctest::Approx(5.0));
  CHECK(nodes["c"]["mean"].get<double>() == doctest::Approx(2.5));
  CHECK(nodes["after_a"]["mean"].get<double>() == doctest::Approx(0.0));  // a's output has mean 0
  CHECK(nodes["after_a"]["samples"] == 6);
  // Wave 1 (a, b, c) reads the 6 training samples once, not three times. Wave 2 (after_a) runs
  // the fitted `a` over them, reading `scaled` from the cache (so not the source); the run, 2.
  CHECK(calls(tmp / "run", "train") == 6);
  CHECK(calls(tmp / "run", "scaled") == 6 + 2);
  CHECK(calls(tmp / "run", "a") == 6 + 2);
  for (const char* n : {"a", "b", "c", "after_a"}) {
    CAPTURE(n);
    CHECK(profile_row(tmp / "run", n)["state"] == "fit");
  }
  // A second run loads every state from the cache and reads no training sample.
  RunOptions again = quiet_options(tmp / "again", tmp / "cache", 2);
  const RunSummary t = run(pipeline(yaml), test_registry(), again);
  CHECK(calls(tmp / "again", "train") == 0);
  CHECK(t.results["nodes"]["b"]["mean"].get<double>() == doctest::Approx(5.0));
  CHECK(t.results["nodes"]["after_a"]["mean"].get<double>() == doctest::Approx(0.0));
}

TEST_CASE("fit_every: a node fits on every N-th training sample; full fits wait for the full pass") {
  // `vocab` learns from samples 0, 4, 8; `after` needs its output on every sample; `beside` could
  // fit in the first pass but waits for the second, so the first produces only 3 samples.
  const std::string yaml = R"(
pipeline: fit_every
sources:
  train: {type: test.counter, params: {count: 12}}
  test: {type: test.counter, params: {count: 2}}
nodes:
  vocab: {type: test.streaming_mean, fit_every: 4, inputs: {x: source.value}}
  words: {type: test.scale, params: {factor: 1}, inputs: {x: vocab.y}}
  after: {type: test.streaming_mean, inputs: {x: words.y}}
  beside: {type: test.mean_model, inputs: {x: source.value}}
  sum: {type: test.add, inputs: {a: after.y, b: beside.y}}
  collect: {type: test.collect, inputs: {x: sum.sum}}
)";
  for (int threads : {1, 2}) {
    CAPTURE(threads);
    TempDir tmp("homesight-exec-fit-every");
    RunOptions o = quiet_options(tmp / "run", tmp / "cache", threads);
    o.use_cache = false;
    const RunSummary s = run(pipeline(yaml), test_registry(), o);
    const Json& nodes = s.results["nodes"];
    CHECK(nodes["vocab"]["samples"] == 3);
    CHECK(nodes["vocab"]["mean"].get<double>() == doctest::Approx(4.0));  // (0 + 4 + 8) / 3
    CHECK(nodes["vocab"]["in_order"] == true);
    CHECK(nodes["after"]["samples"] == 12);
    CHECK(nodes["after"]["mean"].get<double>() == doctest::Approx(1.5));  // mean of 0..11, minus 4
    CHECK(nodes["beside"]["mean"].get<double>() == doctest::Approx(5.5));
    CHECK(calls(tmp / "run", "train") == 3 + 12);  // without the deferral: 12 + 12
  }
  // The subset is part of the state's identity: another fit_every is another model.
  TempDir tmp("homesight-exec-fit-every-key");
  RunOptions a = quiet_options(tmp / "a", tmp / "cache", 1);
  CHECK(run(pipeline(yaml), test_registry(), a).results["nodes"]["vocab"]["mean"].get<double>() ==
        doctest::Approx(4.0));
  std::string other = yaml;
  other.replace(other.find("fit_every: 4"), 12, "fit_every: 3");
  RunOptions b = quiet_options(tmp / "b", tmp / "cache", 1);
  const RunSummary t = run(pipeline(other), test_registry(), b);
  CHECK(profile_row(tmp / "b", "vocab")["state"] == "fit");
  CHECK(t.results["nodes"]["vocab"]["mean"].get<double>() == doctest::Approx(4.5));  // (0 + 3 + 6 + 9) / 4
  CHECK(profile_row(tmp / "b", "beside")["state"] == "cache");
}

TEST_CASE("a pass that fits on every N-th sample has two of those in flight on two threads") {
  // Samples 0, 10, 20, 30 are the only ones produced; each meets another inside `overlap` or
  // waits for one. Were the window counted in samples skipped or not (8 for two threads),
  // sample 10 could not start before sample 0 ended, and each would wait alone. (The run's two
  // samples meet too.)
  const std::string yaml = R"(
pipeline: fit_every_overlap
sources:
  train: {type: test.counter, params: {count: 40}}
  test: {type: test.counter, params: {count: 2}}
nodes:
  overlap: {type: test.overlap, params: {wait_ms: 3000}, inputs: {x: source.value}}
  vocab: {type: test.streaming_mean, fit_every: 10, inputs: {x: overlap.y}}
)";
  TempDir tmp("homesight-exec-fit-every-overlap");
  RunOptions o = quiet_options(tmp / "run", tmp / "cache", 2);
  o.use_cache = false;
  const RunSummary s = run(pipeline(yaml), test_registry(), o);
  const Json& vocab = s.results["nodes"]["vocab"];
  CHECK(vocab["samples"] == 4);
  CHECK(vocab["in_order"] == true);
  // The fitted mean: 2 when every produced sample met another.
  CHECK(vocab["mean"].get<double>() == doctest::Approx(2.0));
}

TEST_CASE("a fit pass stops early once every streaming node has enough samples") {
  const std::string yaml = R"(
pipeline: fit_enough
sources:
  train: {type: test.counter, params: {count: 200}}
  test: {type: test.counter, params: {count: 2}}
nodes:
  model: {type: test.streaming_mean, params: {enough: 3}, inputs: {x: source.value}}
  collect: {type: test.collect, inputs: {x: model.y}}
)";
  for (int threads : {1, 2}) {
    CAPTURE(threads);
    TempDir tmp("homesight-exec-fit-enough");
    RunOptions o = quiet_options(tmp / "run", tmp / "cache", threads);
    const RunSummary s = run(pipeline(yaml), test_registry(), o);
    CHECK(s.results["nodes"]["model"]["samples"] == 3);
    CHECK(s.results["nodes"]["model"]["mean"].get<double>() == doctest::Approx(1.0));
    CHECK_FALSE(s.results["interrupted"].get<bool>());
    CHECK(s.exit_code() == 0);
    // One thread reads exactly 3 training samples; two may have started a few more (the window).
    if (threads == 1)
      CHECK(calls(tmp / "run", "train") == 3);
    else
      CHECK(calls(tmp / "run", "train") < 3 + 10);
  }
}

TEST_CASE("a phase-aware node sees the fit pass, and the cache never gives the run what a fit pass made") {
  // The same source fits and runs, so every sample key is shared by both passes; `shifted` adds
  // 1000 only while fitting, and `scaled` below it is cached too.
  const char* yaml = R"(
pipeline: phases
sources:
  data: {type: test.counter, params: {count: 4}}
nodes:
  shifted: {type: test.fit_offset, inputs: {x: source.value}}
  scaled: {type: test.scale, inputs: {x: shifted.y}, params: {factor: 1}}
  model: {type: test.mean_model, inputs: {x: scaled.y}}
  collect: {type: test.collect, inputs: {x: scaled.y}}
  centred: {type: test.collect, inputs: {x: model.y}}
settings: {fit_source: data, run_source: data}
)";
  TempDir tmp("homesight-exec-fit-phase");
  for (const char* name : {"cold", "warm"}) {
    const RunSummary s = run(pipeline(yaml), test_registry(), quiet_options(tmp / name, tmp / "cache"));
    const Json& nodes = s.results["nodes"];
    CHECK(nodes["model"]["mean"].get<double>() == doctest::Approx(1001.5));  // mean of 1000..1003
    CHECK(nodes["collect"]["sum"].get<double>() == doctest::Approx(6.0));    // the run: 0..3
    CHECK(nodes["centred"]["sum"].get<double>() == doctest::Approx(6.0 - 4 * 1001.5));
  }
}
