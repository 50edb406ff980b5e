#pragma once
/// \file
/// Scalar and small fixed-size linear-algebra types used throughout hvi.
///
/// hvi computes in SI units with plain `double`s inside hot loops; Boost.Units
/// quantities appear only at the boundary (material cards, scene builders,
/// examples), see `hvi/core/units.hpp`.

#include <Eigen/Core>
#include <cstddef>

/// Forces inlining of the small functions of the pair loop (kernel
/// evaluation, the per-side pair terms), which GCC otherwise leaves as calls
/// once the loop body is large: measured 20-30% of a 2D step
/// (bench/PYSPH.md). Expands to nothing on compilers without the attribute.
#if defined(__GNUC__) || defined(__clang__)
#define HVI_ALWAYS_INLINE [[gnu::always_inline]] inline
#else
#define HVI_ALWAYS_INLINE inline
#endif

namespace hvi {

/// The floating-point type of every field.
using real = double;

/// A position, velocity or gradient in D spatial dimensions.
template <int D>
using vec = Eigen::Matrix<real, D, 1>;

/// A D x D tensor (velocity gradient, kernel-gradient correction matrix).
template <int D>
using mat = Eigen::Matrix<real, D, D>;

/// The full 3 x 3 Cauchy stress (symmetric). Stress is kept 3 x 3 in every
/// geometry so that out-of-plane and hoop components exist in 1D and 2D.
using mat3 = Eigen::Matrix<real, 3, 3>;

/// Index of a particle inside one body.
using index_t = std::size_t;

}  // namespace hvi
