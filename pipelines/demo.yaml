# The homesight demo (scripts/demo.sh, the README's first command): a robot learns the objects of
# a small simulated home from views of each object alone, then tours the home, recognises what it
# sees view by view, fuses the views of each object by where it stands in the map and draws the
# owner a semantic map (thesis figure 1-2).
#
#   scripts/demo.sh                                            # builds, runs this, writes out/demo/
#   build/bin/homesight run pipelines/demo.yaml --out out/demo --threads 2
#
# Recognition is the thesis' best online configuration (§6.4, Tables A.5–A.12): one nearest-
# neighbour classifier per feature with the squared-chord distance on SPRH 5x5, opponent colour
# 16x16 and transformed RGB 32, fused per view, then by sector around each object (§6.3.4,
# figure 6-5). One change from the thesis: its 0/1 answers fused by majority (§6.3.3) tie on 95 %
# of this home's views (strict recall 0 %: large thresholds admit many objects), so each knn
# grades the objects it admits (`scoring: margin`) and the answers are averaged (`fusion.mean`):
# strict recall 47 %, no ties (docs/classifiers.md, "Scoring"). pipelines/thesis/ keeps the
# thesis' scoring and vote. Both data sets are rendered on the fly by the simulator (thesis §3.3-3.4):
# training = every object of the home alone, 6 viewing angles, `per_angle` views from 1 to 4 m;
# test = the robot's tour of the home (warm sunlight, back-light, occlusions, fast turns).
pipeline: demo
doc: "Simulated home: train nearest neighbours on offline views, tour the home, fuse views by sector, semantic map"

vars:
  seed: 1
  # The online home of the small scale holds the first 8 objects of the library; two more are
  # learnt that the home does not hold, so a wrong answer has somewhere to go.
  objects: 10
  # 36 views per object and angle lie 0.086 m apart in camera distance: every view has physical
  # neighbours within 0.10 m (eq. 6.2), so every model gets a threshold (docs/classifiers.md).
  per_angle: 36

sources:
  train: {type: io.simulator, params: {preset: offline, scale: small, seed: "${seed}", objects: "${objects}",
                                       per_angle: "${per_angle}"}}
  test:  {type: io.simulator, params: {preset: online, scale: small, seed: "${seed}"}}

nodes:
  # §4.3.1: the floor, calibrated on the first training frames (the mounting is the same).
  floor:
    type: segmentation.calibrate_floor
    params: {mode: fit}
    inputs: {frame: source.frame}
  # Chapter 4 with wider limits than Table 4.1's: the training views run from 1 to 4 m and the
  # close views of big objects fill the image (see pipelines/multiview_online.yaml).
  segment:
    type: segmentation.geometric
    params: {max_distance: 4.5, border_margin: 0.0, max_voxels: 100000}
    inputs: {frame: source.frame, plane: floor.plane}

  # §3.3.4: integral-image normals for the shape feature, only on the tiles holding the
  # candidates' points (the whole-frame normals there, bit for bit; estimating them on each
  # candidate instead costs ~100 ms per candidate, BENCHMARKS.md).
  normals:
    type: segmentation.normals
    inputs: {frame: source.frame, segments: segment.segments}
  # §5.3: one shape and two colour histograms per candidate, the sizes of Table 6.3.
  sprh:
    type: features.sprh
    params: {angle_bins: 5, distance_bins: 5}
    inputs: {frame: source.frame, segments: segment.segments, normals: normals.normals}
  opponent_color:
    type: features.opponent_color
    params: {bins: 16}
    inputs: {frame: source.frame, segments: segment.segments}
  transformed_rgb:
    type: features.transformed_rgb
    params: {bins: 32}
    inputs: {frame: source.frame, segments: segment.segments}

  # §6.2-6.3: a nearest-neighbour classifier per feature, squared chord (its default).
  knn_sprh:
    type: classifiers.knn
    params: {metric: squared_chord, scoring: margin}
    inputs: {histograms: sprh.histograms, frame: source.frame, segments: segment.segments}
  knn_opponent_color:
    type: classifiers.knn
    params: {metric: squared_chord, scoring: margin}
    inputs: {histograms: opponent_color.histograms, frame: source.frame, segments: segment.segments}
  knn_transformed_rgb:
    type: classifiers.knn
    params: {metric: squared_chord, scoring: margin}
    inputs: {histograms: transformed_rgb.histograms, frame: source.frame, segments: segment.segments}
  # §6.3.3 fuses the three answers by majority vote (figure 6-4); graded answers are averaged.
  fused:
    type: fusion.mean
    inputs: {scores: [knn_sprh.scores, knn_opponent_color.scores, knn_transformed_rgb.scores]}

  # §6.3.4, figure 6-5: the views of one object are associated by position (30 cm), then each
  # of 12 sectors around it gets one vote, so a robot that stops in front of it cannot outvote.
  sectors:
    type: multiview.sectors
    inputs: {frame: source.frame, segments: segment.segments, scores: fused.scores}

  # §3.5, §6.4.2: recall (single view and multi-view), ties, precision/recall, confusion matrix.
  recognition:
    type: eval.recognition
    inputs: {frame: source.frame, segments: segment.segments, scores: fused.scores,
             map: sectors.map, detections: sectors.detections}
  # Figure 1-2: artifacts/map/semantic_map.{json,svg,png}.
  map:
    type: map.semantic
    params: {title: "homesight demo: the simulated home"}
    inputs: {frame: source.frame, map: sectors.map, decisions: sectors.decisions, segments: segment.segments}

settings:
  fit_source: train
  run_source: test
