# Four SPRH nodes (three seeds of 5 x 5, one 3 x 3) on demo.yaml's segments and the partial views
# it trains on, over the 312 full-scale offline frames of bench/features/full_scale.yaml: the
# features plugin's share of a perf profile is then mostly SPRH (BENCHMARKS.md, "Features and
# metrics").
pipeline: bench_features_sprh4
doc: "Full-scale offline views, demo's segmentation and partial views, four SPRH nodes"

sources:
  train: {type: io.simulator, params: {preset: offline, scale: full, seed: 1, objects: 52, per_angle: 1}}

nodes:
  floor: {type: segmentation.calibrate_floor, params: {mode: fit}, inputs: {frame: source.frame}}
  segment:
    type: segmentation.geometric
    params: {max_distance: 4.5, border_margin: 0.0, max_voxels: 100000}
    inputs: {frame: source.frame, plane: floor.plane}
  parts: {type: segmentation.partial_views, params: {phase: always}, inputs: {frame: source.frame, segments: segment.segments}}
  normals: {type: segmentation.normals, inputs: {frame: source.frame, segments: parts.segments}}
  sprh0: {type: features.sprh, params: {angle_bins: 5, distance_bins: 5, seed: 0},
          inputs: {frame: source.frame, segments: parts.segments, normals: normals.normals}}
  sprh1: {type: features.sprh, params: {angle_bins: 5, distance_bins: 5, seed: 1},
          inputs: {frame: source.frame, segments: parts.segments, normals: normals.normals}}
  sprh2: {type: features.sprh, params: {angle_bins: 5, distance_bins: 5, seed: 2},
          inputs: {frame: source.frame, segments: parts.segments, normals: normals.normals}}
  sprh3: {type: features.sprh, params: {angle_bins: 3, distance_bins: 3, seed: 3},
          inputs: {frame: source.frame, segments: parts.segments, normals: normals.normals}}

settings:
  fit_source: train
  run_source: train
