#pragma once
/// \file
/// Orthotropic linear elasticity: the 6 x 6 stiffness of thesis Eq. 4-2,
/// Voigt conversions and frame rotations.
///
/// Voigt order (thesis Eq. 4-2): 11, 22, 33, 23, 31, 12. Stress vectors hold
/// the plain components (s11, s22, s33, s23, s31, s12); strain vectors hold
/// engineering shear strains (e11, e22, e33, 2 e23, 2 e31, 2 e12), so that
/// sigma = C eps and the work density is sigma . eps.
///
/// Material frame (thesis §4.5): 11 is the through-thickness direction of the
/// laminate, 22 and 33 are the in-plane directions.
///
/// Poisson-ratio convention. A card states E11, E22, E33, nu12, nu23, nu31,
/// G12, G23, G31. hvi builds the compliance
///
///     S11 = 1/E11,  S22 = 1/E22,  S33 = 1/E33,
///     S12 = S21 = -nu12/E11,
///     S23 = S32 = -nu23/E22,
///     S13 = S31 = -nu31/E33,
///     S44 = 1/G23,  S55 = 1/G31,  S66 = 1/G12,
///
/// and C = S^-1. With nu_ij defined as the contraction in j per unit strain
/// in i under uniaxial stress in i (nu_ij = -eps_j/eps_i, S_ji = -nu_ij/E_i,
/// reciprocity nu_ij/E_i = nu_ji/E_j) this reads:
///   - nu12: load along 11 (through thickness), contraction along 22;
///   - nu23: load along 22 (in plane), contraction along 33;
///   - nu31: load along 33 (in plane), contraction along 11.
/// The three are the "cyclic" ratios 12, 23, 31, each with the first index
/// the loaded direction; the remaining ones follow by reciprocity
/// (nu21 = nu12 E22/E11, nu32 = nu23 E33/E22, nu13 = nu31 E11/E33). The same
/// reading is used by the NU12/NU23/NU31 fields of Nastran's MAT12 solid
/// orthotropic card.
///
/// Why this convention: it is the one under which the thesis' cards are
/// self-consistent, checked in tests/test_orthotropic.cpp:
///   - the effective bulk modulus K_eff (Eq. 4-7) of DM1 is 12.52 GPa, next
///     to rho0 C1^2 = 12.49 GPa of its shock EOS; KFRP gives 5.864 GPa next
///     to its polynomial A1 = 5.895 GPa; HB26T 7.040 GPa next to A1 = 7.04 GPa;
///   - KFRP becomes symmetric in its two in-plane directions (nu21 = nu31 =
///     0.698, nu13 = nu12 = 0.0756), as a cross-ply laminate must be;
///   - reading nu31 the other way round (as nu13, S13 = -nu31/E11) makes the
///     stiffness of every DM card, of KFRP and of HB26T indefinite, since
///     nu13^2 must stay below E11/E33 = 0.07 (DM) while nu31 = 0.5;
///   - reading nu12 as nu21 (S12 = -nu12/E22) keeps the stiffness positive but
///     gives K_eff = 12.29 / 5.097 / 6.931 GPa, away from the EOS values.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <string>
#include <string_view>

#include "hvi/core/error.hpp"
#include "hvi/core/types.hpp"
#include "hvi/core/units.hpp"

namespace hvi {

/// Voigt notation in the order 11, 22, 33, 23, 31, 12 (thesis Eq. 4-2).
namespace voigt {

/// A stress or strain in Voigt form.
using vector = Eigen::Matrix<real, 6, 1>;
/// A stiffness, compliance or Voigt-form rotation.
using matrix = Eigen::Matrix<real, 6, 6>;

/// Tensor row index of Voigt component I.
inline constexpr int row_of[6] = {0, 1, 2, 1, 2, 0};
/// Tensor column index of Voigt component I.
inline constexpr int col_of[6] = {0, 1, 2, 2, 0, 1};

/// Voigt index of tensor component (i, j) (symmetric: (i, j) and (j, i) map
/// to the same index).
constexpr int index_of(int i, int j) noexcept {
  if (i == j) return i;
  return i + j == 3 ? 3 : (i + j == 2 ? 4 : 5);  // 23 -> 3, 31 -> 4, 12 -> 5
}

/// Stress tensor -> Voigt vector (s11, s22, s33, s23, s31, s12). The tensor is
/// expected symmetric; each off-diagonal pair is averaged.
inline vector from_stress(const mat3& s) noexcept {
  vector v;
  v << s(0, 0), s(1, 1), s(2, 2), 0.5 * (s(1, 2) + s(2, 1)), 0.5 * (s(2, 0) + s(0, 2)),
      0.5 * (s(0, 1) + s(1, 0));
  return v;
}

/// Voigt stress vector -> symmetric stress tensor.
inline mat3 to_stress(const vector& v) noexcept {
  mat3 s;
  s << v(0), v(5), v(4),  //
      v(5), v(1), v(3),   //
      v(4), v(3), v(2);
  return s;
}

/// Strain tensor -> Voigt vector with engineering shears
/// (e11, e22, e33, 2 e23, 2 e31, 2 e12). The tensor is expected symmetric;
/// 2 e_ij is taken as e_ij + e_ji.
inline vector from_strain(const mat3& e) noexcept {
  vector v;
  v << e(0, 0), e(1, 1), e(2, 2), e(1, 2) + e(2, 1), e(2, 0) + e(0, 2), e(0, 1) + e(1, 0);
  return v;
}

/// Voigt strain vector (engineering shears) -> symmetric strain tensor.
inline mat3 to_strain(const vector& v) noexcept {
  mat3 e;
  e << v(0), 0.5 * v(5), 0.5 * v(4),  //
      0.5 * v(5), v(1), 0.5 * v(3),   //
      0.5 * v(4), 0.5 * v(3), v(2);
  return e;
}

/// The Voigt form M(Q) of the tensor map s -> Q s Q^T for stresses:
/// from_stress(Q s Q^T) = M from_stress(s) for every symmetric s
/// (Bond's stress matrix). Q need not be orthogonal.
inline matrix stress_rotation(const mat3& Q) noexcept {
  matrix M;
  for (int I = 0; I < 6; ++I) {
    const int i = row_of[I], j = col_of[I];
    for (int J = 0; J < 6; ++J) {
      const int k = row_of[J], l = col_of[J];
      M(I, J) = (k == l) ? Q(i, k) * Q(j, l) : Q(i, k) * Q(j, l) + Q(i, l) * Q(j, k);
    }
  }
  return M;
}

/// The Voigt form N(Q) of the tensor map e -> Q e Q^T for strains with
/// engineering shears: from_strain(Q e Q^T) = N from_strain(e). For an
/// orthogonal Q, N = M(Q)^-T = M(Q^T)^T.
inline matrix strain_rotation(const mat3& Q) noexcept {
  matrix N;
  for (int I = 0; I < 6; ++I) {
    const int i = row_of[I], j = col_of[I];
    const real f = (i == j) ? 1.0 : 2.0;  // engineering shear of the result
    for (int J = 0; J < 6; ++J) {
      const int k = row_of[J], l = col_of[J];
      // e_kl enters as v_J (k == l) or v_J / 2 for each of (k,l) and (l,k).
      N(I, J) = (k == l) ? f * Q(i, k) * Q(j, l) : 0.5 * f * (Q(i, k) * Q(j, l) + Q(i, l) * Q(j, k));
    }
  }
  return N;
}

/// M x for a 6 x 6 matrix of orthotropic structure in the material frame:
/// a full normal block M(0..2, 0..2) and a diagonal shear block, every other
/// entry zero (the stiffness C of `orthotropic_elastic`, whose off-block
/// entries are set to exact zeros, and the criterion matrix A of the
/// quadratic yield criteria). Equal to M * x for such M, with 12
/// multiplications instead of 36 (the 6 x 6 products were a tenth of a DM1
/// update, bench/README.md). Entries outside the pattern are ignored.
HVI_ALWAYS_INLINE vector orthotropic_times(const matrix& M, const vector& x) noexcept {
  vector y;
  for (int i = 0; i < 3; ++i) y(i) = M(i, 0) * x(0) + M(i, 1) * x(1) + M(i, 2) * x(2);
  for (int i = 3; i < 6; ++i) y(i) = M(i, i) * x(i);
  return y;
}

/// Q^T S Q for a symmetric S: the six independent entries only, written
/// out (45 multiplications instead of the 54 of two general 3 x 3 products,
/// and inlined; the frame rotations of a material-point update). The
/// result is exactly symmetric.
HVI_ALWAYS_INLINE mat3 congruence_t(const mat3& Q, const mat3& S) noexcept {
  mat3 T;  // S Q
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) T(i, j) = S(i, 0) * Q(0, j) + S(i, 1) * Q(1, j) + S(i, 2) * Q(2, j);
  mat3 out;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) {
      out(i, j) = Q(0, i) * T(0, j) + Q(1, i) * T(1, j) + Q(2, i) * T(2, j);
      out(j, i) = out(i, j);
    }
  return out;
}

/// Whether M has the orthotropic pattern of `orthotropic_times` (every entry
/// outside the normal block and the shear diagonal exactly zero).
inline bool is_orthotropic_pattern(const matrix& M) noexcept {
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (!((i < 3 && j < 3) || i == j) && M(i, j) != 0.0) return false;
  return true;
}

}  // namespace voigt

/// Frame convention for composite bodies: R is the 3 x 3 rotation whose
/// columns are the material axes 1, 2, 3 written in global coordinates, so a
/// vector transforms as x_global = R x_material. Throws parameter_error
/// naming `owner.name` when R is not a proper rotation (R^T R = I and
/// det R = +1 to 1e-9).
inline const mat3& require_rotation(std::string_view owner, std::string_view name, const mat3& R) {
  const real orth = (R.transpose() * R - mat3::Identity()).cwiseAbs().maxCoeff();
  const real det = R.determinant();
  if (!std::isfinite(orth) || orth > 1e-9 || std::abs(det - 1.0) > 1e-9) {
    const std::string q = detail::qualify(owner, name);
    throw parameter_error(q, "parameter " + q + " is not a proper rotation: max |R^T R - I| = " +
                                 detail::fmt(orth) + ", det R = " + detail::fmt(det) +
                                 " (valid: R^T R = I and det R = 1 to 1e-9)");
  }
  return R;
}

/// A second-order tensor (stress or strain) from the material frame to the
/// global frame: t_global = R t_material R^T (R as in require_rotation).
inline mat3 material_to_global(const mat3& t_material, const mat3& R) noexcept {
  return R * t_material * R.transpose();
}

/// A second-order tensor from the global frame to the material frame:
/// t_material = R^T t_global R (R as in require_rotation).
inline mat3 global_to_material(const mat3& t_global, const mat3& R) noexcept {
  return R.transpose() * t_global * R;
}

/// A Voigt stiffness from the material frame to the global frame:
/// C_global = M(R) C M(R)^T, M the stress rotation. Then
/// from_stress(sigma_g) = C_global from_strain(eps_g) whenever
/// from_stress(sigma_m) = C from_strain(eps_m). R as in require_rotation.
inline voigt::matrix stiffness_to_global(const voigt::matrix& C_material, const mat3& R) noexcept {
  const voigt::matrix M = voigt::stress_rotation(R);
  return M * C_material * M.transpose();
}

/// A Voigt stiffness from the global frame to the material frame:
/// C_material = M(R^T) C_global M(R^T)^T.
inline voigt::matrix stiffness_to_material(const voigt::matrix& C_global, const mat3& R) noexcept {
  return stiffness_to_global(C_global, R.transpose());
}

/// Dimensioned orthotropic elastic constants as a card states them (thesis
/// Tables 7.1, 7.4, A.1-A.4, A.6), in the material frame (11 through
/// thickness). Poisson ratios follow the convention of this file's header:
/// nu_ij = -eps_j/eps_i under uniaxial stress in i.
struct orthotropic_constants {
  units::pressure E11;     ///< Young's modulus along 11 (through thickness)
  units::pressure E22;     ///< Young's modulus along 22 (in plane)
  units::pressure E33;     ///< Young's modulus along 33 (in plane)
  units::dimensionless nu12;  ///< Poisson ratio, load along 11, contraction along 22
  units::dimensionless nu23;  ///< Poisson ratio, load along 22, contraction along 33
  units::dimensionless nu31;  ///< Poisson ratio, load along 33, contraction along 11
  units::pressure G12;     ///< shear modulus of the 12 plane (through-thickness shear)
  units::pressure G23;     ///< shear modulus of the 23 plane (in-plane shear)
  units::pressure G31;     ///< shear modulus of the 31 plane (through-thickness shear)
};

/// Orthotropic linear elasticity in SI doubles: the 6 x 6 stiffness C of
/// thesis Eq. 4-2 in the material frame, built as the inverse of the
/// compliance S described in this file's header. Construct with
/// `from(card, constants)`, which validates every constant and requires C
/// positive definite.
class orthotropic_elastic {
 public:
  /// Validates and converts the constants; `owner` names the card in error
  /// messages. Throws parameter_error when a modulus is not positive and
  /// finite, a Poisson ratio is not finite, or the stiffness is not positive
  /// definite (the message names the card, says "stiffness not positive
  /// definite" and lists the offending values).
  static orthotropic_elastic from(std::string_view owner, const orthotropic_constants& k) {
    orthotropic_elastic m;
    m.E_[0] = require_positive(owner, "E11_Pa", units::si(k.E11));
    m.E_[1] = require_positive(owner, "E22_Pa", units::si(k.E22));
    m.E_[2] = require_positive(owner, "E33_Pa", units::si(k.E33));
    m.nu12_ = require_in(owner, "nu12", units::si(k.nu12), -INFINITY, INFINITY);
    m.nu23_ = require_in(owner, "nu23", units::si(k.nu23), -INFINITY, INFINITY);
    m.nu31_ = require_in(owner, "nu31", units::si(k.nu31), -INFINITY, INFINITY);
    m.G12_ = require_positive(owner, "G12_Pa", units::si(k.G12));
    m.G23_ = require_positive(owner, "G23_Pa", units::si(k.G23));
    m.G31_ = require_positive(owner, "G31_Pa", units::si(k.G31));
    const real E11 = m.E_[0], E22 = m.E_[1], E33 = m.E_[2];

    // The shear block of S is diagonal and positive; S (and C) is positive
    // definite iff its normal 3 x 3 block is. Its 2 x 2 minors name a single
    // Poisson ratio each: nu12^2 < E11/E22, nu23^2 < E22/E33, nu31^2 < E33/E11.
    m.check_pair(owner, "nu12", m.nu12_, E11 / E22, "E11/E22");
    m.check_pair(owner, "nu23", m.nu23_, E22 / E33, "E22/E33");
    m.check_pair(owner, "nu31", m.nu31_, E33 / E11, "E33/E11");

    voigt::matrix& S = m.S_;
    S.setZero();
    S(0, 0) = 1.0 / E11;
    S(1, 1) = 1.0 / E22;
    S(2, 2) = 1.0 / E33;
    S(0, 1) = S(1, 0) = -m.nu12_ / E11;
    S(1, 2) = S(2, 1) = -m.nu23_ / E22;
    S(0, 2) = S(2, 0) = -m.nu31_ / E33;
    S(3, 3) = 1.0 / m.G23_;
    S(4, 4) = 1.0 / m.G31_;
    S(5, 5) = 1.0 / m.G12_;

    // The full condition: det of the normal block, in units of 1/(E11 E22 E33),
    // 1 - nu12 nu21 - nu23 nu32 - nu31 nu13 - 2 nu12 nu23 nu31 > 0.
    const real nu21 = m.nu12_ * E22 / E11, nu32 = m.nu23_ * E33 / E22, nu13 = m.nu31_ * E11 / E33;
    const real delta = 1.0 - m.nu12_ * nu21 - m.nu23_ * nu32 - m.nu31_ * nu13 - 2.0 * m.nu12_ * m.nu23_ * m.nu31_;
    if (!(delta > 0.0)) {
      m.fail(owner, "nu12,nu23,nu31",
             "1 - nu12 nu21 - nu23 nu32 - nu31 nu13 - 2 nu12 nu23 nu31 = " + detail::fmt(delta) + " must be > 0");
    }

    m.C_ = S.inverse();
    m.C_ = 0.5 * (m.C_ + m.C_.transpose()).eval();  // exact symmetry
    // The inverse of S's pattern has the same pattern: make its zeros exact,
    // so that voigt::orthotropic_times is C * x.
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        if (!((i < 3 && j < 3) || i == j)) m.C_(i, j) = 0.0;
    // Belt and braces: numerical positive definiteness of C itself (the
    // checks above make it hold analytically; rounding could still break it
    // for nearly singular constants).
    Eigen::LLT<voigt::matrix> llt(m.C_);
    if (llt.info() != Eigen::Success || !m.C_.allFinite()) {
      m.fail(owner, "stiffness", "the Cholesky factorisation of C fails (det C = " +
                                     detail::fmt(m.C_.determinant()) + " Pa^6)");
    }
    return m;
  }

  /// Stiffness C in the material frame [Pa], Voigt order 11, 22, 33, 23, 31,
  /// 12 with engineering shear strains: sigma = C eps.
  const voigt::matrix& stiffness() const noexcept { return C_; }
  /// Compliance S = C^-1 in the material frame [1/Pa]: eps = S sigma.
  const voigt::matrix& compliance() const noexcept { return S_; }
  /// Stiffness in the global frame for the material-to-global rotation R
  /// (see require_rotation): C_global = M(R) C M(R)^T.
  voigt::matrix stiffness_global(const mat3& R) const noexcept { return stiffness_to_global(C_, R); }

  /// Young's modulus along 11 [Pa].
  real E11() const noexcept { return E_[0]; }
  /// Young's modulus along 22 [Pa].
  real E22() const noexcept { return E_[1]; }
  /// Young's modulus along 33 [Pa].
  real E33() const noexcept { return E_[2]; }
  /// Poisson ratio nu12 as stated (load 11, contraction 22).
  real nu12() const noexcept { return nu12_; }
  /// Poisson ratio nu23 as stated (load 22, contraction 33).
  real nu23() const noexcept { return nu23_; }
  /// Poisson ratio nu31 as stated (load 33, contraction 11).
  real nu31() const noexcept { return nu31_; }
  /// Shear modulus of the 12 plane [Pa].
  real G12() const noexcept { return G12_; }
  /// Shear modulus of the 23 plane [Pa].
  real G23() const noexcept { return G23_; }
  /// Shear modulus of the 31 plane [Pa].
  real G31() const noexcept { return G31_; }

  /// Any Poisson ratio nu_ij = -eps_j/eps_i under uniaxial stress along i,
  /// from the compliance (i, j in 1..3, i != j): nu_ij = -S_ji / S_ii.
  /// poisson(1, 2) == nu12(), poisson(2, 1) == nu12 E22/E11, ...
  real poisson(int i, int j) const noexcept { return -S_(j - 1, i - 1) / S_(i - 1, i - 1); }

  /// Effective bulk modulus of the volumetric part of thesis Eq. 4-7 [Pa]:
  /// K_eff = (C11 + C22 + C33 + 2 (C12 + C23 + C13)) / 9, the pressure per
  /// unit volumetric strain when the strain is isotropic.
  real bulk_modulus() const noexcept {
    const auto& C = C_;
    return (C(0, 0) + C(1, 1) + C(2, 2) + 2.0 * (C(0, 1) + C(1, 2) + C(0, 2))) / 9.0;
  }

  /// Through-thickness longitudinal (uniaxial-strain) wave speed
  /// sqrt(C11/rho0) [m/s] for a reference density rho0 [kg/m^3].
  real longitudinal_wave_speed_11(real rho0) const {
    return std::sqrt(C_(0, 0) / require_positive("", "density_kgm3", rho0));
  }
  /// As above, for a dimensioned density.
  real longitudinal_wave_speed_11(units::density rho0) const { return longitudinal_wave_speed_11(units::si(rho0)); }

  /// Stress for a strain, both in Voigt form in the material frame.
  voigt::vector stress(const voigt::vector& strain) const noexcept { return C_ * strain; }
  /// Strain for a stress, both in Voigt form in the material frame.
  voigt::vector strain(const voigt::vector& stress) const noexcept { return S_ * stress; }

  /// Writes the constants in SI with unit-suffixed keys into `out` (anything
  /// with `set(key, value)`): E11_Pa, E22_Pa, E33_Pa, nu12, nu23, nu31,
  /// G12_Pa, G23_Pa, G31_Pa.
  template <class Out>
  void describe(Out& out) const {
    out.set("E11_Pa", E_[0]);
    out.set("E22_Pa", E_[1]);
    out.set("E33_Pa", E_[2]);
    out.set("nu12", nu12_);
    out.set("nu23", nu23_);
    out.set("nu31", nu31_);
    out.set("G12_Pa", G12_);
    out.set("G23_Pa", G23_);
    out.set("G31_Pa", G31_);
  }

 private:
  std::string values() const {
    return "E11_Pa = " + detail::fmt(E_[0]) + ", E22_Pa = " + detail::fmt(E_[1]) + ", E33_Pa = " +
           detail::fmt(E_[2]) + ", nu12 = " + detail::fmt(nu12_) + ", nu23 = " + detail::fmt(nu23_) +
           ", nu31 = " + detail::fmt(nu31_) + ", G12_Pa = " + detail::fmt(G12_) + ", G23_Pa = " + detail::fmt(G23_) +
           ", G31_Pa = " + detail::fmt(G31_);
  }
  [[noreturn]] void fail(std::string_view owner, std::string_view name, const std::string& why) const {
    const std::string q = detail::qualify(owner, name);
    throw parameter_error(q, "card " + std::string(owner) + ": stiffness not positive definite (parameter " + q +
                                 "): " + why + "; values: " + values());
  }
  void check_pair(std::string_view owner, std::string_view name, real nu, real ratio, const char* ratio_name) const {
    if (!(nu * nu < ratio)) {
      fail(owner, name,
           std::string(name) + " = " + detail::fmt(nu) + " must satisfy |" + std::string(name) + "| < sqrt(" +
               ratio_name + ") = " + detail::fmt(std::sqrt(ratio)));
    }
  }

  real E_[3] = {0, 0, 0};
  real nu12_ = 0, nu23_ = 0, nu31_ = 0, G12_ = 0, G23_ = 0, G31_ = 0;
  voigt::matrix C_ = voigt::matrix::Zero();
  voigt::matrix S_ = voigt::matrix::Zero();
};

}  // namespace hvi
