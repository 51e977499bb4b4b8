#include "map_walls.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace homesight::fusion {

namespace {
constexpr int kAngles = 90;   // Hough angles, 2° apart: the least-squares refit settles the angle
constexpr long kMargin = 40;  // cells added beyond what a frame needs when the grid grows
constexpr double kPi = 3.14159265358979323846;

Json point_json(const Eigen::Vector3d& p) { return Json::array({p.x(), p.y(), p.z()}); }
}  // namespace

double Wall::distance(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

std::optional<Eigen::Isometry3d> level_frame(const Eigen::Vector4d& floor, const Eigen::Isometry3d& camera_to_world) {
  Eigen::Vector3d n = floor.head<3>();
  double d = floor[3];
  const double len = n.norm();
  if (!(len > 1e-9) || !std::isfinite(d)) return std::nullopt;
  n /= len, d /= len;
  if (d < 0) n = -n, d = -d;  // the camera is above the floor
  const Eigen::Vector3d up = camera_to_world.linear() * n;
  const Eigen::Vector3d foot = camera_to_world * (-d * n);  // a floor point, world frame
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - up.x() * up;
  if (x.norm() < 0.1) x = Eigen::Vector3d::UnitY() - up.y() * up;
  x.normalize();
  Eigen::Matrix3d axes;  // columns: the map's x, y, z in world coordinates
  axes.col(0) = x;
  axes.col(1) = up.cross(x);
  axes.col(2) = up;
  const Eigen::Vector3d origin = up * up.dot(foot);  // the world origin dropped onto the floor
  Eigen::Isometry3d world_to_map = Eigen::Isometry3d::Identity();
  world_to_map.linear() = axes.transpose();
  world_to_map.translation() = -(axes.transpose() * origin);
  return world_to_map;
}

Json to_json(const MapWalls& w) {
  Json walls = Json::array();
  for (const MapWall& m : w.walls)
    walls.push_back({{"a", point_json(m.a)}, {"b", point_json(m.b)}, {"length", m.length}, {"cells", m.cells}});
  return Json{{"map", w.map}, {"walls", std::move(walls)}};
}

WallMap::WallMap(const WallMapConfig& config) : cfg_(config) {
  cos_.resize(kAngles);
  sin_.resize(kAngles);
  for (int k = 0; k < kAngles; ++k) {
    cos_[std::size_t(k)] = std::cos(k * kPi / kAngles);
    sin_[std::size_t(k)] = std::sin(k * kPi / kAngles);
  }
}

WallMap::Cell* WallMap::cell(long ix, long iy) {
  if (ix < gx0_ || iy < gy0_ || ix >= gx0_ + gw_ || iy >= gy0_ + gh_) return nullptr;
  return &grid_[std::size_t((iy - gy0_) * gw_ + (ix - gx0_))];
}
const WallMap::Cell* WallMap::cell(long ix, long iy) const { return const_cast<WallMap*>(this)->cell(ix, iy); }

void WallMap::cover(double x0, double y0, double x1, double y1) {
  const double cs = cfg_.cell_size;
  const long ax = long(std::floor(x0 / cs)), ay = long(std::floor(y0 / cs));
  const long bx = long(std::floor(x1 / cs)) + 1, by = long(std::floor(y1 / cs)) + 1;
  if (gw_ > 0 && ax >= gx0_ && ay >= gy0_ && bx <= gx0_ + gw_ && by <= gy0_ + gh_) return;
  long nx0 = ax - kMargin, ny0 = ay - kMargin, nx1 = bx + kMargin, ny1 = by + kMargin;
  if (gw_ > 0) {
    nx0 = std::min(nx0, gx0_), ny0 = std::min(ny0, gy0_);
    nx1 = std::max(nx1, gx0_ + gw_), ny1 = std::max(ny1, gy0_ + gh_);
  }
  std::vector<Cell> grid(std::size_t((nx1 - nx0) * (ny1 - ny0)));
  for (long y = 0; y < gh_; ++y)
    std::copy_n(grid_.begin() + y * gw_, gw_, grid.begin() + ((gy0_ + y - ny0) * (nx1 - nx0) + (gx0_ - nx0)));
  grid_ = std::move(grid);
  gx0_ = nx0, gy0_ = ny0, gw_ = nx1 - nx0, gh_ = ny1 - ny0;
}

void WallMap::rebuild_hough() {
  // Rho is measured from the first view's position; the bins reach a quarter beyond the farthest
  // occupied cell, so the accumulator stays as small as the room and is rarely rebuilt.
  const double cs = cfg_.cell_size;
  double r = 0;
  for (long y = 0; y < gh_; ++y)
    for (long x = 0; x < gw_; ++x)
      if (grid_[std::size_t(y * gw_ + x)].occupied)
        r = std::max(r, std::hypot((double(gx0_ + x) + 0.5) * cs - hx_, (double(gy0_ + y) + 0.5) * cs - hy_));
  hough_radius_ = 1.25 * r + 1.0;
  rho_offset_ = long(std::ceil(hough_radius_ / cs)) + 2;
  rho_bins_ = 2 * rho_offset_ + 1;
  acc_.assign(std::size_t(kAngles * rho_bins_), 0);
  bins_.assign(std::size_t(kAngles * rho_bins_), {});
  hough_stale_ = false;
  for (long y = 0; y < gh_; ++y)
    for (long x = 0; x < gw_; ++x)
      if (grid_[std::size_t(y * gw_ + x)].occupied) vote(gx0_ + x, gy0_ + y, 1);
}

void WallMap::vote(long ix, long iy, int delta) {
  const double cs = cfg_.cell_size;
  const double x = (double(ix) + 0.5) * cs - hx_, y = (double(iy) + 0.5) * cs - hy_;
  if (hough_stale_ || x * x + y * y > hough_radius_ * hough_radius_) {
    hough_stale_ = true;  // commit() rebuilds the accumulator over the larger room
    return;
  }
  const std::uint64_t id = key(ix, iy);
  for (int k = 0; k < kAngles; ++k) {
    const long r = std::lround((x * cos_[std::size_t(k)] + y * sin_[std::size_t(k)]) / cs) + rho_offset_;
    const std::size_t b = std::size_t(k * rho_bins_ + r);
    acc_[b] += delta;
    std::vector<std::uint64_t>& list = bins_[b];
    if (delta > 0) {
      list.push_back(id);
    } else {
      const auto it = std::find(list.begin(), list.end(), id);
      if (it != list.end()) *it = list.back(), list.pop_back();
    }
  }
}

void WallMap::touch(Cell& c, long ix, long iy) {
  if (c.stamp == stamp_) return;
  c.stamp = stamp_;
  touched_.emplace_back(ix, iy);
}

void WallMap::start(double x, double y) {
  if (started_) return;
  started_ = true;
  hx_ = x, hy_ = y;
}

void WallMap::add_point(double x, double y, double height) {
  start(x, y);
  cover(x, y, x, y);
  const double cs = cfg_.cell_size;
  const long ix = long(std::floor(x / cs)), iy = long(std::floor(y / cs));
  Cell& c = *cell(ix, iy);
  ++c.seen;
  if (height >= cfg_.min_height && height <= cfg_.max_height) ++c.hits;
  touch(c, ix, iy);
}

void WallMap::add_frame(const Frame::Cloud& cloud, const Eigen::Isometry3d& camera_to_map,
                        const std::optional<Eigen::Vector4d>& floor, const Intrinsics* intrinsics) {
  ++frames_;
  const Eigen::Vector3d cam = camera_to_map.translation();
  trail_.emplace_back(cam.x(), cam.y());
  start(cam.x(), cam.y());
  const double range = cfg_.max_range;
  cover(cam.x() - range, cam.y() - range, cam.x() + range, cam.y() + range);
  const Eigen::Matrix3f r = camera_to_map.linear().cast<float>();
  const Eigen::Vector3f t = camera_to_map.translation().cast<float>();
  const Eigen::Vector4f plane = floor ? Eigen::Vector4f(floor->cast<float>()) : Eigen::Vector4f::Zero();
  const bool use_plane = bool(floor);
  const float inv = float(1.0 / cfg_.cell_size), range2 = float(range * range);
  const float lo = float(cfg_.min_height), hi = float(cfg_.max_height);
  const int w = int(cloud.width), h = int(cloud.height);
  const int stride = cfg_.pixel_stride;
  const int row_step = h > 1 ? stride : 1;
  // Up in the camera frame and the camera's height; for each sampled column the slope of the ray
  // of the top row with depth, so a point at horizontal distance d has the view's top at
  // cam_h + d * slope. Registered Kinect depth often has empty rows at the top, so the top row is
  // the highest with a sixteenth of its samples measured in any frame of the map so far (the far
  // room may be out of range in one frame).
  const Eigen::Vector3f up = use_plane ? Eigen::Vector3f(plane.head<3>()) : Eigen::Vector3f(r.row(2).transpose());
  const float cam_h = use_plane ? plane[3] : t.z();
  int top_row = -1;
  if (intrinsics && h > 1)
    for (int v = 0; v < h && top_row < 0 && (top_row_ < 0 || v < top_row_); v += stride) {
      int valid = 0, samples = 0;
      for (int u = 0; u < w; u += stride, ++samples)
        valid += std::isfinite(cloud.points[std::size_t(v) * std::size_t(w) + std::size_t(u)].z);
      if (16 * valid >= samples) top_row = v;
    }
  if (top_row >= 0) top_row_ = top_row;
  top_row = top_row_;
  const bool views = intrinsics && h > 1 && top_row >= 0;
  slopes_.assign(std::size_t(w / stride + 1), 0.f);
  if (views)
    for (int u = 0; u < w; u += stride) {
      const Eigen::Vector3f d(float((u - intrinsics->cx) / intrinsics->fx),
                              float((top_row - intrinsics->cy) / intrinsics->fy), 1.f);
      const float rise = up.dot(d), across = std::sqrt(std::max(1e-12f, d.squaredNorm() - rise * rise));
      slopes_[std::size_t(u / stride)] = rise / across;
    }
  for (int v = 0; v < h; v += row_step)
    for (int u = 0; u < w; u += stride) {
      const auto& pt = cloud.points[std::size_t(v) * std::size_t(w) + std::size_t(u)];
      if (!std::isfinite(pt.z) || !std::isfinite(pt.x) || !std::isfinite(pt.y)) continue;
      const Eigen::Vector3f p(pt.x, pt.y, pt.z);
      if (p.squaredNorm() > range2) continue;
      const Eigen::Vector3f q = r * p + t;
      const float height = use_plane ? plane.head<3>().dot(p) + plane[3] : q.z();
      const long ix = long(std::floor(q.x() * inv)), iy = long(std::floor(q.y() * inv));
      Cell* c = cell(ix, iy);
      if (!c) continue;  // float rounding at the edge of the covered box
      ++c->seen;
      if (height >= lo && height <= hi) {
        ++c->hits;
        c->top = std::max(c->top, height);
        // (only occupied cells are asked how high the view reached)
        if (views) {
          const float rise = up.dot(p), across = std::sqrt(std::max(0.f, p.squaredNorm() - rise * rise));
          c->view = std::max(c->view, cam_h + across * slopes_[std::size_t(u / stride)]);
        }
      }
      touch(*c, ix, iy);
    }
  commit();
}

void WallMap::commit() {
  for (const auto& [ix, iy] : touched_) {
    Cell& c = *cell(ix, iy);
    // A cell is occupied by enough points above the floor that are not a few noisy floor points
    // among many (far floor points scatter a few centimetres up).
    const bool occ = c.hits >= std::uint32_t(cfg_.min_hits) && double(c.hits) >= cfg_.occupied_share * double(c.seen);
    if (occ == c.occupied) continue;
    c.occupied = occ;
    vote(ix, iy, occ ? 1 : -1);
    occupied_count_ = occ ? occupied_count_ + 1 : occupied_count_ - 1;
    ++changed_;
  }
  touched_.clear();
  ++stamp_;
  if (hough_stale_) rebuild_hough();
}

const std::vector<Wall>& WallMap::walls() {
  // Refitting costs a scan of the accumulator and a look at each peak: only when enough changed.
  if (changed_ > 0 && double(changed_) >= cfg_.refit_change * double(occupied_count_)) {
    refit();
    changed_ = 0;
  }
  return walls_;
}

double WallMap::topped_share(std::size_t first, std::size_t last) {
  std::size_t known = 0, topped = 0;
  const float ceiling = float(cfg_.max_height), margin = float(cfg_.top_margin);
  for (std::size_t q = first; q < last; ++q) {
    const Cell& c = cell_of(band_[q].id);
    if (c.view < -1e8f) continue;
    ++known;
    topped += c.top < std::min(c.view, ceiling) - margin;
  }
  return known ? double(topped) / double(known) : 0.0;
}

void WallMap::pieces(const Eigen::Vector2d& n, double c, std::size_t first, std::size_t last, double min_length,
                     std::vector<Piece>& out) {
  out.clear();
  const double cs = cfg_.cell_size;
  const Eigen::Vector2d u(-n.y(), n.x()), origin = c * n;
  const double t0 = band_[first].t;
  const long steps = std::max(1L, std::lround((band_[last - 1].t - t0) / cs) + 1);
  // A cell behind counts as seen with min_hits points and a fiftieth of the run's median: the
  // depth noise of a surface seen by thousands of points puts a few of them behind it.
  counts_.clear();
  for (std::size_t q = first; q < last; ++q) counts_.push_back(cell_of(band_[q].id).seen);
  std::nth_element(counts_.begin(), counts_.begin() + std::ptrdiff_t(counts_.size() / 2), counts_.end());
  const std::uint32_t enough = std::max(std::uint32_t(cfg_.min_hits), counts_[counts_.size() / 2] / 50);
  // Per step along the line: was anything seen in the strip behind it, on either side?
  auto profile = [&](double side, std::vector<char>& seen) {
    seen.assign(std::size_t(steps), 0);
    for (long i = 0; i < steps; ++i) {
      const Eigen::Vector2d base = origin + u * (t0 + double(i) * cs);
      for (double off = 0.5 * cfg_.thickness + cs; off <= 0.5 * cfg_.thickness + cfg_.behind_depth + 1e-9; off += cs) {
        const Eigen::Vector2d p = base + side * off * n;
        const Cell* cl = cell(long(std::floor(p.x() / cs)), long(std::floor(p.y() / cs)));
        if (cl && cl->seen >= enough) {
          seen[std::size_t(i)] = 1;
          break;
        }
      }
    }
  };
  profile(1.0, seen_a_);
  profile(-1.0, seen_b_);
  const auto count = [](const std::vector<char>& v) { return std::count(v.begin(), v.end(), char(1)); };
  const std::vector<char>& behind = count(seen_a_) <= count(seen_b_) ? seen_a_ : seen_b_;
  // Cut where something was seen behind for longer than max_gap: a doorway, a window.
  const long max_stretch = std::lround(cfg_.max_gap / cs);
  std::size_t q = first;
  long a = 0;
  for (long i = 0; i <= steps; ++i) {
    if (i < steps && !behind[std::size_t(i)]) continue;
    long j = i;
    while (j < steps && behind[std::size_t(j)]) ++j;
    if (i < steps && j - i <= max_stretch) {
      i = j - 1;
      continue;
    }
    // The piece [a, i) of steps, and its cells.
    const double ta = t0 + (double(a) - 0.5) * cs, tb = t0 + (double(i) - 0.5) * cs;
    while (q < last && band_[q].t < ta) ++q;
    std::size_t e = q;
    while (e < last && band_[e].t < tb) ++e;
    if (e > q && band_[e - 1].t - band_[q].t + cs >= min_length - 1e-9) {
      long seen = 0;
      for (long k = a; k < i; ++k) seen += behind[std::size_t(k)];
      const double share = double(seen) / double(std::max(1L, i - a));
      // A wall rises out of the view (or to the ceiling); the camera saw over a sofa's back.
      if (share <= cfg_.max_seen_behind && topped_share(q, e) <= cfg_.max_topped) out.push_back({q, e, share});
    }
    q = e;
    a = j;
    i = j - 1;
    if (j >= steps) break;
  }
}

std::uint64_t WallMap::key(long ix, long iy) {
  return (std::uint64_t(std::uint32_t(std::int32_t(ix))) << 32) | std::uint32_t(std::int32_t(iy));
}

Eigen::Vector2d WallMap::centre(std::uint64_t k) const {
  const long ix = std::int32_t(std::uint32_t(k >> 32)), iy = std::int32_t(std::uint32_t(k & 0xffffffffu));
  return {(double(ix) + 0.5) * cfg_.cell_size, (double(iy) + 0.5) * cfg_.cell_size};
}

WallMap::Cell& WallMap::cell_of(std::uint64_t k) {
  return *cell(std::int32_t(std::uint32_t(k >> 32)), std::int32_t(std::uint32_t(k & 0xffffffffu)));
}

void WallMap::band(Eigen::Vector2d n, double c, std::vector<Band>& out) {
  out.clear();
  const double cs = cfg_.cell_size, half = 0.5 * cfg_.thickness, step = kPi / kAngles;
  const Eigen::Vector2d u(-n.y(), n.x());  // t runs along the line as the caller gave it
  double a = std::atan2(n.y(), n.x());
  if (a < 0) a += kPi, n = -n, c = -c;  // the same line with its normal in [0, π)
  long k = std::lround(a / step);
  if (k >= kAngles) k = 0, n = -n, c = -c, a -= kPi;
  // The cells of a Hough row at the nearest angle, over the rho bins the line can reach there.
  const double rho = c - n.dot(Eigen::Vector2d(hx_, hy_));
  // A cell's bin is its rho at that angle rounded; its rho on the line's own angle differs by at
  // most its distance from the origin times the sine of the difference.
  const double margin = hough_radius_ * std::sin(std::abs(a - double(k) * step)) + 1e-9;
  const long r0 = std::max(0L, std::lround((rho - half - margin) / cs) + rho_offset_);
  const long r1 = std::min(rho_bins_ - 1, std::lround((rho + half + margin) / cs) + rho_offset_);
  for (long r = r0; r <= r1; ++r)
    for (std::uint64_t id : bins_[std::size_t(k * rho_bins_ + r)]) {
      const Eigen::Vector2d p = centre(id);
      if (std::abs(n.dot(p) - c) <= half + 1e-9) out.push_back({u.dot(p), id});
    }
  // Ties (cells side by side across the line) in key order, whatever order the bins hold them in.
  std::sort(out.begin(), out.end(),
            [](const Band& x, const Band& y) { return x.t < y.t || (x.t == y.t && x.id < y.id); });
}

// Thesis §7.2 proposes finding the walls on the map built from many views rather than in each
// frame: here they are the long straight runs of occupied floor cells beyond which nothing was
// ever seen (the edge of what the robot observed), which a plane fit in one frame cannot tell
// from a large object's face. Hough peaks propose lines; each is refitted to its long runs, cut
// into runs at gaps again, and a run long enough with an unseen strip behind it is a wall, whose
// cells count for no later wall (but still for a later wall's length: walls share corners).
void WallMap::refit() {
  ++fits_;
  walls_.clear();
  if (occupied_count_ == 0 || hough_stale_) return;
  const double cs = cfg_.cell_size;
  const std::uint32_t claim = std::uint32_t(fits_);

  // Peaks of the band sums (the thickness in rho bins): local maxima over ±4° and ±2 bins.
  const long width = std::max(1L, std::lround(cfg_.thickness / cs));
  const long cols = rho_bins_ - width + 1;
  if (cols < 1) return;
  const double min_votes = std::max(3.0, 0.8 * cfg_.min_length / cs);
  sums_.resize(std::size_t(kAngles * cols));
  for (int k = 0; k < kAngles; ++k) {
    const std::int32_t* row = &acc_[std::size_t(k * rho_bins_)];
    std::int32_t* out = &sums_[std::size_t(k * cols)];
    std::int32_t s = 0;
    for (long r = 0; r < width; ++r) s += row[r];
    out[0] = s;
    for (long r = 1; r < cols; ++r) out[r] = s += row[r + width - 1] - row[r - 1];
  }
  struct Peak {
    std::int32_t votes;
    int k;
    long r;
  };
  std::vector<Peak> peaks;
  for (int k = 0; k < kAngles; ++k)
    for (long r = 0; r < cols; ++r) {
      const std::int32_t s = sums_[std::size_t(k * cols + r)];
      if (s < min_votes) continue;
      bool best = true;
      for (int dk = -2; dk <= 2 && best; ++dk) {
        const int kk = k + dk;
        if (kk < 0 || kk >= kAngles) continue;
        for (long dr = -2; dr <= 2; ++dr) {
          const long rr = r + dr;
          if ((dk == 0 && dr == 0) || rr < 0 || rr >= cols) continue;
          const std::int32_t o = sums_[std::size_t(kk * cols + rr)];
          // ties go to the first in scan order
          if (o > s || (o == s && (kk < k || (kk == k && rr < r)))) {
            best = false;
            break;
          }
        }
      }
      if (best) peaks.push_back({s, k, r});
    }
  std::stable_sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) { return a.votes > b.votes; });

  // Runs of a band: [first, last) ranges of cells along the line with no gap above max_gap.
  struct Run {
    std::size_t first, last;
    double length;
  };
  auto runs = [&](const std::vector<Band>& b, double min_length, std::vector<Run>& out) {
    out.clear();
    std::size_t start = 0;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      if (j < b.size() && b[j].t - b[j - 1].t - cs <= cfg_.max_gap + 1e-9) continue;
      const double length = b[j - 1].t - b[start].t + cs;
      if (length >= min_length - 1e-9) out.push_back({start, j, length});
      start = j;
    }
  };
  std::vector<Run> found;
  for (const Peak& pk : peaks) {
    if (int(walls_.size()) >= cfg_.max_walls) break;
    Eigen::Vector2d n(cos_[std::size_t(pk.k)], sin_[std::size_t(pk.k)]);
    double c = (double(pk.r) + 0.5 * double(width - 1) - double(rho_offset_)) * cs + n.dot(Eigen::Vector2d(hx_, hy_));
    // Most peaks are objects seen in many directions, or lines through several of them: only a
    // long enough run on the peak's line is worth a refit.
    band(n, c, band_);
    runs(band_, 0.8 * cfg_.min_length, found);
    // A wall's own peaks at nearby angles and offsets find its cells taken; a line through a
    // large object or a cluttered strip has cells seen on both sides, or their tops seen.
    std::size_t free = 0;
    bool edge = false;
    for (const Run& r : found) {
      for (std::size_t q = r.first; q < r.last; ++q) free += cell_of(band_[q].id).claim != claim;
      if (!edge) pieces(n, c, r.first, r.last, 0.8 * cfg_.min_length, pieces_);
      edge = edge || !pieces_.empty();
    }
    if (double(free) < min_votes || !edge) continue;
    // Least squares over those runs: the line through their cells' mean along their main direction.
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    std::size_t count = 0;
    for (const Run& r : found)
      for (std::size_t q = r.first; q < r.last; ++q) mean += centre(band_[q].id), ++count;
    mean /= double(count);
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (const Run& r : found)
      for (std::size_t q = r.first; q < r.last; ++q) {
        const Eigen::Vector2d d = centre(band_[q].id) - mean;
        cov += d * d.transpose();
      }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
    n = es.eigenvectors().col(0);  // smallest eigenvalue: the normal
    c = n.dot(mean);
    band(n, c, band_);
    runs(band_, cfg_.min_length, found);
    const Eigen::Vector2d u(-n.y(), n.x()), origin = c * n;
    for (const Run& r : found) {
      // Beyond a wall nothing is seen; a large object's face has its body or the floor behind it.
      pieces(n, c, r.first, r.last, cfg_.min_length, pieces_);
      for (const Piece& pc : pieces_) {
        // A piece mostly on walls already found is one of them again.
        std::size_t free = 0;
        for (std::size_t q = pc.first; q < pc.last; ++q) free += cell_of(band_[q].id).claim != claim;
        if (double(free) < min_votes || 2 * free < pc.last - pc.first) continue;
        Wall w;
        w.a = origin + u * (band_[pc.first].t - 0.5 * cs);
        w.b = origin + u * (band_[pc.last - 1].t + 0.5 * cs);
        w.cells = pc.last - pc.first;
        w.seen_behind = pc.behind;
        for (std::size_t q = pc.first; q < pc.last; ++q) cell_of(band_[q].id).claim = claim;
        walls_.push_back(w);
        if (int(walls_.size()) >= cfg_.max_walls) break;
      }
      if (int(walls_.size()) >= cfg_.max_walls) break;
    }
  }
}

double WallMap::on_wall_share(const std::vector<Eigen::Vector2d>& points) {
  const std::vector<Wall>& ws = walls();
  if (points.empty() || ws.empty()) return 0.0;
  std::size_t on = 0;
  for (const Eigen::Vector2d& p : points)
    for (const Wall& w : ws)
      if (w.distance(p) <= cfg_.on_wall_distance) {
        ++on;
        break;
      }
  return double(on) / double(points.size());
}

cv::Mat WallMap::picture(int ppc) const {
  long x0 = gx0_ + gw_, y0 = gy0_ + gh_, x1 = gx0_ - 1, y1 = gy0_ - 1;
  for (long y = 0; y < gh_; ++y)
    for (long x = 0; x < gw_; ++x)
      if (grid_[std::size_t(y * gw_ + x)].seen) {
        x0 = std::min(x0, gx0_ + x), x1 = std::max(x1, gx0_ + x);
        y0 = std::min(y0, gy0_ + y), y1 = std::max(y1, gy0_ + y);
      }
  for (const Eigen::Vector2d& t : trail_) {
    const long ix = long(std::floor(t.x() / cfg_.cell_size)), iy = long(std::floor(t.y() / cfg_.cell_size));
    x0 = std::min(x0, ix), x1 = std::max(x1, ix), y0 = std::min(y0, iy), y1 = std::max(y1, iy);
  }
  if (x1 < x0) return cv::Mat(1, 1, CV_8UC3, cv::Scalar(255, 255, 255));
  x0 -= 4, y0 -= 4, x1 += 4, y1 += 4;
  cv::Mat img(int((y1 - y0 + 1) * ppc), int((x1 - x0 + 1) * ppc), CV_8UC3, cv::Scalar(255, 255, 255));
  // Map y up: row 0 is the largest y.
  auto px = [&](const Eigen::Vector2d& p) {
    return cv::Point(int(std::lround((p.x() / cfg_.cell_size - double(x0)) * ppc)),
                     int(std::lround((double(y1 + 1) - p.y() / cfg_.cell_size) * ppc)));
  };
  for (long iy = y0; iy <= y1; ++iy)
    for (long ix = x0; ix <= x1; ++ix) {
      const Cell* c = cell(ix, iy);
      if (!c || c->seen < std::uint32_t(cfg_.min_hits)) continue;
      const cv::Scalar colour = c->occupied ? cv::Scalar(80, 80, 80) : cv::Scalar(215, 215, 215);
      const int col = int((ix - x0) * ppc), row = int((y1 - iy) * ppc);
      cv::rectangle(img, cv::Rect(col, row, ppc, ppc), colour, cv::FILLED);
    }
  for (std::size_t i = 1; i < trail_.size(); ++i)
    cv::line(img, px(trail_[i - 1]), px(trail_[i]), cv::Scalar(200, 120, 0), 1);
  if (!trail_.empty()) cv::circle(img, px(trail_.front()), 3, cv::Scalar(200, 120, 0), cv::FILLED);
  for (const Wall& w : walls_) cv::line(img, px(w.a), px(w.b), cv::Scalar(0, 0, 230), std::max(2, ppc), cv::LINE_AA);
  return img;
}

}  // namespace homesight::fusion
