# Thesis chapter 5 (§5.3–5.6, Table 5.1): the feed-forward network on every combination of the
# four features of chapter 5 — bag of SIFT words (§5.3.1), hue weighted by saturation (§5.3.2),
# transformed RGB (§5.3.3) and SPRH (§5.3.4): 15 combinations — tested offline (held-out views
# of the training recording), on the online tour view by view, and fused by position (§5.5).
#
#   homesight sweep pipelines/thesis/network.yaml --zip test.preset=offline,online \
#       --zip test.seed=1,2 --zip test.objects=6,6 --out DIR   # online: the first `objects` of the library
# §5.6 protocol: two random 90/10 splits x two initialisations (folds 2, inits 2), the four
# softmax outputs averaged; a combination's histograms are concatenated. Every frame is rendered,
# segmented and described once for the 15 networks, trained in one pass over the training set;
# segments, features and ground truth are cached, so a retraining renders no training frame.
pipeline: thesis_network
doc: "Chapter 5: MLP on the 15 combinations of sift/trgb/hue/sprh, offline / online / multi-view (Table 5.1)"

vars:
  seed: 1
  scale: small
  objects: 6
  # 10 views per angle for a quick run; reproduce.sh's full scale learns chapter 6's 70.
  per_angle: 10
  test_per_angle: 4
  online_frames: -1
  folds: 2
  inits: 2
  # k-means of the SIFT vocabulary (§5.3.1) over at most this many descriptors, of every N-th view.
  sift_descriptors: 20000
  sift_every: 1

sources:
  train: {type: io.simulator, params: {preset: offline, scale: "${scale}", seed: "${seed}", objects: "${objects}",
                                       per_angle: "${per_angle}"}}
  # The offline test: held-out views of the training's own recording (its room, light and object
  # placement; other sensor noise and pose jitter: view_seed), as the thesis tested on its offline
  # dataset's own 21,411 views. reproduce.sh zips test.seed=1,2: the online tour is seed 2's room.
  test:  {type: io.simulator, params: {preset: offline, scale: "${scale}", seed: "${seed}", view_seed: 2,
                                       objects: "${objects}",
                                       per_angle: "${test_per_angle}", frames: "${online_frames}"}}

nodes:
  # §4.3.1 and chapter 4 (Table 4.1's defaults), as in pipelines/thesis/knn.yaml; the training
  # views' ground truth (§3.3); §3.3.4: normals for SPRH, on the candidates' tiles only.
  floor: {type: segmentation.calibrate_floor, params: {mode: fit}, inputs: {frame: source.frame}}
  segment: {type: segmentation.geometric, cache: true, inputs: {frame: source.frame, plane: floor.plane}}
  truth: {type: classifiers.ground_truth, inputs: {frame: source.frame, segments: segment.segments}}
  normals: {type: segmentation.normals, inputs: {frame: source.frame, segments: segment.segments}}

  # §5.3: the four features at the sizes of chapter 5.
  sift: {type: features.sift_bow, params: {words: 100, max_descriptors: "${sift_descriptors}"}, cache: true,
         fit_every: "${sift_every}", inputs: {frame: source.frame, segments: segment.segments}}
  trgb: {type: features.transformed_rgb, params: {bins: 16}, cache: true, inputs: {frame: source.frame, segments: segment.segments}}
  hue: {type: features.hue_saturation, params: {bins: 16}, cache: true, inputs: {frame: source.frame, segments: segment.segments}}
  sprh: {type: features.sprh, params: {angle_bins: 5, distance_bins: 5},
         inputs: {frame: source.frame, segments: segment.segments, normals: normals.normals}}

  # §5.4, §5.6: one network per combination (Table 5.1's rows), named by its features.
  mlp_sift: {type: classifiers.mlp, params: &protocol {folds: "${folds}", inits: "${inits}", seed: "${seed}"},
    inputs: {histograms: [sift.histograms], truth: truth.truth, segments: segment.segments}}
  mlp_trgb: {type: classifiers.mlp, params: *protocol,
    inputs: {histograms: [trgb.histograms], truth: truth.truth, segments: segment.segments}}
  mlp_hue: {type: classifiers.mlp, params: *protocol,
    inputs: {histograms: [hue.histograms], truth: truth.truth, segments: segment.segments}}
  mlp_sprh: {type: classifiers.mlp, params: *protocol,
    inputs: {histograms: [sprh.histograms], truth: truth.truth, segments: segment.segments}}
  mlp_sift_trgb: {type: classifiers.mlp, params: *protocol,
    inputs: {histograms: [sift.histograms, trgb.histograms], truth: truth.truth, segments: segment.segments}}
  mlp_sift_hue: {type: classifiers.mlp, params: *protocol,
    inputs: {histograms: [sift.histograms, hue.histograms], truth: truth.truth, segments: segment.segments}}
  mlp_sift_sprh: {type: classifiers.mlp, params: *protocol,
    inputs: {histograms: [sift.histograms, sprh.histograms], truth: truth.truth, segments: segment.segments}}
  mlp_trgb_hue: {type: classifiers.mlp, params: *protocol,
    inputs: {histograms: [trgb.histograms, hue.histograms], truth: truth.truth, segments: segment.segments}}
  mlp_trgb_sprh: {type: classifiers.mlp, params: *protocol,
    inputs: {histograms: [trgb.histograms, sprh.histograms], truth: truth.truth, segments: segment.segments}}
  mlp_hue_sprh: {type: classifiers.mlp, params: *protocol,
    inputs: {histograms: [hue.histograms, sprh.histograms], truth: truth.truth, segments: segment.segments}}
  mlp_sift_trgb_hue: {type: classifiers.mlp, params: *protocol,
    inputs: {histograms: [sift.histograms, trgb.histograms, hue.histograms], truth: truth.truth, segments: segment.segments}}
  mlp_sift_trgb_sprh: {type: classifiers.mlp, params: *protocol,
    inputs: {histograms: [sift.histograms, trgb.histograms, sprh.histograms], truth: truth.truth, segments: segment.segments}}
  mlp_sift_hue_sprh: {type: classifiers.mlp, params: *protocol,
    inputs: {histograms: [sift.histograms, hue.histograms, sprh.histograms], truth: truth.truth, segments: segment.segments}}
  mlp_trgb_hue_sprh: {type: classifiers.mlp, params: *protocol,
    inputs: {histograms: [trgb.histograms, hue.histograms, sprh.histograms], truth: truth.truth, segments: segment.segments}}
  mlp_sift_trgb_hue_sprh: {type: classifiers.mlp, params: *protocol,
    inputs: {histograms: [sift.histograms, trgb.histograms, hue.histograms, sprh.histograms], truth: truth.truth, segments: segment.segments}}

  # §5.5: each network's views of an object fused by position (0.30 m association, point-count
  # weights): pos_<features>.recall.multi_view is Table 5.1's multi-view rate.
  pos_sift: {type: multiview.position, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_sift.scores}}
  pos_trgb: {type: multiview.position, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_trgb.scores}}
  pos_hue: {type: multiview.position, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_hue.scores}}
  pos_sprh: {type: multiview.position, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_sprh.scores}}
  pos_sift_trgb: {type: multiview.position, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_sift_trgb.scores}}
  pos_sift_hue: {type: multiview.position, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_sift_hue.scores}}
  pos_sift_sprh: {type: multiview.position, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_sift_sprh.scores}}
  pos_trgb_hue: {type: multiview.position, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_trgb_hue.scores}}
  pos_trgb_sprh: {type: multiview.position, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_trgb_sprh.scores}}
  pos_hue_sprh: {type: multiview.position, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_hue_sprh.scores}}
  pos_sift_trgb_hue: {type: multiview.position, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_sift_trgb_hue.scores}}
  pos_sift_trgb_sprh: {type: multiview.position, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_sift_trgb_sprh.scores}}
  pos_sift_hue_sprh: {type: multiview.position, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_sift_hue_sprh.scores}}
  pos_trgb_hue_sprh: {type: multiview.position, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_trgb_hue_sprh.scores}}
  pos_sift_trgb_hue_sprh: {type: multiview.position, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_sift_trgb_hue_sprh.scores}}

  # §5.6: the share of views recognised (recall = accuracy for a softmax's single answer).
  eval_sift: {type: eval.recognition, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_sift.scores, map: pos_sift.map, detections: pos_sift.detections}}
  eval_trgb: {type: eval.recognition, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_trgb.scores, map: pos_trgb.map, detections: pos_trgb.detections}}
  eval_hue: {type: eval.recognition, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_hue.scores, map: pos_hue.map, detections: pos_hue.detections}}
  eval_sprh: {type: eval.recognition, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_sprh.scores, map: pos_sprh.map, detections: pos_sprh.detections}}
  eval_sift_trgb: {type: eval.recognition, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_sift_trgb.scores, map: pos_sift_trgb.map, detections: pos_sift_trgb.detections}}
  eval_sift_hue: {type: eval.recognition, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_sift_hue.scores, map: pos_sift_hue.map, detections: pos_sift_hue.detections}}
  eval_sift_sprh: {type: eval.recognition, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_sift_sprh.scores, map: pos_sift_sprh.map, detections: pos_sift_sprh.detections}}
  eval_trgb_hue: {type: eval.recognition, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_trgb_hue.scores, map: pos_trgb_hue.map, detections: pos_trgb_hue.detections}}
  eval_trgb_sprh: {type: eval.recognition, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_trgb_sprh.scores, map: pos_trgb_sprh.map, detections: pos_trgb_sprh.detections}}
  eval_hue_sprh: {type: eval.recognition, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_hue_sprh.scores, map: pos_hue_sprh.map, detections: pos_hue_sprh.detections}}
  eval_sift_trgb_hue: {type: eval.recognition, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_sift_trgb_hue.scores, map: pos_sift_trgb_hue.map, detections: pos_sift_trgb_hue.detections}}
  eval_sift_trgb_sprh: {type: eval.recognition, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_sift_trgb_sprh.scores, map: pos_sift_trgb_sprh.map, detections: pos_sift_trgb_sprh.detections}}
  eval_sift_hue_sprh: {type: eval.recognition, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_sift_hue_sprh.scores, map: pos_sift_hue_sprh.map, detections: pos_sift_hue_sprh.detections}}
  eval_trgb_hue_sprh: {type: eval.recognition, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_trgb_hue_sprh.scores, map: pos_trgb_hue_sprh.map, detections: pos_trgb_hue_sprh.detections}}
  eval_sift_trgb_hue_sprh: {type: eval.recognition, inputs: {frame: source.frame, segments: segment.segments, scores: mlp_sift_trgb_hue_sprh.scores, map: pos_sift_trgb_hue_sprh.map, detections: pos_sift_trgb_hue_sprh.detections}}
