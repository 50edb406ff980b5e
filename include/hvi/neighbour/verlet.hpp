#pragma once
/// \file
/// Verlet (skin) neighbour lists: lists built with radius cutoff + skin are
/// reused over several steps and rebuilt only when particles may have moved
/// far enough for a true neighbour to be missing.

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hvi/core/types.hpp"
#include "hvi/neighbour/kdtree.hpp"
#include "hvi/neighbour/neighbour.hpp"

namespace hvi::neighbour {

/// Everything a `verlet_lists` needs for a bit-identical restart.
///
/// The lists themselves are not part of the state: they are a deterministic
/// function of the reference positions and of cutoff + build_skin, and
/// `verlet_lists::restore` recomputes them. Checkpointing these members
/// exactly (doubles bit for bit) is sufficient.
template <int D>
struct verlet_state {
  /// Positions at the last build (empty before the first build).
  std::vector<vec<D>> reference_positions;
  /// Cutoff passed to `update` at the last build.
  real cutoff = 0;
  /// Skin in force at the last build (the lists' radius is cutoff + build_skin).
  real build_skin = 0;
  /// Skin that the next build will use (see `verlet_lists::set_skin`).
  real skin = 0;
  /// Number of builds so far.
  std::size_t rebuilds = 0;
  /// Whether the lists are valid for `reference_positions` (false before the
  /// first build and after `verlet_lists::invalidate`).
  bool built = false;

  /// Member-wise equality (exact comparison of the doubles).
  friend bool operator==(const verlet_state&, const verlet_state&) = default;
};

/// Verlet neighbour lists over one point set, owning a search policy.
///
/// `update(x, cutoff)` rebuilds the search and the lists, with radius
/// cutoff + skin around the positions x, when
///  - there is no valid build yet (first call, after `invalidate`), or the
///    number of particles changed;
///  - some particle moved more than (cutoff_b + skin_b - cutoff)/2 away from
///    its reference position (its position at the last build), where
///    cutoff_b and skin_b are those of the last build: with an unchanged
///    cutoff this is skin/2; a cutoff that grew (variable smoothing length)
///    uses up part of the skin.
///
/// Why skin/2: a pair i, j at distance r_ij <= cutoff now was at distance
/// <= r_ij + |d_i| + |d_j| at the last build (triangle inequality, d the
/// displacements). As long as every |d| <= skin/2 -- the worst case being
/// two particles each moving skin/2 straight toward each other -- that is
/// <= cutoff + skin, so the pair is in the lists. Hence, between rebuilds,
/// `lists()` is a superset of the true neighbours within the current cutoff
/// (up to the rounding of the last few ulps); callers must filter the
/// candidates by their actual distance. The displacement test is made on
/// squared lengths, |d|^2 > (skin/2)^2, and a non-finite displacement also
/// triggers a rebuild.
///
/// Particle identity is by index: if particles are reordered, added or
/// removed at constant count, call `invalidate()` before the next `update`.
///
/// \tparam D      spatial dimension
/// \tparam Search search policy satisfying `NeighbourSearch<Search, D>`
template <int D, class Search = kdtree_search<D>>
  requires NeighbourSearch<Search, D>
class verlet_lists {
 public:
  /// Spatial dimension.
  static constexpr int dim = D;

  /// Creates empty lists with the given skin (>= 0) and search policy.
  /// \throws std::invalid_argument for a negative or non-finite skin.
  explicit verlet_lists(real skin = 0, Search search = Search{}) : search_(std::move(search)) {
    set_skin(skin);
  }

  /// Rebuilds if needed (see the class documentation) and returns whether it
  /// did. On a rebuild, the reference positions become x and the lists hold,
  /// for each particle, the sorted indices of all particles within
  /// cutoff + skin (inclusive, itself included).
  /// \throws std::invalid_argument for a negative or non-finite cutoff.
  bool update(std::span<const vec<D>> x, real cutoff) {
    check_length(cutoff, "cutoff");
    if (!needs_rebuild(x, cutoff)) return false;
    state_.reference_positions.assign(x.begin(), x.end());
    state_.cutoff = cutoff;
    state_.build_skin = state_.skin;
    state_.built = false;  // stays false if the build below throws
    rebuild_lists();
    ++state_.rebuilds;
    return true;
  }

  /// Whether `update(x, cutoff)` would rebuild. Parallel with OpenMP.
  [[nodiscard]] bool needs_rebuild(std::span<const vec<D>> x, real cutoff) const {
    if (!state_.built || x.size() != state_.reference_positions.size()) return true;
    // The lists hold every pair within R = cutoff_b + skin_b of the last
    // build. A pair now within the (possibly grown) cutoff c was within
    // c + 2 d_max then, so the lists stay complete while
    // 2 d_max <= R - c: the margin left is shared between motion and a
    // growing cutoff (variable smoothing length).
    const real margin = state_.cutoff + state_.build_skin - cutoff;
    if (margin < 0) return true;
    const real half = real(0.5) * margin;
    const real limit2 = half * half;
    const vec<D>* const ref = state_.reference_positions.data();
    if (relative_) return moved_apart(x, ref, limit2);
    return any_beyond(x, ref, vec<D>::Zero(), limit2);
  }

  /// The relative criterion (off by default): rebuild when some particle
  /// moved more than margin/2 away from c + its reference position, with c
  /// the centre of the displacements' bounding box, instead of from its
  /// reference position. Why it is safe: a pair's distance changed by
  /// |d_i - d_j| <= |d_i - c| + |d_j - c|, for any c. Why it pays: a body
  /// in uniform motion (PySPH's impact scene: a projectile at 3.1 km/s onto
  /// a plate at rest) no longer rebuilds at every skin/2 of its travel but
  /// at every skin/2 of the displacements' spread, here about half as
  /// often. Not for lists that mirror points across planes (symmetry
  /// ghosts): the mirror of d_j is not d_j, and the solver keeps the
  /// absolute criterion there.
  void set_relative(bool on) noexcept { relative_ = on; }
  /// Whether the relative criterion is on (see `set_relative`).
  [[nodiscard]] bool relative() const noexcept { return relative_; }
  /// Largest displacement |x_i - reference_i| since the last build (0 with no
  /// valid build). \throws std::invalid_argument if the particle count differs
  /// from that of the last build.
  [[nodiscard]] real max_displacement(std::span<const vec<D>> x) const {
    if (!state_.built) return 0;
    if (x.size() != state_.reference_positions.size())
      throw std::invalid_argument("hvi::neighbour::verlet_lists: particle count changed");
    real m2 = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
      m2 = std::max(m2, detail::distance_squared<D>(x[i], state_.reference_positions[i]));
    return std::sqrt(m2);
  }

  /// The neighbour lists of the last build (radius `list_radius()` around the
  /// reference positions); empty before the first build.
  [[nodiscard]] const csr_list& lists() const noexcept { return lists_; }

  /// Number of builds so far.
  [[nodiscard]] std::size_t rebuilds() const noexcept { return state_.rebuilds; }

  /// Skin used by the next build.
  [[nodiscard]] real skin() const noexcept { return state_.skin; }

  /// Sets the skin (>= 0) for the next build. The current lists keep the
  /// skin they were built with (`build_skin()`), and the skin/2 criterion
  /// uses that one, so changing the skin never invalidates a valid build.
  /// \throws std::invalid_argument for a negative or non-finite skin.
  void set_skin(real skin) {
    check_length(skin, "skin");
    state_.skin = skin;
  }

  /// Skin of the last build.
  [[nodiscard]] real build_skin() const noexcept { return state_.build_skin; }

  /// Cutoff of the last build.
  [[nodiscard]] real build_cutoff() const noexcept { return state_.cutoff; }

  /// Radius of the current lists: cutoff + skin of the last build.
  [[nodiscard]] real list_radius() const noexcept { return state_.cutoff + state_.build_skin; }

  /// Positions at the last build.
  [[nodiscard]] std::span<const vec<D>> reference_positions() const noexcept {
    return state_.reference_positions;
  }

  /// Whether a valid build exists.
  [[nodiscard]] bool built() const noexcept { return state_.built; }

  /// Forces a rebuild at the next `update` (e.g. after reordering particles).
  void invalidate() noexcept { state_.built = false; }

  /// The search policy (built over the reference positions).
  [[nodiscard]] const Search& search() const noexcept { return search_; }

  /// The complete restart state (see `verlet_state`).
  [[nodiscard]] const verlet_state<D>& state() const noexcept { return state_; }

  /// Restores a checkpointed state: rebuilds the search and the lists from
  /// the reference positions with radius cutoff + build_skin (unless
  /// `s.built` is false), without counting a rebuild. Afterwards this object
  /// behaves bit-identically to the one `s` was taken from.
  /// \throws std::invalid_argument for an inconsistent state (negative or
  ///         non-finite cutoff/skins).
  void restore(verlet_state<D> s) {
    check_length(s.cutoff, "cutoff");
    check_length(s.build_skin, "build_skin");
    check_length(s.skin, "skin");
    const bool built = s.built;
    s.built = false;
    state_ = std::move(s);
    lists_.clear();
    if (built) {
      rebuild_lists();
    }
  }

 private:
  static void check_length(real v, const char* what) {
    if (!(v >= 0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("hvi::neighbour::verlet_lists: ") + what +
                                  " must be finite and >= 0");
  }

  /// Builds search and lists from state_ (reference positions, radius).
  void rebuild_lists() {
    search_.build(std::span<const vec<D>>(state_.reference_positions));
    search_.query(std::span<const vec<D>>(state_.reference_positions), list_radius(), lists_);
    state_.built = true;
  }

  // The relative criterion: the displacements' bounding box, its centre c,
  // then whether some |d_i - c|^2 exceeds limit2 (NaN counts as too far).
  static bool moved_apart(std::span<const vec<D>> x, const vec<D>* ref, real limit2) {
    const auto n = static_cast<std::ptrdiff_t>(x.size());
    vec<D> lo = vec<D>::Constant(std::numeric_limits<real>::infinity());
    vec<D> hi = vec<D>::Constant(-std::numeric_limits<real>::infinity());
    bool finite = true;
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const vec<D> d = x[k] - ref[k];
      finite = finite && d.allFinite();
      lo = lo.cwiseMin(d);
      hi = hi.cwiseMax(d);
    }
    if (!finite) return true;
    return any_beyond(x, ref, real(0.5) * (lo + hi), limit2);
  }

  // Whether some |x_i - ref_i - c|^2 exceeds limit2 (NaN counts as too far).
  // Parallel with OpenMP.
  static bool any_beyond(std::span<const vec<D>> x, const vec<D>* ref, const vec<D>& c, real limit2) {
    const auto n = static_cast<std::ptrdiff_t>(x.size());
    bool moved_too_far = false;
#ifdef _OPENMP
#pragma omp parallel for schedule(static) reduction(|| : moved_too_far) if (n >= 4096)
#endif
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const real d2 = detail::distance_squared<D>(x[k] - c, ref[k]);
      moved_too_far = moved_too_far || !(d2 <= limit2);
    }
    return moved_too_far;
  }

  Search search_;
  verlet_state<D> state_;
  csr_list lists_;
  bool relative_ = false;
};

}  // namespace hvi::neighbour
