#include "nodes/table41.h"

namespace homesight::seg {

void declare_distance(Contract& c) {
  const DistanceSettings d;
  c.param_float("max_distance", d.max_distance,
                "points farther than this along the optical axis (z) are dropped: Kinect depth noise grows with "
                "distance (Table 4.1, §4.3.2)")
      .unit("m")
      .min(0.0);
}

void declare_normals(Contract& c) {
  const NormalSettings d;
  c.param_float("depth_change_factor", d.depth_change_factor,
                "differences across a depth step larger than 2·factor·(z+1) per pixel are left out of the normals "
                "(Table 4.1, §3.3.4)")
      .min(0.0);
  c.param_float("normal_smoothing", d.smoothing,
                "side of the window over which the 3-D gradients are averaged (Table 4.1, §3.3.4)")
      .unit("px")
      .range(1.0, 100.0);
}

void declare_floor(Contract& c) {
  const FloorSettings d;
  c.param_float("floor_band", d.band,
                "points this close to the calibrated floor plane may re-estimate it (Table 4.1, Algorithm 1, §4.3.3)")
      .unit("m")
      .min(0.0);
  c.param_float("floor_normal_dot", d.normal_dot,
                "...and must have normal · floor normal above this (Table 4.1, Algorithm 1)")
      .range(-1.0, 1.0);
  c.param_int("floor_min_points", d.min_points,
              "the plane is re-estimated by PCA only from more than this many such points, else the calibrated "
              "plane is kept (Table 4.1, Algorithm 1)")
      .min(0);
  c.param_float("floor_margin", d.margin,
                "points below the floor or at most this high above it are floor (Table 4.1, Algorithm 1)")
      .unit("m");
  c.param_float("max_height", d.max_height,
                "points higher than this above the floor are removed (Table 4.1, Algorithm 1)")
      .unit("m");
}

void declare_walls(Contract& c) {
  const WallSettings d;
  c.param_float("wall_threshold", d.threshold,
                "RANSAC inlier distance of the wall planes (Table 4.1, Algorithm 2, §4.3.3)")
      .unit("m")
      .min(0.0);
  c.param_int("wall_min_points", d.min_points,
              "a plane must have more inliers than this to leave the temporary cloud (Table 4.1, Algorithm 2)")
      .min(0);
  c.param_float(
       "wall_max_dot", d.max_dot,
       "a large plane with |normal · floor normal| below this is a wall and is removed (Table 4.1, Algorithm 2)")
      .range(0.0, 1.0);
  c.param_float(
       "wall_max_behind", d.max_behind,
       "a vertical plane with more than this share of its inlier count seen beyond it (by 2 × wall_threshold) is "
       "an object's face, not a wall (not in the thesis: nothing is seen through a wall; 1 = Algorithm 2 as printed)")
      .range(0.0, 1.0);
  c.param_int("wall_max_planes", d.max_planes,
              "at most this many large planes are taken out (not in the thesis: a bound on the loop)")
      .range(0, 100);
  c.param_int("ransac_iterations", d.iterations,
              "RANSAC hypotheses per plane at most, with PCL's adaptive stop at probability 0.99 (not in Table 4.1)")
      .range(1, 100000);
  c.param_int("ransac_score_sample", d.score_sample,
              "each hypothesis is scored on this many random points, the winner on all (not in Table 4.1; 0 = all)")
      .range(0, 10000000);
  c.param_int("seed", (long long)d.seed, "seed of the RANSAC generator").min(0);
}

void declare_voxels(Contract& c) {
  const VoxelSettings d;
  c.param_float("voxel_size", d.leaf, "side of the voxel grid's cubes (Table 4.1, §4.3.4)").unit("m").min(1e-4);
}

void declare_cluster(Contract& c) {
  const ClusterSettings d;
  c.param_float("cluster_tolerance", d.tolerance,
                "floor-projected voxels closer than this belong to one candidate (Table 4.1, §4.3.5)")
      .unit("m")
      .min(1e-4);
}

void declare_reject(Contract& c) {
  const RejectSettings d;
  c.param_int("min_voxels", d.min_voxels, "candidates with fewer voxels are rejected (Table 4.1, §4.3.6)").min(0);
  c.param_int("max_voxels", d.max_voxels, "candidates with more voxels are rejected (Table 4.1, §4.3.6)").min(0);
  c.param_float("border_margin", d.border_margin,
                "candidates with a point closer than this to the field of view's border are rejected; the distance is "
                "the perpendicular one from the point to the nearest side plane of the viewing frustum (the planes "
                "through the optical centre and the image's outer edges), so it is metric at the point's depth "
                "(Table 4.1, §4.3.6). Skipped, with a warning, for unorganized clouds")
      .unit("m")
      .min(0.0);
}

void declare_all(Contract& c) {
  declare_distance(c);
  declare_normals(c);
  declare_floor(c);
  declare_walls(c);
  declare_voxels(c);
  declare_cluster(c);
  declare_reject(c);
}

DistanceSettings read_distance(const Params& p) { return {p.number("max_distance")}; }

NormalSettings read_normals(const Params& p) { return {p.number("depth_change_factor"), p.number("normal_smoothing")}; }

FloorSettings read_floor(const Params& p) {
  FloorSettings s;
  s.band = p.number("floor_band");
  s.normal_dot = p.number("floor_normal_dot");
  s.min_points = p.integer("floor_min_points");
  s.margin = p.number("floor_margin");
  s.max_height = p.number("max_height");
  return s;
}

WallSettings read_walls(const Params& p) {
  WallSettings s;
  s.threshold = p.number("wall_threshold");
  s.min_points = p.integer("wall_min_points");
  s.max_dot = p.number("wall_max_dot");
  s.max_behind = p.number("wall_max_behind");
  s.max_planes = int(p.integer("wall_max_planes"));
  s.iterations = int(p.integer("ransac_iterations"));
  s.score_sample = int(p.integer("ransac_score_sample"));
  s.seed = std::uint64_t(p.integer("seed"));
  return s;
}

VoxelSettings read_voxels(const Params& p) { return {p.number("voxel_size")}; }
ClusterSettings read_cluster(const Params& p) { return {p.number("cluster_tolerance")}; }

RejectSettings read_reject(const Params& p) {
  RejectSettings s;
  s.min_voxels = p.integer("min_voxels");
  s.max_voxels = p.integer("max_voxels");
  s.border_margin = p.number("border_margin");
  return s;
}

GeometricSettings read_all(const Params& p) {
  return {read_distance(p), read_normals(p), read_floor(p), read_walls(p),
          read_voxels(p),   read_cluster(p), read_reject(p)};
}

}  // namespace homesight::seg
