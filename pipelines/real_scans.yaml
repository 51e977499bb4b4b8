# The real Kinect scans in ../shared/data/real/pcl, segmented into object
# candidates by the geometric indoor segmentation of thesis chapter 4, with a scene
# interpretation picture per scan (figure 4-5: red floor, blue walls, green candidates).
#
#   build/bin/homesight run pipelines/real_scans.yaml --out runs/real_scans
#   build/bin/homesight run pipelines/real_scans.yaml --tap segment.segments --out runs/real_scans
#
# Pictures go to the run directory's artifacts/pictures/; results.json says, per node, what
# it found. The scans' mounting is unknown, so the floor is found in each frame (`auto`).
pipeline: real_scans
doc: "Real Kinect scans -> geometric segmentation -> object candidates and scene pictures"

vars:
  scans: "${pipeline_dir}/../../shared/data/real/pcl"

sources:
  test:
    type: io.pcd
    params: {path: "${scans}"}
  train:
    type: io.pcd
    params: {path: "${scans}"}

nodes:
  floor:
    type: segmentation.calibrate_floor
    params: {mode: auto}
    inputs: {frame: source.frame}
  segment:
    type: segmentation.geometric
    inputs: {frame: source.frame, plane: floor.plane}
  pictures:
    type: eval.scene_picture
    params: {style: interpretation}
    inputs: {labels: segment.labels, segments: segment.segments}
