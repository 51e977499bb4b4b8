# The homesight demo (scripts/demo.sh, the README's first command): a robot learns the objects of
# a small simulated home from views of each object alone, then tours the home, recognises what it
# sees view by view, fuses the views of each object by where it stands in the map and draws the
# owner a semantic map (thesis figure 1-2).
#
#   scripts/demo.sh                                            # builds, runs this, writes out/demo/
#   build/bin/homesight run pipelines/demo.yaml --out out/demo --threads 2
#
# Recognition: SPRH 5x5 (§5.3.4) and a nearest-neighbour classifier over every training view (and
# copies of it cut by the image border, as the tour sees near objects) that answers only when
# the nearest object is clearly nearer than the next (`scoring: ratio`); where shape cannot
# decide (objects of one shape in several colours), opponent colour picks among shape's 3
# nearest objects (figure 6-3's argument), unless shape finds the view unlike every object
# (then unknown). Then the views of each object are fused by
# sector around it (§6.3.4, figure 6-5). Not the thesis' majority of three features: measured on
# this home (docs/recognition-quality.md), colour's own nearest neighbours are wrong on most tour
# views (the tour's warm, dim, back-lit light moves them) and outvote shape; the thesis' online
# results show the same (Table 5.1: SPRH 65 %, colour 16–26 %).
# pipelines/thesis/ keeps the thesis' configuration. Both data sets are rendered on the fly by the
# simulator (thesis §3.3-3.4): training = every object of the home alone, 6 viewing angles,
# `per_angle` views from 1 to 4 m; test = the robot's tour of the home.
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
  # full: the 23-object room of 150 frames (then learn all 52 objects: --var objects=52;
  # docs/recognition-quality.md measures it so).
  scale: small

sources:
  train: {type: io.simulator, params: {preset: offline, scale: "${scale}", seed: "${seed}", objects: "${objects}",
                                       per_angle: "${per_angle}"}}
  test:  {type: io.simulator, params: {preset: online, scale: "${scale}", seed: "${seed}"}}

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

  # Thesis §7.2: walls found on the floor map built from the whole tour; candidates lying on one
  # (pieces of wall, doors, cupboards flush with a wall) are dropped before the features.
  walls:
    type: map.walls
    inputs: {frame: source.frame, segments: segment.segments, plane: floor.plane}

  # While training only: each training view is followed by copies of it cut as the image's left
  # and right border would cut it (half and 0.7 of its width kept), so cut tour views of big or
  # near objects have near training views (docs/recognition-quality.md). Shape learns them;
  # colour does not need them (a cut view's colour histogram is its whole view's). The run's
  # candidates pass unchanged.
  parts:
    type: segmentation.partial_views
    inputs: {frame: source.frame, segments: walls.segments}

  # §3.3.4: integral-image normals for the shape feature, only on the tiles holding the
  # candidates' points (the whole-frame normals there, bit for bit; estimating them on each
  # candidate instead costs ~100 ms per candidate, BENCHMARKS.md).
  normals:
    type: segmentation.normals
    inputs: {frame: source.frame, segments: parts.segments}
  # What the classifiers learn besides histograms (§3.3: the object, its angle and distance, its
  # segment), over the segments each classifier reads. Not cached here: map.walls is ordered (its
  # walls grow frame by frame), so nothing after it is, and a refit renders the training set.
  truth_parts:
    type: classifiers.ground_truth
    inputs: {frame: source.frame, segments: parts.segments}
  truth_walls:
    type: classifiers.ground_truth
    inputs: {frame: source.frame, segments: walls.segments}
  # §5.3.4: the surflet-pair-relation histogram, 5 angle and 5 distance bins (Table 6.3).
  sprh:
    type: features.sprh
    params: {angle_bins: 5, distance_bins: 5}
    inputs: {frame: source.frame, segments: parts.segments, normals: normals.normals}

  # §6.2: nearest neighbour over every training view (squared chord); the answer is the nearest
  # view's object when the nearest view of any other object is at least 1/0.8 times farther
  # (Lowe 2004's ratio). Its `nearest` output, from the same scan: shape's 3 nearest objects,
  # when the same ratio sets a few nearest objects apart from the rest (`nearest_gap`); none
  # for a view unlike every object, which then stays unknown.
  knn_sprh:
    type: classifiers.knn
    params: {metric: squared_chord, selection: all, scoring: ratio, ratio: 0.8, nearest_labels: 3, nearest_gap: 0.8}
    inputs: {histograms: sprh.histograms, truth: truth_parts.truth, segments: parts.segments}

  # Figure 6-3's argument: shape tells a chair from a sofa, colour a red chair from a blue one.
  # Shape's 3 nearest objects are the candidates; colour picks the nearest of them (opponent
  # colour 16x16 ranks every object; fusion.veto keeps only shape's candidates).
  opponent_color:
    type: features.opponent_color
    params: {bins: 16}
    inputs: {frame: source.frame, segments: walls.segments}
  knn_opponent_color:
    type: classifiers.knn
    params: {metric: squared_chord, selection: all, scoring: nearest_labels, nearest_labels: 100000}
    inputs: {histograms: opponent_color.histograms, truth: truth_walls.truth, segments: walls.segments}
  colour_among_shape:
    type: fusion.veto
    inputs: {scores: [knn_opponent_color.scores, knn_sprh.nearest]}
  # Shape's own answer where it has one (weight 2 outweighs the colour pick), else colour's pick.
  answer:
    type: fusion.mean
    params: {weights: [2, 1]}
    inputs: {scores: [knn_sprh.scores, colour_among_shape.scores]}

  # §6.3.4, figure 6-5: the views of one object are associated by position (30 cm), then each
  # of 12 sectors around it gets one vote, so a robot that stops in front of it cannot outvote.
  # An object seen in one view only stays unknown: it may be a segmentation artefact.
  sectors:
    type: multiview.sectors
    params: {min_views: 2}
    inputs: {frame: source.frame, segments: walls.segments, scores: answer.scores}

  # §3.5, §6.4.2: recall (single view and multi-view), ties, precision/recall, confusion matrix.
  recognition:
    type: eval.recognition
    inputs: {frame: source.frame, segments: walls.segments, scores: answer.scores,
             map: sectors.map, detections: sectors.detections}
  # Figure 1-2: artifacts/map/semantic_map.{json,svg,png}.
  map:
    type: map.semantic
    params: {title: "homesight demo: the simulated home"}
    inputs: {frame: source.frame, map: sectors.map, decisions: sectors.decisions, segments: walls.segments}

settings:
  fit_source: train
  run_source: test
