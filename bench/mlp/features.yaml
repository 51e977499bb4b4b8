# bench/mlp: the training set of pipelines/thesis/network.yaml's largest network (all four
# features: sift + trgb + hue + sprh), written once by classifiers.mlp's `export` so that
# bench_mlp can time the §5.6 protocol's training on it, with the offline test's labelled views
# (appended to <export>.test) to measure its recall. The sources and nodes up to the network are
# network.yaml's (keep them in step); its network and evaluation give the capture's own
# recall. bench/mlp/run.sh runs it at full scale.
pipeline: bench_mlp_features
doc: "network.yaml's training features (sift/trgb/hue/sprh), exported as classifiers.mlp's training rows"

vars:
  seed: 1
  scale: small
  objects: 6
  per_angle: 10
  test_per_angle: 4
  sift_descriptors: 20000
  export: training_set.bin

sources:
  train: {type: io.simulator, params: {preset: offline, scale: "${scale}", seed: "${seed}", objects: "${objects}",
                                       per_angle: "${per_angle}"}}
  test: {type: io.simulator, params: {preset: offline, scale: "${scale}", seed: "${seed}", view_seed: 2,
                                      objects: "${objects}", per_angle: "${test_per_angle}"}}

nodes:
  floor: {type: segmentation.calibrate_floor, params: {mode: fit}, inputs: {frame: source.frame}}
  segment: {type: segmentation.geometric, cache: true, inputs: {frame: source.frame, plane: floor.plane}}
  normals: {type: segmentation.normals, inputs: {frame: source.frame, segments: segment.segments}}
  sift: {type: features.sift_bow, params: {words: 100, max_descriptors: "${sift_descriptors}"},
         inputs: {frame: source.frame, segments: segment.segments}}
  trgb: {type: features.transformed_rgb, params: {bins: 16}, inputs: {frame: source.frame, segments: segment.segments}}
  hue: {type: features.hue_saturation, params: {bins: 16}, inputs: {frame: source.frame, segments: segment.segments}}
  sprh: {type: features.sprh, params: {angle_bins: 5, distance_bins: 5},
         inputs: {frame: source.frame, segments: segment.segments, normals: normals.normals}}
  mlp_sift_trgb_hue_sprh: {type: classifiers.mlp, params: {folds: 2, inits: 2, seed: "${seed}", max_epochs: 1,
                                                           export: "${export}"},
    inputs: {histograms: [sift.histograms, trgb.histograms, hue.histograms, sprh.histograms], frame: source.frame,
             segments: segment.segments}}
