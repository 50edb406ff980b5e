// The SPH core against exact shock physics: planar impacts against the
// Rankine–Hugoniot state from impedance matching, the free-surface velocity
// against the isentropic release, and conservation of momentum and energy.
#include <catch2/catch.hpp>
#include <cmath>

#include "hvi/material/cards/cards.hpp"
#include "hvi/measure/impedance_match.hpp"
#include "hvi/scene/flyer_plate.hpp"
#include "hvi/scene/lattice.hpp"

using namespace hvi;

namespace {
struct expected {
  double p, up, ufs;
};
template <class F, class T>
expected exact(const F& f, const T& t, double v) {
  const auto s = measure::impedance_match(f.eos, t.eos, v);
  return {s.pressure, s.up_target, measure::free_surface_velocity(t.eos, s)};
}
template <class F, class T>
scene::flyer_plate_result check_impact(const F& f, const T& t, double v) {
  scene::flyer_plate_config cfg;
  cfg.velocity = v;
  auto r = scene::run_flyer_plate(f, t, cfg);
  const auto ex = exact(f, t, v);
  INFO(f.name << " -> " << t.name << " at " << v << " m/s: p = " << r.shocked_pressure << " (RH " << ex.p << "), up = "
              << r.particle_velocity << " (RH " << ex.up << "), ufs = " << r.free_surface_velocity << " (exact "
              << ex.ufs << ")");
  CHECK(r.shocked_pressure == Approx(ex.p).epsilon(0.02));
  CHECK(r.particle_velocity == Approx(ex.up).epsilon(0.02));
  CHECK(r.free_surface_velocity == Approx(ex.ufs).epsilon(0.02));
  // Conservation through the impact (named configuration: 1D planar, no
  // boundary conditions, no velocity cap, no kernel correction).
  CHECK(std::abs(r.momentum_final - r.momentum_initial) <= 1e-12 * std::abs(r.momentum_initial));
  CHECK(std::abs(r.energy_final - r.energy_initial) <= 0.01 * r.energy_initial);
  return r;
}
}  // namespace

TEST_CASE("exact references: impedance matching and release", "[reference]") {
  const auto a = cards::as_hydro(cards::al6061_t6());
  // Symmetric impact: the interface moves at v/2.
  const auto s = measure::impedance_match(a.eos, a.eos, 3000.0);
  CHECK(s.up_target == Approx(1500.0).epsilon(1e-10));
  CHECK(s.pressure == Approx(2703.0 * (5240.0 + 1.4 * 1500.0) * 1500.0).epsilon(1e-10));
  // Weak shocks: the release doubles the particle velocity (free-surface approximation).
  const auto w = exact(a, a, 100.0);
  CHECK(w.ufs == Approx(100.0).epsilon(1e-3));
  // Strong shocks: the release isentrope lies above the Hugoniot, ufs > 2 up.
  CHECK(exact(a, a, 8000.0).ufs > 8000.0 * 1.02);
}

TEST_CASE("exact references: the Hugoniot state from Rankine-Hugoniot on any EOS matches the Us-up form", "[reference]") {
  // hugoniot_state solves the jump conditions on evaluate(rho, e) alone; for the
  // Mie-Gruneisen EOS its state must be the one of the Us-up line: rho0 Us/(Us - up), rho0 Us up, up^2/2.
  const auto a = cards::as_hydro(cards::al6061_t6());
  for (double up : {100.0, 1000.0, 3000.0, 6000.0}) {
    const auto h = measure::hugoniot_state(a.eos, up);
    const double us = a.eos.shock_speed(up);
    INFO("up = " << up << ": rho " << h.rho << ", p " << h.p);
    CHECK(h.rho == Approx(2703.0 * us / (us - up)).epsilon(1e-9));
    CHECK(h.p == Approx(a.eos.hugoniot_pressure_of_up(up)).epsilon(1e-8));
    CHECK(h.e == Approx(0.5 * up * up).epsilon(1e-9));
    CHECK(h.c == Approx(std::sqrt(a.eos.evaluate(h.rho, h.e).c2)).epsilon(1e-12));
  }
  // The impedance match on these Hugoniots is the Us-up one: aluminium onto C45 steel at 6 km/s.
  const auto cu = cards::as_hydro(cards::c45());
  const auto m1 = measure::impedance_match(a.eos, cu.eos, 6000.0), m2 = measure::impedance_match(measure::rh_hugoniot{a.eos}, measure::rh_hugoniot{cu.eos}, 6000.0);
  CHECK(m2.up_target == Approx(m1.up_target).epsilon(1e-8));
  CHECK(m2.pressure == Approx(m1.pressure).epsilon(1e-8));
  CHECK(m2.us_target == Approx(m1.us_target).epsilon(1e-7));
  CHECK(m2.us_flyer == Approx(m1.us_flyer).epsilon(1e-7));
  // At rest: the reference state.
  const auto z = measure::hugoniot_state(a.eos, 0.0);
  CHECK(z.rho == 2703.0);
  CHECK(z.c == Approx(5240.0).epsilon(1e-6));
}

TEST_CASE("flyer plate (hydro): symmetric aluminium impacts, 0.5 to 8 km/s, within 2% of Rankine-Hugoniot",
          "[flyer_plate][shock]") {
  const auto a = cards::as_hydro(cards::al6061_t6());
  for (double v : {500.0, 1000.0, 2000.0, 4000.0, 6000.0, 8000.0}) {
    const auto r = check_impact(a, a, v);
    // Where the free-surface approximation holds, the symmetric free-surface
    // velocity equals the impact speed.
    if (v <= 2000.0) CHECK(r.free_surface_velocity == Approx(v).epsilon(0.02));
  }
  check_impact(cards::as_hydro(cards::al2024_t4()), cards::as_hydro(cards::al2024_t4()), 6640.0);
  check_impact(cards::as_hydro(cards::al1100_o()), cards::as_hydro(cards::al1100_o()), 2052.0);
}

TEST_CASE("flyer plate (hydro): large impedance mismatch, C45 onto Al 6061-T6 and the reverse", "[flyer_plate][shock]") {
  const auto steel = cards::as_hydro(cards::c45());
  const auto al = cards::as_hydro(cards::al6061_t6());
  for (double v : {500.0, 2000.0, 8000.0}) {
    check_impact(steel, al, v);
    check_impact(al, steel, v);
  }
}

TEST_CASE("flyer plate: a fixed smoothing length overestimates strong-shock pressure (why h evolves by default)",
          "[flyer_plate][shock]") {
  const auto a = cards::as_hydro(cards::al6061_t6());
  scene::flyer_plate_config cfg;
  cfg.velocity = 8000.0;
  const double pex = exact(a, a, 8000.0).p;
  const double p_var = scene::run_flyer_plate(a, a, cfg).shocked_pressure;
  cfg.sph.variable_h = false;
  const double p_fix = scene::run_flyer_plate(a, a, cfg).shocked_pressure;
  INFO("variable h: " << p_var / pex - 1 << ", fixed h: " << p_fix / pex - 1);
  CHECK(std::abs(p_var / pex - 1) < 0.015);
  CHECK(p_fix / pex - 1 > 0.02);
}

TEST_CASE("flyer plate: bad input names the parameter", "[flyer_plate][validation]") {
  const auto a = cards::al6061_t6();
  scene::flyer_plate_config cfg;
  cfg.h = 0.0;
  CHECK_THROWS_WITH(scene::run_flyer_plate(a, a, cfg), Catch::Matchers::Contains("parameter h"));
  cfg = {};
  cfg.velocity = -5.0;
  CHECK_THROWS_WITH(scene::run_flyer_plate(a, a, cfg), Catch::Matchers::Contains("parameter velocity = -5"));
  cfg = {};
  cfg.flyer_thickness = 1e-3;
  CHECK_THROWS_WITH(scene::run_flyer_plate(a, a, cfg), Catch::Matchers::Contains("flyer-thickness"));
}

namespace {
// A test-only material type different from the cards' (a linear "stiff
// fluid"), to show bodies of different material types in one solver.
struct linear_fluid {
  double rho0_ = 1000.0, c0_ = 1500.0;
  eos::state evaluate(double rho, double) const noexcept { return {rho0_ * c0_ * c0_ * (rho / rho0_ - 1.0), c0_ * c0_}; }
  double rho0() const noexcept { return rho0_; }
  double c0() const noexcept { return c0_; }
  template <class Out>
  void describe(Out&) const {}
};
}  // namespace

TEST_CASE("conservation in 3D: a cube of Al 2024-T4 into a plate of another material type", "[conservation][3d]") {
  // Named configuration: 3D Cartesian, cubic B-spline, no boundary
  // conditions, no velocity cap, no kernel correction, variable h.
  using fluid = material<linear_fluid>;
  const double dx = 0.5e-3, h = 1.2 * dx;
  body<3, cards::metal_hydro> cube("cube", cards::as_hydro(cards::al2024_t4()));
  body<3, fluid> plate("plate", fluid{"water-like", "test", linear_fluid{}});
  scene::fill_box(cube, vec<3>(-2e-3, -2e-3, 0.25e-3), vec<3>(2e-3, 2e-3, 4.25e-3), dx, vec<3>(0, 0, -3000.0), h);
  scene::fill_box(plate, vec<3>(-4e-3, -4e-3, -2e-3), vec<3>(4e-3, 4e-3, 0.0), dx, vec<3>(0, 0, 0), h);
  solver<policies<geometry::cartesian_3d>, cards::metal_hydro, fluid> s({}, std::move(cube), std::move(plate));
  const auto t0 = s.sum();
  for (int k = 0; k < 150; ++k) s.step();
  const auto t1 = s.sum();
  const double p0 = t0.momentum.norm();
  INFO("momentum change " << (t1.momentum - t0.momentum).transpose() << ", energy change "
                          << (t1.energy() - t0.energy()) / t0.energy());
  CHECK((t1.momentum - t0.momentum).norm() <= 1e-12 * p0);
  CHECK(std::abs(t1.energy() - t0.energy()) <= 0.01 * t0.energy());
  // The impact really happened: a sizeable part of the kinetic energy became internal.
  CHECK(t1.internal > 0.05 * t0.kinetic);
  CHECK(t1.mass == t0.mass);
}

TEST_CASE("symmetry planes: a quarter model with mirrored ghosts reproduces the full 3D impact", "[symmetry][3d]") {
  using M = cards::metal_hydro;
  using S = solver<policies<geometry::cartesian_3d>, M, M>;
  const double dx = 0.5e-3, h = 1.2 * dx;
  auto build = [&](double x0, std::vector<symmetry_plane> planes) {
    body<3, M> cube("cube", cards::as_hydro(cards::al2024_t4()));
    body<3, M> plate("plate", cards::as_hydro(cards::al6061_t6()));
    scene::fill_box(cube, vec<3>(x0 * 1.5e-3, x0 * 1.5e-3, 0.25e-3), vec<3>(1.5e-3, 1.5e-3, 3.25e-3), dx,
                    vec<3>(0, 0, -4000.0), h);
    scene::fill_box(plate, vec<3>(x0 * 4e-3, x0 * 4e-3, -1.5e-3), vec<3>(4e-3, 4e-3, 0.0), dx, vec<3>(0, 0, 0), h);
    sph_options o;
    o.symmetry = std::move(planes);
    return S(o, std::move(cube), std::move(plate));
  };
  S full = build(-1.0, {});
  S quarter = build(0.0, {{0, 0.0}, {1, 0.0}});
  REQUIRE(full.get<0>().size() == 4 * quarter.get<0>().size());
  for (int k = 0; k < 60; ++k) {
    full.step();
    quarter.step();
  }
  REQUIRE(full.time() == Approx(quarter.time()).epsilon(1e-12));
  // Axial momentum and energies of the cube: the quarter model carries a quarter.
  auto cube_pz = [](const auto& s) {
    double pz = 0;
    for (std::size_t i = 0; i < s.template get<0>().size(); ++i) pz += s.template get<0>().m[i] * s.template get<0>().v[i][2];
    return pz;
  };
  INFO("full " << cube_pz(full) << ", 4 x quarter " << 4 * cube_pz(quarter));
  CHECK(4 * cube_pz(quarter) == Approx(cube_pz(full)).epsilon(1e-9));
  CHECK(4 * quarter.sum().internal == Approx(full.sum().internal).epsilon(1e-9));
  // The impact changed the cube's momentum (the comparison is not trivial).
  CHECK(cube_pz(full) > -0.95 * full.get<0>().m[0] * full.get<0>().size() * 4000.0);
  // Without the planes, the quarter model is a different (free) problem.
  S free_quarter = build(0.0, {});
  for (int k = 0; k < 60; ++k) free_quarter.step();
  CHECK(std::abs(4 * free_quarter.sum().internal / full.sum().internal - 1.0) > 1e-3);
}

TEST_CASE("symmetry planes: a particle on the ghost side is rejected", "[symmetry][validation]") {
  using M = cards::metal_hydro;
  body<3, M> b("block", cards::as_hydro(cards::al6061_t6()));
  scene::fill_box(b, vec<3>(-1e-3, 0, 0), vec<3>(1e-3, 1e-3, 1e-3), 0.5e-3, vec<3>(0, 0, 0), 0.6e-3);
  sph_options o;
  o.symmetry = {{0, 0.0}};
  using S1 = solver<policies<geometry::cartesian_3d>, M>;
  CHECK_THROWS_WITH(S1(o, std::move(b)), Catch::Matchers::Contains("symmetry[0]") && Catch::Matchers::Contains("ghost side"));
}

TEST_CASE("solver: overlapping bodies and invalid particles are rejected, naming the parameter", "[validation]") {
  using M = cards::metal_hydro;
  auto plate = [](double x0) {
    body<2, M> b("plate", cards::as_hydro(cards::al6061_t6()));
    scene::fill_box(b, vec<2>(x0, 0), vec<2>(x0 + 1e-3, 1e-3), 0.1e-3, vec<2>(0, 0), 0.1e-3);
    return b;
  };
  auto other = plate(0.5e-3);
  other.name = "flyer";
  CHECK_THROWS_WITH((solver<policies<geometry::planar_2d>, M, M>({}, plate(0.0), std::move(other))),
                    Catch::Matchers::Contains("bodies 'plate' and 'flyer' overlap"));
  auto apart = plate(1.1e-3);
  CHECK_NOTHROW((solver<policies<geometry::planar_2d>, M, M>({}, plate(0.0), std::move(apart))));
  auto neg = plate(0.0);
  neg.h[3] = -1e-4;
  CHECK_THROWS_WITH((solver<policies<geometry::planar_2d>, M>({}, std::move(neg))),
                    Catch::Matchers::Contains("body 'plate' particle 3 h = -0.0001"));
  auto nanm = plate(0.0);
  nanm.m[0] = std::nan("");
  CHECK_THROWS_WITH((solver<policies<geometry::planar_2d>, M>({}, std::move(nanm))),
                    Catch::Matchers::Contains("particle 0 mass"));
}
