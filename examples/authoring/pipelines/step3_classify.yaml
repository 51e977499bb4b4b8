# Steps 2 and 3 (docs/plugin-authoring.md): ladder.nearest_centroid, fitted on training views,
# measures its distances with the ladder_canberra metric; eval.recognition scores its answers
# on held-out views of the same objects.
#   homesight --plugin-path build/lib/homesight/example-plugins run examples/authoring/pipelines/step3_classify.yaml \
#       --out out/ladder3
pipeline: ladder_step3
vars: {objects: 4, per_angle: 2}
sources:
  train: {type: io.simulator, params: {preset: offline, objects: "${objects}", per_angle: "${per_angle}"}}
  test:  {type: io.simulator, params: {preset: offline, objects: "${objects}", per_angle: 1, view_seed: 2}}
nodes:
  segment: {type: segmentation.mask, inputs: {frame: source.frame}}
  hue: {type: ladder.hue_histogram, inputs: {frame: source.frame, segments: segment.segments}}
  classify:
    type: ladder.nearest_centroid
    params: {metric: ladder_canberra}
    inputs: {histograms: hue.histograms, frame: source.frame}
  rec: {type: eval.recognition, inputs: {frame: source.frame, segments: segment.segments, scores: classify.scores}}
