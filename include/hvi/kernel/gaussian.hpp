#pragma once
/// \file
/// Gaussian kernel truncated at q = 3 and renormalised for the truncation.

#include <cmath>
#include <cstddef>
#include <numbers>

#include "hvi/core/exp.hpp"
#include "hvi/kernel/kernel.hpp"

namespace hvi::kernel {

/// Gaussian kernel \f$\exp(-q^2)\f$, q = r/h, truncated at q = 3 and
/// renormalised exactly for the truncation.
///
/// Its exponential is hvi::detail::exp_inline (within 1.5 eps of std::exp,
/// core/exp.hpp), in W, dWdr and the pair loop's batched `pairs` alike.
///
/// The untruncated kernel (Gingold & Monaghan 1977; Monaghan 1992, ARA&A 30,
/// 543) is \f$ W = \frac{1}{\pi^{D/2} h^D} e^{-q^2} \f$. Cutting it at q = 3
/// removes the mass fraction \f$1 - N_D\f$, where \f$N_D\f$ is the integral
/// of the untruncated kernel over the ball q < 3:
///  - \f$N_1 = \mathrm{erf}(3)\f$,
///  - \f$N_2 = 1 - e^{-9}\f$,
///  - \f$N_3 = \mathrm{erf}(3) - \frac{6}{\sqrt\pi}\,e^{-9}\f$.
/// hvi uses
/// \f[ W(r,h) = \frac{1}{N_D\,\pi^{D/2} h^D}\, e^{-q^2} \quad (q < 3),
///     \qquad W = 0 \quad (q \ge 3), \f]
/// which integrates to exactly one over R^D. (The renormalisation changes the
/// kernel by 2.2e-5, 1.2e-4 and 4.4e-4 relative in 1D, 2D, 3D.)
///
/// Caveat: the truncated kernel is discontinuous at r = 3h: W jumps from
/// \f$e^{-9}\approx 1.23\times10^{-4}\f$ times its peak value to zero, and
/// dW/dr from \f$-6e^{-9}/h\f$ times the peak to zero, so dW/dr is not the
/// derivative of W across r = 3h. One consequence: the first-moment
/// (gradient) normalisation \f$\int (x\otimes\nabla W)\,d^Dx\f$ is not
/// exactly the identity but \f$(1 - |B_{3h}|\,W(3h^-))\,I\f$, short by
/// 4.2e-4, 1.1e-3 and 2.5e-3 in 1D, 2D, 3D, even for perfect sampling. The
/// plain SPH gradient of a linear field is low by that much (plus lattice
/// error); the kernel-gradient correction (correction.hpp) removes it.
struct gaussian {
  /// Identifier used in logs and output files.
  static constexpr const char* name = "gaussian";
  /// Support radius in units of h: W = 0 for r >= 3h (truncation radius).
  static constexpr real support = 3.0;

  /// erf(3), rounded to double (checked against std::erf in the tests;
  /// std::erf is not constexpr).
  static constexpr real erf3 = 0.9999779095030014;
  /// exp(-9), rounded to double (checked against std::exp in the tests).
  static constexpr real exp_m9 = 1.2340980408667956e-4;

  /// Truncation mass \f$N_D\f$: the integral of the untruncated normalised
  /// Gaussian over the ball q < 3 (see the struct documentation).
  template <int D>
    requires(D >= 1 && D <= 3)
  static constexpr real truncated_mass() noexcept {
    if constexpr (D == 1) return erf3;
    else if constexpr (D == 2) return real(1) - exp_m9;
    else return erf3 - real(6) * std::numbers::inv_sqrtpi_v<real> * exp_m9;
  }

  /// Full normalisation constant \f$\sigma_D = 1/(N_D\,\pi^{D/2})\f$, so that
  /// \f$W = \sigma_D\, e^{-q^2} / h^D\f$.
  template <int D>
    requires(D >= 1 && D <= 3)
  static constexpr real sigma() noexcept {
    return detail::ipow<D>(std::numbers::inv_sqrtpi_v<real>) / truncated_mass<D>();
  }

  /// Kernel value W(r, h) in D dimensions, normalised to unit integral over R^D
  /// including the truncation.
  template <int D>
    requires(D >= 1 && D <= 3)
  static real W(real r, real h) noexcept {
    if (r >= support * h) return real(0);
    const real q = r / h;
    return sigma<D>() / detail::ipow<D>(h) * hvi::detail::exp_inline(-q * q);
  }

  /// Radial derivative dW/dr = -2 q W / h for r < 3h, zero for r >= 3h
  /// (see the discontinuity caveat above).
  template <int D>
    requires(D >= 1 && D <= 3)
  static real dWdr(real r, real h) noexcept {
    if (r >= support * h) return real(0);
    const real q = r / h;
    return real(-2) * q * sigma<D>() / detail::ipow<D + 1>(h) * hvi::detail::exp_inline(-q * q);
  }

  /// W and (dW/dr)/r from the squared distance r2 with one exp and no square
  /// root: W = sigma_D e^{-q^2}/h^D, (dW/dr)/r = -2 W/h^2 (0 at r = 0, as
  /// for every kernel), both zero for r2 >= 9 h^2 (kernel.hpp, `evaluate_pair`).
  template <int D>
    requires(D >= 1 && D <= 3)
  HVI_ALWAYS_INLINE static pair_value pair(real r2, real h) noexcept {
    const real inv_h = real(1) / h;
    const real q2 = r2 * inv_h * inv_h;
    if (q2 >= support * support) return {};
    const real w = sigma<D>() * detail::ipow<D>(inv_h) * hvi::detail::exp_inline(-q2);
    return {w, r2 > real(0) ? real(-2) * w * inv_h * inv_h : real(0)};
  }

  /// `pair` for n pairs at once (kernel.hpp, `evaluate_pairs`), for
  /// 0 < r2[k] < 9 h[k]^2: a loop without branches, which the compiler
  /// vectorises, exp included. The same values as `pair`, bit for bit.
  template <int D>
    requires(D >= 1 && D <= 3)
  HVI_ALWAYS_INLINE static void pairs(std::size_t n, const real* r2, const real* h, real* W, real* dWdr_over_r) noexcept {
#pragma omp simd
    for (std::size_t k = 0; k < n; ++k) {
      const real inv_h = real(1) / h[k];
      const real w = sigma<D>() * detail::ipow<D>(inv_h) * hvi::detail::exp_inline(-(r2[k] * inv_h * inv_h));
      W[k] = w;
      dWdr_over_r[k] = real(-2) * w * inv_h * inv_h;
    }
  }
};

}  // namespace hvi::kernel
