#pragma once
// The three-layer feed-forward network of thesis §5.4: inputs, `hidden` sigmoid units, softmax
// outputs, with bias units. All weights live in one flat vector so the optimiser (Rprop) treats
// them alike; the layer matrices are Eigen maps into it.
#include <Eigen/Core>
#include <cstdint>

namespace homesight::classifiers {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct MlpShape {
  int inputs = 0, hidden = 0, outputs = 0;
  Eigen::Index parameters() const {
    return Eigen::Index(inputs) * hidden + hidden + Eigen::Index(hidden) * outputs + outputs;
  }
  bool operator==(const MlpShape& o) const { return inputs == o.inputs && hidden == o.hidden && outputs == o.outputs; }
};

// Scratch matrices of a batch's forward and backward pass, kept between calls so that an epoch
// allocates nothing (a matrix only grows, to the largest batch it has seen).
struct MlpWorkspace {
  RowMatrix h, y, d1;
};

class Mlp {
 public:
  using Map = Eigen::Map<Eigen::MatrixXf>;
  using ConstMap = Eigen::Map<const Eigen::MatrixXf>;
  using RowMap = Eigen::Map<Eigen::RowVectorXf>;
  using ConstRowMap = Eigen::Map<const Eigen::RowVectorXf>;

  Mlp() = default;
  explicit Mlp(MlpShape shape) : shape_(shape), theta_(Eigen::VectorXf::Zero(shape.parameters())) {}

  const MlpShape& shape() const { return shape_; }
  Eigen::VectorXf& parameters() { return theta_; }
  const Eigen::VectorXf& parameters() const { return theta_; }

  // Seeded uniform initialisation in ±sqrt(6 / (fan_in + fan_out)) per layer, biases 0.
  void initialise(std::uint64_t seed);

  // Softmax outputs for every row of x (rows = samples): returns rows × outputs.
  RowMatrix forward(const Eigen::Ref<const RowMatrix>& x) const;
  // The same into ws.y (ws.h: the hidden activations), without allocating once ws is large enough.
  void forward(const Eigen::Ref<const RowMatrix>& x, MlpWorkspace& ws) const;
  // One sample, without allocating a batch.
  Eigen::VectorXf forward_one(const Eigen::Ref<const Eigen::VectorXf>& x) const;

  // Adds to `gradient` (same layout as the parameters) the gradient of the summed cross-entropy
  // of rows x with one-hot targets `labels` (output indices); returns that summed cross-entropy.
  double accumulate_gradient(const Eigen::Ref<const RowMatrix>& x, const int* labels,
                             Eigen::Ref<Eigen::VectorXf> gradient) const;
  double accumulate_gradient(const Eigen::Ref<const RowMatrix>& x, const int* labels,
                             Eigen::Ref<Eigen::VectorXf> gradient, MlpWorkspace& ws) const;

  // Views of the layers inside a parameter vector of this shape.
  ConstMap w1(const Eigen::VectorXf& p) const { return ConstMap(p.data(), shape_.inputs, shape_.hidden); }
  ConstRowMap b1(const Eigen::VectorXf& p) const { return ConstRowMap(p.data() + offset_b1(), shape_.hidden); }
  ConstMap w2(const Eigen::VectorXf& p) const {
    return ConstMap(p.data() + offset_w2(), shape_.hidden, shape_.outputs);
  }
  ConstRowMap b2(const Eigen::VectorXf& p) const { return ConstRowMap(p.data() + offset_b2(), shape_.outputs); }

 private:
  Eigen::Index offset_b1() const { return Eigen::Index(shape_.inputs) * shape_.hidden; }
  Eigen::Index offset_w2() const { return offset_b1() + shape_.hidden; }
  Eigen::Index offset_b2() const { return offset_w2() + Eigen::Index(shape_.hidden) * shape_.outputs; }

  MlpShape shape_;
  Eigen::VectorXf theta_;
};

}  // namespace homesight::classifiers
