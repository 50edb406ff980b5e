#pragma once
/// \file
/// The EquationOfState concept: pressure and sound speed from density and
/// specific internal energy.

#include <concepts>

#include "hvi/core/types.hpp"

namespace hvi::eos {

/// Pressure and squared isentropic sound speed of a state.
struct state {
  real p;   ///< pressure [Pa] (positive in compression)
  real c2;  ///< squared adiabatic sound speed (dp/drho at constant entropy) [m^2/s^2]
};

/// Grüneisen coefficient on the expansion branch (rho < rho0) of the
/// Mie–Grüneisen-type EOS (shock and polynomial); the decision and its
/// reason are in mie_gruneisen.hpp.
enum class expansion_gruneisen {
  gamma_rho_constant,  ///< Gamma*rho = Gamma0*rho0 (Autodyn; the thesis' equations)
  gamma_constant,      ///< Gamma = Gamma0 (bounded sound speed in hot expanded debris)
};

/// An equation of state maps density rho [kg/m^3] and specific internal
/// energy e [J/kg] to pressure and sound speed. `rho0()` is the reference
/// density used to initialise bodies; `c0()` a reference sound speed used for
/// flooring the sound speed in strong expansion.
template <class E>
concept EquationOfState = requires(const E& eos, real rho, real e) {
  { eos.evaluate(rho, e) } -> std::same_as<state>;
  { eos.rho0() } -> std::convertible_to<real>;
  { eos.c0() } -> std::convertible_to<real>;
};

}  // namespace hvi::eos
