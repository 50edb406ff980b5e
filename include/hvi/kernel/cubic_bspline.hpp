#pragma once
/// \file
/// The M4 cubic B-spline kernel of Monaghan & Lattanzio (1985), the standard
/// SPH kernel of Autodyn and of most impact codes.

#include <cmath>
#include <numbers>

#include "hvi/kernel/kernel.hpp"

namespace hvi::kernel {

/// M4 cubic B-spline kernel (Monaghan & Lattanzio 1985, A&A 149, 135;
/// reviewed in Monaghan 1992, ARA&A 30, 543 and Monaghan 2005, Rep. Prog.
/// Phys. 68, 1703).
///
/// With q = r/h, \f$W(r,h) = \sigma_D\,w(q)/h^D\f$ where
///  - \f$w(q) = 1 - \tfrac32 q^2 + \tfrac34 q^3\f$ for 0 <= q < 1,
///  - \f$w(q) = \tfrac14 (2-q)^3\f$ for 1 <= q < 2,
///  - \f$w(q) = 0\f$ for q >= 2,
///
/// with the normalisation constants of Monaghan (1992, 2005)
/// \f$\sigma_1 = 2/3\f$, \f$\sigma_2 = 10/(7\pi)\f$, \f$\sigma_3 = 1/\pi\f$,
/// which make \f$\int_{R^D} W\,d^Dx = 1\f$ exactly.
/// The kernel is C2 (piecewise cubic); support radius 2h.
struct cubic_bspline {
  /// Identifier used in logs and output files.
  static constexpr const char* name = "cubic_bspline";
  /// Support radius in units of h: W = 0 for r >= 2h.
  static constexpr real support = 2.0;

  /// Normalisation constant \f$\sigma_D\f$ (Monaghan 1992, 2005).
  template <int D>
    requires(D >= 1 && D <= 3)
  static constexpr real sigma() noexcept {
    if constexpr (D == 1) return real(2) / real(3);
    else if constexpr (D == 2) return real(10) / (real(7) * std::numbers::pi_v<real>);
    else return real(1) / std::numbers::pi_v<real>;
  }

  /// Kernel value W(r, h) in D dimensions, normalised to unit integral over R^D.
  template <int D>
    requires(D >= 1 && D <= 3)
  static constexpr real W(real r, real h) noexcept {
    if (r >= support * h) return real(0);
    const real q = r / h;
    const real w = q < real(1) ? real(1) - q * q * (real(1.5) - real(0.75) * q)
                               : real(0.25) * (real(2) - q) * (real(2) - q) * (real(2) - q);
    return sigma<D>() / detail::ipow<D>(h) * w;
  }

  /// Radial derivative dW/dr (<= 0; zero at r = 0 and for r >= 2h).
  template <int D>
    requires(D >= 1 && D <= 3)
  static constexpr real dWdr(real r, real h) noexcept {
    if (r >= support * h) return real(0);
    const real q = r / h;
    // dw/dq = -3q + 9/4 q^2 on [0,1), -3/4 (2-q)^2 on [1,2)
    const real dw = q < real(1) ? q * (real(-3) + real(2.25) * q)
                                : real(-0.75) * (real(2) - q) * (real(2) - q);
    return sigma<D>() / detail::ipow<D + 1>(h) * dw;
  }

  /// W and (dW/dr)/r from the squared distance r2 with one square root and
  /// one division (kernel.hpp, `evaluate_pair`); (dW/dr)/r = 0 at r = 0.
  template <int D>
    requires(D >= 1 && D <= 3)
  HVI_ALWAYS_INLINE static pair_value pair(real r2, real h) noexcept {
    const real inv_h = real(1) / h;
    const real q = std::sqrt(r2) * inv_h;
    if (q >= support) return {};
    const real s = sigma<D>() * detail::ipow<D>(inv_h);
    if (q < real(1)) {
      // dw/dq / q = -3 + 9/4 q on [0, 1)
      return {s * (real(1) - q * q * (real(1.5) - real(0.75) * q)),
              q > real(0) ? s * inv_h * inv_h * (real(-3) + real(2.25) * q) : real(0)};
    }
    const real t = real(2) - q;
    return {s * real(0.25) * t * t * t, s * inv_h * inv_h * real(-0.75) * t * t / q};
  }
};

}  // namespace hvi::kernel
