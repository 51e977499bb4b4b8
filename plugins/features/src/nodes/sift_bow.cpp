// features.sift_bow: a bag of SIFT words (thesis §5.3.1), with a trainable vocabulary.
// GCC 12 warns inside Eigen's matrix-vector kernel (BlasUtil.h:193, "iteration … invokes
// undefined behavior") when it instantiates the descriptor × vocabulary product for a bound it
// cannot see is small: a false positive in the library's code, silenced for these headers only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Waggressive-loop-optimizations"
#endif
#include <Eigen/Core>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "algorithms/rng.h"
#include "homesight/registry.h"
#include "homesight/serialize.h"
#include "nodes/feature_node.h"

namespace homesight::features {
namespace {

constexpr int kDims = 128;                         // SIFT descriptor length
constexpr std::uint32_t kStateMagic = 0x57425348;  // "HSBW"
constexpr std::uint32_t kStateVersion = 1;
using Descriptors = Eigen::Matrix<float, Eigen::Dynamic, kDims, Eigen::RowMajor>;

// The segment as a colour image and a mask. An organized frame gives its pixels directly
// (cropped to the segment with a margin, since SIFT looks around each keypoint); an unorganized
// cloud is projected through the frame's intrinsics, the nearest point winning each pixel.
void segment_image(const SegmentView& s, cv::Mat& gray, cv::Mat& mask) {
  const auto& cloud = *s.frame.cloud;
  constexpr int kMargin = 16;
  std::vector<cv::Point> pix;
  std::vector<std::uint32_t> colour;  // 0x00RRGGBB per entry of pix
  int width = 0, height = 0;
  std::vector<float> depth;
  if (s.frame.organized()) {
    width = static_cast<int>(cloud.width), height = static_cast<int>(cloud.height);
    for (int i : s.segment.indices) pix.emplace_back(i % width, i / width);
  } else {
    const auto& k = s.frame.intrinsics;
    width = k.width, height = k.height;
    for (int i : s.points) {
      const auto& p = cloud[static_cast<std::size_t>(i)];
      if (!(p.z > 0.0f)) continue;
      const int u = static_cast<int>(std::lround(k.fx * p.x / p.z + k.cx));
      const int v = static_cast<int>(std::lround(k.fy * p.y / p.z + k.cy));
      if (u < 0 || v < 0 || u >= width || v >= height) continue;
      pix.emplace_back(u, v);
      colour.push_back((std::uint32_t(p.r) << 16) | (std::uint32_t(p.g) << 8) | p.b);
      depth.push_back(p.z);
    }
  }
  if (pix.empty()) {
    gray.release(), mask.release();
    return;
  }
  cv::Rect box = cv::boundingRect(pix);
  box.x -= kMargin, box.y -= kMargin, box.width += 2 * kMargin, box.height += 2 * kMargin;
  box &= cv::Rect(0, 0, width, height);
  cv::Mat bgr(box.size(), CV_8UC3, cv::Scalar::all(0));
  mask = cv::Mat::zeros(box.size(), CV_8U);
  if (s.frame.organized()) {
    for (int y = box.y; y < box.y + box.height; ++y)
      for (int x = box.x; x < box.x + box.width; ++x) {
        const auto& p = cloud(static_cast<std::size_t>(x), static_cast<std::size_t>(y));
        bgr.at<cv::Vec3b>(y - box.y, x - box.x) = cv::Vec3b(p.b, p.g, p.r);
      }
    for (const auto& q : pix) mask.at<std::uint8_t>(q.y - box.y, q.x - box.x) = 255;
  } else {
    cv::Mat zbuf(box.size(), CV_32F, cv::Scalar(std::numeric_limits<float>::infinity()));
    for (std::size_t k = 0; k < pix.size(); ++k) {
      const int x = pix[k].x - box.x, y = pix[k].y - box.y;
      if (depth[k] >= zbuf.at<float>(y, x)) continue;
      zbuf.at<float>(y, x) = depth[k];
      const std::uint32_t c = colour[k];
      bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(c & 0xff, (c >> 8) & 0xff, (c >> 16) & 0xff);
      mask.at<std::uint8_t>(y, x) = 255;
    }
  }
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
}

// OpenCV SIFT (Lowe 2004) with its default parameters on the segment's masked image.
Descriptors sift_descriptors(const SegmentView& s) {
  cv::Mat gray, mask;
  segment_image(s, gray, mask);
  if (gray.empty()) return Descriptors(0, kDims);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat desc;
  cv::SIFT::create()->detectAndCompute(gray, mask, keypoints, desc);
  Descriptors out(desc.rows, kDims);
  for (int r = 0; r < desc.rows; ++r)
    for (int c = 0; c < kDims; ++c) out(r, c) = desc.at<float>(r, c);
  return out;
}

// Bag of words (thesis §5.3.1): every descriptor votes for its nearest vocabulary word (L2);
// the vocabulary is k-means with k-means++ seeding (Arthur & Vassilvitskii 2007) over the
// training set's descriptors.
class SiftBow : public FeatureNode {
 public:
  SiftBow() : FeatureNode(false) {}

  static void declare(Contract& c) {
    c.doc(
        "Bag of SIFT words (thesis §5.3.1): OpenCV SIFT on the segment's masked colour image; each descriptor counts "
        "for the nearest of `words` vocabulary words (L2). Trainable: the vocabulary is k-means (k-means++ "
        "initialisation) over the training set's descriptors. Layout {words}. No spreading: words have no order.");
    declare_ports(c, false);
    c.trainable();
    c.param_int("words", 100, "vocabulary size (thesis §5.3.1)").range(1, 100000);
    c.param_int("iterations", 100, "at most this many k-means iterations (stops earlier when centres move < 1e-4)")
        .min(1);
    c.param_int("max_descriptors", 200000,
                "at most this many training descriptors enter k-means (a seeded random subset when there are more)")
        .min(1);
    c.param_int("seed", 0, "seed of the k-means++ initialisation and of the descriptor subset").min(0);
  }

  void configure(const Params& p) override {
    words_ = static_cast<int>(p.integer("words"));
    iterations_ = static_cast<int>(p.integer("iterations"));
    max_descriptors_ = p.integer("max_descriptors");
    seed_ = static_cast<std::uint64_t>(p.integer("seed"));
  }

  // A training sample leaves only its SIFT descriptors behind.
  void fit_start() override { fit_parts_.clear(); }
  bool fit_sample(const TrainingSample& sample) override {
    const FeatureInputs in = read_inputs(sample.inputs, "features.sift_bow", sample.info.id);
    for (std::size_t s = 0; s < in.segments->size(); ++s)
      fit_parts_.push_back(sift_descriptors(view(in, s, sample.info.index)));
    return true;
  }
  void fit_finish() override {
    const std::vector<Descriptors> parts = std::move(fit_parts_);
    fit_parts_.clear();
    Eigen::Index total = 0;
    for (const auto& p : parts) total += p.rows();
    if (total < words_)
      throw data_error("the training set gives " + std::to_string(total) + " SIFT descriptors, fewer than the " +
                       std::to_string(words_) + " vocabulary words asked for (lower `words` or add training samples)")
          .node("features.sift_bow")
          .param("words");
    // A seeded subset when there are more descriptors than k-means should see.
    std::vector<Eigen::Index> pick(static_cast<std::size_t>(total));
    for (Eigen::Index i = 0; i < total; ++i) pick[static_cast<std::size_t>(i)] = i;
    const auto keep = static_cast<Eigen::Index>(std::min<long long>(total, max_descriptors_));
    Rng rng(seed_);
    for (Eigen::Index i = 0; i < keep && keep < total; ++i) {
      const auto j = i + static_cast<Eigen::Index>(rng.below(static_cast<std::uint32_t>(total - i)));
      std::swap(pick[static_cast<std::size_t>(i)], pick[static_cast<std::size_t>(j)]);
    }
    std::sort(pick.begin(), pick.begin() + keep);
    cv::Mat data(static_cast<int>(keep), kDims, CV_32F);
    {
      Eigen::Index part = 0, base = 0;
      for (Eigen::Index r = 0; r < keep; ++r) {
        const Eigen::Index g = pick[static_cast<std::size_t>(r)];
        while (g >= base + parts[static_cast<std::size_t>(part)].rows())
          base += parts[static_cast<std::size_t>(part++)].rows();
        const auto& src = parts[static_cast<std::size_t>(part)];
        for (int c = 0; c < kDims; ++c) data.at<float>(static_cast<int>(r), c) = src(g - base, c);
      }
    }
    cv::Mat labels, centres;
    // cv::kmeans draws from the calling thread's cv::theRNG(): seed it, and restore it after.
    const std::uint64_t saved = cv::theRNG().state;
    cv::theRNG().state = seed_ * 0x9e3779b97f4a7c15ull + 1;
    cv::kmeans(data, words_, labels,
               cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, iterations_, 1e-4), 1,
               cv::KMEANS_PP_CENTERS, centres);
    cv::theRNG().state = saved;
    vocabulary_.resize(words_, kDims);
    for (int r = 0; r < words_; ++r)
      for (int c = 0; c < kDims; ++c) vocabulary_(r, c) = centres.at<float>(r, c);
    word_norms_ = vocabulary_.rowwise().squaredNorm();
    training_descriptors_ = static_cast<long long>(keep);
  }

  void save_state(std::ostream& os) const override {
    bin::write(os, kStateMagic);
    bin::write(os, kStateVersion);
    bin::write<std::int32_t>(os, static_cast<std::int32_t>(vocabulary_.rows()));
    bin::write<std::int32_t>(os, kDims);
    os.write(reinterpret_cast<const char*>(vocabulary_.data()),
             static_cast<std::streamsize>(sizeof(float) * static_cast<std::size_t>(vocabulary_.size())));
  }

  void load_state(std::istream& is) override {
    if (bin::read<std::uint32_t>(is) != kStateMagic)
      throw data_error("not a features.sift_bow vocabulary (bad magic number)").node("features.sift_bow");
    if (const auto v = bin::read<std::uint32_t>(is); v != kStateVersion)
      throw data_error("features.sift_bow vocabulary has state version " + std::to_string(v) + ", expected " +
                       std::to_string(kStateVersion))
          .node("features.sift_bow");
    const auto rows = bin::read<std::int32_t>(is), dims = bin::read<std::int32_t>(is);
    if (dims != kDims || rows != words_)
      throw data_error("the stored vocabulary has " + std::to_string(rows) + " words of " + std::to_string(dims) +
                       " dimensions; this node wants " + std::to_string(words_) + " of " + std::to_string(kDims))
          .node("features.sift_bow")
          .param("words");
    Descriptors v(rows, kDims);
    if (!is.read(reinterpret_cast<char*>(v.data()),
                 static_cast<std::streamsize>(sizeof(float) * static_cast<std::size_t>(v.size()))))
      throw data_error("truncated features.sift_bow vocabulary").node("features.sift_bow");
    vocabulary_ = std::move(v);
    word_norms_ = vocabulary_.rowwise().squaredNorm();
  }

  Json report() override {
    if (vocabulary_.rows() == 0) return nullptr;
    return Json{{"words", vocabulary_.rows()}};
  }
  // Not in the state: a vocabulary read from the cache reports it from its cache entry.
  Json fit_report() const override {
    if (training_descriptors_ < 0) return nullptr;
    return Json{{"training_descriptors", training_descriptors_}};
  }

  Histogram compute(const SegmentView& s) const override {
    if (vocabulary_.rows() == 0)
      throw config_error(
          "features.sift_bow has no vocabulary: it must be fitted on a training source (or its state "
          "loaded) before it runs");
    Histogram h;
    h.feature = "sift_bow";
    h.layout = {static_cast<int>(vocabulary_.rows())};
    h.bins = Eigen::VectorXf::Zero(vocabulary_.rows());
    const Descriptors d = sift_descriptors(s);
    if (d.rows() > 0) {
      // |d − w|² = |w|² − 2 d·w + |d|²; the last term does not change the nearest word.
      const Eigen::MatrixXf score = (-2.0f * (d * vocabulary_.transpose())).rowwise() + word_norms_.transpose();
      for (Eigen::Index r = 0; r < score.rows(); ++r) {
        Eigen::Index best = 0;
        score.row(r).minCoeff(&best);
        h.bins[best] += 1.0f;
      }
    }
    normalise_l1(h.bins);
    return h;
  }

 private:
  int words_ = 100, iterations_ = 100;
  long long max_descriptors_ = 200000;
  std::uint64_t seed_ = 0;
  Descriptors vocabulary_;
  Eigen::VectorXf word_norms_;
  std::vector<Descriptors> fit_parts_;  // between fit_start() and fit_finish()
  long long training_descriptors_ = -1;
};

}  // namespace

void register_sift_bow(Registry& r) { r.node<SiftBow>("features.sift_bow"); }

}  // namespace homesight::features
