# Step 1 (docs/plugin-authoring.md): ladder.hue_histogram on simulated views of single objects.
#   homesight --plugin-path build/lib/homesight/example-plugins run examples/authoring/pipelines/step1_hue.yaml \
#       --out out/ladder1 --tap hue.histograms
pipeline: ladder_step1
vars: {objects: 3, per_angle: 1}
sources:
  test: {type: io.simulator, params: {preset: offline, objects: "${objects}", per_angle: "${per_angle}"}}
nodes:
  segment: {type: segmentation.mask, inputs: {frame: source.frame}}
  hue:
    type: ladder.hue_histogram
    params: {bins: 16, min_saturation: 0.2}
    inputs: {frame: source.frame, segments: segment.segments}
