#pragma once
/// \file
/// Monaghan's artificial stress against the SPH tensile instability.
///
/// Swegle, Hicks & Attaway (1995, J. Comput. Phys. 116:123) showed that SPH
/// is unstable where W''(r) sigma > 0 at the neighbour distances, sigma the
/// stress along the pair (tension positive): a uniformly stretched lattice
/// clumps into pairs and strings. Monaghan (2000, J. Comput. Phys. 159:290)
/// for fluids and Gray, Monaghan & Swift (2001, Comput. Methods Appl. Mech.
/// Engrg. 190:6641) for elastic solids add a short-range repulsion in
/// tension: the pair term of the momentum equation gets
///
///   (sigma_i/rho_i^2 + sigma_j/rho_j^2 + f_ij^n R_ij - Pi_ij I) grad_i W_ij,
///   R_ij = R_i + R_j,   f_ij = W(r_ij, h_ij) / W(dp, h_ij),
///
/// with dp the mean particle spacing (hvi: dp = s h_ij, s =
/// `sph_options::artificial_stress_spacing`, 1 for hvi's h = dx lattices),
/// n = 4 and, per particle, R_i built in the principal frame of the stress:
/// with sigma_i = Q diag(s_1 .. s_D) Q^T,
///
///   R_i = Q diag(r_1 .. r_D) Q^T,   r_a = -eps s_a / rho_i^2 if s_a > 0, else 0,
///
/// eps = 0.3 (GMS 2001). In 2D this is GMS's Eq. (31)-(33) (principal angle
/// tan 2 theta = 2 sigma_xy / (sigma_xx - sigma_yy), R'^xx and R'^yy rotated
/// back). f_ij^n falls off steeply with r_ij, so the term acts between near
/// neighbours only, where clumping starts; R_ij is symmetric in i and j, so
/// momentum stays conserved to round-off.

#include <Eigen/Eigenvalues>
#include <cmath>

#include "hvi/core/types.hpp"

namespace hvi {

/// Monaghan's artificial stress R_i (D x D, symmetric) of a particle of
/// density `rho` whose D x D stress block is `sigma` (tension positive):
/// -eps s_a / rho^2 along every tensile principal direction a, 0 along the
/// compressive ones (Gray, Monaghan & Swift 2001). Exactly zero when no
/// principal stress is tensile.
template <int D>
[[nodiscard]] inline mat<D> artificial_stress_tensor(const mat<D>& sigma, real rho, real eps) {
  const real k = -eps / (rho * rho);
  if constexpr (D == 1) {
    mat<1> r;
    r(0, 0) = sigma(0, 0) > 0.0 ? k * sigma(0, 0) : 0.0;
    return r;
  } else if constexpr (D == 2) {
    // Closed form (no eigenvector solve): with sigma = [[a, b], [b, c]] the
    // principal stresses are s_1,2 = m +- rad, m = (a + c)/2, rad =
    // sqrt(((a - c)/2)^2 + b^2). Both tensile: R = k sigma. Only s_1 tensile:
    // R = k s_1 P_1 with the projector onto its principal direction P_1 =
    // (sigma - s_2 I)/(s_1 - s_2) (Cayley-Hamilton; s_1 - s_2 = 2 rad > 0
    // there, and rad >= |m| keeps it well conditioned). The same R as the
    // principal-frame construction to round-off (tests/test_stability.cpp);
    // why: the 2D eigen-solver took 5% of a 1-thread step on the PySPH scene
    // (perf, 2026-12-21).
    const real m = 0.5 * (sigma(0, 0) + sigma(1, 1)), d = 0.5 * (sigma(0, 0) - sigma(1, 1));
    const real rad = std::sqrt(d * d + sigma(0, 1) * sigma(0, 1));
    const real s1 = m + rad, s2 = m - rad;
    if (!(s1 > 0.0)) return mat<2>::Zero();
    if (s2 > 0.0) return k * sigma;
    mat<2> P = sigma;
    P.diagonal().array() -= s2;
    return (k * s1 / (2.0 * rad)) * P;
  } else {
    Eigen::SelfAdjointEigenSolver<mat<D>> es;
    es.computeDirect(sigma);  // closed form for 2 x 2 and 3 x 3
    const vec<D>& s = es.eigenvalues();
    vec<D> r;
    bool any = false;
    for (int a = 0; a < D; ++a) {
      r[a] = s[a] > 0.0 ? k * s[a] : 0.0;
      any = any || s[a] > 0.0;
    }
    if (!any) return mat<D>::Zero();
    const mat<D>& Q = es.eigenvectors();
    return Q * r.asDiagonal() * Q.transpose();
  }
}

}  // namespace hvi
