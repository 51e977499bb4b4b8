// iRprop− (thesis §5.4.1; Igel & Hüsken 2000).
#include "rprop.h"

namespace homesight::classifiers {

Rprop::Rprop(Eigen::Index parameters, RpropSettings s)
    : s_(s), delta_(Eigen::ArrayXf::Constant(parameters, s.delta0)), previous_(Eigen::ArrayXf::Zero(parameters)) {}

// One iRprop− step (thesis §5.4.1; Igel & Hüsken 2000).
void Rprop::step(Eigen::Ref<Eigen::VectorXf> weights, const Eigen::Ref<const Eigen::VectorXf>& gradient) {
  const Eigen::ArrayXf g = gradient.array();
  const Eigen::ArrayXf same = g * previous_;
  // Same sign: grow the step; opposite sign: shrink it and forget this gradient (iRprop−).
  delta_ = (same > 0.0f)
               .select((delta_ * s_.eta_plus).min(s_.delta_max),
                       (same < 0.0f).select((delta_ * s_.eta_minus).max(s_.delta_min), delta_));
  const Eigen::ArrayXf g_used = (same < 0.0f).select(Eigen::ArrayXf::Zero(g.size()), g);
  weights.array() -= g_used.sign() * delta_;
  previous_ = g_used;
}

}  // namespace homesight::classifiers
