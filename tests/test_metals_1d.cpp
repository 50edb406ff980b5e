// Metals with strength and spall in the SPH solver (1D planar): the elastic
// precursor of a low-speed impact and pmin spall at the plane a flyer
// thickness from the target's free surface.
#include <catch2/catch.hpp>
#include <cmath>

#include "hvi/material/cards/cards.hpp"
#include "hvi/scene/flyer_plate.hpp"
#include "hvi/scene/lattice.hpp"
#include "hvi/boundary/fixed_velocity.hpp"
#include "hvi/strength/von_mises.hpp"

using namespace hvi;

namespace {
// Al 6061-T6 with a perfectly plastic von Mises strength at the card's G0
// and Y0: the two-wave structure is then exact (no hardening, no pressure
// dependence).
material<eos::mie_gruneisen, strength::von_mises> al6061_von_mises() {
  auto m = cards::with_eos_of<material<eos::mie_gruneisen, strength::von_mises>>(cards::al6061_t6());
  m.name = "Al6061-T6 (von Mises)";
  m.strength = strength::von_mises::from(m.name, {.G = 27.6 * units::GPa, .Y = 0.29 * units::GPa});
  return m;
}

// Median of the mid-gauge longitudinal stress over the fraction [a, b] of
// the interval between the elastic and plastic arrivals.
double precursor(const scene::flyer_plate_result& r, double t_el, double t_pl, double a, double b) {
  std::vector<double> w;
  for (const auto& s : r.history)
    if (s.t > t_el + a * (t_pl - t_el) && s.t < t_el + b * (t_pl - t_el)) w.push_back(s.sxx_mid);
  if (w.size() < 10) return NAN;
  std::sort(w.begin(), w.end());
  return w[w.size() / 2];
}
}  // namespace

TEST_CASE("strength: elastic precursor at the Hugoniot elastic limit (von Mises and Steinberg-Guinan)",
          "[strength][flyer_plate][slow]") {
  // h = 0.02 mm: the measured precursor converges from above (+6.9% at
  // h = 0.04 mm, +2.9% at 0.02 mm), so this resolution is needed.
  const auto vm = al6061_von_mises();
  const auto al = cards::al6061_t6();
  scene::flyer_plate_config cfg;
  cfg.velocity = 200.0;
  cfg.flyer_thickness = 12e-3;
  cfg.target_thickness = 12e-3;
  const auto r = scene::run_flyer_plate(vm, vm, cfg);
  // Exact two-wave structure (uniaxial strain, von Mises): the precursor
  // carries sigma_HEL = Y (K + 4G/3) / (2G) at the longitudinal speed
  // c_L = sqrt((K + 4G/3)/rho0); the plastic wave follows at about the bulk
  // shock speed. Y and G are the card's at the HEL state (SG pressure
  // dependence, a fixed point in p_HEL = sigma_HEL - 2Y/3).
  const double rho0 = al.rho0(), K = rho0 * al.eos.c0() * al.eos.c0();
  const double G = 27.6e9, Y = 0.29e9;
  const double sigma = Y * (K + 4.0 * G / 3.0) / (2.0 * G);  // = Y (1 - nu)/(1 - 2 nu)
  const double cL = std::sqrt((K + 4.0 * G / 3.0) / rho0);
  const double up = 100.0, us = al.eos.c0() + al.eos.s1() * up;
  const double xg = 0.5 * cfg.target_thickness;
  const double t_el = xg / cL, t_pl = xg / us;
  REQUIRE(t_pl > t_el);
  const double measured = precursor(r, t_el, t_pl, 0.25, 0.75);
  INFO("sigma_HEL exact " << sigma << " Pa, measured precursor " << measured << " Pa");
  CHECK(measured == Approx(sigma).epsilon(0.05));
  // Steinberg-Guinan: its yield stress grows with pressure (Y'_p p / eta^(1/3))
  // and with plastic strain (beta = 125, n = 0.1), so the precursor comes out
  // above the constant-Y value; bounded here, the number is reported.
  const auto rsg = scene::run_flyer_plate(al, al, cfg);
  const double msg = precursor(rsg, t_el, t_pl, 0.25, 0.75);
  INFO("Steinberg-Guinan precursor " << msg << " Pa");
  CHECK(msg > sigma);
  CHECK(msg < 1.15 * sigma);
  // The precursor is well below the final (plastic) longitudinal stress.
  CHECK(r.history.back().t > t_pl);
  CHECK(measured < 0.5 * r.shocked_pressure);
  // Hydro would show no precursor: the longitudinal stress at the same time is ~0.
  const auto rh = scene::run_flyer_plate(cards::as_hydro(al), cards::as_hydro(al), cfg);
  CHECK(precursor(rh, t_el, t_pl, 0.25, 0.5) < 0.2 * sigma);
}

namespace {
// Symmetric Al 6061-T6 impact, flyer 1 mm onto a 4 mm target; returns the
// failed target particles' positions measured from the target's rear face.
std::vector<double> spall_positions(double v) {
  using M = cards::metal_sg;
  const double dx = 0.02e-3, Lf = 1e-3, Lt = 4e-3;
  body<1, M> flyer("flyer", cards::al6061_t6()), target("target", cards::al6061_t6());
  scene::detail::fill_line(flyer, -Lf, static_cast<std::size_t>(std::lround(Lf / dx)), dx, v, dx);
  scene::detail::fill_line(target, 0.0, static_cast<std::size_t>(std::lround(Lt / dx)), dx, 0.0, dx);
  solver<policies<geometry::planar_1d>, M, M> s({}, std::move(flyer), std::move(target));
  // The release waves from the flyer's rear and the target's rear meet about
  // (Lt + Lf)/c after impact; run well past it.
  while (s.time() < 1.6e-6) s.step();
  std::vector<double> out;
  const auto& t = s.get<1>();
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t.failed[i]) out.push_back(Lt - (static_cast<double>(i) + 0.5) * dx);  // Lagrangian position
  return out;
}
}  // namespace

TEST_CASE("spall: pmin failure at the plane a flyer thickness from the free surface, none below pmin", "[spall]") {
  // Shock pressure ~ rho0 Us up: 300 m/s -> 2.2 GPa < |pmin| = 2.6 GPa; 800 m/s -> 6.2 GPa.
  CHECK(spall_positions(300.0).empty());
  const auto pos = spall_positions(800.0);
  REQUIRE_FALSE(pos.empty());
  double mean = 0;
  for (double x : pos) mean += x;
  mean /= static_cast<double>(pos.size());
  INFO(pos.size() << " failed target particles, mean distance from the rear face " << mean * 1e3 << " mm");
  CHECK(mean == Approx(1.0e-3).epsilon(0.2));
  // Failure is confined to a band around the spall plane, not spread through the target.
  for (double x : pos) CHECK(std::abs(x - 1.0e-3) < 0.6e-3);
}

TEST_CASE("time-step controls: the velocity cap's removed energy closes the budget", "[controls]") {
  using M = cards::metal_hydro;
  const double dx = 0.02e-3;
  body<1, M> flyer("flyer", cards::as_hydro(cards::al6061_t6())), target("target", cards::as_hydro(cards::al6061_t6()));
  scene::detail::fill_line(flyer, -2e-3, 100, dx, 2000.0, dx);
  scene::detail::fill_line(target, 0.0, 100, dx, 0.0, dx);
  sph_options o;
  o.v_max = 1500.0;
  solver<policies<geometry::planar_1d>, M, M> s(o, std::move(flyer), std::move(target));
  const double e0 = s.sum().energy();
  for (int k = 0; k < 300; ++k) s.step();
  double vmax = 0;
  s.for_each_body([&](const auto& b, std::size_t) {
    for (const auto& v : b.v) vmax = std::max(vmax, v.norm());
  });
  CHECK(vmax <= 1500.0 * (1 + 1e-12));
  // The whole flyer was slowed from 2000 to 1500 m/s at the first step (less the few contact
  // particles that the impact itself decelerated in that step: 1% allowance).
  const double flyer_mass = 100 * 2703.0 * dx;
  CHECK(s.capped_kinetic_energy() >= 0.5 * flyer_mass * (2000.0 * 2000.0 - 1500.0 * 1500.0) * 0.99);
  const double e1 = s.sum().energy();
  INFO("E0 " << e0 << ", E1 " << e1 << ", capped " << s.capped_kinetic_energy());
  CHECK(e1 + s.capped_kinetic_energy() == Approx(e0).epsilon(0.01));
}

TEST_CASE("time-step controls: a step below dt_min stops the run naming particle, material and speed", "[controls]") {
  using M = cards::metal_hydro;
  body<1, M> b("slab", cards::as_hydro(cards::c45()));
  scene::detail::fill_line(b, 0.0, 50, 0.02e-3, 100.0, 0.02e-3);
  sph_options o;
  o.dt_min = 1e-6;  // far above the CFL step
  solver<policies<geometry::planar_1d>, M> s(o, std::move(b));
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(s.step(), Contains("dt_min") && Contains("particle") && Contains("body 'slab'") &&
                                  Contains("material C45") && Contains("signal speed"));
}

TEST_CASE("boundary: a clamped ring held in the impact direction only keeps that component at zero", "[boundary]") {
  using M = cards::metal_sg;
  const double dx = 0.25e-3, h = 1.2 * dx;
  body<2, M> proj("projectile", cards::al2024_t4()), plate("plate", cards::al6061_t6());
  scene::fill_box(proj, vec<2>(0.125e-3, -1e-3), vec<2>(2.125e-3, 1e-3), dx, vec<2>(-3000.0, 0.0), h);
  scene::fill_box(plate, vec<2>(-1e-3, -4e-3), vec<2>(0.0, 4e-3), dx, vec<2>(0.0, 0.0), h);
  boundary::fixed_velocity bc;
  std::vector<std::size_t> rim;
  for (std::size_t i = 0; i < plate.size(); ++i)
    if (std::abs(plate.x[i][1]) > 3.5e-3) {
      bc.hold(1, i, 0b01);  // x (impact direction) only: slip along y allowed
      rim.push_back(i);
    }
  REQUIRE(rim.size() > 10);
  solver<policies<geometry::planar_2d, kernel::cubic_bspline, boundary::fixed_velocity>, M, M> s({}, std::move(proj),
                                                                                                   std::move(plate), bc);
  for (int k = 0; k < 200; ++k) s.step();
  const auto& p = s.get<1>();
  double max_vx = 0, max_vy = 0, max_vx_free = 0;
  for (std::size_t i : rim) {
    max_vx = std::max(max_vx, std::abs(p.v[i][0]));
    max_vy = std::max(max_vy, std::abs(p.v[i][1]));
  }
  for (std::size_t i = 0; i < p.size(); ++i) max_vx_free = std::max(max_vx_free, std::abs(p.v[i][0]));
  CHECK(max_vx == 0.0);
  CHECK(max_vy > 0.0);        // slip is allowed
  CHECK(max_vx_free > 100.0);  // the impact did load the plate
}

TEST_CASE("time-step controls: a particle with no neighbour does not limit the step", "[controls]") {
  // solver::limit: a particle whose neighbour list holds only itself
  // interacts with nothing until the next list rebuild, so its CFL condition
  // is void. A slab of 50 particles plus one over-compressed particle (its
  // sound speed gives a smaller step): far away it must not set the step,
  // within reach it must; alone it still gives a finite step.
  using M = cards::metal_hydro;
  const double dx = 0.02e-3;
  auto scene = [&](double x_lone, bool with_slab) {
    body<1, M> b("slab", cards::as_hydro(cards::al6061_t6()));
    if (with_slab) scene::detail::fill_line(b, 0.0, 50, dx, 0.0, dx);
    scene::detail::fill_line(b, x_lone, 1, dx, 0.0, dx);
    b.rho.back() *= 1.6;
    return b;
  };
  sph_options o;
  const std::size_t lone = 50;
  body<1, M> plain("slab", cards::as_hydro(cards::al6061_t6()));
  scene::detail::fill_line(plain, 0.0, 50, dx, 0.0, dx);
  solver<policies<geometry::planar_1d>, M> slab(o, std::move(plain));
  slab.step();
  const double dt_slab = slab.last_dt();
  // Within reach (next to the slab's end): the outlier sets the step.
  solver<policies<geometry::planar_1d>, M> near(o, scene(50 * dx, true));
  REQUIRE(near.limit().particle == lone);  // before the first lists, every particle counts
  const double dt_outlier = near.limit().dt;
  REQUIRE(dt_outlier < 0.8 * dt_slab);
  near.step();
  CHECK(near.last_dt() == Approx(dt_outlier).epsilon(1e-12));
  // 1 m away (nothing within its reach): the slab's own step.
  solver<policies<geometry::planar_1d>, M> far(o, scene(1.0, true));
  far.step();
  CHECK(far.last_dt() == Approx(dt_slab).epsilon(1e-12));
  CHECK(far.limit().particle != lone);
  // Alone: its own step, finite.
  solver<policies<geometry::planar_1d>, M> alone(o, scene(1.0, false));
  const double dt_alone = alone.limit().dt;
  alone.step();
  CHECK(std::isfinite(alone.last_dt()));
  CHECK(alone.last_dt() == Approx(dt_alone).epsilon(1e-12));
}

TEST_CASE("time-step controls: freezing the particle below dt_min lets the run go on, accounted", "[controls]") {
  using M = cards::metal_hydro;
  const double dx = 0.02e-3;
  body<1, M> b("slab", cards::as_hydro(cards::al6061_t6()));
  scene::detail::fill_line(b, 0.0, 50, dx, 0.0, dx);
  b.rho[25] *= 1.6;  // one strongly over-compressed particle: its sound speed sets a tiny time step
  sph_options o;
  solver<policies<geometry::planar_1d>, M> probe(o, body<1, M>(b));
  const auto lim = probe.limit();
  REQUIRE(lim.particle == 25);
  o.dt_min = 1.5 * lim.dt;  // between the outlier's step and everyone else's
  solver<policies<geometry::planar_1d>, M> stop(o, body<1, M>(b));
  CHECK_THROWS_AS(stop.step(), run_error);
  o.freeze_below_dt_min = true;
  solver<policies<geometry::planar_1d>, M> s(o, std::move(b));
  const auto t0 = s.sum();
  for (int k = 0; k < 20; ++k) s.step();
  // Frozen particles leave the dynamics with their mass and energy
  // accounted: what is left plus what was frozen is the initial budget (the
  // slab starts at rest with e = 0, so any energy is created; freezing
  // without recomputing the rates left one step of the outlier's 40 GPa
  // push in its neighbours and created 43 J/m^2).
  const auto t1 = s.sum();
  CHECK(t1.mass + s.frozen_mass() == Approx(t0.mass).epsilon(1e-12));
  CHECK(t1.energy() + s.frozen_kinetic_energy() + s.frozen_internal_energy() ==
        Approx(t0.energy()).epsilon(1e-3));
  CHECK(s.get<0>().m[25] == 0.0);
  // The outlier is frozen first; neighbours it compresses may follow.
  CHECK(s.frozen_count() >= 1);
  CHECK(s.frozen_count() < 10);
  CHECK(s.frozen_mass() == Approx(2703.0 * dx * static_cast<double>(s.frozen_count())));
  CHECK(s.get<0>().v[25][0] == 0.0);
  CHECK(s.last_dt() >= o.dt_min);
}

TEST_CASE("time-step controls: erosion by sound speed freezes the over-compressed particle, not a normal one", "[controls]") {
  using M = cards::metal_hydro;
  const double dx = 0.02e-3;
  body<1, M> b("slab", cards::as_hydro(cards::al6061_t6()));
  scene::detail::fill_line(b, 0.0, 50, dx, 0.0, dx);
  b.rho[25] *= 1.6;
  sph_options o;
  solver<policies<geometry::planar_1d>, M> probe(o, body<1, M>(b));
  const auto& c = probe.get<0>().c;
  double c_rest = 0;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (i != 25) c_rest = std::max(c_rest, c[i]);
  REQUIRE(c[25] > 1.5 * c_rest);
  // Above every sound speed: nothing is eroded, and the run is the one without the option, bit for bit.
  o.erode_sound_speed = 2.0 * c[25];
  solver<policies<geometry::planar_1d>, M> off(o, body<1, M>(b));
  solver<policies<geometry::planar_1d>, M> plain(sph_options{}, body<1, M>(b));
  for (int k = 0; k < 5; ++k) off.step(), plain.step();
  CHECK(off.frozen_count() == 0);
  CHECK(off.get<0>().x[24][0] == plain.get<0>().x[24][0]);
  // Between the outlier's and the others': the outlier goes first, at the first step, with no dt_min involved.
  o.erode_sound_speed = std::sqrt(c[25] * c_rest);
  solver<policies<geometry::planar_1d>, M> s(o, std::move(b));
  const auto t0 = s.sum();
  for (int k = 0; k < 20; ++k) s.step();
  REQUIRE(s.freeze_events().size() >= 1);
  const auto& ev = s.freeze_events().front();
  CHECK(ev.particle == 25);
  CHECK(ev.t == 0.0);
  CHECK(ev.c > o.erode_sound_speed);
  CHECK(ev.m == Approx(2703.0 * dx));
  CHECK(s.freeze_events().size() == static_cast<std::size_t>(s.frozen_count()));
  for (const auto& e : s.freeze_events()) CHECK(e.c > o.erode_sound_speed);  // only what exceeds the bound
  const auto t1 = s.sum();
  CHECK(t1.mass + s.frozen_mass() == Approx(t0.mass).epsilon(1e-12));
  CHECK(t1.energy() + s.frozen_kinetic_energy() + s.frozen_internal_energy() == Approx(t0.energy()).epsilon(1e-3));
  // The limiting particle of the last step is below the bound.
  CHECK(s.limit().c <= o.erode_sound_speed);
  // A bound that is not positive is a named parameter error.
  sph_options bad;
  bad.erode_sound_speed = -1.0;
  CHECK_THROWS_WITH(bad.validate(), Catch::Contains("erode_sound_speed"));
}
