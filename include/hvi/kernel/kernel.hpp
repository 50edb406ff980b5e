#pragma once
/// \file
/// The SPH smoothing-kernel concept and kernel-independent helpers.
///
/// A kernel in hvi is a stateless value type with only static members:
///
/// \code
/// struct my_kernel {
///   static constexpr const char* name = "my_kernel";
///   static constexpr real support = 2.0;                       // in units of h
///   template <int D> static real W(real r, real h) noexcept;     // normalised in R^D
///   template <int D> static real dWdr(real r, real h) noexcept;  // dW/dr, <= 0
/// };
/// \endcode
///
/// Conventions shared by every kernel of this directory:
///  - `h` is the smoothing length; the kernel vanishes identically for
///    `r >= support * h`, where `support * h` is evaluated in floating point
///    exactly as `support_radius<K>(h)` does, so a neighbour search using that
///    cut-off radius and the kernel agree on which pairs interact.
///  - `W<D>` integrates to one over R^D (D = 1, 2, 3), with `r` the Euclidean
///    distance in D dimensions (no geometric weighting: axisymmetric or
///    slab-symmetric corrections are the solver's business).
///  - `dWdr<D>` is the radial derivative dW/dr, non-positive on [0, support*h)
///    and zero at r = 0 for every kernel provided here.

#include <cmath>
#include <concepts>
#include <cstddef>

#include "hvi/core/types.hpp"

namespace hvi::kernel {

/// Implementation details of the kernels; not part of the public interface.
namespace detail {

/// x^N for a small non-negative compile-time N (used for h^D, h^(D+1)).
template <int N>
[[nodiscard]] constexpr real ipow(real x) noexcept {
  static_assert(N >= 0, "ipow: negative exponent");
  real p = real(1);
  for (int k = 0; k < N; ++k) p *= x;
  return p;
}

}  // namespace detail

/// A smoothing kernel usable in `D` dimensions.
///
/// Requires a static `support` (support radius in units of h, convertible to
/// `real`), a static `name` (convertible to `const char*`), and static member
/// templates `W<D>(r, h)` and `dWdr<D>(r, h)` both returning exactly `real`.
template <class K, int D>
concept Kernel = (D >= 1 && D <= 3) && requires(real r, real h) {
  { K::support } -> std::convertible_to<real>;
  { K::name } -> std::convertible_to<const char*>;
  { K::template W<D>(r, h) } -> std::same_as<real>;
  { K::template dWdr<D>(r, h) } -> std::same_as<real>;
};

/// The cut-off radius `K::support * h` beyond which (inclusive) kernel `K`
/// vanishes; use this for neighbour searches.
template <class K>
[[nodiscard]] constexpr real support_radius(real h) noexcept {
  return K::support * h;
}

/// Gradient of the kernel with respect to the position of particle i,
/// \f$\nabla_i W(|x_i - x_j|, h) = \frac{dW}{dr}\,\frac{x_i - x_j}{r}\f$.
///
/// \param xij  x_i - x_j (note the order: the gradient points from j to i
///             scaled by dW/dr <= 0, i.e. towards j)
/// \param r    |xij|, passed in because callers have it already
/// \param h    smoothing length
/// \return the gradient; the zero vector when r == 0 (self-pair or
///         coincident particles), where the radial direction is undefined and
///         dW/dr vanishes for every kernel provided here.
///
/// Antisymmetry: grad_W(xji) = -grad_W(xij).
template <int D, class K>
  requires Kernel<K, D>
[[nodiscard]] inline vec<D> grad_W(const vec<D>& xij, real r, real h) noexcept {
  if (!(r > real(0))) return vec<D>::Zero();
  return (K::template dWdr<D>(r, h) / r) * xij;
}

/// Convenience overload of grad_W() computing r = |xij| itself.
template <int D, class K>
  requires Kernel<K, D>
[[nodiscard]] inline vec<D> grad_W(const vec<D>& xij, real h) noexcept {
  return grad_W<D, K>(xij, xij.norm(), h);
}

/// A kernel's value and gradient factor at one pair, from the squared
/// distance: what the solver's pair loop needs (`evaluate_pair`).
struct pair_value {
  /// W(r, h).
  real W = 0;
  /// (dW/dr)(r, h) / r, so that grad_i W_ij = dWdr_over_r * x_ij (0 at r = 0
  /// and outside the support).
  real dWdr_over_r = 0;
};

/// Whether kernel K supplies its own fused `pair<D>(r2, h)` returning a
/// `pair_value` (one evaluation of the shared parts, e.g. a single exp for
/// the Gaussian and no square root).
template <class K, int D>
concept HasFusedPair = requires(real r2, real h) {
  { K::template pair<D>(r2, h) } -> std::same_as<pair_value>;
};

/// W and (dW/dr)/r at squared distance r2 (>= 0) and smoothing length h.
/// Uses the kernel's fused `pair` where it has one, otherwise W and dWdr at
/// r = sqrt(r2). Both ways give W(r, h) and dWdr(r, h)/r to rounding
/// (tests/test_kernels.cpp checks every kernel against its W and dWdr);
/// r2 = 0 gives dWdr_over_r = 0.
template <int D, class K>
  requires Kernel<K, D>
[[nodiscard]] HVI_ALWAYS_INLINE pair_value evaluate_pair(real r2, real h) noexcept {
  if constexpr (HasFusedPair<K, D>) {
    return K::template pair<D>(r2, h);
  } else {
    const real r = std::sqrt(r2);
    pair_value out;
    out.W = K::template W<D>(r, h);
    out.dWdr_over_r = r > real(0) ? K::template dWdr<D>(r, h) / r : real(0);
    return out;
  }
}

/// Whether kernel K supplies a batched `pairs<D>(n, r2, h, W, dWdr_over_r)`
/// (`evaluate_pairs`).
template <class K, int D>
concept HasBatchedPairs = requires(std::size_t n, const real* r2, const real* h, real* W, real* g) {
  K::template pairs<D>(n, r2, h, W, g);
};

/// `evaluate_pair` for n pairs at once: W[k] and dWdr_over_r[k] at squared
/// distance r2[k] and smoothing length h[k], k < n, for pairs inside the
/// support with r2 > 0 (the pair loop has already dropped the others). Uses
/// the kernel's batched `pairs` where it has one (the Gaussian: its exp
/// vectorised), otherwise `evaluate_pair` pair by pair; the values are
/// `evaluate_pair`'s either way.
template <int D, class K>
  requires Kernel<K, D>
HVI_ALWAYS_INLINE void evaluate_pairs(std::size_t n, const real* r2, const real* h, real* W, real* dWdr_over_r) noexcept {
  if constexpr (HasBatchedPairs<K, D>) {
    K::template pairs<D>(n, r2, h, W, dWdr_over_r);
  } else {
    for (std::size_t k = 0; k < n; ++k) {
      const pair_value v = evaluate_pair<D, K>(r2[k], h[k]);
      W[k] = v.W;
      dWdr_over_r[k] = v.dWdr_over_r;
    }
  }
}

}  // namespace hvi::kernel
