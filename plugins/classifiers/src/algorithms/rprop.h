#pragma once
// Resilient back-propagation, the iRprop− variant (Igel & Hüsken 2000), as the thesis trained its
// networks (§5.4.1): each weight has its own step size, grown by η+ while its gradient keeps its
// sign and shrunk by η− when the sign flips; after a flip the weight rests for one epoch.
#include <Eigen/Core>

namespace homesight::classifiers {

struct RpropSettings {
  float eta_plus = 1.2f, eta_minus = 0.5f;
  float delta0 = 0.1f, delta_min = 1e-6f, delta_max = 50.0f;
};

class Rprop {
 public:
  Rprop(Eigen::Index parameters, RpropSettings s);
  // One step: move `weights` against `gradient` (the full-batch gradient of this epoch).
  void step(Eigen::Ref<Eigen::VectorXf> weights, const Eigen::Ref<const Eigen::VectorXf>& gradient);

 private:
  RpropSettings s_;
  Eigen::ArrayXf delta_, previous_;
};

}  // namespace homesight::classifiers
