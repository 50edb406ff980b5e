#pragma once
/// \file
/// KD-tree radius search built on nanoflann (`KDTreeSingleIndexAdaptor` with
/// the `L2_Simple_Adaptor` metric).
///
/// nanoflann is used only to find candidates: its radius tests are strict
/// (`dist < radius`) and its cell pruning accumulates round-off, so the tree
/// is asked for a slightly enlarged ball and every candidate is then accepted
/// or rejected by `detail::within`, the same inclusive predicate as the brute
/// force. The result therefore equals `brute_force_search` exactly.

#include <nanoflann.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "hvi/core/types.hpp"
#include "hvi/neighbour/neighbour.hpp"

namespace hvi::neighbour {

namespace detail {

/// nanoflann dataset adaptor over an owned copy of the points.
template <int D>
struct kd_point_cloud {
  std::vector<vec<D>> points;

  [[nodiscard]] std::size_t kdtree_get_point_count() const noexcept { return points.size(); }
  [[nodiscard]] real kdtree_get_pt(std::size_t i, std::size_t k) const noexcept {
    return points[i][static_cast<Eigen::Index>(k)];
  }
  /// No precomputed bounding box: nanoflann computes it.
  template <class BBox>
  bool kdtree_get_bbox(BBox& /*bb*/) const noexcept {
    return false;
  }
};

/// Squared pruning radius handed to nanoflann for a squared search radius
/// r2: a relative margin of 1e-9 (far above the few-ulp error of nanoflann's
/// incremental cell distances) plus the smallest normal double, so that
/// r2 == 0 still lets coincident points (distance exactly 0) through
/// nanoflann's strict `dist < worstDist()` test.
[[nodiscard]] inline real pruning_bound_squared(real r2) noexcept {
  return r2 + r2 * 1e-9 + std::numeric_limits<real>::min();
}

/// nanoflann result-set callback: counts, and writes up to `cap` of, the
/// candidates that pass the exact inclusive predicate.
template <int D>
class inclusive_radius_result {
 public:
  inclusive_radius_result(const std::vector<vec<D>>& pts, const vec<D>& q, real r2, real prune2,
                          std::uint32_t* dst, std::size_t cap) noexcept
      : pts_(pts), q_(q), r2_(r2), prune2_(prune2), dst_(dst), cap_(cap) {}

  /// SQUARED pruning radius (nanoflann's L2_Simple metric works with squared
  /// distances throughout).
  [[nodiscard]] real worstDist() const noexcept { return prune2_; }

  /// Candidate from nanoflann; its squared distance `d2` is ignored and the
  /// decision re-made with the shared exact predicate.
  bool addPoint(real /*d2*/, std::uint32_t idx) noexcept {
    if (within<D>(q_, pts_[idx], r2_)) {
      if (n_ < cap_) dst_[n_] = idx;
      ++n_;
    }
    return true;  // never stop early: we need all neighbours
  }

  /// Accepted neighbours so far.
  [[nodiscard]] std::size_t size() const noexcept { return n_; }
  /// Always true: the set accepts any number of points.
  [[nodiscard]] bool full() const noexcept { return true; }

 private:
  const std::vector<vec<D>>& pts_;
  const vec<D>& q_;
  real r2_;
  real prune2_;
  std::uint32_t* dst_;
  std::size_t cap_;
  std::size_t n_ = 0;
};

}  // namespace detail

/// KD-tree radius search (nanoflann).
///
/// Lifetime: `build` copies the points into heap storage owned by this object
/// (nanoflann keeps a reference to that storage, never to the caller's
/// buffer), so the caller's span may change or die after `build` returns and
/// the search keeps answering for the positions of the last `build`. Moving a
/// `kdtree_search` is cheap and keeps the tree valid; copying it copies the
/// points and rebuilds the tree (deterministic, so the copy answers
/// identically). A default-constructed or moved-from search is an empty
/// point set.
///
/// The neighbour criterion is the inclusive |p - q| <= radius of
/// `neighbour.hpp`; results are sorted ascending and equal to those of
/// `brute_force_search` exactly.
template <int D>
class kdtree_search {
 public:
  /// Spatial dimension of the points.
  static constexpr int dim = D;

  /// Default nanoflann leaf size.
  static constexpr std::size_t default_leaf_max_size = 10;

  /// Creates an empty search; `leaf_max_size` (>= 1) is the largest number of
  /// points in a KD-tree leaf.
  explicit kdtree_search(std::size_t leaf_max_size = default_leaf_max_size)
      : leaf_max_size_(leaf_max_size == 0 ? 1 : leaf_max_size) {}

  /// Copies the points of `other` and rebuilds the tree over them.
  kdtree_search(const kdtree_search& other) : leaf_max_size_(other.leaf_max_size_) {
    if (other.cloud_) build(other.cloud_->points);
  }
  /// Copy-assigns by copying the points and rebuilding the tree.
  kdtree_search& operator=(const kdtree_search& other) {
    if (this != &other) {
      kdtree_search tmp(other);
      *this = std::move(tmp);
    }
    return *this;
  }
  /// Moves the tree and its points (the heap addresses nanoflann refers to do
  /// not change).
  kdtree_search(kdtree_search&&) noexcept = default;
  /// Move assignment; see the move constructor.
  kdtree_search& operator=(kdtree_search&& other) noexcept {
    if (this != &other) {
      tree_ = std::move(other.tree_);  // old tree goes before the old cloud
      cloud_ = std::move(other.cloud_);
      leaf_max_size_ = other.leaf_max_size_;
    }
    return *this;
  }
  /// Destructor.
  ~kdtree_search() = default;

  /// Copies `points` and builds the KD tree over the copy.
  /// \throws std::length_error for more than 2^32 - 1 points.
  void build(std::span<const vec<D>> points) {
    detail::check_point_count(points.size());
    auto cloud = std::make_unique<cloud_t>();
    cloud->points.assign(points.begin(), points.end());
    // The tree constructor builds the index over *cloud; both live on the
    // heap, so their addresses survive moves of *this.
    auto tree = std::make_unique<tree_t>(D, *cloud, nanoflann::KDTreeSingleIndexAdaptorParams(leaf_max_size_));
    // Replace the old tree before the old cloud it refers to (strong
    // exception guarantee: nothing of *this changed if the above threw).
    tree_ = std::move(tree);
    cloud_ = std::move(cloud);
  }

  /// For every query q, the sorted indices of all points p with
  /// |p - q| <= radius (boundary inclusive), written to `out` (previous
  /// contents discarded). Parallel over queries with OpenMP; thread-safe on a
  /// const object.
  /// \throws std::invalid_argument if radius is negative or NaN.
  void query(std::span<const vec<D>> queries, real radius, csr_list& out) const {
    const real r2 = detail::checked_radius_squared(radius);
    query_squared(queries, [r2](std::size_t) noexcept { return r2; }, out);
  }

  /// Per-query radii: for every query q_i, the sorted indices of all points
  /// p with |p - q_i| <= radii[i] (inclusive, the same predicate as above).
  /// Parallel over queries with OpenMP; thread-safe on a const object.
  /// \throws std::invalid_argument if radii and queries differ in length or a
  ///         radius is negative or NaN.
  void query(std::span<const vec<D>> queries, std::span<const real> radii, csr_list& out) const {
    detail::check_radii(queries.size(), radii);
    query_squared(queries, [radii](std::size_t i) noexcept { return radii[i] * radii[i]; }, out);
  }

  /// Number of points of the last `build` (0 if never built).
  [[nodiscard]] std::size_t size() const noexcept { return cloud_ ? cloud_->points.size() : 0; }

  /// The copy of the points taken by the last `build` (empty if never built).
  [[nodiscard]] std::span<const vec<D>> points() const noexcept {
    return cloud_ ? std::span<const vec<D>>(cloud_->points) : std::span<const vec<D>>();
  }

  /// Largest number of points per KD-tree leaf.
  [[nodiscard]] std::size_t leaf_max_size() const noexcept { return leaf_max_size_; }

 private:
  // The one search of both queries: squared radius r2_of(i) for query i.
  template <class R2>
  void query_squared(std::span<const vec<D>> queries, const R2& r2_of, csr_list& out) const {
    const tree_t* const tree = (cloud_ && !cloud_->points.empty()) ? tree_.get() : nullptr;
    const std::vector<vec<D>>* const pts = cloud_ ? &cloud_->points : nullptr;
    // eps = 0 (exact search); sorting by distance is irrelevant for a custom
    // result set, we sort by index ourselves.
    const nanoflann::SearchParams params(32, 0.0f, false);
    detail::fill_csr(queries.size(), out,
                     [&](std::size_t qi, std::uint32_t* dst, std::size_t cap) noexcept {
                       if (tree == nullptr) return std::size_t{0};
                       const vec<D>& q = queries[qi];
                       const real r2 = r2_of(qi);
                       detail::inclusive_radius_result<D> result(*pts, q, r2, detail::pruning_bound_squared(r2), dst, cap);
                       // nanoflann radius search: with the L2_Simple metric all
                       // distances are SQUARED -- the radius it prunes with is
                       // result.worstDist() (the pruning bound), a squared length,
                       // and the distance passed to addPoint is squared.
                       tree->radiusSearchCustomCallback(q.data(), result, params);
                       const std::size_t n = result.size();
                       if (cap > 0) std::sort(dst, dst + std::min(n, cap));
                       return n;
                     });
  }

  using cloud_t = detail::kd_point_cloud<D>;
  using metric_t = nanoflann::L2_Simple_Adaptor<real, cloud_t, real, std::uint32_t>;
  using tree_t = nanoflann::KDTreeSingleIndexAdaptor<metric_t, cloud_t, D, std::uint32_t>;

  std::size_t leaf_max_size_;
  std::unique_ptr<cloud_t> cloud_;  // declared before tree_: destroyed after it
  std::unique_ptr<tree_t> tree_;    // refers to *cloud_
};

}  // namespace hvi::neighbour
