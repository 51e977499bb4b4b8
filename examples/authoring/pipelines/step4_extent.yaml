# Step 4 (docs/plugin-authoring.md): ladder.extent makes a ladder.Extents per frame (cached on
# disk: its type has a binary form); ladder.size_filter reads it and drops oversized candidates.
#   homesight --plugin-path build/lib/homesight/example-plugins run examples/authoring/pipelines/step4_extent.yaml \
#       --out out/ladder4 --tap extent.extents
pipeline: ladder_step4
vars: {objects: 3, per_angle: 1}
sources:
  test: {type: io.simulator, params: {preset: offline, objects: "${objects}", per_angle: "${per_angle}"}}
nodes:
  segment: {type: segmentation.mask, inputs: {frame: source.frame}}
  extent: {type: ladder.extent, inputs: {frame: source.frame, segments: segment.segments}}
  filter:
    type: ladder.size_filter
    params: {max_size: 2.0}
    inputs: {segments: segment.segments, extents: extent.extents}
  hue: {type: ladder.hue_histogram, inputs: {frame: source.frame, segments: filter.segments}}
