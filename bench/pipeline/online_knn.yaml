# bench/pipeline: the online nearest-neighbour pipeline of pipelines/demo.yaml (segmentation, three
# features, three searches, majority, multi-view by sector, recognition measures), without the
# map picture, so that bench/pipeline/run.sh can time it per frame (results.json `timing`) with
# the fast nodes and with the stock-PCL segmentation and exact-scan search. Run that script.
pipeline: bench_online_knn
doc: "bench/pipeline: per-frame time of the online nearest-neighbour pipeline, fast nodes or stock PCL + exact scan"

vars:
  seed: 1
  # The online home of the small scale holds the first 8 objects of the library; two more are
  # learnt that the home does not hold, so a wrong answer has somewhere to go.
  objects: 10
  # 36 views per object and angle lie 0.086 m apart in camera distance: every view has physical
  # neighbours within 0.10 m (eq. 6.2), so every model gets a threshold (docs/classifiers.md).
  per_angle: 36
  # The two variants bench/pipeline/run.sh measures in one go.
  segmenter: segmentation.geometric   # or segmentation.pcl_stock (the thesis' stock PCL chain)
  search: auto                        # or scan (exact comparison with every model)
  frames: 120                         # frames of the robot's tour that are timed

sources:
  train: {type: io.simulator, params: {preset: offline, scale: small, seed: "${seed}", objects: "${objects}",
                                       per_angle: "${per_angle}"}}
  test:  {type: io.simulator, params: {preset: online, scale: small, seed: "${seed}", frames: "${frames}"}}

nodes:
  # §4.3.1: the floor, calibrated on the first training frames (the mounting is the same).
  floor:
    type: segmentation.calibrate_floor
    params: {mode: fit}
    inputs: {frame: source.frame}
  # Chapter 4 with wider limits than Table 4.1's: the training views run from 1 to 4 m and the
  # close views of big objects fill the image (see pipelines/multiview_online.yaml).
  segment:
    type: "${segmenter}"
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
    params: {metric: squared_chord, search: "${search}"}
    inputs: {histograms: sprh.histograms, frame: source.frame, segments: segment.segments}
  knn_opponent_color:
    type: classifiers.knn
    params: {metric: squared_chord, search: "${search}"}
    inputs: {histograms: opponent_color.histograms, frame: source.frame, segments: segment.segments}
  knn_transformed_rgb:
    type: classifiers.knn
    params: {metric: squared_chord, search: "${search}"}
    inputs: {histograms: transformed_rgb.histograms, frame: source.frame, segments: segment.segments}
  # §6.3.3, figure 6-4: majority vote over the three answers.
  majority:
    type: fusion.majority
    inputs: {scores: [knn_sprh.scores, knn_opponent_color.scores, knn_transformed_rgb.scores]}

  # §6.3.4, figure 6-5: the views of one object are associated by position (30 cm), then each
  # of 12 sectors around it gets one vote, so a robot that stops in front of it cannot outvote.
  sectors:
    type: multiview.sectors
    inputs: {frame: source.frame, segments: segment.segments, scores: majority.scores}

  # §3.5, §6.4.2: recall (single view and multi-view), ties, precision/recall, confusion matrix.
  recognition:
    type: eval.recognition
    inputs: {frame: source.frame, segments: segment.segments, scores: majority.scores,
             map: sectors.map, detections: sectors.detections}
settings:
  fit_source: train
  run_source: test
