#pragma once
/// \file
/// Exact Rankine–Hugoniot state of a planar impact by impedance matching on
/// the flyer's and target's Us–up Hugoniots (the analytic reference for the
/// flyer-plate verification).

#include <cmath>

#include "hvi/core/types.hpp"

namespace hvi::measure {

/// The shocked state at the flyer/target interface.
struct impact_state {
  real up_target;   ///< particle velocity of the shocked target (lab frame) [m/s]
  real pressure;    ///< shocked pressure on both sides [Pa]
  real us_target;   ///< shock speed in the target [m/s]
  real us_flyer;    ///< shock speed in the flyer, relative to the unshocked flyer [m/s]
};

/// Solves p_t(u) = p_f(v - u) for the interface velocity u, where a flyer at
/// speed v hits a target at rest and p(up) = rho0 Us(up) up on each
/// principal Hugoniot. `F` and `T` provide `hugoniot_pressure_of_up(up)` and
/// `shock_speed(up)` (e.g. eos::mie_gruneisen). Bisection to 1e-12 relative.
template <class F, class T>
impact_state impedance_match(const F& flyer, const T& target, real v) {
  real lo = 0.0, hi = v;
  for (int it = 0; it < 200 && hi - lo > 1e-12 * v; ++it) {
    const real u = 0.5 * (lo + hi);
    const real mismatch = target.hugoniot_pressure_of_up(u) - flyer.hugoniot_pressure_of_up(v - u);
    (mismatch > 0.0 ? hi : lo) = u;
  }
  const real u = 0.5 * (lo + hi);
  return {u, target.hugoniot_pressure_of_up(u), target.shock_speed(u), flyer.shock_speed(v - u)};
}

/// A state on the principal Hugoniot of an equation of state.
struct hugoniot_point {
  real rho;  ///< density [kg/m^3]
  real e;    ///< specific internal energy above the reference state [J/kg]
  real p;    ///< pressure [Pa]
  real c;    ///< bulk sound speed [m/s]
};

/// The principal Hugoniot state of particle velocity `up` (from rho0, e = 0,
/// p = 0 at rest) of any EOS that provides `rho0()` and `evaluate(rho, e)`
/// -> {p, c2}: mass and momentum give up^2 = p (1/rho0 - 1/rho), energy
/// gives e = p (1/rho0 - 1/rho) / 2 = up^2 / 2. For a trial density the
/// energy equation is solved by secant iteration; the density is then
/// bisected until up matches, between rho0 and `rho_max` (default 20 rho0;
/// an EOS whose Hugoniot has no state of that particle velocity below it
/// returns the state at rho_max). Used for bounds, not for the verification
/// (which takes the Us-up form of mie_gruneisen directly): lassig's floor for
/// its erosion bound on the sound speed (sph_options::erode_sound_speed).
template <class E>
hugoniot_point hugoniot_state(const E& eos, real up, real rho_max = 0) {
  const real rho0 = eos.rho0();
  if (!(rho_max > rho0)) rho_max = 20.0 * rho0;
  if (!(up > 0.0)) {
    const auto s = eos.evaluate(rho0, 0.0);
    return {rho0, 0.0, s.p, std::sqrt(std::max(s.c2, 0.0))};
  }
  // e on the Rayleigh line and the energy equation at density rho: e = p(rho, e) x / 2, x = 1/rho0 - 1/rho.
  auto energy_at = [&](real rho) {
    const real x = 1.0 / rho0 - 1.0 / rho;
    auto g = [&](real e) { return e - 0.5 * eos.evaluate(rho, e).p * x; };
    real e0 = 0.0, e1 = 0.5 * eos.evaluate(rho, 0.0).p * x;
    real g0 = g(e0), g1 = g(e1);
    for (int it = 0; it < 50 && g1 != g0 && std::abs(g1) > 1e-12 * (std::abs(e1) + 1.0); ++it) {
      const real e2 = e1 - g1 * (e1 - e0) / (g1 - g0);
      e0 = e1, g0 = g1, e1 = e2, g1 = g(e1);
    }
    return e1;
  };
  real lo = rho0, hi = rho_max;
  for (int it = 0; it < 200 && hi - lo > 1e-13 * hi; ++it) {
    const real mid = 0.5 * (lo + hi);
    const real e = energy_at(mid);
    // e = up^2 / 2 on the Hugoniot, and e grows with the compression.
    (e < 0.5 * up * up ? lo : hi) = mid;
  }
  const real rho = 0.5 * (lo + hi), e = energy_at(rho);
  const auto s = eos.evaluate(rho, e);
  return {rho, e, s.p, std::sqrt(std::max(s.c2, 0.0))};
}

/// The principal Hugoniot of any EOS with `rho0()` and `evaluate(rho, e)`,
/// from the jump conditions (hugoniot_state), in the form impedance_match
/// takes: `impedance_match(rh_hugoniot{a}, rh_hugoniot{b}, v)` matches two
/// such EOS (and agrees with the Us-up match on mie_gruneisen; test_flyer_plate).
template <class E>
struct rh_hugoniot {
  const E& eos;  ///< the equation of state
  /// Pressure of the Hugoniot state of particle velocity up [Pa].
  real hugoniot_pressure_of_up(real up) const { return hugoniot_state(eos, up).p; }
  /// Shock speed of that state, up rho/(rho - rho0) [m/s]; the bulk sound speed at up = 0.
  real shock_speed(real up) const {
    const auto h = hugoniot_state(eos, up);
    return h.rho > eos.rho0() ? up * h.rho / (h.rho - eos.rho0()) : h.c;
  }
};

/// Particle-velocity increment of an isentropic release from the state
/// (rho, e) to zero pressure: Delta u = integral of c drho / rho along the
/// isentrope de = p drho / rho^2 (the Riemann invariant of a simple
/// rarefaction). The free-surface velocity after a shock of particle
/// velocity up is up + release_velocity(rho_H, e_H); its "free-surface
/// approximation" is 2 up. `E` provides `evaluate(rho, e)` -> {p, c2}.
/// Classical RK4 in rho with n steps over [rho_end, rho]; the zero-pressure
/// end is bracketed first and refined by bisection.
template <class E>
real release_velocity(const E& eos, real rho, real e, int n = 4000) {
  struct st {
    real e, u;
  };
  // Integrate from rho to rho_to and return (e, u increment).
  auto integrate = [&](real rho_to) {
    const real d = (rho_to - rho) / n;
    real r = rho, ee = e, u = 0;
    auto f = [&](real rr, real eee) {
      const auto s = eos.evaluate(rr, eee);
      return st{s.p / (rr * rr), -std::sqrt(s.c2) / rr};  // d/drho of (e, u); u grows as rho falls
    };
    for (int k = 0; k < n; ++k) {
      const st k1 = f(r, ee);
      const st k2 = f(r + 0.5 * d, ee + 0.5 * d * k1.e);
      const st k3 = f(r + 0.5 * d, ee + 0.5 * d * k2.e);
      const st k4 = f(r + d, ee + d * k3.e);
      ee += d / 6.0 * (k1.e + 2 * k2.e + 2 * k3.e + k4.e);
      u += d / 6.0 * (k1.u + 2 * k2.u + 2 * k3.u + k4.u);
      r += d;
    }
    return st{ee, u};
  };
  // Bracket the zero-pressure density between rho_lo and rho.
  real lo = 0.5 * eos.rho0(), hi = rho;
  for (int it = 0; it < 60; ++it) {
    const real mid = 0.5 * (lo + hi);
    const st s = integrate(mid);
    (eos.evaluate(mid, s.e).p > 0.0 ? hi : lo) = mid;
  }
  return integrate(0.5 * (lo + hi)).u;
}

/// Free-surface velocity after the shocked state `s` of the target reaches
/// a free surface: the target's Hugoniot state (rho_H from mass
/// conservation, e_H = up^2/2) released isentropically, up + Delta u. `E`
/// is the target's equation of state.
template <class E>
real free_surface_velocity(const E& target_eos, const impact_state& s) {
  const real rho_H = target_eos.rho0() * s.us_target / (s.us_target - s.up_target);
  return s.up_target + release_velocity(target_eos, rho_H, 0.5 * s.up_target * s.up_target);
}

}  // namespace hvi::measure
