// The trained classifiers.mlp ensemble: standardisation, prediction, versioned persistence.
#include "mlp_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "homesight/serialize.h"
#include "parallel.h"
#include "state_io.h"

namespace homesight::classifiers {

namespace {
const Magic kMlpMagic{'H', 'S', 'M', 'L', 'P', 0, 0, 0};
constexpr std::uint32_t kMlpVersion = 1;
const Magic kSetMagic{'H', 'S', 'M', 'L', 'P', 'S', 'E', 'T'};
constexpr std::uint32_t kSetVersion = 1;

// The labels and the input layout, which the model and the exported training set both start with.
void write_layout(std::ostream& os, const std::vector<std::string>& labels, const std::vector<InputBlock>& blocks) {
  bin::write<std::uint64_t>(os, labels.size());
  for (const auto& l : labels) bin::write_string(os, l);
  bin::write<std::uint64_t>(os, blocks.size());
  for (const auto& b : blocks) {
    bin::write_string(os, b.feature);
    bin::write<std::int32_t>(os, b.bins);
  }
}

// Reads what write_layout wrote; returns the layout's total number of inputs.
int read_layout(std::istream& is, const std::string& what, std::vector<std::string>& labels,
                std::vector<InputBlock>& blocks) {
  const auto nl = bin::read<std::uint64_t>(is);
  if (nl > bin::kMaxElements) throw data_error(what + ": corrupt label count");
  for (std::uint64_t i = 0; i < nl; ++i) labels.push_back(bin::read_string(is));
  const auto nb = bin::read<std::uint64_t>(is);
  if (nb > bin::kMaxElements) throw data_error(what + ": corrupt input layout");
  int total = 0;
  for (std::uint64_t i = 0; i < nb; ++i) {
    InputBlock b;
    b.feature = bin::read_string(is);
    b.bins = bin::read<std::int32_t>(is);
    if (b.bins <= 0 || b.bins > std::numeric_limits<int>::max() - total)
      throw data_error(what + ": corrupt input layout (block of " + std::to_string(b.bins) + " bins)");
    total += b.bins;
    blocks.push_back(b);
  }
  return total;
}
}  // namespace

std::string MlpModel::layout_text() const {
  std::string s;
  for (const auto& b : blocks)
    s += (s.empty() ? "" : " + ") + (b.feature.empty() ? "?" : b.feature) + " " + std::to_string(b.bins);
  return s;
}

void MlpModel::fit_standardisation(const RowMatrix& raw) {
  const Eigen::Index n = raw.rows();
  mean = n ? Eigen::VectorXf(raw.colwise().mean().transpose()) : Eigen::VectorXf::Zero(raw.cols());
  inv_std = Eigen::VectorXf::Zero(raw.cols());
  if (n == 0) return;
  for (Eigen::Index c = 0; c < raw.cols(); ++c) {
    const double var = (raw.col(c).array() - mean[c]).square().cast<double>().sum() / static_cast<double>(n);
    inv_std[c] = var > 1e-18 ? static_cast<float>(1.0 / std::sqrt(var)) : 0.0f;
  }
}

void MlpModel::standardise(Eigen::Ref<Eigen::VectorXf> x) const {
  x = ((x - mean).array() * inv_std.array()).max(-kClip).min(kClip).matrix();
}

void MlpModel::standardise_rows(RowMatrix& x) const {
  for (Eigen::Index r = 0; r < x.rows(); ++r)
    x.row(r) = ((x.row(r) - mean.transpose()).array() * inv_std.transpose().array()).max(-kClip).min(kClip).matrix();
}

Eigen::VectorXf MlpModel::predict(const Eigen::Ref<const Eigen::VectorXf>& x,
                                  std::vector<Eigen::VectorXf>* each) const {
  Eigen::VectorXf sum = Eigen::VectorXf::Zero(static_cast<Eigen::Index>(labels.size()));
  if (each) each->clear();
  for (const auto& n : networks) {
    Eigen::VectorXf y = n.net.forward_one(x);
    sum += y;
    if (each) each->push_back(std::move(y));
  }
  if (!networks.empty()) sum /= static_cast<float>(networks.size());
  return sum;
}

void MlpModel::write(std::ostream& os) const {
  write_header(os, kMlpMagic, kMlpVersion);
  write_layout(os, labels, blocks);
  bin::write_vector(os, std::vector<float>(mean.data(), mean.data() + mean.size()));
  bin::write_vector(os, std::vector<float>(inv_std.data(), inv_std.data() + inv_std.size()));
  bin::write<std::uint64_t>(os, networks.size());
  for (const auto& n : networks) {
    bin::write<std::int32_t>(os, n.fold);
    bin::write<std::int32_t>(os, n.init);
    bin::write<std::int32_t>(os, n.net.shape().inputs);
    bin::write<std::int32_t>(os, n.net.shape().hidden);
    bin::write<std::int32_t>(os, n.net.shape().outputs);
    const auto& p = n.net.parameters();
    bin::write_vector(os, std::vector<float>(p.data(), p.data() + p.size()));
    bin::write_string(os, n.summary.dump());
  }
}

MlpModel MlpModel::read(std::istream& is, int hidden, const std::string& what) {
  return reading(what, [&] { return read_unchecked(is, hidden, what); });
}

MlpModel MlpModel::read_unchecked(std::istream& is, int hidden, const std::string& what) {
  read_header(is, kMlpMagic, kMlpVersion, what);
  MlpModel m;
  const int total = read_layout(is, what, m.labels, m.blocks);
  const auto mean = bin::read_vector<float>(is), inv = bin::read_vector<float>(is);
  if (static_cast<int>(mean.size()) != total || inv.size() != mean.size())
    throw data_error(what + ": corrupt standardisation (" + std::to_string(mean.size()) + " inputs for a layout of " +
                     std::to_string(total) + ")");
  m.mean = Eigen::Map<const Eigen::VectorXf>(mean.data(), static_cast<Eigen::Index>(mean.size()));
  m.inv_std = Eigen::Map<const Eigen::VectorXf>(inv.data(), static_cast<Eigen::Index>(inv.size()));
  const auto nn = bin::read<std::uint64_t>(is);
  if (nn == 0 || nn > 1024) throw data_error(what + ": corrupt network count " + std::to_string(nn));
  for (std::uint64_t i = 0; i < nn; ++i) {
    TrainedNetwork t;
    t.fold = bin::read<std::int32_t>(is);
    t.init = bin::read<std::int32_t>(is);
    MlpShape s;
    s.inputs = bin::read<std::int32_t>(is);
    s.hidden = bin::read<std::int32_t>(is);
    s.outputs = bin::read<std::int32_t>(is);
    if (s.inputs != total || s.outputs != static_cast<int>(m.labels.size()) || s.hidden <= 0)
      throw data_error(what + ": network " + std::to_string(i) + " has shape " + std::to_string(s.inputs) + "-" +
                       std::to_string(s.hidden) + "-" + std::to_string(s.outputs) + ", expected " +
                       std::to_string(total) + " inputs and " + std::to_string(m.labels.size()) + " outputs");
    if (hidden > 0 && s.hidden != hidden)
      throw data_error(what + ": the stored network has " + std::to_string(s.hidden) +
                       " hidden units, this node is configured for " + std::to_string(hidden));
    const auto p = bin::read_vector<float>(is);
    if (static_cast<Eigen::Index>(p.size()) != s.parameters())
      throw data_error(what + ": network " + std::to_string(i) + " has " + std::to_string(p.size()) +
                       " weights, its shape needs " + std::to_string(s.parameters()));
    t.net = Mlp(s);
    t.net.parameters() = Eigen::Map<const Eigen::VectorXf>(p.data(), static_cast<Eigen::Index>(p.size()));
    try {
      t.summary = Json::parse(bin::read_string(is));
    } catch (const Json::exception&) {
      throw data_error(what + ": corrupt training summary of network " + std::to_string(i));
    }
    m.networks.push_back(std::move(t));
  }
  if (is.peek() != std::char_traits<char>::eof()) throw data_error(what + ": unexpected bytes after the last network");
  return m;
}

void MlpTrainingSet::write(std::ostream& os) const {
  write_header(os, kSetMagic, kSetVersion);
  write_layout(os, labels, blocks);
  bin::write<std::uint64_t>(os, static_cast<std::uint64_t>(x.rows()));
  bin::write<std::uint64_t>(os, static_cast<std::uint64_t>(x.cols()));
  bin::write_vector(os, y);
  os.write(reinterpret_cast<const char*>(x.data()), static_cast<std::streamsize>(x.size() * sizeof(float)));
}

MlpTrainingSet MlpTrainingSet::read(std::istream& is, const std::string& what) {
  return reading(what, [&] {
    read_header(is, kSetMagic, kSetVersion, what);
    MlpTrainingSet s;
    const auto total = static_cast<std::uint64_t>(read_layout(is, what, s.labels, s.blocks));
    const auto rows = bin::read<std::uint64_t>(is), cols = bin::read<std::uint64_t>(is);
    if (cols != total || rows > bin::kMaxElements) throw data_error(what + ": corrupt matrix shape");
    s.y = bin::read_vector<int>(is);
    if (s.y.size() != rows)
      throw data_error(what + ": " + std::to_string(s.y.size()) + " labels for " + std::to_string(rows) + " rows");
    for (int l : s.y)
      if (l < 0 || static_cast<std::uint64_t>(l) >= s.labels.size())
        throw data_error(what + ": label index out of range");
    s.x.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
    if (!is.read(reinterpret_cast<char*>(s.x.data()), static_cast<std::streamsize>(s.x.size() * sizeof(float))))
      throw data_error(what + ": truncated binary data");
    return s;
  });
}

MlpModel train_mlp_model(MlpTrainingSet set, int folds, int inits, std::uint64_t seed,
                         const MlpTrainSettings& settings) {
  MlpModel m;
  m.labels = std::move(set.labels);
  m.blocks = std::move(set.blocks);
  RowMatrix& x = set.x;
  const std::vector<int>& y = set.y;
  m.fit_standardisation(x);
  m.standardise_rows(x);
  const int classes = static_cast<int>(m.labels.size());
  std::vector<Split> splits;
  for (int f = 0; f < folds; ++f)
    splits.push_back(
        split_fold(y, classes, settings.validation_fraction, mix_seed(seed, 1, static_cast<std::uint64_t>(f))));
  // One network per thread, side by side: no synchronisation per epoch, so two threads train
  // two networks in about the time of one. Leftover threads split each network's batch.
  const int count = folds * inits;
  const int side_by_side = std::max(1, std::min(settings.threads, count));
  MlpTrainSettings each = settings;
  each.threads = std::max(1, settings.threads / side_by_side);
  std::vector<MlpTrainResult> results(static_cast<std::size_t>(count));
  parallel_for(results.size(), side_by_side, [&](std::size_t k) {
    const int f = static_cast<int>(k) / inits, i = static_cast<int>(k) % inits;
    results[k] = train_mlp(x, y, classes, splits[static_cast<std::size_t>(f)],
                           mix_seed(seed, 2, static_cast<std::uint64_t>(i)), each);
  });
  for (int k = 0; k < count; ++k) {
    MlpTrainResult& r = results[static_cast<std::size_t>(k)];
    const int f = k / inits, i = k % inits;
    TrainedNetwork t;
    t.fold = f, t.init = i;
    t.summary = {{"fold", f},
                 {"init", i},
                 {"epochs", r.epochs},
                 {"best_epoch", r.best_epoch},
                 {"stop", r.stop},
                 {"train_samples", r.train_count},
                 {"validation_samples", r.validation_count},
                 {"train_mse", r.train_mse},
                 {"validation_mse", r.validation_mse},
                 {"train_accuracy", r.train_accuracy},
                 {"validation_accuracy", r.validation_accuracy}};
    t.train_ms = r.ms;
    t.net = std::move(r.network);
    m.networks.push_back(std::move(t));
  }
  return m;
}

}  // namespace homesight::classifiers
