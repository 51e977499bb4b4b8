# Thesis chapter 6 (§6.2–6.4; Tables 6.1, 6.2, 6.3, A.1–A.12): the nearest-neighbour classifier
# with physically guided model selection, one per feature, fused by majority (§6.3.3) and, on the
# online tour, over views by sector (§6.3.4). As written, the thesis' selection (Table 6.3:
# squared chord, SPRH 5x5, opponent colour 16x16, transformed RGB 32); the thesis' grid is a sweep:
#
#   homesight sweep pipelines/thesis/knn.yaml --out DIR \
#       --grid sprh.angle_bins+sprh.distance_bins=3,4,5 --grid opp.bins=8,16 --grid trgb.bins=8,16,32 \
#       --grid knn_sprh.metric+knn_opp.metric+knn_trgb.metric=l2,chi2,jeffreys,squared_chord \
#       --zip test.preset=offline,online --zip test.seed=1,2 --zip test.objects=6,6
#   scripts/reproduce.sh                 # runs this sweep, then scripts/reproduce_tables.py
#
# 18 size combinations x 4 metrics x 2 test sets = 144 points. The points of one test set run as
# one plan (docs/sweeps.md): each frame is rendered and segmented once, each of the 8 feature
# sizes computed once, the 32 classifiers fitted in one pass over the training set. Segments,
# features and ground truth are cached: a refit (another metric) renders no training frame.
pipeline: thesis_knn
doc: "Chapter 6: nearest neighbour per feature, majority of three, sectors (Tables 6.1-6.3, A.1-A.12)"

vars:
  seed: 1
  # Objects learnt; the online room holds the first `objects` of the library (the same ones).
  objects: 6
  # §6.3.2, eq. 6.2: a view's threshold comes from its physical neighbours, views of the same
  # object and angle within 0.10 m of camera distance. 36 views per angle over 1-4 m lie
  # 0.086 m apart, so views have some (with the 5 views of the small preset every threshold is
  # 0 and every answer unknown: docs/classifiers.md).
  per_angle: 36
  # Offline test views per angle: held-out views of the training recording (view_seed below).
  test_per_angle: 4
  # Online tour frames (-1: the scale's, 40 small / 150 full).
  online_frames: -1
  scale: small

sources:
  # §3.3: every object alone, 6 viewing angles, 1-4 m.
  train: {type: io.simulator, params: {preset: offline, scale: "${scale}", seed: "${seed}", objects: "${objects}",
                                       per_angle: "${per_angle}"}}
  # The test set, swept: offline or online (the tour, §3.4).
  # The offline test: held-out views of the training's own recording (its room, light and object
  # placement; other sensor noise and pose jitter: view_seed), as the thesis tested on its offline
  # dataset's own 21,411 views. reproduce.sh zips test.seed=1,2: the online tour is seed 2's room.
  test:  {type: io.simulator, params: {preset: offline, scale: "${scale}", seed: "${seed}", view_seed: 2,
                                       objects: "${objects}",
                                       per_angle: "${test_per_angle}", frames: "${online_frames}"}}

nodes:
  # §4.3.1: the floor, calibrated on the training frames (the mounting is the same online).
  floor:
    type: segmentation.calibrate_floor
    params: {mode: fit}
    inputs: {frame: source.frame}
  # Chapter 4 with Table 4.1's defaults (max_distance 3 m, border_margin 0.10 m, max_voxels
  # 10,000) in both phases: far (> 3 m) and cropped training views are dropped, which keeps the
  # thresholds of eq. 6.2 tighter than demo.yaml's relaxed segmentation (docs/reproduce.md).
  segment: {type: segmentation.geometric, cache: true, inputs: {frame: source.frame, plane: floor.plane}}
  # What the classifiers learn besides histograms (§3.3: object, angle, distance; its segment).
  truth: {type: classifiers.ground_truth, inputs: {frame: source.frame, segments: segment.segments}}
  # §3.3.4: integral-image normals for SPRH, only on the tiles holding the candidates' points
  # (the whole-frame normals there, bit for bit).
  normals:
    type: segmentation.normals
    inputs: {frame: source.frame, segments: segment.segments}

  # §6.3.1: the three features of chapter 6. Swept sizes: SPRH 3x3, 4x4, 5x5 (angle x distance
  # bins, §5.3.4); opponent colour 8x8, 16x16; transformed RGB 8, 16, 32 per channel (§5.3.3).
  sprh:
    type: features.sprh
    params: {angle_bins: 5, distance_bins: 5}
    inputs: {frame: source.frame, segments: segment.segments, normals: normals.normals}
  opp:
    type: features.opponent_color
    params: {bins: 16}
    cache: true
    inputs: {frame: source.frame, segments: segment.segments}
  trgb:
    type: features.transformed_rgb
    params: {bins: 32}
    cache: true
    inputs: {frame: source.frame, segments: segment.segments}

  # §6.2-6.3: one classifier per feature (eq. 6.2-6.3, Algorithms 3-4, bounded search). Swept
  # metrics, the same for the three: L2, chi-square, Jeffreys, squared chord.
  knn_sprh:
    type: classifiers.knn
    params: {metric: squared_chord}
    inputs: {histograms: sprh.histograms, truth: truth.truth, segments: segment.segments}
  knn_opp:
    type: classifiers.knn
    params: {metric: squared_chord}
    inputs: {histograms: opp.histograms, truth: truth.truth, segments: segment.segments}
  knn_trgb:
    type: classifiers.knn
    params: {metric: squared_chord}
    inputs: {histograms: trgb.histograms, truth: truth.truth, segments: segment.segments}

  # §6.4.2, Table 6.1: each classifier alone (recall: the answer contains the right label).
  eval_sprh:
    type: eval.recognition
    inputs: {frame: source.frame, segments: segment.segments, scores: knn_sprh.scores}
  eval_opp:
    type: eval.recognition
    inputs: {frame: source.frame, segments: segment.segments, scores: knn_opp.scores}
  eval_trgb:
    type: eval.recognition
    inputs: {frame: source.frame, segments: segment.segments, scores: knn_trgb.scores}

  # §6.3.3, figure 6-4: majority of the three features (Tables 6.2, A.1-A.8); §6.3.4, figure
  # 6-5: the views fused by sector around each map object (12 sectors, 0.30 m association;
  # Tables 6.3, A.9-A.12).
  maj:
    type: fusion.majority
    inputs: {scores: [knn_sprh.scores, knn_opp.scores, knn_trgb.scores]}
  sec:
    type: multiview.sectors
    inputs: {frame: source.frame, segments: segment.segments, scores: maj.scores}
  eval:
    type: eval.recognition
    inputs: {frame: source.frame, segments: segment.segments, scores: maj.scores, map: sec.map,
             detections: sec.detections}
