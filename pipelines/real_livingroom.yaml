# Five real Kinect views of a living/dining room with their camera poses (slambook ch5 joinMap,
# ../shared/data/real): each view is segmented into object candidates with the floor found in the
# frame itself (the mounting is unknown), the candidates are placed in the map by the camera
# poses and associated across views (thesis §5.5: 30 cm on the floor), and the semantic map
# shows the objects found. Nothing is labelled (no model of this room's objects exists), so the
# map objects are unnamed: what this shows is that the armchair, the sofa and the chairs each
# become one map object seen from several views, not one per view.
#
#   build/bin/homesight run pipelines/real_livingroom.yaml --out runs/livingroom
#
# artifacts/map/semantic_map.{json,svg,png}; results.json `views.objects` = map objects.
pipeline: real_livingroom
doc: "Real RGB-D views with poses -> auto floor -> geometric segmentation -> association in the map -> semantic map"

vars:
  room: "${pipeline_dir}/../../shared/data/real/slambook/ch5/joinMap"

sources:
  test:
    type: io.rgbd
    # The sequence's own intrinsics (MANIFEST.md); depth in millimetres.
    params: {path: "${room}", layout: slambook, fx: 518.0, fy: 519.0, cx: 325.5, cy: 253.5}

nodes:
  # §4.3.1, `auto`: the largest plane within 45° of the camera's up axis, the lowest of those.
  floor:
    type: segmentation.calibrate_floor
    params: {mode: auto}
    inputs: {frame: source.frame}
  # Chapter 4. The room is furnished wall to wall, so the distance filter is wider than Table
  # 4.1's 3 m, and candidates touching the image border are kept (the armchair fills view 5).
  segment:
    type: segmentation.geometric
    params: {max_distance: 4.0, border_margin: 0.0, max_voxels: 100000}
    inputs: {frame: source.frame, plane: floor.plane}
  # The poses are camera-to-world in the first camera's optical frame; the multi-view nodes
  # associate on the floor, so the map frame must stand on it.
  level:
    type: map.align_to_floor
    inputs: {frame: source.frame, plane: floor.plane}
  # §5.5: a candidate joins the nearest map object within 30 cm on the floor, else founds one.
  views:
    type: multiview.position
    inputs: {frame: level.frame, segments: segment.segments}
  # Figure 1-2, unlabelled.
  map:
    type: map.semantic
    params: {title: "slambook living room: candidates associated across five views"}
    inputs: {frame: level.frame, map: views.map, decisions: views.decisions, segments: segment.segments}

settings:
  fit_source: test
  run_source: test
