#pragma once
/// \file
/// Per-particle (material-point) update of the deviatoric stress: objective
/// Jaumann rate, elastic increment and radial return to the von Mises
/// surface. These are the functions the SPH solver calls once per particle
/// and integrator stage; they need no solver and are tested standalone.
///
/// Conventions
/// -----------
/// * `L(i,j) = d v_i / d x_j` (velocity gradient, 3 x 3 in every geometry;
///   in 1D/2D the rows/columns of the missing directions are zero; in
///   axisymmetric runs the caller sets the hoop rate `L(2,2) = v_r / r`).
/// * `D = (L + L^T)/2` (rate of deformation), `W = (L - L^T)/2` (spin).
/// * `S` is the deviatoric Cauchy stress, tension positive; the full stress
///   is `sigma = -p I + S`.
/// * Jaumann rate (hypoelastic, isotropic):
///       dS/dt = 2 G (D - tr(D)/3 I) + W S - S W.
///   With this sign of the spin terms a body in rigid rotation
///   `x(t) = R(t) X`, `dR/dt = W R`, carries its stress with it:
///   `S(t) = R S0 R^T` solves `dS/dt = W S - S W` exactly, since
///   d(R S0 R^T)/dt = W R S0 R^T + R S0 R^T W^T = W S - S W.
///   (Texts that write `S Omega^T + Omega S` with `Omega = W` state the same
///   thing; texts with `Omega = -W` flip both signs.)
///
/// Update order and accuracy (`update_deviatoric`)
/// ------------------------------------------------
/// Given the start-of-step stress `S_n`, a velocity gradient `L` taken at the
/// stage where the solver evaluates its right-hand side (the midpoint for the
/// explicit midpoint scheme), `dt`, `G` and `Y`:
///   1. half elastic increment    S1 = S_n + (dt/2) 2G dev(D)
///   2. objective rotation        S2 = Q S1 Q^T,
///      Q = (I - dt/2 W)^-1 (I + dt/2 W)  (Hughes & Winget 1980; exactly
///      orthogonal, equal to exp(dt W) to second order, local error
///      O(dt^3) per step)
///   3. half elastic increment    S_trial = S2 + (dt/2) 2G dev(D)
///   4. radial return             S = S_trial min(1, Y / sigma_eq(S_trial)).
/// Steps 1-3 are a symmetric (Strang) splitting of the linear Jaumann ODE
/// with constant D and W over the step: second order in dt (local error
/// O(dt^3)); a pure spin preserves every invariant of S to round-off (Q is
/// orthogonal). The trace and symmetry are re-imposed after the step to
/// remove round-off drift. The radial return is the exact closest-point
/// projection for von Mises with perfect plasticity over the step (yield
/// stress explicit: `Y` is evaluated by the caller from the start-of-step
/// state, as in Wilkins' method; hardening therefore lags by one step).
///
/// Plastic strain: with the flow direction n = (3/2) S/sigma_eq,
///   d eps_p = (sigma_eq_trial - Y) / (3 G),
/// which is the exact increment of equivalent plastic strain for the
/// backward-Euler (radial-return) step. Plastic work per unit volume in the
/// step: dW_p = S : d eps_p_tensor = Y d eps_p (diagnostic only: the SPH
/// energy equation already contains sigma : D, so it must not be added to e
/// a second time).

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <concepts>
#include <limits>

#include "hvi/core/types.hpp"
#include "hvi/strength/hydro.hpp"

namespace hvi::strength {

/// The thermodynamic state a strength model needs at one particle.
/// All SI: p [Pa] (compression positive), rho and rho0 [kg/m^3], T [K],
/// eps_p the accumulated equivalent plastic strain (dimensionless).
struct thermo_state {
  real p;      ///< pressure [Pa], compression positive
  real rho;    ///< current density [kg/m^3]
  real T;      ///< temperature [K]
  real eps_p;  ///< equivalent plastic strain [-]
  real rho0;   ///< reference density [kg/m^3]
};

/// A strength policy with a deviatoric stress: it provides the shear modulus
/// and the yield stress (+inf for elastic) at a thermodynamic state.
template <class S>
concept DeviatoricStrengthModel = StrengthModel<S> && S::has_deviatoric && requires(const S& s, const thermo_state& st) {
  { s.shear_modulus(st) } -> std::convertible_to<real>;
  { s.yield_stress(st) } -> std::convertible_to<real>;
};

/// The deviatoric (trace-free) part of a 3 x 3 tensor: A - tr(A)/3 I.
inline mat3 deviator(const mat3& A) noexcept { return A - (A.trace() / 3.0) * mat3::Identity(); }

/// Symmetric part (A + A^T)/2.
inline mat3 sym(const mat3& A) noexcept { return 0.5 * (A + A.transpose()); }

/// Antisymmetric part (A - A^T)/2.
inline mat3 skew(const mat3& A) noexcept { return 0.5 * (A - A.transpose()); }

/// The von Mises equivalent stress sqrt(3/2 S:S) of a deviatoric stress S.
inline real von_mises_stress(const mat3& S) noexcept { return std::sqrt(1.5 * S.cwiseProduct(S).sum()); }

/// The Jaumann stress rate dS/dt = 2G dev(D) + W S - S W (see the file
/// comment for the sign convention), for solvers that integrate the rate
/// themselves. `L` is the velocity gradient, `G` the shear modulus [Pa].
inline mat3 jaumann_rate(const mat3& S, const mat3& L, real G) noexcept {
  const mat3 D = sym(L);
  const mat3 W = skew(L);
  return 2.0 * G * deviator(D) + W * S - S * W;
}

/// The Hughes–Winget incremental rotation Q = (I - dt/2 W)^-1 (I + dt/2 W)
/// for a spin W over a step dt: exactly orthogonal, equal to exp(dt W) up to
/// O(dt^3). W must be antisymmetric (then I - dt/2 W is always invertible).
///
/// Evaluated in closed form (the Cayley transform of a skew matrix): with K =
/// dt/2 W and k its axial vector (K v = k x v, K^2 = k k^T - |k|^2 I),
/// (I - K)^-1 (I + K) = I + 2 (K + K^2) / (1 + |k|^2). It agrees with the
/// explicit inversion to 5e-14 over spins of 1e-3 to 1e3 rad per step
/// (tests/test_strength.cpp) and costs no 3x3 inversion (2026-12-20: with
/// the inversion this function took 5.7% of the perf samples of a 2-thread
/// step on the PySPH scene; closed form 2-3% less wall time, bench/PYSPH.md).
inline mat3 incremental_rotation(const mat3& W, real dt) noexcept {
  const real a = 0.5 * dt;
  const real kx = a * 0.5 * (W(2, 1) - W(1, 2)), ky = a * 0.5 * (W(0, 2) - W(2, 0)), kz = a * 0.5 * (W(1, 0) - W(0, 1));
  const real k2 = kx * kx + ky * ky + kz * kz;
  const real f = 2.0 / (1.0 + k2);
  // K + K^2 = K + k k^T - |k|^2 I, written out.
  mat3 Q;
  Q(0, 0) = 1.0 + f * (kx * kx - k2);
  Q(1, 1) = 1.0 + f * (ky * ky - k2);
  Q(2, 2) = 1.0 + f * (kz * kz - k2);
  Q(0, 1) = f * (-kz + kx * ky);
  Q(1, 0) = f * (kz + kx * ky);
  Q(0, 2) = f * (ky + kx * kz);
  Q(2, 0) = f * (-ky + kx * kz);
  Q(1, 2) = f * (-kx + ky * kz);
  Q(2, 1) = f * (kx + ky * kz);
  return Q;
}

/// Q A Q^T for the plane rotation of incremental_rotation with kx = ky = 0
/// and the given kz = dt/2 * (axial spin about the 3-axis): c = 1 - f kz^2,
/// s = f kz, f = 2/(1 + kz^2). Reads A's upper triangle (A symmetric);
/// returns an exactly symmetric matrix.
inline mat3 rotate_stress_plane(const mat3& A, real kz) noexcept {
  const real f = 2.0 / (1.0 + kz * kz);
  const real c = 1.0 - f * kz * kz, s = f * kz;
  const real cc = c * c, ss = s * s, cs = c * s;
  mat3 B;
  B(0, 0) = cc * A(0, 0) - 2.0 * cs * A(0, 1) + ss * A(1, 1);
  B(1, 1) = ss * A(0, 0) + 2.0 * cs * A(0, 1) + cc * A(1, 1);
  B(0, 1) = B(1, 0) = cs * (A(0, 0) - A(1, 1)) + (cc - ss) * A(0, 1);
  B(0, 2) = B(2, 0) = c * A(0, 2) - s * A(1, 2);
  B(1, 2) = B(2, 1) = s * A(0, 2) + c * A(1, 2);
  B(2, 2) = A(2, 2);
  return B;
}

/// The objectively rotated stress Q A Q^T, Q = incremental_rotation(W, dt),
/// of a symmetric A. When the spin is about the 3-axis alone (W(0,2) =
/// W(1,2) = 0: every 2D planar and axisymmetric velocity gradient, whose
/// hoop rate is diagonal) Q is a plane rotation [[c, -s, 0], [s, c, 0],
/// [0, 0, 1]] and the product is written out (about 25 operations instead
/// of two 3 x 3 products); the result equals the general product to
/// round-off (tests/test_strength.cpp). Why: the two 3 x 3 products were 3%
/// of a 1-thread step on the PySPH scene, the whole update 10% (perf,
/// 2026-12-21).
inline mat3 rotate_stress(const mat3& A, const mat3& W, real dt) noexcept {
  if (W(0, 2) == 0.0 && W(1, 2) == 0.0 && W(2, 0) == 0.0 && W(2, 1) == 0.0)
    return rotate_stress_plane(A, 0.25 * dt * (W(1, 0) - W(0, 1)));
  const mat3 Q = incremental_rotation(W, dt);
  return Q * A * Q.transpose();
}

/// What one deviatoric update returns.
struct deviatoric_result {
  mat3 S = mat3::Zero();     ///< deviatoric stress at the end of the step [Pa]
  real deps_p = 0.0;         ///< increment of equivalent plastic strain in the step [-]
  real sigma_eq_trial = 0.0; ///< von Mises stress of the elastic trial state [Pa]
  real plastic_work = 0.0;   ///< plastic work per unit volume in the step, Y * deps_p [J/m^3]
  bool yielded = false;      ///< true when the trial state was outside the yield surface
};

/// Radial return of a trial deviatoric stress onto the von Mises surface
/// sqrt(3/2 S:S) <= Y. Inside the surface the stress is returned unchanged.
/// Outside it is scaled by Y / sigma_eq and the equivalent plastic strain
/// increment is (sigma_eq_trial - Y) / (3G). `Y = +inf` never yields;
/// `Y <= 0` (melt) returns S = 0. With `G <= 0` (a fluid) no plastic strain
/// is accumulated (deps_p = 0), the stress is still projected.
inline deviatoric_result radial_return(const mat3& S_trial, real G, real Y) noexcept {
  deviatoric_result r;
  r.sigma_eq_trial = von_mises_stress(S_trial);
  if (!(r.sigma_eq_trial > Y)) {  // also true for Y = +inf
    r.S = S_trial;
    return r;
  }
  r.yielded = true;
  const real Yc = Y > 0.0 ? Y : 0.0;
  r.S = S_trial * (Yc / r.sigma_eq_trial);
  r.deps_p = G > 0.0 ? (r.sigma_eq_trial - Yc) / (3.0 * G) : 0.0;
  r.plastic_work = Yc * r.deps_p;
  return r;
}

/// One material-point step of the deviatoric stress (order and accuracy in
/// the file comment): from the start-of-step stress `S_n`, with velocity
/// gradient `L` [1/s], step `dt` [s], shear modulus `G` [Pa] and yield stress
/// `Y` [Pa] (+inf for an elastic material). Preconditions: dt >= 0, G >= 0,
/// Y >= 0 (or +inf), S_n symmetric and trace-free.
inline deviatoric_result update_deviatoric(const mat3& S_n, const mat3& L, real dt, real G, real Y) noexcept {
  if (L(0, 2) == L(2, 0) && L(1, 2) == L(2, 1)) {
    // Spin about the 3-axis only (every 2D planar and axisymmetric L): the
    // same steps on the symmetric entries alone, with the plane rotation
    // (rotate_stress_plane), which keeps S exactly symmetric. Equal to the
    // general path to round-off (tests/test_strength.cpp). Why: this update
    // was 12% of a 1-thread step on the PySPH scene (perf, 2026-12-21).
    const real k = dt * G, tr3 = (L(0, 0) + L(1, 1) + L(2, 2)) / 3.0;
    mat3 half;  // (dt/2) 2G dev(D)
    half(0, 0) = k * (L(0, 0) - tr3);
    half(1, 1) = k * (L(1, 1) - tr3);
    half(2, 2) = k * (L(2, 2) - tr3);
    half(0, 1) = half(1, 0) = k * 0.5 * (L(0, 1) + L(1, 0));
    half(0, 2) = half(2, 0) = k * L(0, 2);
    half(1, 2) = half(2, 1) = k * L(1, 2);
    mat3 S = rotate_stress_plane(S_n + half, 0.25 * dt * (L(1, 0) - L(0, 1))) + half;
    S.diagonal().array() -= S.trace() / 3.0;
    return radial_return(S, G, Y);
  }
  const mat3 W = skew(L);
  const mat3 half = (dt * G) * deviator(sym(L));  // (dt/2) * 2G dev(D)
  mat3 S = rotate_stress(S_n + half, W, dt) + half;
  S = deviator(sym(S));  // remove round-off asymmetry and trace
  return radial_return(S, G, Y);
}

/// +inf, the yield stress of an elastic material.
inline constexpr real infinite_yield = std::numeric_limits<real>::infinity();

}  // namespace hvi::strength
