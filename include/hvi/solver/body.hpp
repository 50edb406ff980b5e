#pragma once
/// \file
/// A body: the particles of one material, stored as a structure of arrays.

#include <cstdint>
#include <string>
#include <vector>

#include "hvi/core/types.hpp"

namespace hvi {

namespace detail {
/// A material whose whole stress comes from a material-point update with its
/// own state (the orthotropic composites): it names a `state` type and
/// provides `update(state&, L, dt, length)` and `initial_state()`.
template <class M>
concept point_material = requires(const M& m, typename M::state& s, const mat3& L) {
  m.update(s, L, 1.0, 1.0);
  m.initial_state();
  m.wave_speed2(s);
};
template <class M, bool = point_material<M>>
struct point_states {
  struct none {};
  using type = std::vector<none>;
};
template <class M>
struct point_states<M, true> {
  using type = std::vector<typename M::state>;
};
}  // namespace detail

/// The particles of one body, all of one material type (so that per-particle
/// material calls are non-virtual and inlined). Fields are plain SI arrays.
///
/// Primary state (integrated): x, v, rho, e. Derived (from the EOS each
/// stage): p, c. Rates: a, drho, de, xsph. Mass m and the initial smoothing
/// length h0 are constant.
template <int D, class Material>
struct body {
  using material_type = Material;  ///< the composed material type
  static constexpr int dim = D;    ///< spatial dimension

  /// An empty body called `name_` of material `mat_`.
  body(std::string name_, Material mat_) : name(std::move(name_)), mat(std::move(mat_)) {}

  std::string name;  ///< body name for reports (e.g. "flyer")
  Material mat;      ///< the material (constants)

  std::vector<vec<D>> x;   ///< position [m]
  std::vector<vec<D>> v;   ///< velocity [m/s]
  std::vector<real> m;     ///< mass [kg] (per unit area in 1D, per unit length in 2D planar)
  std::vector<real> rho;   ///< density [kg/m^3]
  std::vector<real> e;     ///< specific internal energy [J/kg]
  std::vector<real> h;     ///< smoothing length [m]
  std::vector<real> h0;    ///< initial smoothing length [m]
  std::vector<real> p;     ///< pressure [Pa] (derived)
  std::vector<real> c;     ///< sound speed [m/s] (derived)

  std::vector<vec<D>> a;     ///< acceleration [m/s^2] (rate)
  std::vector<vec<D>> xsph;  ///< XSPH velocity correction [m/s] (rate)
  std::vector<real> drho;    ///< density rate [kg/m^3/s]
  std::vector<real> de;      ///< energy rate [J/kg/s]
  std::vector<real> mu_max;  ///< largest viscous |mu_ij| seen by the particle (time-step control)
  std::vector<real> mp;      ///< area mass m / (2 pi r) in axisymmetric geometry (derived; empty otherwise)
  std::vector<real> pr2;     ///< p / rho^2 (derived, once per stage for the pair loop)
  std::vector<real> vol;     ///< particle volume m / rho (area m_p / rho in axisymmetric geometry; derived)
  std::vector<mat3> Sr2;     ///< S / rho^2 (derived; materials with deviatoric stress only)

  std::vector<vec<D>> x_n, v_n;  ///< start-of-step copies (integrator)
  std::vector<real> rho_n, e_n;  ///< start-of-step copies (integrator)
  /// time_integrator::leapfrog only (empty otherwise): the velocity the
  /// current rates were evaluated with, and start-of-step copies of the
  /// rates and of that velocity.
  std::vector<vec<D>> v_r, v_r_n, a_n, xsph_n;
  std::vector<real> drho_n, de_n;  ///< leapfrog: start-of-step rates
  std::vector<mat3> L_n;           ///< leapfrog: start-of-step velocity gradient (deviatoric materials)

  /// True when the material carries a deviatoric stress (strength model);
  /// the fields below are then sized to the particle count, else empty.
  /// True for material-point models with their own state (composites): the
  /// solver then takes the whole stress from `Material::update`.
  static constexpr bool is_point = detail::point_material<Material>;
  static constexpr bool has_deviatoric = is_point || Material::strength_type::has_deviatoric;
  /// True when the solver applies the material's failure model (point
  /// models apply theirs inside their update).
  static constexpr bool can_fail = !is_point && Material::failure_type::can_fail;
  /// Material-point states of point models (current and start of step).
  typename detail::point_states<Material>::type pt, pt_n;
  std::vector<mat3> S;        ///< deviatoric Cauchy stress [Pa] (primary state)
  std::vector<mat3> S_n;      ///< start-of-step copy
  std::vector<mat3> L;        ///< velocity gradient dv_a/dx_b [1/s] (rate; 3x3, zero outside the D x D block)
  std::vector<real> eps_p;    ///< equivalent plastic strain (primary state)
  std::vector<real> eps_p_n;  ///< start-of-step copy
  std::vector<real> G;        ///< shear modulus [Pa] (derived)
  std::vector<real> Y;        ///< yield stress [Pa] (derived; +inf elastic, 0 melted)
  std::vector<std::uint8_t> failed;  ///< 1 once the failure model has failed the particle

  /// Number of particles.
  std::size_t size() const noexcept { return x.size(); }

  /// Appends one particle at rest-state density `rho_` and energy `e_`.
  void add(const vec<D>& x_, const vec<D>& v_, real m_, real rho_, real e_, real h_) {
    x.push_back(x_);
    v.push_back(v_);
    m.push_back(m_);
    rho.push_back(rho_);
    e.push_back(e_);
    h.push_back(h_);
    h0.push_back(h_);
  }

  /// Sizes the derived, rate and scratch arrays to the particle count.
  void allocate() {
    const std::size_t n = size();
    p.assign(n, 0.0);
    c.assign(n, 0.0);
    a.assign(n, vec<D>::Zero());
    xsph.assign(n, vec<D>::Zero());
    drho.assign(n, 0.0);
    de.assign(n, 0.0);
    mu_max.assign(n, 0.0);
    pr2.assign(n, 0.0);
    vol.assign(n, 0.0);
    if constexpr (has_deviatoric) {
      Sr2.assign(n, mat3::Zero());
      if (S.size() != n) S.assign(n, mat3::Zero());
      if (eps_p.size() != n) eps_p.assign(n, 0.0);
      L.assign(n, mat3::Zero());
      G.assign(n, 0.0);
      Y.assign(n, 0.0);
    }
    if constexpr (can_fail) {
      if (failed.size() != n) failed.assign(n, 0);
    }
    if constexpr (is_point) {
      if (pt.size() != n) pt.assign(n, mat.initial_state());  // material axes = global axes (11 along x[0])
    }
  }
};

}  // namespace hvi
