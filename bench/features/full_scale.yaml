# The feature nodes of the full-scale reproduction on a moderate set (BENCHMARKS.md, "Features
# and metrics"): the full-scale offline views with one view per angle (312 frames of 52 objects),
# segmented as demo.yaml does (its relaxed limits, then the partial views it trains on, here in
# the run too: phase always) and as the thesis pipelines do (segmentation.geometric's defaults),
# then normals, SPRH 5 x 5 on both and the bag of SIFT words (vocabulary on every 10th frame, as
# scripts/reproduce.sh fits it) on the thesis' candidates. bench/features/ab.sh times two builds
# on it and compares the histograms they write.
pipeline: bench_features_full
doc: "Full-scale offline views, demo's and the thesis' segmentation, normals, SPRH, SIFT words"

vars:
  seed: 1
  objects: 52
  per_angle: 1

sources:
  train: {type: io.simulator, params: {preset: offline, scale: full, seed: "${seed}", objects: "${objects}",
                                       per_angle: "${per_angle}"}}

nodes:
  floor: {type: segmentation.calibrate_floor, params: {mode: fit}, inputs: {frame: source.frame}}
  # demo.yaml's candidates and the partial views it learns (sprh__p0 in the reproduction).
  segment:
    type: segmentation.geometric
    params: {max_distance: 4.5, border_margin: 0.0, max_voxels: 100000}
    inputs: {frame: source.frame, plane: floor.plane}
  parts:
    type: segmentation.partial_views
    params: {phase: always}
    inputs: {frame: source.frame, segments: segment.segments}
  normals: {type: segmentation.normals, inputs: {frame: source.frame, segments: parts.segments}}
  sprh:
    type: features.sprh
    params: {angle_bins: 5, distance_bins: 5}
    inputs: {frame: source.frame, segments: parts.segments, normals: normals.normals}
  # The thesis pipelines' candidates (knn.yaml, network.yaml).
  tsegment: {type: segmentation.geometric, inputs: {frame: source.frame, plane: floor.plane}}
  tnormals: {type: segmentation.normals, inputs: {frame: source.frame, segments: tsegment.segments}}
  tsprh:
    type: features.sprh
    params: {angle_bins: 5, distance_bins: 5}
    inputs: {frame: source.frame, segments: tsegment.segments, normals: tnormals.normals}
  sift:
    type: features.sift_bow
    params: {words: 100, max_descriptors: 20000}
    fit_every: 10
    inputs: {frame: source.frame, segments: tsegment.segments}

settings:
  fit_source: train
  run_source: train
