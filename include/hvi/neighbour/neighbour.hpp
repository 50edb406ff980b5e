#pragma once
/// \file
/// Common vocabulary of the neighbour searches: the compressed-sparse-row
/// result type `csr_list`, the `NeighbourSearch` concept that every search
/// policy satisfies, and the (internal) machinery shared by the policies.
///
/// Conventions shared by all searches in `hvi::neighbour`:
///  - A point p is a neighbour of a query q iff |p - q|^2 <= radius^2, where
///    both sides are evaluated in double precision, |p - q|^2 as the sum over
///    the components k = 0 .. D-1 (in that order) of (q_k - p_k)^2. The
///    boundary is INCLUSIVE: a point exactly on the sphere of radius `radius`
///    is a neighbour. Every policy applies this very same predicate
///    (`detail::within`), so the brute-force and KD-tree results are equal
///    bit for bit, not merely up to round-off. (For SPH the choice is
///    harmless: kernels vanish at the edge of their support.)
///  - The lists of each query are sorted ascending. When the query set is the
///    point set, each point is its own neighbour (distance 0).
///  - Point indices are `std::uint32_t`; a search refuses point sets with
///    more than 2^32 - 1 points (`std::length_error`).
///  - Queries run in parallel with OpenMP when it is enabled, each query's
///    list in its own slice, so the result does not depend on the thread
///    count (`detail::fill_csr`).

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "hvi/core/types.hpp"

namespace hvi::neighbour {

/// Compressed-sparse-row neighbour lists: neighbours of query i are
/// indices[offsets[i] .. offsets[i+1]), sorted ascending, including i itself
/// when the query set is the point set.
///
/// After a query over n queries, `offsets` has n + 1 entries with
/// `offsets[0] == 0` and `offsets[n] == indices.size()`. A default-constructed
/// list has no offsets at all and `size() == 0`.
struct csr_list {
  /// Start of each query's list in `indices`; one more entry than queries.
  std::vector<std::size_t> offsets;
  /// Concatenated neighbour indices (indices into the searched point set).
  std::vector<std::uint32_t> indices;

  /// Number of queries (lists).
  [[nodiscard]] std::size_t size() const noexcept {
    return offsets.empty() ? 0 : offsets.size() - 1;
  }

  /// The sorted neighbours of query `i` (no bounds check beyond Debug asserts
  /// of the standard library).
  [[nodiscard]] std::span<const std::uint32_t> operator[](std::size_t i) const noexcept {
    return {indices.data() + offsets[i], offsets[i + 1] - offsets[i]};
  }

  /// Total number of (query, neighbour) entries over all lists.
  [[nodiscard]] std::size_t total() const noexcept { return indices.size(); }

  /// Removes all lists (`size() == 0` afterwards); keeps the capacity.
  void clear() noexcept {
    offsets.clear();
    indices.clear();
  }

  /// Element-wise equality of offsets and indices.
  friend bool operator==(const csr_list&, const csr_list&) = default;
};

/// A neighbour-search policy in D dimensions.
///
/// A model `S` exposes `S::dim == D`, a mutating `build(points)` which takes
/// the point set (a policy must not rely on the caller keeping `points`
/// alive after `build` returns unless it documents otherwise) and a `const`
/// `query(queries, radius, out)` filling `out` with, for every query, the
/// sorted indices of all points p with |p - q| <= radius (inclusive, see the
/// file documentation). `query` must be safe to call concurrently on a
/// const object.
template <class S, int D>
concept NeighbourSearch =
    std::movable<S> &&
    requires(S& s, const S& cs, std::span<const vec<D>> pts, real radius, csr_list& out) {
      requires(S::dim == D);
      { s.build(pts) } -> std::same_as<void>;
      { cs.query(pts, radius, out) } -> std::same_as<void>;
    };

/// Internal helpers shared by the search policies; not part of the API.
namespace detail {

/// |a - b|^2 summed over components in the fixed order 0 .. D-1. This is the
/// one distance evaluation of every policy, so their decisions agree exactly.
template <int D>
[[nodiscard]] inline real distance_squared(const vec<D>& a, const vec<D>& b) noexcept {
  real s = 0;
  for (int k = 0; k < D; ++k) {
    const real d = a[k] - b[k];
    s += d * d;
  }
  return s;
}

/// The neighbour predicate: |p - q|^2 <= r2 (inclusive boundary).
template <int D>
[[nodiscard]] inline bool within(const vec<D>& q, const vec<D>& p, real r2) noexcept {
  return distance_squared<D>(q, p) <= r2;
}

/// Validates a search radius and returns its square.
/// \throws std::invalid_argument if radius is negative or NaN (+inf is
///         accepted and selects every point).
[[nodiscard]] inline real checked_radius_squared(real radius) {
  if (!(radius >= 0)) throw std::invalid_argument("hvi::neighbour: search radius must be >= 0");
  return radius * radius;
}

/// Validates per-query radii: one per query, each >= 0 (+inf accepted).
/// \throws std::invalid_argument otherwise.
inline void check_radii(std::size_t n_queries, std::span<const real> radii) {
  if (radii.size() != n_queries)
    throw std::invalid_argument("hvi::neighbour: " + std::to_string(radii.size()) + " radii for " +
                                std::to_string(n_queries) + " queries");
  for (real r : radii)
    if (!(r >= 0)) throw std::invalid_argument("hvi::neighbour: search radius must be >= 0");
}

/// Refuses point sets whose indices do not fit the `std::uint32_t` of
/// `csr_list::indices`.
inline void check_point_count(std::size_t n) {
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("hvi::neighbour: more than 2^32 - 1 points");
}

/// Below this many queries, `fill_csr` runs serially (a parallel region
/// costs more than it saves).
inline constexpr std::ptrdiff_t parallel_threshold = 256;

/// Fills `out` for `n_queries` queries, running each query once.
///
/// `visit(q, dst, cap)` must return the number of neighbours of query q and,
/// when `cap > 0`, write the first min(count, cap) of them, sorted ascending,
/// to `dst[0 .. cap)`; with `cap == 0` it only counts (dst may be null).
/// `visit` is called concurrently from OpenMP threads and must be
/// thread-safe and must not throw. Each thread visits its queries into a
/// scratch array (grown and the query repeated when a list does not fit)
/// and appends the lists to its own store; the prefix sum of the counts
/// gives the offsets, and the lists are copied to their slices of
/// `out.indices`. Each query's list depends only on the query, so the result
/// is identical for any number of threads and any schedule. (An earlier
/// version ran every query twice, once to count and once to write: the
/// search and fill were 15% of a step of the PySPH scene, now 10%,
/// bench/PYSPH.md.)
/// \throws std::logic_error if a repeated query gives a different count (a
///         non-deterministic `visit`, i.e. a bug).
template <class Visit>
void fill_csr(std::size_t n_queries, csr_list& out, const Visit& visit) {
  out.offsets.assign(n_queries + 1, 0);
  const auto nq = static_cast<std::ptrdiff_t>(n_queries);
  std::size_t* const counts = out.offsets.data() + 1;
  int threads = 1;
#ifdef _OPENMP
  if (nq >= parallel_threshold) threads = omp_get_max_threads();
#endif
  // Per-thread stores and scratch arrays, and the query -> (thread, place)
  // map, kept between calls (thread_local: OpenMP's pool threads persist), so
  // that a rebuild allocates and faults in no fresh memory.
  std::vector<std::vector<std::uint32_t>*> store(static_cast<std::size_t>(threads));
  // (The map is the calling thread's: inside the parallel region only these
  // pointers name it, a thread_local's name there would be each thread's own.)
  static thread_local std::vector<std::size_t> where_store;
  static thread_local std::vector<int> owner_store;
  where_store.resize(n_queries);
  owner_store.resize(n_queries);
  std::size_t* const where = where_store.data();
  int* const owner = owner_store.data();
  bool mismatch = false;
#ifdef _OPENMP
#pragma omp parallel num_threads(threads) reduction(|| : mismatch)
#endif
  {
    int t = 0;
#ifdef _OPENMP
    t = omp_get_thread_num();
#endif
    static thread_local std::vector<std::uint32_t> st, scratch;
    st.clear();
    if (scratch.size() < 256) scratch.resize(256);
    store[static_cast<std::size_t>(t)] = &st;
#ifdef _OPENMP
#pragma omp for schedule(dynamic, 64)
#endif
    for (std::ptrdiff_t q = 0; q < nq; ++q) {
      const auto i = static_cast<std::size_t>(q);
      std::size_t n = visit(i, scratch.data(), scratch.size());
      if (n > scratch.size()) {
        scratch.resize(std::max(n, 2 * scratch.size()));
        const std::size_t again = visit(i, scratch.data(), scratch.size());
        mismatch = mismatch || again != n;
      }
      counts[i] = n;
      owner[i] = t;
      where[i] = st.size();
      st.insert(st.end(), scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(std::min(n, scratch.size())));
    }
  }
  if (mismatch) throw std::logic_error("hvi::neighbour: a repeated query gave a different count");

  std::partial_sum(out.offsets.begin(), out.offsets.end(), out.offsets.begin());
  out.indices.resize(out.offsets.back());
  const std::size_t* const offsets = out.offsets.data();
  std::uint32_t* const indices = out.indices.data();
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if (nq >= parallel_threshold)
#endif
  for (std::ptrdiff_t q = 0; q < nq; ++q) {
    const auto i = static_cast<std::size_t>(q);
    const auto& st = *store[static_cast<std::size_t>(owner[i])];
    std::copy_n(st.data() + where[i], offsets[i + 1] - offsets[i], indices + offsets[i]);
  }
}

}  // namespace detail
}  // namespace hvi::neighbour
