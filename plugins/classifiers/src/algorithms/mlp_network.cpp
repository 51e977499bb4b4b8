// The feed-forward network (thesis §5.4): forward pass and back-propagated gradient.
#include "mlp_network.h"

#include <cmath>
#include <random>

namespace homesight::classifiers {

namespace {

// Numerically safe softmax of every row, in place.
template <class M>
void softmax_rows(M&& a) {
  for (Eigen::Index r = 0; r < a.rows(); ++r) {
    auto row = a.row(r).array();
    row = (row - row.maxCoeff()).exp();
    row /= row.sum();
  }
}

template <class M>
void sigmoid_in_place(M&& a) {
  a = (1.0f + (-a.array()).exp()).inverse();
}

// Uniform in [-r, r] from the top 24 bits of a 64-bit draw: the same numbers on every platform
// (std::uniform_real_distribution is not specified bit for bit).
float uniform(std::mt19937_64& rng, float r) {
  const float u = static_cast<float>(rng() >> 40) * (1.0f / 16777216.0f);
  return (2.0f * u - 1.0f) * r;
}

}  // namespace

void Mlp::initialise(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  theta_.setZero(shape_.parameters());
  const float r1 = std::sqrt(6.0f / static_cast<float>(shape_.inputs + shape_.hidden));
  const float r2 = std::sqrt(6.0f / static_cast<float>(shape_.hidden + shape_.outputs));
  for (Eigen::Index i = 0; i < offset_b1(); ++i) theta_[i] = uniform(rng, r1);
  for (Eigen::Index i = offset_w2(); i < offset_b2(); ++i) theta_[i] = uniform(rng, r2);
}

// The three-layer network of thesis §5.4: sigmoid hidden units, softmax outputs, bias units.
void Mlp::forward(const Eigen::Ref<const RowMatrix>& x, MlpWorkspace& ws) const {
  // resize() keeps the buffer when the size is unchanged, so an epoch's batches reuse it.
  ws.h.resize(x.rows(), shape_.hidden);
  ws.h.noalias() = x * w1(theta_);
  ws.h.rowwise() += b1(theta_);
  sigmoid_in_place(ws.h);
  ws.y.resize(x.rows(), shape_.outputs);
  ws.y.noalias() = ws.h * w2(theta_);
  ws.y.rowwise() += b2(theta_);
  softmax_rows(ws.y);
}

RowMatrix Mlp::forward(const Eigen::Ref<const RowMatrix>& x) const {
  MlpWorkspace ws;
  forward(x, ws);
  return std::move(ws.y);
}

Eigen::VectorXf Mlp::forward_one(const Eigen::Ref<const Eigen::VectorXf>& x) const {
  Eigen::VectorXf h = w1(theta_).transpose() * x + b1(theta_).transpose();
  sigmoid_in_place(h);
  Eigen::VectorXf y = w2(theta_).transpose() * h + b2(theta_).transpose();
  y = (y.array() - y.maxCoeff()).exp();
  y /= y.sum();
  return y;
}

double Mlp::accumulate_gradient(const Eigen::Ref<const RowMatrix>& x, const int* labels,
                                Eigen::Ref<Eigen::VectorXf> gradient) const {
  MlpWorkspace ws;
  return accumulate_gradient(x, labels, gradient, ws);
}

// Back-propagation (thesis §5.4.1) of the softmax cross-entropy.
double Mlp::accumulate_gradient(const Eigen::Ref<const RowMatrix>& x, const int* labels,
                                Eigen::Ref<Eigen::VectorXf> gradient, MlpWorkspace& ws) const {
  forward(x, ws);
  RowMatrix& y = ws.y;
  // Softmax with cross-entropy: the output error is y − t.
  double loss = 0.0;
  for (Eigen::Index r = 0; r < y.rows(); ++r) {
    loss -= std::log(std::max(y(r, labels[r]), 1e-30f));
    y(r, labels[r]) -= 1.0f;
  }
  const RowMatrix& d2 = y;
  const RowMatrix& h = ws.h;
  Map gw2(gradient.data() + offset_w2(), shape_.hidden, shape_.outputs);
  RowMap gb2(gradient.data() + offset_b2(), shape_.outputs);
  gw2.noalias() += h.transpose() * d2;
  gb2 += d2.colwise().sum();
  // Back through the sigmoid: σ' = σ (1 − σ).
  ws.d1.resize(x.rows(), shape_.hidden);
  ws.d1.noalias() = d2 * w2(theta_).transpose();
  ws.d1.array() *= h.array() * (1.0f - h.array());
  Map gw1(gradient.data(), shape_.inputs, shape_.hidden);
  RowMap gb1(gradient.data() + offset_b1(), shape_.hidden);
  gw1.noalias() += x.transpose() * ws.d1;
  gb1 += ws.d1.colwise().sum();
  return loss;
}

}  // namespace homesight::classifiers
