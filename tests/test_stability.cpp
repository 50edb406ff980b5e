// Stability tests where SPH is known to fail (issue 7): the tensile
// instability and Monaghan's artificial stress against it, colliding rubber
// rings, energy drift over long free runs and the energy removed by the
// velocity cap, and particles escaping their neighbours' support.
//
// Numbers in the comments beside the assertions are what these runs
// measured (Release build, one thread); the assertions leave a margin.
#include <catch2/catch.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>

#include "hvi/boundary/fixed_velocity.hpp"
#include "hvi/material/cards/cards.hpp"
#include "hvi/measure/fragments.hpp"
#include "hvi/scene/lattice.hpp"
#include "hvi/scene/shapes.hpp"
#include "hvi/solver/solver.hpp"

using namespace hvi;

namespace {

// A deterministic uniform number in [-1/2, 1/2) (LCG, the same on every platform).
struct lcg {
  unsigned state = 12345u;
  double operator()() {
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 8) / static_cast<double>(1u << 24) - 0.5;
  }
};

// Nearest-neighbour distances of the particles `which` among all particles of `x` (brute force).
std::vector<double> nearest_distances(const std::vector<vec<2>>& x, const std::vector<std::size_t>& which) {
  std::vector<double> d;
  for (std::size_t i : which) {
    double dn = INFINITY;
    for (std::size_t j = 0; j < x.size(); ++j)
      if (j != i) dn = std::min(dn, (x[i] - x[j]).norm());
    d.push_back(dn);
  }
  return d;
}

using elastic = cards::metal_elastic;  // material<mie_gruneisen, strength::elastic, failure::none>

}  // namespace

TEST_CASE("artificial stress: R is -eps sigma/rho^2 along the tensile principal directions only", "[stability]") {
  const double rho = 2.0, eps = 0.3;
  // Principal stresses +4 (tension) along (cos 30, sin 30) and -2 (compression) across it.
  const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
  mat<2> Q;
  Q << c, -s, s, c;
  const mat<2> sigma = Q * vec<2>(4.0, -2.0).asDiagonal() * Q.transpose();
  const mat<2> R = artificial_stress_tensor<2>(sigma, rho, eps);
  const mat<2> expect = Q * vec<2>(-eps * 4.0 / (rho * rho), 0.0).asDiagonal() * Q.transpose();
  CHECK((R - expect).norm() < 1e-15);
  CHECK((R - R.transpose()).norm() == 0.0);
  // Pure compression: exactly zero; 1D and 3D hydrostatic tension: -eps |p| / rho^2 I.
  CHECK(artificial_stress_tensor<2>(mat<2>(-3.0 * mat<2>::Identity()), rho, eps).isZero(0.0));
  // Both principal stresses tensile: R = -eps sigma / rho^2 exactly.
  const mat<2> both = Q * vec<2>(4.0, 1.0).asDiagonal() * Q.transpose();
  CHECK((artificial_stress_tensor<2>(both, rho, eps) + (eps / (rho * rho)) * both).norm() < 1e-15);
  // The 2D closed form against the principal-frame construction (Eigen's
  // eigen-solver) over random stress states of every sign pattern, GPa scale.
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> u(-1e9, 1e9);
  double worst = 0.0;
  int n_one = 0, n_two = 0, n_none = 0;
  for (int t = 0; t < 20000; ++t) {
    mat<2> sg;
    sg(0, 0) = u(gen);
    sg(1, 1) = u(gen);
    sg(0, 1) = sg(1, 0) = (t % 4 == 0 ? 1e-6 : 1.0) * u(gen);  // also nearly principal frames
    Eigen::SelfAdjointEigenSolver<mat<2>> es(sg);
    vec<2> r;
    for (int a = 0; a < 2; ++a) r[a] = es.eigenvalues()[a] > 0.0 ? -eps * es.eigenvalues()[a] / (rho * rho) : 0.0;
    const int tensile = (es.eigenvalues().array() > 0.0).count();
    (tensile == 0 ? n_none : tensile == 1 ? n_one : n_two) += 1;
    const mat<2> ref = es.eigenvectors() * r.asDiagonal() * es.eigenvectors().transpose();
    const mat<2> got = artificial_stress_tensor<2>(sg, rho, eps);
    worst = std::max(worst, (got - ref).norm() / (eps * sg.norm() / (rho * rho)));
  }
  CHECK(n_none > 2000);  // every branch sampled
  CHECK(n_one > 2000);
  CHECK(n_two > 2000);
  CHECK(worst < 1e-14);
  mat<1> s1;
  s1 << 8.0;
  CHECK(artificial_stress_tensor<1>(s1, rho, eps)(0, 0) == Approx(-0.6));
  const mat<3> R3 = artificial_stress_tensor<3>(mat<3>(8.0 * mat<3>::Identity()), rho, eps);
  CHECK((R3 + 0.6 * mat<3>::Identity()).norm() < 1e-14);
  // Option validation names the parameter.
  sph_options o;
  o.artificial_stress = -0.1;
  CHECK_THROWS_WITH(o.validate(), Catch::Matchers::Contains("artificial_stress"));
  o = {};
  o.artificial_stress_spacing = 2.5;
  CHECK_THROWS_WITH(o.validate(), Catch::Matchers::Contains("artificial_stress_spacing"));
}

namespace {
// A 2D planar C45 block (elastic strength, no failure) in uniform hydrostatic
// tension: 24 x 24 particles of spacing dx = 0.5 mm at density rho0 (1 - 3%)
// (p = rho0 c0^2 (rho/rho0 - 1) = -4.73 GPa), h = 1.3 dx, the outer three
// layers held at rest (fixed_velocity) so the tension cannot relax, the
// inner particles displaced at random by up to +-0.5% dx to seed the
// instability. Returns the nearest-neighbour distances of the inner
// particles, in units of dx, after `steps` steps.
std::vector<double> stretched_block(double eps, int steps) {
  const int n = 24, frame = 3;
  const double dx = 0.5e-3, h = 1.3 * dx, strain = 0.03;
  body<2, elastic> b("block", cards::c45());
  scene::fill_box(b, vec<2>(0, 0), vec<2>(n * dx, n * dx), dx, vec<2>(0, 0), h);
  const double rho = b.mat.rho0() * (1.0 - strain);
  lcg rnd;
  boundary::fixed_velocity bc;
  std::vector<std::size_t> inner;
  for (std::size_t i = 0; i < b.size(); ++i) {
    b.rho[i] = rho;
    b.m[i] = rho * dx * dx;
    const double u = rnd(), w = rnd();
    const int ix = static_cast<int>(b.x[i][0] / dx), iy = static_cast<int>(b.x[i][1] / dx);
    if (ix < frame || iy < frame || ix >= n - frame || iy >= n - frame) {
      bc.hold(0, i, 3u);
    } else {
      b.x[i] += 0.01 * dx * vec<2>(u, w);
      inner.push_back(i);
    }
  }
  sph_options o;
  o.artificial_stress = eps;
  o.artificial_stress_spacing = dx / h;  // f = W(r)/W(dx)
  solver<policies<geometry::planar_2d, kernel::cubic_bspline, boundary::fixed_velocity>, elastic> s(o, std::move(b), bc);
  REQUIRE(s.get<0>().p[0] == Approx(-4.73e9).epsilon(0.01));
  for (int k = 0; k < steps; ++k) s.step();
  auto d = nearest_distances(s.get<0>().x, inner);
  for (double& v : d) v /= dx;
  return d;
}
}  // namespace

TEST_CASE("tensile instability: a block in uniform tension clumps; Monaghan's artificial stress holds it",
          "[stability]") {
  // Swegle et al. (1995): with W'' sigma > 0 at the neighbour distances
  // (cubic B-spline, h = 1.3 dx: W'' > 0 beyond 2/3 h, so at every
  // neighbour) uniform tension is unstable: particles pair up. 1500 steps =
  // 23 us, about 250 h/c.
  const int steps = 1500;
  const auto plain = stretched_block(0.0, steps);
  const auto with_as = stretched_block(0.3, steps);
  auto stats = [](const std::vector<double>& d) {
    const double mn = *std::min_element(d.begin(), d.end());
    double mean = 0;
    std::size_t close = 0;
    for (double v : d) {
      mean += v;
      if (v < 0.8) ++close;
    }
    return std::array<double, 3>{mn, mean / d.size(), static_cast<double>(close) / d.size()};
  };
  const auto a = stats(plain), b = stats(with_as);
  INFO("nearest-neighbour distance / dx over " << plain.size() << " inner particles: without artificial stress min "
                                               << a[0] << ", mean " << a[1] << ", fraction < 0.8 dx " << a[2]
                                               << "; with (eps = 0.3, n = 4) min " << b[0] << ", mean " << b[1]
                                               << ", fraction < 0.8 dx " << b[2]);
  // Initially min 0.990, mean 0.996 (the seeded +-0.5% dx displacements).
  CHECK(a[0] < 0.75);  // without: measured min 0.629
  CHECK(a[1] < 0.85);  // without: measured mean 0.745 (pairs)
  CHECK(a[2] > 0.5);   // without: measured 0.77 of the 324 inner particles closer than 0.8 dx to another
  CHECK(b[0] > 0.85);  // with: measured min 0.900
  CHECK(b[1] > 0.97);  // with: measured mean 0.993
  CHECK(b[2] == 0.0);  // with: measured 0 particles closer than 0.8 dx
}

namespace {
// Rubber-like elastic card for the rings of Gray, Monaghan & Swift (2001,
// section 5): linear EOS p = rho0 c0^2 (rho/rho0 - 1) in tension (a shock
// EOS with s1 = 0 and no Grueneisen term; rho0 c0^2 (1 - rho0/rho) in
// compression, same slope at rho0), shear modulus G = 0.22 rho0 c0^2, no
// yield, no failure, rings approaching at 0.059 c0 each (the values issue 7
// gives after GMS, who work in units rho0 = 1, c0 = 1); here rho0 = 1000
// kg/m^3 and c0 = 100 m/s.
elastic rubber() {
  using namespace units;
  elastic m;
  m.name = "rubber";
  m.source = "test: Gray, Monaghan & Swift (2001) section 5, normalised constants in SI";
  m.eos = eos::mie_gruneisen::from(m.name, {.rho0 = 1000.0 * kg_per_m3, .c0 = 100.0 * m_per_s, .s1 = 0.0 * one,
                                            .gamma0 = 0.0 * one});
  m.set_thermal({.cv = 1000.0 * J_per_kgK, .T0 = 300.0 * K});
  m.strength = strength::elastic::from(m.name, {.G = 0.22 * 1000.0 * 100.0 * 100.0 * Pa});
  return m;
}

// A ring (inner radius 3 cm, outer 4 cm) of lattice particles of spacing dx
// centred at (cx, 0), moving with velocity (v, 0).
body<2, elastic> ring(const char* name, double cx, double v, double dx, double h) {
  body<2, elastic> lattice("lattice", rubber()), b(name, rubber());
  const double ri = 0.03, ro = 0.04;
  scene::fill_box(lattice, vec<2>(-ro, -ro), vec<2>(ro, ro), dx, vec<2>(0, 0), h);
  for (std::size_t i = 0; i < lattice.size(); ++i) {
    const double r = lattice.x[i].norm();
    const vec<2> x = lattice.x[i] + vec<2>(cx, 0);
    if (r >= ri && r <= ro) b.add(x, vec<2>(v, 0), lattice.m[i], lattice.rho[i], 0.0, h);
  }
  return b;
}

struct ring_outcome {
  double separation0, separation, opening_speed;   // centre-of-mass distance [m] and d/dt of it [m/s] at the end
  double min_separation;                           // closest approach of the centres of mass [m]
  double ke_ratio;                                 // kinetic energy at the end / initial
  double energy_error, momentum_error;             // |E - E0|/E0, |P|/(M v)
  std::size_t fragments_left, fragments_right, fragments_all;
  double largest_left;  // mass fraction of the left ring's largest fragment
  std::size_t particles;
};

// Two rings, dx = 2 mm (5 particles across the wall), h = 1.3 dx, 2 dx apart,
// approaching at 0.059 c0 each, run to t_end. Friends-of-friends with a
// linking length of 1.5 dx counts fragments.
ring_outcome colliding_rings(double eps, double t_end) {
  const double dx = 2e-3, h = 1.3 * dx, v = 0.059 * 100.0, gap = 2 * dx;
  using S = solver<policies<geometry::planar_2d>, elastic, elastic>;
  sph_options o;
  o.artificial_stress = eps;
  o.artificial_stress_spacing = dx / h;
  S s(o, ring("left", -0.04 - gap / 2, v, dx, h), ring("right", 0.04 + gap / 2, -v, dx, h));
  auto com_x = [](const auto& b) {
    double mx = 0, m = 0, mv = 0;
    for (std::size_t i = 0; i < b.size(); ++i) {
      mx += b.m[i] * b.x[i][0];
      mv += b.m[i] * b.v[i][0];
      m += b.m[i];
    }
    return std::array<double, 3>{mx / m, mv / m, m};
  };
  const auto t0 = s.sum();
  ring_outcome r{};
  r.separation0 = com_x(s.get<1>())[0] - com_x(s.get<0>())[0];
  r.min_separation = r.separation0;
  r.particles = s.get<0>().size() + s.get<1>().size();
  while (s.time() < t_end) {
    s.step();
    r.min_separation = std::min(r.min_separation, com_x(s.get<1>())[0] - com_x(s.get<0>())[0]);
  }
  const auto L = com_x(s.get<0>()), R = com_x(s.get<1>());
  const auto t1 = s.sum();
  r.separation = R[0] - L[0];
  r.opening_speed = R[1] - L[1];
  r.ke_ratio = t1.kinetic / t0.kinetic;
  r.energy_error = std::abs(t1.energy() - t0.energy()) / t0.energy();
  r.momentum_error = t1.momentum.norm() / (t0.mass * v);
  const auto& a = s.get<0>();
  const auto& b = s.get<1>();
  const auto fl = measure::find_fragments<2>(a.x, a.m, 1.5 * dx);
  const auto fr = measure::find_fragments<2>(b.x, b.m, 1.5 * dx);
  std::vector<vec<2>> x(a.x);
  x.insert(x.end(), b.x.begin(), b.x.end());
  std::vector<double> m(a.m);
  m.insert(m.end(), b.m.begin(), b.m.end());
  r.fragments_left = fl.count();
  r.fragments_right = fr.count();
  r.fragments_all = measure::find_fragments<2>(x, m, 1.5 * dx).count();
  r.largest_left = fl.mass[0] / L[2];
  return r;
}
}  // namespace

TEST_CASE("colliding rubber rings (Gray, Monaghan & Swift 2001): with artificial stress they bounce apart whole, "
          "without they fragment and stick",
          "[stability][slow]") {
  // 2 x 548 particles; 16 ms is about 5000 steps (contact from 0.3 ms,
  // closest approach at 8 ms, apart again from 14 ms).
  const double t_end = 16e-3;
  const auto w = colliding_rings(0.3, t_end);
  INFO("with artificial stress: " << w.particles << " particles, centre separation " << w.separation0 << " -> min "
                                  << w.min_separation << " -> " << w.separation << " m, opening at " << w.opening_speed
                                  << " m/s, KE/KE0 " << w.ke_ratio << ", fragments " << w.fragments_left << " + "
                                  << w.fragments_right << " (together " << w.fragments_all << "), |dE|/E0 "
                                  << w.energy_error << ", |P|/(M v) " << w.momentum_error);
  CHECK(w.particles == 1096);
  CHECK(w.min_separation < 0.05);            // measured 0.0461 m: a real collision (rings squashed by 3.8 cm)
  CHECK(w.separation > w.separation0);        // measured 0.0962 m > 0.084 m: bounced apart
  CHECK(w.opening_speed > 0.4 * 2 * 5.9);     // measured +8.6 m/s opening speed (closing speed was 11.8 m/s)
  CHECK(w.fragments_all == 2);                // measured 2: no contact left
  CHECK(w.fragments_left == 1);               // measured 1: the ring is whole
  CHECK(w.fragments_right == 1);              // measured 1
  CHECK(w.ke_ratio > 0.4);                    // measured 0.66 (the rest: strain energy of the ringing rings, viscous heat)
  CHECK(w.energy_error < 1e-5);               // measured 1.4e-6 (time integration): the artificial stress's work is accounted
  CHECK(w.momentum_error < 1e-12);            // measured 3e-16: R_ij = R_i + R_j is symmetric

  const auto p = colliding_rings(0.0, t_end);
  INFO("without artificial stress: centre separation " << p.separation0 << " -> min " << p.min_separation << " -> "
                                                       << p.separation << " m, opening at " << p.opening_speed
                                                       << " m/s, KE/KE0 " << p.ke_ratio << ", fragments "
                                                       << p.fragments_left << " + " << p.fragments_right
                                                       << " (together " << p.fragments_all << "), largest piece of the left ring "
                                                       << p.largest_left << ", |dE|/E0 " << p.energy_error);
  CHECK(p.fragments_left > 1);         // measured 4 fragments per ring (tensile instability at the rebound)
  CHECK(p.fragments_right > 1);        // measured 4
  CHECK(p.largest_left < 0.9);         // measured 0.46 of the ring's mass
  CHECK(p.separation < p.separation0); // measured 0.0388 m < 0.084 m (closest 0.0358 m): still stuck together
  CHECK(p.fragments_all < 2 * p.fragments_left);  // measured 6 < 8: pieces of both rings joined
  CHECK(p.ke_ratio < 0.2);             // measured 0.033; centres opening at 0.93 m/s
}

TEST_CASE("artificial stress on symmetry ghosts: a ring against a mirror plane is half of the two-ring collision",
          "[stability][symmetry]") {
  // The ghost's R is mirrored like S: the half model must follow the full one.
  const double dx = 2e-3, h = 1.3 * dx, v = 0.059 * 100.0, gap = 2 * dx;
  sph_options o;
  o.artificial_stress = 0.3;
  o.artificial_stress_spacing = dx / h;
  solver<policies<geometry::planar_2d>, elastic, elastic> full(o, ring("left", -0.04 - gap / 2, v, dx, h),
                                                               ring("right", 0.04 + gap / 2, -v, dx, h));
  sph_options oh = o;
  oh.symmetry = {{0, 0.0}};
  solver<policies<geometry::planar_2d>, elastic> half(oh, ring("right", 0.04 + gap / 2, -v, dx, h));
  REQUIRE(half.get<0>().size() == full.get<1>().size());
  for (int k = 0; k < 400; ++k) {  // 1.2 ms: contact since 0.3 ms
    full.step();
    half.step();
  }
  auto px = [](const auto& b) {
    double p = 0;
    for (std::size_t i = 0; i < b.size(); ++i) p += b.m[i] * b.v[i][0];
    return p;
  };
  const double p_full = px(full.get<1>()), p_half = px(half.get<0>()), p0 = 2.2e-3 * 1000 * 5.9;
  double worst = 0;
  for (std::size_t i = 0; i < half.get<0>().size(); ++i)
    worst = std::max(worst, (half.get<0>().x[i] - full.get<1>().x[i]).norm());
  INFO("right ring's x momentum: full " << p_full << ", half " << p_half << " (initial about " << -p0
                                        << "); largest position difference " << worst << " m");
  CHECK(p_full > -0.8 * p0);  // measured -9.69 of -12.98 kg m/s per m: the contact has slowed the ring
  CHECK(p_half == Approx(p_full).epsilon(1e-9));  // measured equal to the 6 digits printed
  CHECK(worst < 1e-9 * dx);                       // measured 1.7e-17 m
}

namespace {
// A 2D C45 block (24 x 24, dx = 0.5 mm, h = dx), free, vibrating: v_y =
// 20 m/s sin(pi x / L) (a shear/bending mode, stresses up to ~1 GPa).
// Runs `steps` steps; returns the largest |E(t) - E0| / E0 seen and, at the
// end, the total power of the spatial scheme sum_i m_i (v_i . a_i + de_i/dt)
// relative to sum_i m_i |v_i . a_i| (zero to round-off for the symmetric form).
// The block: 24 x 24 particles of C45 at dx = 0.5 mm, elastic, with the
// shear mode v_y = 20 m/s sin(pi x / L).
body<2, elastic> shear_block() {
  const int n = 24;
  const double dx = 0.5e-3, L = n * dx;
  body<2, elastic> b("block", cards::c45());
  scene::fill_box(b, vec<2>(0, 0), vec<2>(L, L), dx, vec<2>(0, 0), dx);
  for (std::size_t i = 0; i < b.size(); ++i) b.v[i] = vec<2>(0.0, 20.0 * std::sin(std::numbers::pi * b.x[i][0] / L));
  return b;
}

std::array<double, 2> vibrating_block(energy_form form, double eps, int steps) {
  auto b = shear_block();
  sph_options o;
  o.energy = form;
  o.artificial_stress = eps;
  solver<policies<geometry::planar_2d>, elastic> s(o, std::move(b));
  const double e0 = s.sum().energy();
  double worst = 0;
  for (int k = 0; k < steps; ++k) {
    s.step();
    worst = std::max(worst, std::abs(s.sum().energy() - e0) / e0);
  }
  s.rates();
  const auto& bd = s.get<0>();
  double power = 0, scale = 0;
  for (std::size_t i = 0; i < bd.size(); ++i) {
    power += bd.m[i] * (bd.v[i].dot(bd.a[i]) + bd.de[i]);
    scale += bd.m[i] * std::abs(bd.v[i].dot(bd.a[i]));
  }
  return {worst, std::abs(power) / scale};
}

// 1D planar: a 2 mm Al 6061-T6 flyer (hydro) at `v` onto a 2 mm target, h =
// dx = 20 um, no boundaries, run to t_end (long after impact: the plates
// separate at about 1.6 us and fly apart). Returns the largest relative
// error of E(t) + capped_kinetic_energy() over the run and the capped energy.
std::array<double, 3> flyer_plate_energy(double v, double v_max, double t_end) {
  using H = cards::metal_hydro;
  const double dx = 20e-6;
  body<1, H> f("flyer", cards::as_hydro(cards::al6061_t6())), t("target", cards::as_hydro(cards::al6061_t6()));
  scene::fill_box(f, vec<1>(-2e-3), vec<1>(0.0), dx, vec<1>(v), dx);
  scene::fill_box(t, vec<1>(dx), vec<1>(2e-3 + dx), dx, vec<1>(0.0), dx);
  sph_options o;
  o.v_max = v_max;
  solver<policies<geometry::planar_1d>, H, H> s(o, std::move(f), std::move(t));
  const double e0 = s.sum().energy();
  double worst = 0;
  while (s.time() < t_end) {
    s.step();
    worst = std::max(worst, std::abs(s.sum().energy() + s.capped_kinetic_energy() - e0) / e0);
  }
  return {worst, s.capped_kinetic_energy() / e0, static_cast<double>(s.steps())};
}
}  // namespace

TEST_CASE("energy: the spatial scheme conserves total energy exactly, artificial stress included; the velocity cap's "
          "energy is accounted exactly",
          "[stability][conservation]") {
  // Total power sum_i m_i (v_i . a_i + de_i/dt) of the right-hand side after
  // 300 steps of the vibrating block (stresses ~ 1 GPa, tension included):
  // zero to round-off for the symmetric energy form, with or without the
  // artificial stress, whose work enters the energy equation pair by pair.
  const auto sym = vibrating_block(energy_form::symmetric, 0.0, 300);
  const auto sym_as = vibrating_block(energy_form::symmetric, 0.3, 300);
  const auto pp = vibrating_block(energy_form::per_particle, 0.0, 300);
  INFO("power imbalance / sum m |v.a|: symmetric " << sym[1] << ", symmetric + artificial stress " << sym_as[1]
                                                   << ", per_particle " << pp[1]);
  CHECK(sym[1] < 1e-12);     // measured 3.8e-17
  CHECK(sym_as[1] < 1e-12);  // measured 9.1e-18
  CHECK(pp[1] > 1e-10);      // measured 6.3e-7: per_particle conserves only to the spatial truncation error

  // A body moving uniformly at 1000 m/s (no forces: rest density, zero
  // energy) with v_max = 800 m/s. One step removes m (1000^2 - 800^2)/2 per
  // particle, and capped_kinetic_energy() says so to round-off.
  body<2, elastic> b("block", cards::c45());
  scene::fill_box(b, vec<2>(0, 0), vec<2>(5e-3, 5e-3), 0.5e-3, vec<2>(600.0, 800.0), 0.5e-3);
  sph_options o;
  o.v_max = 800.0;
  solver<policies<geometry::planar_2d>, elastic> s(o, std::move(b));
  const double ke0 = s.sum().kinetic;
  s.step();
  const double ke1 = s.sum().kinetic, removed = ke0 - ke1;
  INFO("KE " << ke0 << " -> " << ke1 << " J/m, removed " << removed << ", capped_kinetic_energy " << s.capped_kinetic_energy());
  CHECK(removed == Approx(ke0 * (1.0 - 0.64)).epsilon(1e-12));         // measured 35325 J/m of 98125
  CHECK(s.capped_kinetic_energy() == Approx(removed).epsilon(1e-12));  // measured 35325 J/m
  CHECK(s.capped_count() == 100);  // every particle once (counted in the final stage)
  s.step();
  CHECK(s.capped_kinetic_energy() == Approx(removed).epsilon(1e-12));  // nothing more to cap
}

TEST_CASE("energy drift over long free runs, with and without the velocity cap", "[stability][conservation][slow]") {
  // Symmetric energy form (the default): the drift is the midpoint integrator's.
  const auto sym = vibrating_block(energy_form::symmetric, 0.0, 3000);
  const auto sym_as = vibrating_block(energy_form::symmetric, 0.3, 3000);
  const auto pp = vibrating_block(energy_form::per_particle, 0.0, 3000);
  INFO("vibrating C45 block, 576 particles, 3000 steps (36 us): max |E - E0|/E0 symmetric " << sym[0]
       << ", symmetric + artificial stress " << sym_as[0] << ", per_particle " << pp[0]);
  CHECK(sym[0] < 1e-4);     // measured 1.45e-5
  CHECK(sym_as[0] < 1e-4);  // measured 1.28e-5
  CHECK(pp[0] < 1e-4);      // measured 1.45e-5

  // A 1D impact run long after the plates separated: no cap.
  const auto free_run = flyer_plate_energy(2000.0, std::numeric_limits<double>::infinity(), 6e-6);
  // The same with the cap below the impact speed: E + capped energy conserved.
  const auto capped = flyer_plate_energy(2000.0, 1500.0, 6e-6);
  INFO("1D Al-Al at 2 km/s to 6 us (" << free_run[2] << " steps): max |E - E0|/E0 " << free_run[0]
                                      << "; with v_max = 1.5 km/s: max |E + capped - E0|/E0 " << capped[0]
                                      << ", capped energy / E0 " << capped[1]);
  CHECK(free_run[0] < 1e-4);  // measured 7.0e-6 over 12968 steps
  CHECK(capped[0] < 1e-4);    // measured 3.0e-6
  // The flyer lost 1 - (1500/2000)^2 = 43.75% of E0 at the first step, plus any later caps.
  CHECK(capped[1] >= 0.4375 * (1 - 1e-12));  // measured 0.4413 (later caps at the free surfaces)
}

TEST_CASE("isolated particles: one launched away from a block is counted once it leaves every support",
          "[stability]") {
  using H = cards::metal_hydro;
  const double dx = 0.5e-3;
  body<2, elastic> block("block", cards::c45());
  scene::fill_box(block, vec<2>(0, 0), vec<2>(10 * dx, 10 * dx), dx, vec<2>(0, 0), dx);  // centres 0.5 .. 9.5 dx
  body<2, H> shot("shot", cards::as_hydro(cards::c45()));
  // One spacing beyond the block's last column, at mid-height, leaving at
  // 1500 m/s (at 500 m/s the SPH tension between the shot and the block held
  // it: it stopped at 10.6 dx, never isolated).
  shot.add(vec<2>(10.5 * dx, 5.5 * dx), vec<2>(1500.0, 0.0), block.m[0], block.rho[0], 0.0, dx);
  solver<policies<geometry::planar_2d>, elastic, H> s({}, std::move(block), std::move(shot));
  CHECK(s.isolated_count() == 0);  // measured 0: the shot sits inside the block's support
  std::size_t first = 0;
  long step_left = -1;
  double gap = 0;  // at that step: nearest block particle's distance / (2 h_ij)
  while (s.time() < 10e-6) {
    s.step();
    if (first == 0 && (first = s.isolated_count()) > 0) {
      step_left = s.steps();
      const auto& bl = s.get<0>();
      const auto& sh = s.get<1>();
      gap = INFINITY;
      for (std::size_t i = 0; i < bl.size(); ++i)
        gap = std::min(gap, (bl.x[i] - sh.x[0]).norm() / (bl.h[i] + sh.h[0]));
      INFO("isolated at step " << step_left << ", t = " << s.time() << " s, shot at x = " << sh.x[0][0] / dx
                               << " dx, nearest block particle at " << gap << " x 2 h_ij");
      CHECK(gap >= 1.0);                  // measured 1.00x: it left the support at this step
      CHECK(sh.x[0][0] > 11.4 * dx);      // measured 11.55 dx (last column at 9.5 dx, 2 h_ij ~ 2 dx)
    }
  }
  const auto& sh = s.get<1>();
  INFO("at 10 us: shot at x = " << sh.x[0][0] / dx << " dx, v = " << sh.v[0][0] << " m/s, density " << sh.rho[0]
                                << " kg/m^3; first isolated at step " << step_left);
  CHECK(first == 1);               // measured 1: only the shot
  CHECK(s.isolated_count() == 1);  // measured 1 at 10 us
  // Known SPH behaviour: the pair tension slowed it before it left (1500 ->
  // 1034 m/s), and once isolated it keeps its expanded density for ever.
  CHECK(sh.v[0][0] > 1000.0);      // measured 1034 m/s
  CHECK(sh.rho[0] < 0.9 * 7850.0); // measured 6540 kg/m^3
}

namespace {
// Two bodies (elastic C45 and its hydro form) side by side with pseudo-random
// velocities, densities, energies and deviatoric stresses, so that every pair
// term (pressure, deviator, viscosity, XSPH, artificial stress, velocity
// gradient) is non-zero; `shift` moves them along x (axisymmetric: along z).
template <int D>
std::pair<body<D, elastic>, body<D, cards::metal_hydro>> random_pair_scene(double dx, int k = 1) {
  body<D, elastic> a("a", cards::c45());
  body<D, cards::metal_hydro> b("b", cards::as_hydro(cards::c45()));
  // Two boxes of 6k x 10k (x 10k) spacings side by side along x.
  vec<D> lo = vec<D>::Zero(), hi = vec<D>::Constant(10 * k * dx), lo2 = vec<D>::Zero(), hi2 = vec<D>::Constant(10 * k * dx);
  lo[0] = 0.0;
  hi[0] = 6 * k * dx;
  lo2[0] = 6 * k * dx;
  hi2[0] = 12 * k * dx;
  scene::fill_box(a, lo, hi, dx, vec<D>(vec<D>::Zero()), 1.3 * dx);
  scene::fill_box(b, lo2, hi2, dx, vec<D>(vec<D>::Zero()), 1.3 * dx);
  lcg u;
  auto jitter = [&](auto& bd) {
    for (std::size_t i = 0; i < bd.size(); ++i) {
      for (int k = 0; k < D; ++k) {
        bd.v[i][k] = 300.0 * u();
        bd.x[i][k] += 0.1 * dx * u();
      }
      bd.rho[i] *= 1.0 + 0.02 * u();
      bd.e[i] = 1e4 * (0.5 + u());
    }
  };
  jitter(a);
  jitter(b);
  a.S.assign(a.size(), mat3::Zero());  // kept by the solver (body.hpp) when sized
  for (std::size_t i = 0; i < a.size(); ++i) {
    mat3 S;
    S << u(), u(), 0, 0, u(), 0, 0, 0, u();
    S = 1e8 * (S + S.transpose()).eval();
    S -= (S.trace() / 3.0) * mat3::Identity();
    if (D < 3) {
      // In 2D only the D x D block and S_tt (axisymmetric) carry stress.
      S(0, 2) = S(2, 0) = S(1, 2) = S(2, 1) = 0.0;
    }
    a.S[i] = S;
  }
  return {std::move(a), std::move(b)};
}

template <class G, class Bodies>
void compare_pair_loops(sph_options o, Bodies make) {
  auto [a1, b1] = make();
  auto [a2, b2] = make();
  o.pairs = pair_loop::gather;
  solver<policies<G>, elastic, cards::metal_hydro> g(o, std::move(a1), std::move(b1));
  o.pairs = pair_loop::symmetric;
  solver<policies<G>, elastic, cards::metal_hydro> s(o, std::move(a2), std::move(b2));
  g.rates();
  s.rates();
  double worst = 0;
  long compared = 0;
  auto cmp = [&](const auto& x, const auto& y, double scale) {
    const double d = (x - y).cwiseAbs().maxCoeff() / scale;
    worst = std::max(worst, d);
    ++compared;
  };
  auto check_body = [&](const auto& bg, const auto& bs) {
    REQUIRE(bg.size() == bs.size());
    double amax = 0, dmax = 0, emax = 0, xmax = 0;
    for (std::size_t i = 0; i < bg.size(); ++i) {
      amax = std::max(amax, bg.a[i].norm());
      dmax = std::max(dmax, std::abs(bg.drho[i]));
      emax = std::max(emax, std::abs(bg.de[i]));
      xmax = std::max(xmax, bg.xsph[i].norm());
    }
    REQUIRE(amax > 0.0);
    REQUIRE(dmax > 0.0);
    REQUIRE(emax > 0.0);
    for (std::size_t i = 0; i < bg.size(); ++i) {
      cmp(bg.a[i], bs.a[i], amax);
      cmp(vec<1>(bg.drho[i]), vec<1>(bs.drho[i]), dmax);
      cmp(vec<1>(bg.de[i]), vec<1>(bs.de[i]), emax);
      if (xmax > 0.0) cmp(bg.xsph[i], bs.xsph[i], xmax);
      CHECK(bg.mu_max[i] == Approx(bs.mu_max[i]).epsilon(1e-12).margin(1e-300));
      if constexpr (std::remove_cvref_t<decltype(bg)>::has_deviatoric) {
        double lmax = 0;
        for (std::size_t k = 0; k < bg.size(); ++k) lmax = std::max(lmax, bg.L[k].cwiseAbs().maxCoeff());
        cmp(bg.L[i], bs.L[i], lmax);
      }
    }
  };
  check_body(g.template get<0>(), s.template get<0>());
  check_body(g.template get<1>(), s.template get<1>());
  INFO("largest difference between the pair loops, relative to each field's largest value: " << worst << " over "
                                                                                               << compared << " fields");
  CHECK(compared > 100);
  CHECK(worst < 1e-12);  // measured 2e-16 .. 4e-15: rounding only
}
}  // namespace

namespace {
// The vibrating block's shear mode (24 x 24 C45, elastic, 20 m/s) without
// artificial viscosity (alpha = beta = 0: a smooth right-hand side, so that
// the integrator's own order shows), at the fixed step dt up to t = 1.2 us.
// Returns the final velocities.
std::vector<vec<2>> smooth_block(time_integrator ti, double dt) {
  auto b = shear_block();
  sph_options o;
  o.alpha = 0.0;
  o.beta = 0.0;
  o.dt_fixed = dt;
  o.integrator = ti;
  solver<policies<geometry::planar_2d>, elastic> s(o, std::move(b));
  const long steps = std::lround(1.2e-6 / dt);
  for (long k = 0; k < steps; ++k) s.step();
  REQUIRE(s.cfl_exceeded() == 0);
  return s.get<0>().v;
}
double rms_difference(const std::vector<vec<2>>& a, const std::vector<vec<2>>& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]).squaredNorm();
  return std::sqrt(sum / static_cast<double>(a.size()));
}
}  // namespace

TEST_CASE("time integration: leapfrog and midpoint rule are both second order, with errors of the same size",
          "[solver][integrator]") {
  // Velocities at t = 1.2 us against the midpoint rule at dt = 1.25 ns, for
  // dt = 20, 10 and 5 ns (the CFL step of this block is about 25 ns).
  const auto ref = smooth_block(time_integrator::midpoint, 1.25e-9);
  for (auto ti : {time_integrator::midpoint, time_integrator::leapfrog}) {
    const double e20 = rms_difference(smooth_block(ti, 20e-9), ref);
    const double e10 = rms_difference(smooth_block(ti, 10e-9), ref);
    const double e5 = rms_difference(smooth_block(ti, 5e-9), ref);
    INFO((ti == time_integrator::leapfrog ? "leapfrog" : "midpoint") << ": rms velocity error " << e20 << ", " << e10 << ", "
                                                                  << e5 << " m/s at dt 20, 10, 5 ns; ratios " << e20 / e10
                                                                  << ", " << e10 / e5);
    CHECK(e20 / e10 == Approx(4.0).margin(0.6));
    CHECK(e10 / e5 == Approx(4.0).margin(0.6));
    CHECK(e20 < 0.01 * 20.0);  // small against the 20 m/s amplitude
  }
  // Same order and comparable size: the leapfrog's error at dt is within a
  // factor 3 of the midpoint rule's, either way (measured: 2.5x the
  // midpoint's, 0.0053 against 0.0021 m/s at 10 ns; ratios 4.0-4.2 for both).
  const double m10 = rms_difference(smooth_block(time_integrator::midpoint, 10e-9), ref);
  const double l10 = rms_difference(smooth_block(time_integrator::leapfrog, 10e-9), ref);
  INFO("rms velocity error at dt = 10 ns: midpoint " << m10 << ", leapfrog " << l10 << " m/s");
  CHECK(l10 < 3.0 * m10);
  CHECK(m10 < 3.0 * l10);
}

TEST_CASE("time integration: the leapfrog evaluates the rates once per step and conserves total energy to round-off",
          "[solver][integrator][conservation]") {
  auto build = [&](bool correction) {
    auto b = shear_block();
    sph_options o;
    o.integrator = time_integrator::leapfrog;
    o.energy_correction = correction;
    o.artificial_stress = 0.3;
    return solver<policies<geometry::planar_2d>, elastic>(o, std::move(b));
  };
  auto drift = [&](bool correction) {
    auto s = build(correction);
    const double e0 = s.sum().energy();
    double worst = 0;
    for (int k = 0; k < 300; ++k) {
      s.step();
      worst = std::max(worst, std::abs(s.sum().energy() - e0) / e0);
    }
    CHECK(s.rhs_evaluations() == 301);  // the first step's start, then one per step
    return worst;
  };
  const double with = drift(true), without = drift(false);
  INFO("largest |E - E0| / E0 over 300 leapfrog steps: with the energy correction " << with << ", without " << without);
  CHECK(with < 1e-12);            // measured 2.6e-15
  CHECK(without > 1e3 * with);    // measured 1.3e-5
  // invalidate_rates(): the next step evaluates the rates anew (one more evaluation).
  auto s = build(true);
  s.step();
  s.step();
  CHECK(s.rhs_evaluations() == 3);
  s.invalidate_rates();
  s.step();
  CHECK(s.rhs_evaluations() == 5);
}

TEST_CASE("the symmetric pair loop gives the gather loop's rates", "[solver][pairs]") {
  const double dx = 1e-4;
  sph_options o;
  o.xsph = 0.5;
  SECTION("2D planar, artificial stress, a symmetry plane, symmetric energy") {
    o.artificial_stress = 0.3;
    o.symmetry = {{1, 0.0}};
    compare_pair_loops<geometry::planar_2d>(o, [&] { return random_pair_scene<2>(dx); });
  }
  SECTION("2D planar, per-particle energy") {
    o.energy = energy_form::per_particle;
    compare_pair_loops<geometry::planar_2d>(o, [&] { return random_pair_scene<2>(dx); });
  }
  SECTION("3D") {
    compare_pair_loops<geometry::planar<3>>(o, [&] { return random_pair_scene<3>(2 * dx); });
  }
  SECTION("axisymmetric, conservative form, axis ghosts") {
    o.axisymmetric = axisymmetric_form::conservative;
    o.artificial_stress = 0.3;
    compare_pair_loops<geometry::axisymmetric>(o, [&] { return random_pair_scene<2>(dx); });
  }
  SECTION("axisymmetric, area-mass form") {
    o.axisymmetric = axisymmetric_form::area_mass;
    compare_pair_loops<geometry::axisymmetric>(o, [&] { return random_pair_scene<2>(dx); });
  }
}

TEST_CASE("the symmetric pair loop works inside an outer parallel region (one thread per solver)", "[solver][pairs]") {
  // Each outer thread steps its own solver; the inner parallel regions then
  // get one thread while omp_get_max_threads() may say more. Before the fix
  // the symmetric loop summed buffers that the single thread never filled.
  const double dx = 1e-4;
  sph_options o;
  o.pairs = pair_loop::symmetric;
  auto run = [&] {
    auto [a, b] = random_pair_scene<2>(dx, 5);  // 3000 particles: above the solver's parallel threshold
    solver<policies<geometry::planar_2d>, elastic, cards::metal_hydro> s(o, std::move(a), std::move(b));
    s.rates();
    return s.get<0>().a;
  };
  const auto ref = run();
  std::vector<std::vector<vec<2>>> got(2);
#ifdef _OPENMP
#pragma omp parallel for num_threads(2) schedule(static)
#endif
  for (int k = 0; k < 2; ++k) got[static_cast<std::size_t>(k)] = run();
  double scale = 0, worst = 0;
  for (const auto& x : ref) scale = std::max(scale, x.norm());
  for (const auto& g : got) {
    REQUIRE(g.size() == ref.size());
    for (std::size_t i = 0; i < g.size(); ++i) worst = std::max(worst, (g[i] - ref[i]).norm() / scale);
  }
  INFO("largest acceleration difference, relative: " << worst);
  CHECK(scale > 0.0);
  CHECK(worst < 1e-12);  // measured 1.1e-16 (one thread inside against two outside: rounding)
}

namespace {
// Total power sum_i M_i (v_i . a_i + de_i/dt) of the right-hand side over
// every body, relative to sum_i M_i |v_i . a_i| (M the particle mass: ring
// mass in the axisymmetric geometry).
template <class S>
double power_imbalance(S& s) {
  s.rates();
  double power = 0, scale = 0;
  s.for_each_body([&](const auto& bd, std::size_t) {
    for (std::size_t i = 0; i < bd.size(); ++i) {
      power += bd.m[i] * (bd.v[i].dot(bd.a[i]) + bd.de[i]);
      scale += bd.m[i] * std::abs(bd.v[i].dot(bd.a[i]));
    }
  });
  return std::abs(power) / scale;
}
}  // namespace

TEST_CASE("energy: the own-stress form conserves total energy exactly and gives a stress-free particle no stress work",
          "[stability][conservation]") {
  // Planar: the vibrating C45 block, with and without artificial stress.
  const auto own = vibrating_block(energy_form::own_stress, 0.0, 300);
  const auto own_as = vibrating_block(energy_form::own_stress, 0.3, 300);
  INFO("planar power imbalance: own_stress " << own[1] << ", with artificial stress " << own_as[1]);
  CHECK(own[1] < 1e-12);
  CHECK(own_as[1] < 1e-12);
  CHECK(own[0] < 1e-4);  // and the 300-step drift is the integrator's, as for the symmetric form

  // Axisymmetric, conservative form, stress with shear and hoop parts: a C45
  // ring block with a shearing, radially moving velocity field; both
  // exact forms balance to round-off (the hoop force and hoop work included).
  auto axi = [](energy_form ef) {
    body<2, elastic> b("ring block", cards::c45());
    // Off the axis (r = 3-6 mm), beyond the reach of the mirror ghosts, whose
    // pairs are one-sided; ring masses M = 2 pi r rho dx^2.
    scene::fill_box(b, vec<2>(0, 3e-3), vec<2>(3e-3, 6e-3), 0.5e-3, vec<2>(0, 0), 0.5e-3);
    for (std::size_t i = 0; i < b.size(); ++i) b.m[i] *= 2.0 * std::numbers::pi * b.x[i][1];
    for (std::size_t i = 0; i < b.size(); ++i) {
      b.v[i] = vec<2>(30.0 * std::sin(900.0 * b.x[i][1]), -20.0 * std::cos(700.0 * b.x[i][0]));
      b.rho[i] *= 1.0 + 0.01 * std::sin(1300.0 * b.x[i][0]);
    }
    sph_options o;
    o.axisymmetric = axisymmetric_form::conservative;
    o.energy = ef;
    solver<policies<geometry::axisymmetric>, elastic> s(o, std::move(b));
    for (int k = 0; k < 20; ++k) s.step();  // let a deviatoric stress build up
    return power_imbalance(s);
  };
  const double axi_sym = axi(energy_form::symmetric), axi_own = axi(energy_form::own_stress),
               axi_pp = axi(energy_form::per_particle);
  INFO("axisymmetric power imbalance: symmetric " << axi_sym << ", own_stress " << axi_own << ", per_particle " << axi_pp);
  CHECK(axi_sym < 1e-12);
  CHECK(axi_own < 1e-12);
  CHECK(axi_pp > 1e-10);  // the comparison can fail: per_particle is not exact

  // A stress-free particle (hydro aluminium at its reference density, e = 0:
  // p = 0) beside a compressed C45 block that moves away from it. Without
  // viscosity its energy rate is the pair work of stresses only: none of its
  // own in the own-stress form, half its neighbours' in the symmetric form.
  using H = cards::metal_hydro;
  auto lone = [](energy_form ef) {
    body<2, elastic> blk("block", cards::c45());
    scene::fill_box(blk, vec<2>(0, 0), vec<2>(3e-3, 3e-3), 0.5e-3, vec<2>(-50.0, 0), 0.5e-3);
    for (std::size_t i = 0; i < blk.size(); ++i) blk.rho[i] *= 1.02;
    body<2, H> free("free", cards::as_hydro(cards::al6061_t6()));
    free.add(vec<2>(3.25e-3, 1.25e-3), vec<2>(0, 0), free.mat.rho0() * 0.25e-6, free.mat.rho0(), 0.0, 0.5e-3);
    sph_options o;
    o.energy = ef;
    o.alpha = o.beta = 0.0;
    solver<policies<geometry::planar_2d>, elastic, H> s(o, std::move(blk), std::move(free));
    const double imbalance = power_imbalance(s);
    return std::array<double, 3>{s.template get<1>().de[0], s.template get<1>().p[0], imbalance};
  };
  const auto l_own = lone(energy_form::own_stress), l_sym = lone(energy_form::symmetric);
  INFO("free particle: p " << l_own[1] << " Pa; de/dt own_stress " << l_own[0] << ", symmetric " << l_sym[0]
                           << " J/kg/s; power imbalance " << l_own[2] << " / " << l_sym[2]);
  REQUIRE(l_own[1] == 0.0);
  CHECK(l_own[0] == 0.0);
  CHECK(std::abs(l_sym[0]) > 1e3);  // the symmetric form heats (or cools) it
  CHECK(l_own[2] < 1e-12);
  CHECK(l_sym[2] < 1e-12);
}
