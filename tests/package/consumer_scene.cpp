// consumer_scene.cpp — an embedding code builds and runs its own impact scene
// with hvi: its own aluminium card, hvi's DM2 composite as the target, a
// solver type composed from hvi's policies, and checks on the result.
//
// Scene (2D axisymmetric, x[0] = z along the shot line, x[1] = r):
//   projectile  a 2 mm radius sphere of the consumer's own aluminium card
//               (Al 1100-O shock EOS, but von Mises strength instead of the
//               card's Steinberg-Guinan: a composition hvi ships no card of),
//               at 1.5 km/s;
//   target      a 3 mm thick, 10 mm radius plate of hvi's DM2 composite
//               (through-thickness axis 11 along the shot line), free (no
//               clamp, so that no boundary condition acts on momentum);
//   resolution  h = spacing = 0.25 mm (coarse: a test of the embedding, not
//               a validation), 300 steps (about 1.2 us); under a second.
// The same scene then runs in 2D plane strain (only the geometry policy
// changes) as a control.
//
// Checks (exit status 1 with a message when one fails, 2 when hvi throws):
//   both geometries: no velocity cap and no frozen particle acted; the
//      projectile slowed down (kept < 90% of its axial momentum) and the
//      target was pushed forward (> 10% of it); every density, pressure and
//      velocity finite, densities within [0.5, 2] rho0 at every step (of a
//      cracked target point: its solid's); the
//      time step did not collapse (last > 0.2 x first);
//   axisymmetric: total axial momentum conserved to 3% at every step (the
//      ring-mass scheme conserves it to its truncation error only, see
//      run()); the target's peak pressure between 0.3 and 1.2 x the 1D
//      impedance-match pressure of the two Hugoniots;
//   plane strain: total momentum conserved to round-off (1e-12).
// Also: the consumer's EOS equals hvi's Al1100-O card's (a transcription guard).
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

#include <hvi/hvi.hpp>                          // solver, bodies, metals, EOS/strength/failure policies
#include <hvi/material/cards/composites.hpp>    // the composite cards (not in the umbrella header)
#include <hvi/scene/shapes.hpp>                 // fill_sphere, fill_plate (not in the umbrella header)

#include "consumer_concepts.hpp"

namespace {

// ---------------------------------------------------------------------------
// The consumer's own material types, composed from hvi's policies.
// ---------------------------------------------------------------------------

/// The projectile material: shock EOS + von Mises strength + pmin spall.
using my_aluminium = hvi::material<hvi::eos::mie_gruneisen, hvi::strength::von_mises, hvi::failure::hydro_tensile>;
/// The target material: hvi's DM2 composite card type (a material point).
using target_material = decltype(hvi::cards::dm2());

/// The solver: a 2D geometry policy, the cubic B-spline kernel, no boundary
/// condition; body 0 of my_aluminium, body 1 of DM2. The scene runs in
/// 2D axisymmetric (axi_solver) and, as a control, in 2D plane strain.
template <class Geometry>
using scene_solver =
    hvi::solver<hvi::policies<Geometry, hvi::kernel::cubic_bspline, hvi::boundary::none>, my_aluminium, target_material>;
using axi_solver = scene_solver<hvi::geometry::axisymmetric>;
using projectile_body = hvi::body<2, my_aluminium>;
using target_body = hvi::body<2, target_material>;

// ---------------------------------------------------------------------------
// What the composition is, checked at compile time.
// ---------------------------------------------------------------------------

// The materials satisfy the consumer's concepts and hvi's own policy concepts.
static_assert(consumer::policy_material<my_aluminium>);
static_assert(consumer::material_point<target_material>);
static_assert(!consumer::material_point<my_aluminium> && !consumer::policy_material<target_material>);
static_assert(consumer::eos_policy<my_aluminium::eos_type> && hvi::eos::EquationOfState<my_aluminium::eos_type>);
static_assert(hvi::strength::DeviatoricStrengthModel<my_aluminium::strength_type>);
static_assert(hvi::failure::FailureModel<my_aluminium::failure_type>);
static_assert(hvi::geometry::Geometry<hvi::geometry::axisymmetric>);
static_assert(hvi::kernel::Kernel<hvi::kernel::cubic_bspline, 2>);

// The solver's policies and bodies are exactly the ones composed above.
static_assert(std::is_same_v<axi_solver::geometry_type, hvi::geometry::axisymmetric>);
static_assert(std::is_same_v<axi_solver::kernel_type, hvi::kernel::cubic_bspline>);
static_assert(std::is_same_v<axi_solver::boundary_type, hvi::boundary::none>);
static_assert(axi_solver::D == 2 && axi_solver::hoop && axi_solver::n_bodies == 2);
static_assert(std::is_same_v<axi_solver::bodies_type, std::tuple<projectile_body, target_body>>);
static_assert(std::is_same_v<std::remove_cvref_t<decltype(std::declval<axi_solver&>().get<0>())>, projectile_body>);
static_assert(std::is_same_v<std::remove_cvref_t<decltype(std::declval<axi_solver&>().get<1>())>, target_body>);
static_assert(std::is_same_v<projectile_body::material_type, my_aluminium>);
static_assert(std::is_same_v<target_body::material_type, target_material>);
static_assert(std::is_same_v<my_aluminium::eos_type, hvi::eos::mie_gruneisen>);
static_assert(std::is_same_v<my_aluminium::strength_type, hvi::strength::von_mises>);
static_assert(std::is_same_v<my_aluminium::failure_type, hvi::failure::hydro_tensile>);
static_assert(std::is_same_v<target_material::eos_type, hvi::eos::mie_gruneisen>);
static_assert(std::is_same_v<target_material::strength_type, hvi::strength::orthotropic_von_mises>);
static_assert(std::is_same_v<target_material::failure_type, hvi::failure::material_stress>);
static_assert(std::is_same_v<target_material, hvi::cards::composite_shock_von_mises>);

// Which per-particle code path each body takes is decided at compile time:
// the projectile integrates a deviatoric stress and is failed by the solver
// (pmin); the target's whole stress comes from its material-point update,
// which applies its own failure model.
static_assert(!projectile_body::is_point && projectile_body::has_deviatoric && projectile_body::can_fail);
static_assert(target_body::is_point && target_body::has_deviatoric && !target_body::can_fail);

// No virtual dispatch anywhere in the per-particle path: the solver, each
// body, each material and each of their policies has no vtable.
static_assert(consumer::static_dispatch<axi_solver> && consumer::static_dispatch<scene_solver<hvi::geometry::planar_2d>>);
static_assert(consumer::static_dispatch<projectile_body> && consumer::static_dispatch<target_body>);
static_assert(consumer::statically_composed<my_aluminium> && consumer::statically_composed<target_material>);
static_assert(consumer::static_dispatch<target_material::state>);
static_assert(consumer::static_dispatch<hvi::geometry::axisymmetric> &&
              consumer::static_dispatch<hvi::kernel::cubic_bspline> && consumer::static_dispatch<hvi::boundary::none>);

// ---------------------------------------------------------------------------
// The consumer's own aluminium card.
// ---------------------------------------------------------------------------

/// Al 1100-O's shock EOS and thermal constants (the values of
/// hvi::cards::al1100_o), von Mises strength with the card's initial shear
/// modulus and a 0.1 GPa yield stress, and its -1 GPa spall strength. Every
/// constant is validated by the policies' from(), which throws
/// hvi::parameter_error naming "my-Al1100" and the parameter.
my_aluminium make_my_aluminium() {
  using namespace hvi::units;
  my_aluminium m;
  m.name = "my-Al1100";
  m.source = "consumer test: Al 1100-O EOS of hvi::cards::al1100_o, von Mises G0 = 27.1 GPa, Y = 0.1 GPa";
  m.eos = hvi::eos::mie_gruneisen::from(m.name, {.rho0 = 2707.0 * kg_per_m3, .c0 = 5386.0 * m_per_s,
                                                 .s1 = 1.339 * one, .gamma0 = 1.97 * one});
  m.strength = hvi::strength::von_mises::from(m.name, {.G = 27.1 * GPa, .Y = 0.1 * GPa});
  m.failure = hvi::failure::hydro_tensile::from(m.name, {.pmin = -1.0 * GPa});
  m.set_thermal({.cv = 884.0 * J_per_kgK, .T0 = 300.0 * K});
  return m;
}

int failures = 0;

void check(bool ok, const std::string& what) {
  std::printf("  [%s] %s\n", ok ? "ok" : "FAILED", what.c_str());
  if (!ok) ++failures;
}

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
  char buf[320];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

// ---------------------------------------------------------------------------
// The scene, for either geometry.
// ---------------------------------------------------------------------------

constexpr double h = 0.25e-3;    // smoothing length = particle spacing [m]
constexpr double R = 2.0e-3;     // sphere radius [m]
constexpr double T = 3.0e-3;     // target thickness [m]
constexpr double Rt = 10.0e-3;   // target radius [m]
constexpr double v0 = 1500.0;    // impact speed [m/s]
constexpr long n_steps = 300;

/// What the consumer measures during and after a run.
struct scene_result {
  std::size_t n_projectile = 0, n_target = 0;
  double time = 0, dt_first = 0, dt_last = 0;
  hvi::vec<2> P0, P1;                   // total momentum at the start and end [kg m/s] (2D planar: per unit length)
  double worst_axial_drift = 0;         // largest |P_z(t) / P_z(0) - 1| over the run
  double P0_projectile = 0, P1_projectile = 0, P1_target = 0;  // axial momenta
  double E0 = 0, E1 = 0;                // total energy (kinetic + internal) [J]
  double rho_ratio_min = 1, rho_ratio_max = 1;  // density / rho0 over the run (a cracked point's solid)
  double rho_sph_min = 1;                       // SPH density / rho0 over the run, cracks included
  double p_peak_target = 0;             // largest target pressure over the run [Pa]
  bool finite = true;                   // every density, pressure, velocity finite over the run
  long capped = 0, frozen = 0;          // velocity caps and frozen particles (must stay 0)
  std::size_t target_failed = 0;        // target points with a failed direction at the end (reported)
};

double axial_momentum_of(const auto& bd) {
  double p = 0;
  for (std::size_t i = 0; i < bd.size(); ++i) p += bd.m[i] * bd.v[i][0];  // m: ring mass in axisymmetric geometry
  return p;
}

/// Builds the scene in `Geometry`, runs n_steps and measures.
template <class Geometry>
scene_result run_scene(const my_aluminium& al) {
  using S = scene_solver<Geometry>;
  using P = std::tuple_element_t<0, typename S::bodies_type>;
  using B = std::tuple_element_t<1, typename S::bodies_type>;
  // Bodies: particles on a lattice of spacing h (axisymmetric: rings of
  // mass 2 pi r rho0 h^2; the sphere scaled to its nominal mass).
  P projectile("projectile", al);
  B target("target", hvi::cards::dm2());
  hvi::scene::fill_sphere<Geometry>(projectile, hvi::vec<2>(-R - 0.5 * h, 0.0), R, h, hvi::vec<2>(v0, 0.0), h);
  hvi::scene::fill_plate<Geometry>(target, 0.0, T, Rt, h, h);

  scene_result r;
  r.n_projectile = projectile.size();
  r.n_target = target.size();
  // Options: the defaults, stated where the checks depend on them.
  hvi::sph_options opt;
  opt.v_max = INFINITY;               // no velocity cap (it would remove momentum)
  opt.freeze_below_dt_min = false;    // a collapsing time step stops the run with hvi::run_error
  S s(opt, std::move(projectile), std::move(target));

  const auto t0 = s.sum();
  r.P0 = t0.momentum;
  r.E0 = t0.energy();
  r.P0_projectile = axial_momentum_of(s.template get<0>());
  const double rho0[2] = {s.template get<0>().mat.rho0(), s.template get<1>().mat.rho0()};
  while (s.steps() < n_steps) {
    s.step();
    if (s.steps() == 1) r.dt_first = s.last_dt();
    r.worst_axial_drift = std::max(r.worst_axial_drift, std::abs(s.sum().momentum[0] / r.P0[0] - 1.0));
    s.for_each_body([&](const auto& bd, std::size_t k) {
      for (std::size_t i = 0; i < bd.size(); ++i) {
        r.finite = r.finite && std::isfinite(bd.rho[i]) && std::isfinite(bd.p[i]) && bd.v[i].allFinite();
        // A target point with open cracks (a failed normal direction pulled
        // open) has an SPH density that counts the cracks' volume; the bound
        // is on its solid, rho exp(open_11 + open_22 + open_33), the density
        // its EOS sees (orthotropic_point.hpp, step 2a).
        double ratio = bd.rho[i] / rho0[k];
        if constexpr (requires { bd.pt[i].solid_density(); }) {
          auto pt = bd.pt[i];
          pt.rho = bd.rho[i];  // the SPH density, with this point's cracks
          ratio = pt.solid_density() / rho0[k];
        }
        r.rho_ratio_min = std::min(r.rho_ratio_min, ratio);
        r.rho_ratio_max = std::max(r.rho_ratio_max, ratio);
        r.rho_sph_min = std::min(r.rho_sph_min, bd.rho[i] / rho0[k]);
        if (k == 1) r.p_peak_target = std::max(r.p_peak_target, bd.p[i]);
      }
    });
  }
  const auto t1 = s.sum();
  r.P1 = t1.momentum;
  r.E1 = t1.energy();
  r.P1_projectile = axial_momentum_of(s.template get<0>());
  r.P1_target = axial_momentum_of(s.template get<1>());
  r.time = s.time();
  r.dt_last = s.last_dt();
  r.capped = s.capped_count();
  r.frozen = s.frozen_count();
  // A point body keeps each particle's material-point state (here DM2's
  // orthotropic_state, failure state included) in `pt`.
  for (const auto& pt : s.template get<1>().pt) r.target_failed += pt.failure.failed != 0 ? 1 : 0;
  return r;
}

void report(const char* geometry, const char* momentum_unit, const scene_result& r) {
  std::printf("%s: %zu projectile + %zu target particles, %ld steps to t = %.3f us (dt %.3g s first, %.3g s last)\n",
              geometry, r.n_projectile, r.n_target, n_steps, r.time * 1e6, r.dt_first, r.dt_last);
  std::printf("  axial momentum %.6e -> %.6e %s (projectile %.4e -> %.4e, target 0 -> %.4e)\n", r.P0[0], r.P1[0],
              momentum_unit, r.P0_projectile, r.P1_projectile, r.P1_target);
  std::printf("  total energy %.6e -> %.6e J (%+.2f%%, not checked); density / rho0 in [%.3f, %.3f]\n", r.E0, r.E1,
              100.0 * (r.E1 / r.E0 - 1.0), r.rho_ratio_min, r.rho_ratio_max);
  std::printf("  target peak pressure %.3g Pa; %zu of %zu target points have a failed direction\n", r.p_peak_target,
              r.target_failed, r.n_target);
}

/// The checks both geometries share.
void common_checks(const scene_result& r) {
  check(r.capped == 0 && r.frozen == 0, "no velocity cap and no frozen particle acted");
  check(r.P1_projectile < 0.9 * r.P0_projectile,
        fmt("the projectile slowed down: it kept %.1f%% of its axial momentum (< 90%%)", 100.0 * r.P1_projectile / r.P0_projectile));
  check(r.P1_target > 0.1 * r.P0_projectile,
        fmt("the target was pushed forward: %.1f%% of the projectile's initial axial momentum (> 10%%)",
            100.0 * r.P1_target / r.P0_projectile));
  check(r.finite, "every density, pressure and velocity finite at every step");
  check(r.rho_ratio_min > 0.5 && r.rho_ratio_max < 2.0,
        fmt("densities (a cracked point's solid) within [0.5, 2] rho0 at every step: [%.3f, %.3f]; SPH density "
            "with open cracks down to %.3f",
            r.rho_ratio_min, r.rho_ratio_max, r.rho_sph_min));
  check(r.dt_last > 0.2 * r.dt_first,
        fmt("the time step did not collapse: last / first = %.3f (> 0.2)", r.dt_last / r.dt_first));
}

int run() {
  const my_aluminium al = make_my_aluminium();
  std::printf("my-Al1100 -> DM2 at %.0f m/s, sphere R = %.1f mm, plate %.1f mm x R %.1f mm, h = %.2f mm\n", v0, R * 1e3,
              T * 1e3, Rt * 1e3, h * 1e3);
  // The transcription of the EOS constants is guarded against hvi's own
  // card: the same pressure at 20% compression and 1 MJ/kg.
  const double p_mine = al.eos.evaluate(1.2 * 2707.0, 1.0e6).p;
  const double p_card = hvi::cards::al1100_o().eos.evaluate(1.2 * 2707.0, 1.0e6).p;
  check(std::abs(p_mine / p_card - 1.0) < 1e-12, fmt("my-Al1100 EOS equals hvi's Al1100-O card: p = %.6g Pa", p_mine));
  // The planar 1D Hugoniot state of the two materials: the scale of the target's peak pressure.
  const auto rh = hvi::measure::impedance_match(al.eos, hvi::cards::dm2().coupling.eos(), v0);

  // 2D axisymmetric: the scene itself.
  const auto ax = run_scene<hvi::geometry::axisymmetric>(al);
  report("axisymmetric", "kg m/s", ax);
  common_checks(ax);
  // Ring masses make the pair forces only approximately antisymmetric, so
  // axial momentum is conserved to the scheme's truncation error (first
  // order in h/r), not to round-off: measured 1.5% here with the axial hoop
  // term sigma_zr / (rho r) in the momentum equation. Without that term (as
  // in hvi 0.1 at commit d2a9731) the drift is 5.8% and this check fails.
  constexpr double axial_momentum_tolerance = 0.03;
  check(ax.worst_axial_drift < axial_momentum_tolerance,
        fmt("total axial momentum conserved to %.0f%% at every step: worst drift %.3g", 100.0 * axial_momentum_tolerance,
            ax.worst_axial_drift));
  check(ax.p_peak_target > 0.3 * rh.pressure && ax.p_peak_target < 1.2 * rh.pressure,
        fmt("target peak pressure %.3g Pa within [0.3, 1.2] x the 1D impedance match %.3g Pa", ax.p_peak_target,
            rh.pressure));

  // 2D plane strain, the same bodies and options with only the geometry
  // policy swapped: here every pair force is antisymmetric, so momentum is
  // conserved to round-off.
  const auto pl = run_scene<hvi::geometry::planar_2d>(al);
  report("planar_2d", "kg m/s per m", pl);
  common_checks(pl);
  const double drift = (pl.P1 - pl.P0).norm() / pl.P0.norm();
  check(drift < 1e-12 && pl.worst_axial_drift < 1e-12,
        fmt("total momentum (both components) conserved to round-off: %.2g at the end, worst axial %.2g", drift,
            pl.worst_axial_drift));
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main() {
  try {
    const int rc = run();
    std::fflush(stdout);
    if (rc != 0) std::fprintf(stderr, "consumer_scene: %d check(s) failed\n", failures);
    return rc;
  } catch (const std::exception& e) {  // hvi::parameter_error, hvi::run_error
    std::fflush(stdout);
    std::fprintf(stderr, "consumer_scene: %s\n", e.what());
    return 2;
  }
}
