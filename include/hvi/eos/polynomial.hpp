#pragma once
/// \file
/// Polynomial Mie–Grüneisen equation of state (Autodyn's "Polynomial";
/// thesis Eq. 3-8 to 3-12).
///
/// With mu = rho/rho0 - 1:
///     mu >= 0:  p = A1 mu + A2 mu^2 + A3 mu^3 + (B0 + B1 mu) rho0 e
///     mu <  0:  p = T1 mu + T2 mu^2 + B0 rho0 e
/// (the energy term is written with e, not e - e_H: Autodyn's form, in which
/// the reference curve is the cold curve at e = 0). T1 = 0 means T1 = A1
/// (Autodyn's convention), so that the curve is smooth at mu = 0. A1 is
/// rho0 c0^2 (Eq. 3-10); c0() returns sqrt(A1/rho0).
///
/// Expansion branch: with `expansion_gruneisen::gamma_constant` the energy
/// term for mu < 0 is B0 rho e instead of B0 rho0 e (Gamma = B0 constant
/// instead of Gamma*rho constant), for the reason given in mie_gruneisen.hpp;
/// the default stays Autodyn's.
///
/// Sound speed: c^2 = dp/drho|_e + (p/rho^2) dp/de|_rho, floored at
/// (0.05 c0)^2 as in mie_gruneisen.hpp (a strongly expanded, cold state
/// keeps a finite time step).

#include <cmath>
#include <string_view>

#include "hvi/core/error.hpp"
#include "hvi/core/units.hpp"
#include "hvi/eos/eos.hpp"

namespace hvi::eos {

/// Dimensioned coefficients of a polynomial EOS, as a card states them.
struct polynomial_coefficients {
  units::density rho0;      ///< reference density
  units::pressure A1;       ///< linear compression coefficient (rho0 c0^2)
  units::pressure A2;       ///< quadratic compression coefficient
  units::pressure A3;       ///< cubic compression coefficient
  units::dimensionless B0;  ///< energy coefficient
  units::dimensionless B1;  ///< energy coefficient, linear in mu (compression only)
  units::pressure T1;       ///< linear tension coefficient (0: use A1)
  units::pressure T2;       ///< quadratic tension coefficient
};

/// Polynomial EOS in SI doubles. Construct with `from(card, coefficients)`,
/// which validates every coefficient.
class polynomial {
 public:
  /// Validates and converts; `owner` names the card in error messages.
  /// Ranges: density_kgm3 in [1, 1e5]; A1_Pa in (0, 1e13]; A2_Pa, A3_Pa,
  /// T2_Pa in [-1e13, 1e13]; T1_Pa in [0, 1e13] (0 means A1); B0, B1 in
  /// [-10, 10].
  static polynomial from(std::string_view owner, const polynomial_coefficients& k) {
    polynomial m;
    m.rho0_ = require_in(owner, "density_kgm3", units::si(k.rho0), 1.0, 1.0e5);
    m.A1_ = require_positive(owner, "A1_Pa", units::si(k.A1));
    require_in(owner, "A1_Pa", m.A1_, 0.0, 1.0e13);
    m.A2_ = require_in(owner, "A2_Pa", units::si(k.A2), -1.0e13, 1.0e13);
    m.A3_ = require_in(owner, "A3_Pa", units::si(k.A3), -1.0e13, 1.0e13);
    m.B0_ = require_in(owner, "B0", units::si(k.B0), -10.0, 10.0);
    m.B1_ = require_in(owner, "B1", units::si(k.B1), -10.0, 10.0);
    m.T1_ = require_in(owner, "T1_Pa", units::si(k.T1), 0.0, 1.0e13);
    if (m.T1_ == 0.0) m.T1_ = m.A1_;
    m.T2_ = require_in(owner, "T2_Pa", units::si(k.T2), -1.0e13, 1.0e13);
    return m;
  }

  /// Reference density [kg/m^3].
  real rho0() const noexcept { return rho0_; }
  /// Reference (bulk) sound speed sqrt(A1/rho0) [m/s].
  real c0() const noexcept { return std::sqrt(A1_ / rho0_); }
  /// Coefficient A1 [Pa].
  real A1() const noexcept { return A1_; }
  /// Coefficient A2 [Pa].
  real A2() const noexcept { return A2_; }
  /// Coefficient A3 [Pa].
  real A3() const noexcept { return A3_; }
  /// Coefficient B0.
  real B0() const noexcept { return B0_; }
  /// Coefficient B1.
  real B1() const noexcept { return B1_; }
  /// Coefficient T1 [Pa] (A1 when the card gives 0).
  real T1() const noexcept { return T1_; }
  /// Coefficient T2 [Pa].
  real T2() const noexcept { return T2_; }

  /// Grüneisen coefficient on the expansion branch.
  expansion_gruneisen expansion() const noexcept { return expansion_; }
  /// Selects the expansion-branch Grüneisen coefficient (see the file comment).
  void set_expansion(expansion_gruneisen x) noexcept { expansion_ = x; }

  /// Writes the coefficients in SI with unit-suffixed keys.
  template <class Out>
  void describe(Out& out) const {
    out.set("eos", "polynomial");
    out.set("density_kgm3", rho0_);
    out.set("A1_Pa", A1_);
    out.set("A2_Pa", A2_);
    out.set("A3_Pa", A3_);
    out.set("B0", B0_);
    out.set("B1", B1_);
    out.set("T1_Pa", T1_);
    out.set("T2_Pa", T2_);
    out.set("expansion_gruneisen", expansion_ == expansion_gruneisen::gamma_constant ? "gamma_constant" : "gamma_rho_constant");
  }

  /// dp/de at fixed density rho [kg/m^3] (the branch of `evaluate`): the EOS
  /// is linear in e at fixed density, so p(rho, e2) - p(rho, e1) =
  /// dp_de(rho) (e2 - e1) (used by the material points' energy correction;
  /// tests/test_eos_cards.cpp checks it against two evaluations).
  real dp_de(real rho) const noexcept {
    const real mu = rho / rho0_ - 1.0;
    if (mu >= 0.0) return (B0_ + B1_ * mu) * rho0_;
    if (expansion_ == expansion_gruneisen::gamma_constant) return B0_ * rho;
    return B0_ * rho0_;
  }

  /// Pressure and squared sound speed at density rho and specific internal
  /// energy e.
  state evaluate(real rho, real e) const noexcept {
    const real mu = rho / rho0_ - 1.0;
    real p, dp_dmu, dp_de;
    if (mu >= 0.0) {
      p = A1_ * mu + A2_ * mu * mu + A3_ * mu * mu * mu + (B0_ + B1_ * mu) * rho0_ * e;
      dp_dmu = A1_ + 2.0 * A2_ * mu + 3.0 * A3_ * mu * mu + B1_ * rho0_ * e;
      dp_de = (B0_ + B1_ * mu) * rho0_;
    } else if (expansion_ == expansion_gruneisen::gamma_constant) {
      p = T1_ * mu + T2_ * mu * mu + B0_ * rho * e;
      dp_dmu = T1_ + 2.0 * T2_ * mu + B0_ * rho0_ * e;  // d(B0 rho e)/dmu = B0 rho0 e
      dp_de = B0_ * rho;
    } else {
      p = T1_ * mu + T2_ * mu * mu + B0_ * rho0_ * e;
      dp_dmu = T1_ + 2.0 * T2_ * mu;
      dp_de = B0_ * rho0_;
    }
    real c2 = dp_dmu / rho0_ + p / (rho * rho) * dp_de;
    const real floor = 0.0025 * A1_ / rho0_;
    if (!(c2 > floor)) c2 = floor;
    return {p, c2};
  }

 private:
  real rho0_ = 0, A1_ = 0, A2_ = 0, A3_ = 0, B0_ = 0, B1_ = 0, T1_ = 0, T2_ = 0;
  expansion_gruneisen expansion_ = expansion_gruneisen::gamma_rho_constant;
};

static_assert(EquationOfState<polynomial>);

}  // namespace hvi::eos
