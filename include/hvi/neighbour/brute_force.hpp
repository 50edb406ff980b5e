#pragma once
/// \file
/// O(N M) all-pairs neighbour search: the reference implementation against
/// which the KD tree is tested, and a reasonable choice for a few hundred
/// points.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "hvi/core/types.hpp"
#include "hvi/neighbour/neighbour.hpp"

namespace hvi::neighbour {

/// Brute-force radius search: every query is compared with every point.
///
/// `build` stores a copy of the points, so the caller's buffer may change or
/// die after `build` returns; the search always sees the positions of the
/// last `build`. A default-constructed search is an empty point set.
/// The neighbour criterion is the inclusive |p - q| <= radius of
/// `neighbour.hpp`, evaluated by the same `detail::within` as the KD tree.
template <int D>
class brute_force_search {
 public:
  /// Spatial dimension of the points.
  static constexpr int dim = D;

  /// Replaces the point set by a copy of `points`.
  /// \throws std::length_error for more than 2^32 - 1 points.
  void build(std::span<const vec<D>> points) {
    detail::check_point_count(points.size());
    points_.assign(points.begin(), points.end());
  }

  /// For every query q, the sorted indices of all points p with
  /// |p - q| <= radius (boundary inclusive), written to `out` (previous
  /// contents discarded). Parallel over queries with OpenMP.
  /// \throws std::invalid_argument if radius is negative or NaN.
  void query(std::span<const vec<D>> queries, real radius, csr_list& out) const {
    const real r2 = detail::checked_radius_squared(radius);
    query_squared(queries, [r2](std::size_t) noexcept { return r2; }, out);
  }

  /// Per-query radii: for every query q_i, the sorted indices of all points
  /// p with |p - q_i| <= radii[i] (inclusive). Parallel over queries.
  /// \throws std::invalid_argument if radii and queries differ in length or a
  ///         radius is negative or NaN.
  void query(std::span<const vec<D>> queries, std::span<const real> radii, csr_list& out) const {
    detail::check_radii(queries.size(), radii);
    query_squared(queries, [radii](std::size_t i) noexcept { return radii[i] * radii[i]; }, out);
  }

  /// Number of points of the last `build`.
  [[nodiscard]] std::size_t size() const noexcept { return points_.size(); }

  /// The copy of the points taken by the last `build`.
  [[nodiscard]] std::span<const vec<D>> points() const noexcept { return points_; }

 private:
  // The one search of both queries: squared radius r2_of(i) for query i.
  template <class R2>
  void query_squared(std::span<const vec<D>> queries, const R2& r2_of, csr_list& out) const {
    const vec<D>* const pts = points_.data();
    const std::size_t np = points_.size();
    detail::fill_csr(queries.size(), out,
                     [&](std::size_t qi, std::uint32_t* dst, std::size_t cap) noexcept {
                       const vec<D>& q = queries[qi];
                       const real r2 = r2_of(qi);
                       std::size_t n = 0;
                       // Ascending j, so each list comes out sorted.
                       for (std::size_t j = 0; j < np; ++j) {
                         if (detail::within<D>(q, pts[j], r2)) {
                           if (n < cap) dst[n] = static_cast<std::uint32_t>(j);
                           ++n;
                         }
                       }
                       return n;
                     });
  }

  std::vector<vec<D>> points_;
};

}  // namespace hvi::neighbour
