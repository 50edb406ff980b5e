// Material-point update cost per card, in ns per update (issue 6, item 1).
//
// What is measured: the per-particle work the solver does for a material in
// one integrator stage, over an array of 1024 different, physically
// plausible particle states (so nothing can be hoisted out of the loop), one
// update per state per benchmark iteration:
//
//   baseline_elastic   the unit of comparison: an isotropic linear-elastic
//                      deviatoric update with the solver's state layout
//                      (symmetric 3x3 S, Hughes-Winget objective rotation)
//                      = strength::update_deviatoric(S_n, L, dt, G, Y = inf),
//                      with G from the C45 card's elastic policy;
//   von_mises          the same update with a finite yield stress, G and Y
//                      of Al6061-T6 (radial return; the counter
//                      yield_fraction says how many states yield);
//   steinberg_guinan   G(p, T) and Y(p, T, eps_p) of an aluminium card
//                      (melt check, pressure/temperature bracket, work
//                      hardening) followed by the update with that G and Y;
//   sg_moduli_only     the G and Y evaluation of Steinberg-Guinan alone;
//   mie_gruneisen      eos::mie_gruneisen::evaluate(rho, e) (p and c^2);
//   full_card          everything solver::derive() + advance() do per particle
//                      and stage for an aluminium card: EOS, pmin failure
//                      check, T = T0 + e/cv, SG G and Y, sound speed, and the
//                      deviatoric update;
//   composite          one orthotropic material-point update
//                      (orthotropic_material::update: co-rotation, Anderson
//                      EOS coupling, Chen or von Mises return, softening or
//                      material-stress failure, energy) of each composite
//                      card, from 1024 states pre-loaded by 20 random strain
//                      increments (so some have yielded or failed); each
//                      update starts from a copy of its saved state, whose
//                      cost alone is composite_copy_only.
//
// The reported counter t_per_update is (CPU time) / (iterations x 1024).
// Ratios to the baseline are in bench/README.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "hvi/material/cards/composites.hpp"
#include "hvi/material/cards/metals.hpp"
#include "hvi/strength/deviatoric.hpp"
#include "hvi/strength/von_mises.hpp"

using namespace hvi;

namespace {

constexpr std::size_t n_states = 1024;

/// One particle's inputs: start-of-step deviatoric stress, velocity gradient,
/// thermodynamic state.
struct point {
  mat3 S;
  mat3 L;
  real rho, e, eps_p;
};

/// Deterministic, varying states around an aluminium card at a few GPa:
/// von Mises stress of S_n uniform in [0.5, 1.3] x 290 MPa (Y0 of Al6061-T6), strain rates ~1e5 1/s with spin,
/// compression rho/rho0 in [0.95, 1.25], e in [0, 3e5] J/kg (T up to ~640 K),
/// eps_p in [0, 0.3].
std::vector<point> make_states(real rho0) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<real> u(-1.0, 1.0), u01(0.0, 1.0);
  std::vector<point> pts(n_states);
  for (auto& pt : pts) {
    mat3 A;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) A(i, j) = u(rng);
    mat3 S = strength::deviator(strength::sym(A));
    const real target = 290e6 * (0.5 + 0.8 * u01(rng));  // von Mises stress in [0.5, 1.3] x 290 MPa
    S *= target / strength::von_mises_stress(S);
    pt.S = S;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) pt.L(i, j) = 2e5 * u(rng);
    pt.rho = rho0 * (0.95 + 0.30 * u01(rng));
    pt.e = 3e5 * u01(rng);
    pt.eps_p = 0.3 * u01(rng);
  }
  return pts;
}

constexpr real dt = 5e-9;  // a typical CFL step at dx ~ 0.1 mm in aluminium

void set_counters(benchmark::State& st) {
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * n_states));
  st.counters["t_per_update"] = benchmark::Counter(static_cast<double>(n_states),
                                                    benchmark::Counter::kIsIterationInvariantRate |
                                                        benchmark::Counter::kInvert);
}

// ---------------------------------------------------------------------------

void BM_baseline_elastic(benchmark::State& st) {
  const auto card = cards::c45();  // elastic card: G constant, Y = +inf
  const auto pts = make_states(2703.0);
  std::vector<mat3> out(n_states);
  const strength::thermo_state ts{0, card.rho0(), 300, 0, card.rho0()};
  for (auto _ : st) {
    for (std::size_t i = 0; i < n_states; ++i) {
      const real G = card.strength.shear_modulus(ts);
      const real Y = card.strength.yield_stress(ts);
      out[i] = strength::update_deviatoric(pts[i].S, pts[i].L, dt, G, Y).S;
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  set_counters(st);
}
BENCHMARK(BM_baseline_elastic);

void BM_von_mises(benchmark::State& st) {
  const auto vm = strength::von_mises::from("bench", {.G = 27.6 * units::GPa, .Y = 0.29 * units::GPa});
  const auto pts = make_states(2703.0);
  std::vector<mat3> out(n_states);
  std::vector<real> deps(n_states);
  const strength::thermo_state ts{0, 2703.0, 300, 0, 2703.0};
  std::size_t yielded = 0;
  for (auto _ : st) {
    yielded = 0;
    for (std::size_t i = 0; i < n_states; ++i) {
      const auto r = strength::update_deviatoric(pts[i].S, pts[i].L, dt, vm.shear_modulus(ts), vm.yield_stress(ts));
      out[i] = r.S;
      deps[i] = r.deps_p;
      yielded += r.yielded;
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::DoNotOptimize(deps.data());
    benchmark::ClobberMemory();
  }
  set_counters(st);
  st.counters["yield_fraction"] = static_cast<double>(yielded) / n_states;
}
BENCHMARK(BM_von_mises);

template <auto Card>
void BM_steinberg_guinan(benchmark::State& st) {
  const auto card = Card();
  const auto& sg = card.strength;
  const auto pts = make_states(card.rho0());
  const auto eos = card.eos;
  // Pressures from the EOS, precomputed: this benchmark times strength only.
  std::vector<real> p(n_states);
  for (std::size_t i = 0; i < n_states; ++i) p[i] = eos.evaluate(pts[i].rho, pts[i].e).p;
  std::vector<mat3> out(n_states);
  std::vector<real> deps(n_states);
  std::size_t yielded = 0;
  for (auto _ : st) {
    yielded = 0;
    for (std::size_t i = 0; i < n_states; ++i) {
      const strength::thermo_state ts{p[i], pts[i].rho, card.T0 + pts[i].e / card.cv, pts[i].eps_p, card.rho0()};
      const real G = sg.shear_modulus(ts);
      const real Y = sg.yield_stress(ts);
      const auto r = strength::update_deviatoric(pts[i].S, pts[i].L, dt, G, Y);
      out[i] = r.S;
      deps[i] = r.deps_p;
      yielded += r.yielded;
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::DoNotOptimize(deps.data());
    benchmark::ClobberMemory();
  }
  set_counters(st);
  st.counters["yield_fraction"] = static_cast<double>(yielded) / n_states;
}
BENCHMARK(BM_steinberg_guinan<cards::al6061_t6>)->Name("BM_steinberg_guinan/Al6061-T6");
BENCHMARK(BM_steinberg_guinan<cards::al2024_t4>)->Name("BM_steinberg_guinan/Al2024-T4");
BENCHMARK(BM_steinberg_guinan<cards::al1100_o>)->Name("BM_steinberg_guinan/Al1100-O");

void BM_sg_moduli_only(benchmark::State& st) {
  const auto card = cards::al6061_t6();
  const auto& sg = card.strength;
  const auto pts = make_states(card.rho0());
  std::vector<real> p(n_states);
  for (std::size_t i = 0; i < n_states; ++i) p[i] = card.eos.evaluate(pts[i].rho, pts[i].e).p;
  std::vector<real> G(n_states), Y(n_states);
  for (auto _ : st) {
    for (std::size_t i = 0; i < n_states; ++i) {
      const strength::thermo_state ts{p[i], pts[i].rho, card.T0 + pts[i].e / card.cv, pts[i].eps_p, card.rho0()};
      G[i] = sg.shear_modulus(ts);
      Y[i] = sg.yield_stress(ts);
    }
    benchmark::DoNotOptimize(G.data());
    benchmark::DoNotOptimize(Y.data());
    benchmark::ClobberMemory();
  }
  set_counters(st);
}
BENCHMARK(BM_sg_moduli_only);

void BM_mie_gruneisen(benchmark::State& st) {
  const auto card = cards::al6061_t6();
  const auto eos = card.eos;
  const auto pts = make_states(card.rho0());
  std::vector<real> p(n_states), c2(n_states);
  for (auto _ : st) {
    for (std::size_t i = 0; i < n_states; ++i) {
      const auto s = eos.evaluate(pts[i].rho, pts[i].e);
      p[i] = s.p;
      c2[i] = s.c2;
    }
    benchmark::DoNotOptimize(p.data());
    benchmark::DoNotOptimize(c2.data());
    benchmark::ClobberMemory();
  }
  set_counters(st);
}
BENCHMARK(BM_mie_gruneisen);

// Everything the solver does per particle and stage for an aluminium card
// (solver::derive() then the deviatoric part of solver::advance()), minus
// the smoothing-length update and the finiteness checks.
void BM_full_card_al6061(benchmark::State& st) {
  const auto card = cards::al6061_t6();
  const auto pts = make_states(card.rho0());
  std::vector<mat3> out(n_states);
  std::vector<real> pc(n_states), cc(n_states);
  for (auto _ : st) {
    for (std::size_t i = 0; i < n_states; ++i) {
      const auto s = card.eos.evaluate(pts[i].rho, pts[i].e);
      real p = s.p, c2 = s.c2;
      const bool failed = card.failure.fails_now(p, false);
      if (failed) p = card.failure.failed_pressure(p);
      const strength::thermo_state ts{p, pts[i].rho, card.T0 + pts[i].e / card.cv, pts[i].eps_p, card.rho0()};
      const real G = failed ? 0.0 : card.strength.shear_modulus(ts);
      const real Y = failed ? 0.0 : card.strength.yield_stress(ts);
      c2 += 4.0 * G / (3.0 * pts[i].rho);
      pc[i] = p;
      cc[i] = std::sqrt(c2);
      out[i] = strength::update_deviatoric(pts[i].S, pts[i].L, dt, G, Y).S;
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::DoNotOptimize(pc.data());
    benchmark::DoNotOptimize(cc.data());
    benchmark::ClobberMemory();
  }
  set_counters(st);
}
BENCHMARK(BM_full_card_al6061);

// ---------------------------------------------------------------------------
// Composite material points (issue 6: "DM2 within 3x, DM1 within 6x of the
// baseline update").

/// 1024 states of card `m` pre-loaded by 20 random increments each, and the
/// velocity gradients of the timed step (the same scale as make_states: about
/// 1e-3 strain per step).
template <class M>
auto composite_states(const M& m, std::vector<mat3>& L) {
  std::mt19937_64 rng(777);
  std::uniform_real_distribution<real> u(-1.0, 1.0);
  std::vector<typename M::state> st(n_states, m.initial_state());
  L.assign(n_states, mat3::Zero());
  for (std::size_t i = 0; i < n_states; ++i) {
    for (int k = 0; k <= 20; ++k) {
      mat3 Lk;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) Lk(a, b) = 2e5 * u(rng);
      if (k == 20) L[i] = Lk;
      else m.update(st[i], Lk, dt, 1e-4);
    }
  }
  return st;
}

template <auto Card>
void BM_composite(benchmark::State& bs) {
  const auto m = Card();
  std::vector<mat3> L;
  const auto saved = composite_states(m, L);
  std::vector<mat3> out(n_states);
  std::size_t yielded = 0, failed = 0, iterations = 0, unconverged = 0;
  for (const auto& s : saved) failed += s.failure.max_damage() > 0.0;
  for (auto _ : bs) {
    yielded = 0;
    iterations = 0;
    unconverged = 0;
    for (std::size_t i = 0; i < n_states; ++i) {
      auto s = saved[i];
      const auto r = m.update(s, L[i], dt, 1e-4);
      out[i] = r.stress;
      yielded += r.yielded;
      iterations += static_cast<std::size_t>(r.iterations);
      unconverged += !r.converged;
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  set_counters(bs);
  bs.counters["yield_fraction"] = static_cast<double>(yielded) / n_states;
  bs.counters["damaged_fraction"] = static_cast<double>(failed) / n_states;
  // Cutting-plane iterations per yielding state (the return mapping's cost).
  bs.counters["iterations_per_yield"] = yielded ? static_cast<double>(iterations) / static_cast<double>(yielded) : 0.0;
  // States whose cutting plane did not converge and took the fallback (regula falsi onto the surface).
  bs.counters["fallback_fraction"] = static_cast<double>(unconverged) / n_states;
}
BENCHMARK(BM_composite<cards::dm0>)->Name("BM_composite/DM0");
BENCHMARK(BM_composite<cards::dm1>)->Name("BM_composite/DM1");
BENCHMARK(BM_composite<cards::dm2>)->Name("BM_composite/DM2");
// DM2 before the 2026-12-13 formulation decisions (von Mises on the material
// shears, no kinking): the card the earlier ratios were measured on.
BENCHMARK(BM_composite<cards::dm2_thesis>)->Name("BM_composite/DM2_thesis");
BENCHMARK(BM_composite<cards::im1>)->Name("BM_composite/IM1");
BENCHMARK(BM_composite<cards::im4>)->Name("BM_composite/IM4");
BENCHMARK(BM_composite<cards::kfrp>)->Name("BM_composite/KFRP");
BENCHMARK(BM_composite<cards::hb26t>)->Name("BM_composite/HB26T");

void BM_composite_copy_only(benchmark::State& bs) {
  const auto m = cards::dm1();
  std::vector<mat3> L;
  const auto saved = composite_states(m, L);
  std::vector<real> out(n_states);
  for (auto _ : bs) {
    for (std::size_t i = 0; i < n_states; ++i) {
      auto s = saved[i];
      benchmark::DoNotOptimize(s);
      out[i] = s.e;
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  set_counters(bs);
}
BENCHMARK(BM_composite_copy_only);

}  // namespace

BENCHMARK_MAIN();
