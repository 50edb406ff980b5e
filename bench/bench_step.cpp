// Cost of one full SPH step (issue 6, item 1; the scaling figures of item 3
// come from the step/2D/* families, see bench/scaling.py).
//
// Scene: an aluminium projectile block (Al2024-T4) hitting a plate
// (Al6061-T6) at 5 km/s, both simple lattices of spacing dx with h = 1.2 dx,
// default sph_options (cubic B-spline, variable h, Verlet skin 0.2 h, explicit
// midpoint integrator: solver::step() = 2 right-hand-side evaluations).
// The physical size is fixed and dx is chosen so that the scene has about N
// particles (refinement, not a larger domain):
//   2D planar: plate 20 x 4 mm, projectile 4 x 4 mm, touching (gap one dx);
//   3D:        plate 8 x 8 x 2 mm, projectile cube 2 mm, touching.
//   2D axisymmetric (r-z, x[0] = z, x[1] = r): plate 4 mm thick, radius
//              10 mm, projectile cylinder 4 mm long, radius 2 mm (the same
//              half-plane as the 2D planar scene, with the solver's mirrored
//              axis ghosts and hoop terms), via scene::fill_plate.
// Materials: "hydro" = the cards without strength (cards::as_hydro), "sg" =
// the full cards (Mie-Grüneisen, Steinberg-Guinan, pmin spall).
//
// Timing: the solver is built and stepped twice (warm-up: the first Verlet
// build, the impact under way) outside the timed region; each benchmark
// iteration is one solver::step(), on wall-clock time (UseRealTime: the
// solver is OpenMP-parallel, CPU time of the main thread would mislead). The
// number of steps per run is fixed per N (Iterations), so each run steps the
// same states and is reproducible for a fixed thread count.
//
// Counters:
//   N                          particles
//   particle_steps_per_s       N x steps / wall time
//   pair_interactions_per_s    ordered pairs (i, j != i) with r_ij < 2 h_ij,
//                              i.e. the pair terms the gather loop really
//                              evaluates, COUNTED (not estimated) from a KD
//                              tree over the positions before and after the
//                              timed steps (mean of the two), x the RHS
//                              evaluations per step (rhs_per_step: 2 for the
//                              midpoint rule, 1 for the leapfrog);
//                              axisymmetric: pairs with the mirrored axis
//                              ghosts included
//   nbrs_per_particle          that pair count / N (true neighbours, self excluded)
//   rebuilds_per_step          Verlet-list rebuilds per step in the timed region
//   threads                    omp_get_max_threads() (set OMP_NUM_THREADS)
//
// step_skin/2D/sg/10000/skin_pct_h:S repeats step/2D/sg/10000 with
// sph_options::skin = S/100 (default 0.2): rebuild rate against list length.
// step_integrator/2D/sg/10000/leapfrog:L repeats it with the midpoint rule
// (L = 0, the default) and the leapfrog (L = 1, sph_options::integrator).
// step_neighbours/axi/sg/graded/per_particle:P is the 2D axisymmetric scene
// with its plate on a graded lattice (scene::fill_plate_graded: spacing dx =
// 0.05 mm out to r = 3 mm, then zones 1.25x coarser up to 4 dx; the
// projectile at dx), with one search radius from the largest h (P = 0,
// neighbour_radius::uniform) and per-particle radii (P = 1, the default):
// the same states bit for bit, and the cost of the longer lists. Its
// list_entries_per_particle counter is the lists' length (candidates, self
// included), nbrs_per_particle the true neighbours.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "hvi/material/cards/metals.hpp"
#include "hvi/neighbour/kdtree.hpp"
#include "hvi/scene/lattice.hpp"
#include "hvi/scene/shapes.hpp"
#include "hvi/solver/solver.hpp"

using namespace hvi;

namespace {

constexpr real impact_speed = 5000.0;

/// Geometry tags of the step families: 2 = 2D planar, 3 = 3D, 0 = 2D axisymmetric.
template <int G>
using geometry_of = std::conditional_t<G == 0, geometry::axisymmetric,
                                       std::conditional_t<G == 2, geometry::planar_2d, geometry::cartesian_3d>>;

template <int G, class M>
auto make_solver(long n_target, M projectile_card, M plate_card, const sph_options& opt = {}) {
  using geom = geometry_of<G>;
  constexpr int D = geom::dim;
  body<D, M> proj("projectile", std::move(projectile_card));
  body<D, M> plate("plate", std::move(plate_card));
  if constexpr (G == 0) {
    const real area = 4e-3 * 10e-3 + 4e-3 * 2e-3;
    const real dx = std::sqrt(area / static_cast<real>(n_target));
    scene::fill_plate<geom>(plate, -4e-3, 4e-3, 10e-3, dx, 1.2 * dx);
    scene::fill_plate<geom>(proj, 0.0, 4e-3, 2e-3, dx, 1.2 * dx);
    for (auto& v : proj.v) v = vec<2>(-impact_speed, 0.0);
  } else if constexpr (G == 2) {
    const real area = 20e-3 * 4e-3 + 4e-3 * 4e-3;
    const real dx = std::sqrt(area / static_cast<real>(n_target));
    scene::fill_box(plate, vec<2>(-10e-3, -4e-3), vec<2>(10e-3, 0.0), dx, vec<2>(0, 0), 1.2 * dx);
    scene::fill_box(proj, vec<2>(-2e-3, 0.0), vec<2>(2e-3, 4e-3), dx, vec<2>(0, -impact_speed), 1.2 * dx);
  } else {
    const real volume = 8e-3 * 8e-3 * 2e-3 + 2e-3 * 2e-3 * 2e-3;
    const real dx = std::cbrt(volume / static_cast<real>(n_target));
    scene::fill_box(plate, vec<3>(-4e-3, -4e-3, -2e-3), vec<3>(4e-3, 4e-3, 0.0), dx, vec<3>(0, 0, 0), 1.2 * dx);
    scene::fill_box(proj, vec<3>(-1e-3, -1e-3, 0.0), vec<3>(1e-3, 1e-3, 2e-3), dx, vec<3>(0, 0, -impact_speed),
                    1.2 * dx);
  }
  return solver<policies<geom>, M, M>(opt, std::move(proj), std::move(plate));
}

/// Ordered pairs (i, j), j != i, with r_ij < support * h_ij over all bodies:
/// the pair terms one right-hand-side evaluation computes.
template <class S>
double count_pairs(const S& s) {
  constexpr int D = S::D;
  std::vector<vec<D>> x;
  std::vector<real> h;
  s.for_each_body([&](const auto& bd, std::size_t) {
    x.insert(x.end(), bd.x.begin(), bd.x.end());
    h.insert(h.end(), bd.h.begin(), bd.h.end());
  });
  const std::size_t n_real = x.size();
  real hmax = 0;
  for (real v : h) hmax = std::max(hmax, v);
  constexpr real support = S::kernel_type::support;
  if constexpr (S::geometry_type::has_hoop_terms) {
    // The axis ghosts: mirror images across r = 0 of the particles within reach.
    for (std::size_t i = 0; i < n_real; ++i)
      if (x[i][1] <= support * hmax) {
        x.push_back(vec<D>(x[i][0], -x[i][1]));
        h.push_back(h[i]);
      }
  }
  neighbour::kdtree_search<D> tree;
  tree.build(std::span<const vec<D>>(x));
  neighbour::csr_list lists;
  tree.query(std::span<const vec<D>>(x).first(n_real), support * hmax, lists);
  double pairs = 0;
  for (std::size_t i = 0; i < n_real; ++i)
    for (std::uint32_t j : lists[i]) {
      if (j == i) continue;
      const real hij = 0.5 * (h[i] + h[j]);
      const real r2 = (x[i] - x[j]).squaredNorm();
      if (r2 < support * support * hij * hij && r2 > 0.0) pairs += 1;
    }
  return pairs;
}

template <int G, bool Strength>
void step_impl(benchmark::State& st, const sph_options& opt) {
  const long n_target = st.range(0);
  auto run = [&](auto&& s) {
    for (int k = 0; k < 2; ++k) s.step();  // warm-up
    std::size_t n = 0;
    s.for_each_body([&](const auto& bd, std::size_t) { n += bd.size(); });
    const double pairs0 = count_pairs(s);
    const long rebuilds0 = s.neighbour_rebuilds();
    const long evals0 = s.rhs_evaluations();
    for (auto _ : st) {
      const real dt = s.step();
      benchmark::DoNotOptimize(dt);
    }
    const double pairs = 0.5 * (pairs0 + count_pairs(s));
    const double steps = static_cast<double>(st.iterations());
    st.counters["N"] = static_cast<double>(n);
    st.counters["particle_steps_per_s"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
    const double evals_per_step = static_cast<double>(s.rhs_evaluations() - evals0) / steps;
    st.counters["rhs_per_step"] = evals_per_step;
    st.counters["pair_interactions_per_s"] =
        benchmark::Counter(evals_per_step * pairs, benchmark::Counter::kIsIterationInvariantRate);
    st.counters["nbrs_per_particle"] = pairs / static_cast<double>(n);
    st.counters["rebuilds_per_step"] = static_cast<double>(s.neighbour_rebuilds() - rebuilds0) / steps;
#ifdef _OPENMP
    st.counters["threads"] = omp_get_max_threads();
#else
    st.counters["threads"] = 1;
#endif
  };
  if constexpr (Strength) {
    run(make_solver<G>(n_target, cards::al2024_t4(), cards::al6061_t6(), opt));
  } else {
    run(make_solver<G>(n_target, cards::as_hydro(cards::al2024_t4()), cards::as_hydro(cards::al6061_t6()), opt));
  }
}

/// One step at the default options: Arg = N.
template <int G, bool Strength>
void BM_step(benchmark::State& st) {
  step_impl<G, Strength>(st, sph_options{});
}

/// One step with sph_options::skin = range(1)/100: Args = {N, skin in % of h}.
template <int G, bool Strength>
void BM_step_skin(benchmark::State& st) {
  sph_options opt;
  opt.skin = 0.01 * static_cast<real>(st.range(1));
  step_impl<G, Strength>(st, opt);
}

/// One step with the integrator range(1) (0: midpoint, 1: leapfrog): Args = {N, leapfrog}.
template <int G, bool Strength>
void BM_step_integrator(benchmark::State& st) {
  sph_options opt;
  opt.integrator = st.range(1) != 0 ? time_integrator::leapfrog : time_integrator::midpoint;
  step_impl<G, Strength>(st, opt);
}

/// One step of the graded axisymmetric scene (file comment) with
/// neighbour_radius range(0) (0: uniform, 1: per_particle).
void BM_step_neighbours(benchmark::State& st) {
  using M = cards::metal_sg;
  using geom = geometry::axisymmetric;
  const real dx = 0.05e-3;
  body<2, M> proj("projectile", cards::al2024_t4()), plate("plate", cards::al6061_t6());
  scene::fill_plate_graded(plate, -4e-3, 4e-3, 10e-3, dx, 1.2 * dx, scene::grading{3e-3, 1.25, 4, 4 * dx});
  scene::fill_plate<geom>(proj, 0.0, 4e-3, 2e-3, dx, 1.2 * dx);
  for (auto& v : proj.v) v = vec<2>(-impact_speed, 0.0);
  sph_options opt;
  opt.neighbours = st.range(0) != 0 ? neighbour_radius::per_particle : neighbour_radius::uniform;
  solver<policies<geom>, M, M> s(opt, std::move(proj), std::move(plate));
  for (int k = 0; k < 2; ++k) s.step();
  std::size_t n = 0;
  s.for_each_body([&](const auto& bd, std::size_t) { n += bd.size(); });
  const double pairs0 = count_pairs(s);
  double entries = 0;
  for (auto _ : st) {
    const real dt = s.step();
    benchmark::DoNotOptimize(dt);
    entries += static_cast<double>(s.neighbour_entries());
  }
  const double steps = static_cast<double>(st.iterations());
  st.counters["N"] = static_cast<double>(n);
  st.counters["particle_steps_per_s"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
  st.counters["nbrs_per_particle"] = 0.5 * (pairs0 + count_pairs(s)) / static_cast<double>(n);
  st.counters["list_entries_per_particle"] = entries / steps / static_cast<double>(n);
  st.counters["t_end_us"] = s.time() * 1e6;  // the same in both modes: the same states
}

/// Registers step/<geom>/<model>/N with a fixed, even number of steps per N
/// (about `work` particle-steps, at least `min_steps`).
template <int G, bool Strength>
void register_family(const std::vector<long>& sizes, double work, long min_steps) {
  const std::string name = std::string("step/") + (G == 0 ? "axi" : (G == 2 ? "2D" : "3D")) + (Strength ? "/sg" : "/hydro");
  for (long n : sizes) {
    // An even number of steps: the lists are rebuilt about every second step
    // in these scenes, so an odd count would over- or under-weight rebuilds.
    long steps = std::max(min_steps, static_cast<long>(work / static_cast<double>(n)));
    steps += steps % 2;
    benchmark::RegisterBenchmark(name.c_str(), BM_step<G, Strength>)
        ->Arg(n)
        ->Iterations(steps)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
  // 2D planar: N = 2.5k .. 80k (32x, the scaling range); 2D axisymmetric
  // 2.5k .. 40k; 3D: 4k .. 32k.
  const std::vector<long> sizes_2d = {2500, 5000, 10000, 20000, 40000, 80000};
  const std::vector<long> sizes_axi = {2500, 10000, 40000};
  const std::vector<long> sizes_3d = {4000, 8000, 16000, 32000};
  register_family<0, false>(sizes_axi, 4e5, 5);
  register_family<0, true>(sizes_axi, 4e5, 5);
  register_family<2, false>(sizes_2d, 4e5, 5);
  register_family<2, true>(sizes_2d, 4e5, 5);
  register_family<3, false>(sizes_3d, 1.6e5, 3);
  register_family<3, true>(sizes_3d, 1.6e5, 3);
  // One option varied on step/2D/sg/10000, 40 steps each: name/10000/<arg_name>:<value>.
  auto variants = [](const char* name, void (*fn)(benchmark::State&), const char* arg_name, std::vector<long> values) {
    for (long v : values)
      benchmark::RegisterBenchmark(name, fn)
          ->Args({10000, v})
          ->ArgNames({"", arg_name})
          ->Iterations(40)
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
  };
  // The Verlet skin against the rebuild rate: step_skin/2D/sg/10000/<skin in % of h>.
  variants("step_skin/2D/sg", BM_step_skin<2, true>, "skin_pct_h", {10, 20, 30, 40, 60});
  // The integrators in one run: step_integrator/2D/sg/10000/leapfrog:0|1
  // (midpoint: 2 rate evaluations per step; leapfrog: 1).
  variants("step_integrator/2D/sg", BM_step_integrator<2, true>, "leapfrog", {0, 1});
  // Neighbour-list radius on a graded lattice: step_neighbours/axi/sg/graded/per_particle:0|1.
  for (long p : {0L, 1L})
    benchmark::RegisterBenchmark("step_neighbours/axi/sg/graded", BM_step_neighbours)
        ->Arg(p)
        ->ArgName("per_particle")
        ->Iterations(40)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
