// The Kinect v1 model as node parameters: every number of the sensor can be overridden from a
// pipeline, so a pipeline can model another sensor or mounting (docs/simulator.md).
#include "nodes/simulator_nodes.h"

namespace homesight::io::sim {

void declare_sensor_params(Contract& c) {
  const SensorModel d;
  c.param_int("width", d.intrinsics.width, "image width (Kinect v1: 640)").range(16, 4096).unit("px");
  c.param_int("height", d.intrinsics.height, "image height (Kinect v1: 480)").range(16, 4096).unit("px");
  c.param_float("fx", d.intrinsics.fx, "focal length, x (Kinect v1: 525, thesis §3.2)").min(1).unit("px");
  c.param_float("fy", d.intrinsics.fy, "focal length, y (Kinect v1: 525)").min(1).unit("px");
  c.param_float("cx", d.intrinsics.cx, "principal point, x (Kinect v1: 319.5)").unit("px");
  c.param_float("cy", d.intrinsics.cy, "principal point, y (Kinect v1: 239.5)").unit("px");
  c.param_float("min_depth", d.min_depth, "nearest valid depth; nearer is NaN (Kinect v1: 0.8)").min(0).unit("m");
  c.param_float("max_depth", d.max_depth, "farthest valid depth; farther is NaN (Kinect v1: 4.0)").min(0).unit("m");
  c.param_float("noise_coefficient", d.noise_coefficient,
                "axial noise sigma_z = c * z^2 (Khoshelham & Elberink 2012: 1.425e-3)")
      .min(0)
      .unit("1/m");
  c.param_float("disparity_focal", d.disparity_focal, "IR camera focal length used for disparity (580)")
      .min(1)
      .unit("px");
  c.param_float("baseline", d.baseline, "projector to IR camera baseline (0.075)").min(0).unit("m");
  c.param_float("subpixel", d.subpixel, "disparity quantisation step (1/8 pixel)").min(1e-6).unit("px");
  c.param_bool("quantise", d.quantise, "quantise disparity to `subpixel` steps");
  c.param_float("dark_albedo", d.dark_albedo, "IR return below which depth starts to drop out").range(1e-6, 1);
  c.param_float("dark_dropout", d.dark_dropout, "dropout probability of a black surface").range(0, 1);
  c.param_float("range_ref", d.range_ref, "distance beyond which the IR return weakens as 1/z").min(0.1).unit("m");
  c.param_float("specular_dropout", d.specular_dropout, "dropout on specular surfaces seen obliquely").range(0, 1);
  c.param_float("grazing_cos", d.grazing_cos, "cosine of incidence below which depth fades out").range(0, 1);
  c.param_float("edge_threshold", d.edge_threshold, "relative depth jump that marks a discontinuity").min(0);
  c.param_float("edge_dropout", d.edge_dropout, "dropout probability at a depth discontinuity").range(0, 1);
  c.param_bool("projector_shadow", d.projector_shadow, "no depth where the projector's pattern is occluded");
  c.param_float("sunlight_dropout", d.sunlight_dropout, "dropout per unit of direct sunlight (IR wash-out)").min(0);
  c.param_float("colour_noise", d.colour_noise, "colour sensor noise, 8-bit standard deviation").min(0);
  c.param_bool("auto_exposure", d.auto_exposure, "set the colour gain from the scene's mean luminance");
  c.param_float("white_balance", d.white_balance,
                "auto white balance: the share of the light's colour cast removed, from the mean irradiance over the "
                "visible surfaces (the Kinect camera's on-chip AWB, on by default; 1 = perfect, 0 = off)")
      .range(0, 1);
  c.param_float("exposure_target", d.exposure_target, "mean linear luminance auto-exposure aims for").min(1e-3);
  c.param_float("exposure", d.exposure, "colour gain when auto_exposure is off").min(0);
  c.param_float("exposure_time", d.exposure_time, "colour exposure time (motion blur length)").min(0).unit("s");
  c.param_bool("motion_blur", d.motion_blur, "blur colour (and lose depth at edges) while the robot turns");
  const CameraMount m;
  c.param_float("camera_height", m.height, "camera height above the floor").min(0.05).unit("m");
  c.param_float("camera_pitch", m.pitch, "camera pitch, down (15 degrees = 0.2618)").range(-1.5, 1.5).unit("rad");
}

SensorModel sensor_from_params(const Params& p) {
  SensorModel s;
  s.intrinsics.width = static_cast<int>(p.integer("width"));
  s.intrinsics.height = static_cast<int>(p.integer("height"));
  s.intrinsics.fx = p.number("fx");
  s.intrinsics.fy = p.number("fy");
  s.intrinsics.cx = p.number("cx");
  s.intrinsics.cy = p.number("cy");
  s.min_depth = p.number("min_depth");
  s.max_depth = p.number("max_depth");
  s.noise_coefficient = p.number("noise_coefficient");
  s.disparity_focal = p.number("disparity_focal");
  s.baseline = p.number("baseline");
  s.subpixel = p.number("subpixel");
  s.quantise = p.flag("quantise");
  s.dark_albedo = p.number("dark_albedo");
  s.dark_dropout = p.number("dark_dropout");
  s.range_ref = p.number("range_ref");
  s.specular_dropout = p.number("specular_dropout");
  s.grazing_cos = p.number("grazing_cos");
  s.edge_threshold = p.number("edge_threshold");
  s.edge_dropout = p.number("edge_dropout");
  s.projector_shadow = p.flag("projector_shadow");
  s.sunlight_dropout = p.number("sunlight_dropout");
  s.colour_noise = p.number("colour_noise");
  s.auto_exposure = p.flag("auto_exposure");
  s.white_balance = p.number("white_balance");
  s.exposure_target = p.number("exposure_target");
  s.exposure = p.number("exposure");
  s.exposure_time = p.number("exposure_time");
  s.motion_blur = p.flag("motion_blur");
  return s;
}

}  // namespace homesight::io::sim
