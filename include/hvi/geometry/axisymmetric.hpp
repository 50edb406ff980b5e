#pragma once
/// \file
/// 2D axisymmetric (r–z) geometry.
///
/// Coordinates: x[0] = z along the symmetry axis, x[1] = r >= 0. Stress and
/// velocity gradient are 3 x 3 with index 0 = z, 1 = r, 2 = hoop (theta).
///
/// Formulation (after Johnson, Stryk & Beissel 1996, "SPH for high velocity
/// impact computations", Comput. Methods Appl. Mech. Eng. 139:347, and
/// Petschek & Libersky 1993, J. Comput. Phys. 109:76): every particle carries
/// the mass of its ring, M_i = 2 pi r_i rho_i A_i (what `body::m` holds, so
/// masses, momenta and energies in reports are physical), and the SPH sums
/// are planar sums in the (z, r) half-plane with the area mass
/// m_i = M_i / (2 pi r_i) = rho_i A_i, recomputed each stage as particles move
/// radially. The axisymmetric terms are added per particle:
///   continuity   drho/dt = -rho (div_zr v + v_r / r)
///   momentum     a_r    += (S_rr - S_tt) / (rho r)      (pressure cancels)
///   energy       de/dt  += sigma_tt v_r / (rho r)
///   strain rate  L_tt    = v_r / r
/// Near the axis: the solver mirrors the particles within reach of r = 0
/// into ghosts (a symmetry plane at r = 0, added automatically), which
/// completes the kernel support with the even extension of rho, p, S_zz,
/// S_rr, S_tt and the odd extension of v_r and S_zr; and 1/r is guarded by
/// r >= r_min = h/4 (a particle can approach the axis only to a fraction of
/// its smoothing length before the guard acts). The smoothing length evolves
/// with the area of the particle, h = h0 sqrt(r0 rho0 / (r rho)).
/// The cylindrical terms take, in place of the hoop deviator S_tt, S_tt + w (S_rr
/// - S_tt) with w = W(2r, h)/W(0, h), the kernel weight between a particle and its
/// own mirror image: on the axis the radial and hoop directions are one (a
/// regular field has sigma_rr = sigma_tt there), and a particle within h of it
/// would otherwise carry the hoop stress of its own noisy v_r/r (a DM2 point on
/// the axis with an open hoop crack, sigma_tt = 0 against sigma_rr = -1e11 Pa,
/// was pulled into the axis and over-compressed; solver::axis_hoop_deviator).
/// An isolated particle (no real neighbour within its support) gets none of
/// the cylindrical terms: no hoop strain rate, hoop force or hoop work. A lone
/// SPH ring stands for a fragment of debris, not for a hoop that can be
/// squeezed or stretched; with the terms, a lone ring moving to the axis was
/// compressed and heated with no force acting on it (axisymmetric_form::
/// area_mass), and a lone composite particle near the axis kept its hoop
/// stress and was pumped to the velocity cap bouncing off the axis
/// (axisymmetric_form::conservative; measured in solver.hpp's notes).
///
/// Conservation: in the area-mass form (axisymmetric_form::area_mass) the
/// pair forces with ring masses are not exactly antisymmetric (the area
/// masses differ from the ring masses by 2 pi r), so axial momentum and
/// energy are conserved to the accuracy of the scheme, not to round-off
/// (measured in tests/test_axisymmetric.cpp). In the conservative form the
/// pairs of real particles conserve both exactly; the axis ghosts' forces
/// (one-sided, with the image's signed radius) do not conserve axial
/// momentum, and their work is booked on the particle's own internal energy,
/// which keeps total energy exact (test "axisymmetric: the axis ghosts'
/// forces do no work that the energy equation misses").

#include <numbers>

#include "hvi/core/types.hpp"

namespace hvi::geometry {

/// 2D axisymmetric geometry (x[0] = z axial, x[1] = r radial).
struct axisymmetric {
  /// Spatial dimension of the particle positions.
  static constexpr int dim = 2;
  /// This geometry adds hoop terms.
  static constexpr bool has_hoop_terms = true;
  /// Index of the radial coordinate.
  static constexpr int radial = 1;
  /// Name used in run reports.
  static constexpr const char* name = "axisymmetric_2d";
  /// Volume weight: 2 pi r (ring mass = 2 pi r x area mass).
  static real volume_weight(const vec<2>& x) noexcept { return 2.0 * std::numbers::pi * x[1]; }
};

}  // namespace hvi::geometry
