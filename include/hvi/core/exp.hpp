#pragma once
/// \file
/// An inline, branch-free exponential for the Gaussian kernel's pair loop.

#include <bit>
#include <cstdint>

#include "hvi/core/types.hpp"

namespace hvi::detail {

/// e^x for |x| <= 708 (normal results only), branch-free so that a loop of
/// calls vectorises (SSE2 at the x86-64 baseline, wider with -mavx2), with a
/// relative error below 1.5 double epsilons (test "exp_inline: within 1.5
/// eps of std::exp ..." in tests/test_kernels.cpp measures 1.0 eps as the
/// worst over 2e7 arguments in [-708, 0]; std::exp is itself within 1 ulp).
///
/// Method (the textbook one, e.g. Muller, "Elementary Functions", 3rd ed.,
/// ch. 11): x = k ln 2 + r with k = nearest integer to x / ln 2 (by adding and
/// subtracting 1.5 * 2^52, which leaves k in the low bits of the sum) and r
/// reduced in two parts (Cody & Waite: ln 2 = ln2_hi + ln2_lo, ln2_hi with
/// its low 21 bits zero so that k ln2_hi is exact), |r| <= ln 2 / 2; e^r by
/// its Taylor polynomial of degree 13 (truncation error r^14/14! <= 6e-18,
/// far below an ulp), evaluated in Estrin's scheme (fewer dependent
/// operations than Horner) with the leading 1 added last; 2^k put into the exponent field directly.
/// Outside |x| <= 708 the result is wrong (no range checks: the caller
/// guarantees the range; the Gaussian kernel passes -q^2 in (-9, 0]). NaN in
/// gives NaN out.
///
/// Why not std::exp: in the Gaussian kernel's pair loop std::exp was 18% of
/// a 1-thread step on the PySPH scene (perf, 2026-12-21), a call per pair
/// that the compiler cannot vectorise or interleave; this one, batched per
/// row (kernel::evaluate_pairs), costs less than half as much per value.
[[nodiscard]] HVI_ALWAYS_INLINE real exp_inline(real x) noexcept {
  constexpr real log2e = 1.4426950408889634074;
  constexpr real shifter = 6755399441055744.0;  // 1.5 * 2^52
  constexpr real ln2_hi = 6.93147180369123816490e-01;  // ln 2 to 32 bits (the low 21 mantissa bits zero)
  constexpr real ln2_lo = 1.90821492927058770002e-10;  // ln 2 - ln2_hi
  const real t = x * log2e + shifter;
  const real kd = t - shifter;  // k, exactly
  const real r = (x - kd * ln2_hi) - kd * ln2_lo;
  const real r2 = r * r, r4 = r2 * r2;
  constexpr real c2 = 1.0 / 2, c3 = 1.0 / 6, c4 = 1.0 / 24, c5 = 1.0 / 120, c6 = 1.0 / 720, c7 = 1.0 / 5040,
                 c8 = 1.0 / 40320, c9 = 1.0 / 362880, c10 = 1.0 / 3628800, c11 = 1.0 / 39916800,
                 c12 = 1.0 / 479001600, c13 = 1.0 / 6227020800;
  // Q = c2 + c3 r + ... + c13 r^11 (Estrin), then 1 + (r + r^2 Q): the
  // leading 1 added last keeps the rounding error near half an ulp (adding
  // it first, inside Estrin's pairs, gave 1.9 ulp).
  const real p23 = c2 + c3 * r, p45 = c4 + c5 * r, p67 = c6 + c7 * r, p89 = c8 + c9 * r, p1011 = c10 + c11 * r,
             p1213 = c12 + c13 * r;
  const real q0 = p23 + p45 * r2, q1 = p67 + p89 * r2, q2 = p1011 + p1213 * r2;
  const real Q = q0 + (q1 + q2 * r4) * r4;
  const real p = 1.0 + (r + r2 * Q);
  // The low bits of t's mantissa hold k in two's complement; shifted into the
  // exponent field (the mantissa's 2^51 and everything above fall off the
  // top), plus the bias, they make the bits of 2^k.
  const std::uint64_t e = (std::bit_cast<std::uint64_t>(t) << 52) + (std::uint64_t{1023} << 52);
  return p * std::bit_cast<real>(e);
}

}  // namespace hvi::detail
