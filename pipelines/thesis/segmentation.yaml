# Thesis chapter 4, §4.4, Table 4.2: pixel-wise precision and recall of floor, wall and object
# and the time per frame of the geometric segmentation (§4.3, Table 4.1's parameters), against
# the same chain in stock PCL classes and PCL's organized multi-plane segmentation, on the
# simulator's segmentation scenes (each a new room, 3-8 objects, four lightings; docs/simulator.md).
#
#   homesight sweep pipelines/thesis/segmentation.yaml --grid test.seed=1 --out DIR
#   homesight run pipelines/thesis/segmentation.yaml --var scale=full       # 70 scenes
#
# pipelines/segmentation_eval.yaml is the same experiment on a dataset on disk (and also times
# the step-by-step chain of pipelines/include/segmentation.yaml).
pipeline: thesis_segmentation
doc: "Chapter 4: geometric segmentation vs. stock PCL vs. PCL organized, simulated scenes (Table 4.2)"

vars:
  scale: small
  # Scenes (-1: the scale's, 10 small / 70 full).
  scenes: -1

sources:
  test: {type: io.simulator, params: {preset: segmentation, scale: "${scale}", seed: 1, frames: "${scenes}"}}

settings:
  # §4.3.1: the floor is calibrated once over the scenes (the camera's mounting is the same).
  fit_source: test

nodes:
  floor:
    type: segmentation.calibrate_floor
    params: {mode: fit}
    inputs: {frame: source.frame}
  # §4.3: the method, with Table 4.1's parameters (the node's defaults).
  geometric:
    type: segmentation.geometric
    inputs: {frame: source.frame, plane: floor.plane}
  # The baselines on the same frames and calibration.
  pcl_stock:
    type: segmentation.pcl_stock
    inputs: {frame: source.frame, plane: floor.plane}
  pcl_organized:
    type: segmentation.pcl_organized
    inputs: {frame: source.frame, plane: floor.plane}
  # Table 4.2, one row per method.
  eval_geometric:
    type: eval.segmentation
    params: {method: geometric}
    inputs: {frame: source.frame, labels: geometric.labels, timing: [geometric.timing]}
  eval_pcl_stock:
    type: eval.segmentation
    params: {method: pcl_stock}
    inputs: {frame: source.frame, labels: pcl_stock.labels, timing: [pcl_stock.timing]}
  eval_pcl_organized:
    type: eval.segmentation
    params: {method: pcl_organized}
    inputs: {frame: source.frame, labels: pcl_organized.labels, timing: [pcl_organized.timing]}
