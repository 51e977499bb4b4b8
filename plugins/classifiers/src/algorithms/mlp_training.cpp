// Training one network (thesis §5.4.1): split, initialise, iRprop− epochs, early stopping.
#include "mlp_training.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>

#include "parallel.h"

namespace homesight::classifiers {

namespace {

// Rows per gradient chunk: fixed, so the summation order (and the result) is the same for any
// thread count.
constexpr Eigen::Index kChunkRows = 512;

RowMatrix gather_rows(const RowMatrix& x, const std::vector<int>& rows) {
  RowMatrix out(static_cast<Eigen::Index>(rows.size()), x.cols());
  for (std::size_t i = 0; i < rows.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = x.row(rows[i]);
  return out;
}

std::vector<int> gather_labels(const std::vector<int>& labels, const std::vector<int>& rows) {
  std::vector<int> out;
  out.reserve(rows.size());
  for (int r : rows) out.push_back(labels[static_cast<std::size_t>(r)]);
  return out;
}

// The full-batch gradient of the mean cross-entropy, summed chunk by chunk in chunk order. The
// buffers live as long as a training, so that an epoch allocates nothing on one thread.
class BatchGradient {
 public:
  BatchGradient(const Mlp& net, const RowMatrix& x, const std::vector<int>& labels, int threads)
      : net_(net),
        x_(x),
        labels_(labels),
        threads_(threads),
        chunks_(static_cast<std::size_t>((x.rows() + kChunkRows - 1) / kChunkRows)) {
    const Eigen::Index p = net.shape().parameters();
    parts_.assign(threads_ > 1 ? chunks_ : 1, Eigen::VectorXf(p));
    losses_.assign(chunks_, 0.0);
    if (threads_ > 1) workspaces_.resize(chunks_);
  }

  double operator()(Eigen::VectorXf& gradient) {
    const Eigen::Index n = x_.rows();
    gradient.setZero(net_.shape().parameters());
    if (threads_ <= 1) {
      // Each chunk's gradient apart, then added: the same sums as the threaded order below.
      for (std::size_t c = 0; c < chunks_; ++c) {
        chunk(c, parts_[0], ws_);
        gradient += parts_[0];
      }
    } else {
      // Chunks run in any order on any thread, each into its own part; summed in chunk order.
      parallel_for(chunks_, threads_, [&](std::size_t c) { chunk(c, parts_[c], workspaces_[c]); });
      for (std::size_t c = 0; c < chunks_; ++c) gradient += parts_[c];
    }
    double loss = 0.0;
    for (std::size_t c = 0; c < chunks_; ++c) loss += losses_[c];
    if (n > 0) gradient /= static_cast<float>(n);
    return n > 0 ? loss / static_cast<double>(n) : 0.0;
  }

 private:
  void chunk(std::size_t c, Eigen::VectorXf& part, MlpWorkspace& ws) {
    const Eigen::Index r0 = static_cast<Eigen::Index>(c) * kChunkRows;
    const Eigen::Index rows = std::min(kChunkRows, x_.rows() - r0);
    part.setZero();
    losses_[c] = net_.accumulate_gradient(x_.middleRows(r0, rows), labels_.data() + r0, part, ws);
  }

  const Mlp& net_;
  const RowMatrix& x_;
  const std::vector<int>& labels_;
  const int threads_;
  const std::size_t chunks_;
  std::vector<Eigen::VectorXf> parts_;
  std::vector<double> losses_;
  MlpWorkspace ws_;
  std::vector<MlpWorkspace> workspaces_;
};

}  // namespace

std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t purpose, std::uint64_t k) {
  // splitmix64 over the three values.
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + purpose * 0xBF58476D1CE4E5B9ull + k * 0x94D049BB133111EBull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// The 90/10 split of thesis §5.4.1 (one fold of the §5.6 protocol), stratified by label.
Split split_fold(const std::vector<int>& labels, int classes, double validation_fraction, std::uint64_t seed) {
  std::vector<std::vector<int>> by_label(static_cast<std::size_t>(std::max(classes, 0)));
  for (std::size_t i = 0; i < labels.size(); ++i)
    by_label[static_cast<std::size_t>(labels[i])].push_back(static_cast<int>(i));
  std::mt19937_64 rng(seed);
  Split s;
  for (auto& rows : by_label) {
    // Fisher–Yates with our own index draw, so the split is the same on every platform.
    for (std::size_t i = rows.size(); i > 1; --i) std::swap(rows[i - 1], rows[rng() % i]);
    std::size_t v = static_cast<std::size_t>(std::llround(validation_fraction * static_cast<double>(rows.size())));
    if (rows.size() > 0) v = std::min(v, rows.size() - 1);
    s.validation.insert(s.validation.end(), rows.begin(), rows.begin() + static_cast<std::ptrdiff_t>(v));
    s.train.insert(s.train.end(), rows.begin() + static_cast<std::ptrdiff_t>(v), rows.end());
  }
  std::sort(s.train.begin(), s.train.end());
  std::sort(s.validation.begin(), s.validation.end());
  return s;
}

Fit evaluate(const Mlp& net, const RowMatrix& x, const std::vector<int>& labels) {
  MlpWorkspace ws;
  return evaluate(net, x, labels, ws);
}

Fit evaluate(const Mlp& net, const RowMatrix& x, const std::vector<int>& labels, MlpWorkspace& ws) {
  Fit f;
  if (x.rows() == 0) return f;
  net.forward(x, ws);
  const RowMatrix& y = ws.y;
  double se = 0.0;
  std::size_t right = 0;
  for (Eigen::Index r = 0; r < y.rows(); ++r) {
    const int t = labels[static_cast<std::size_t>(r)];
    for (Eigen::Index k = 0; k < y.cols(); ++k) {
      const double e = y(r, k) - (k == t ? 1.0 : 0.0);
      se += e * e;
    }
    Eigen::Index best;
    y.row(r).maxCoeff(&best);
    right += (best == t);
  }
  f.mse = se / static_cast<double>(y.rows() * y.cols());
  f.accuracy = static_cast<double>(right) / static_cast<double>(y.rows());
  return f;
}

// Training as in thesis §5.4.1: iRprop− epochs, early stop on `patience` rises of the validation MSE.
MlpTrainResult train_mlp(const RowMatrix& x, const std::vector<int>& labels, int classes, const Split& split,
                         std::uint64_t init_seed, const MlpTrainSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  const RowMatrix xt = gather_rows(x, split.train), xv = gather_rows(x, split.validation);
  const std::vector<int> lt = gather_labels(labels, split.train), lv = gather_labels(labels, split.validation);

  MlpTrainResult r;
  r.train_count = split.train.size();
  r.validation_count = split.validation.size();
  Mlp net(MlpShape{static_cast<int>(x.cols()), settings.hidden, classes});
  net.initialise(init_seed);
  Rprop rprop(net.shape().parameters(), settings.rprop);
  Eigen::VectorXf gradient, best = net.parameters();
  BatchGradient batch_gradient(net, xt, lt, settings.threads);
  MlpWorkspace validation;
  double best_mse = std::numeric_limits<double>::infinity(), previous = best_mse;
  int rises = 0;
  r.stop = "max_epochs";
  for (int epoch = 1; epoch <= settings.max_epochs; ++epoch) {
    const double loss = batch_gradient(gradient);
    if (loss < 1e-7) {  // nothing left to learn: every training sample is right with certainty
      r.stop = "converged";
      if (xv.rows() == 0) best = net.parameters(), r.best_epoch = epoch - 1;
      break;
    }
    rprop.step(net.parameters(), gradient);
    r.epochs = epoch;
    if (xv.rows() == 0) {  // no validation set: keep the latest weights
      best = net.parameters();
      r.best_epoch = epoch;
      continue;
    }
    const double mse = evaluate(net, xv, lv, validation).mse;
    r.validation_curve.push_back(mse);
    if (mse < best_mse) best_mse = mse, best = net.parameters(), r.best_epoch = epoch;  // a copy, no allocation
    rises = mse > previous ? rises + 1 : 0;
    previous = mse;
    if (rises >= settings.patience) {
      r.stop = "validation";
      break;
    }
  }
  net.parameters() = best;
  const Fit ft = evaluate(net, xt, lt), fv = evaluate(net, xv, lv);
  r.train_mse = ft.mse, r.train_accuracy = ft.accuracy;
  r.validation_mse = fv.mse, r.validation_accuracy = fv.accuracy;
  r.network = std::move(net);
  r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace homesight::classifiers
