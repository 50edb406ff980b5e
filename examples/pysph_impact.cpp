// pysph_impact: the scene of PySPH's examples/solid_mech/impact.py (Debian
// python3-pysph 1.0~b1) in hvi, for the throughput comparison of
// bench/pysph_compare.sh (bench/PYSPH.md says what was compared and how).
//
//   pysph_impact --steps 200 --threads 2 --json
//   pysph_impact --steps 200 --checkpoint-every 100 --checkpoint-dir ck
//   pysph_impact --restart ck/checkpoint_00000100.bin --json
//
// Scene, as the PySPH example builds it: a 5 mm-radius steel disc at
// 3.1 km/s along +x onto a 2 mm x 40 mm aluminium plate at rest, 2D planar,
// spacing dx = 0.1 mm, h = 1.3 dx (fixed), Gaussian kernel (support 3h),
// fixed dt = 1 ns, particle mass rho0 dx^2. The lattices are generated the
// way numpy does it in the example, so the 16 258 positions are the same
// doubles (bench/pysph_compare.sh checks them against the example's own
// functions):
//  - disc: numpy.mgrid[-r:r:dx, -r:r:dx] (100 x 100 points i dx - r, i and j
//    from 0), kept where x^2 + y^2 <= r^2, then x -= r + 2 dx: 7 837 points;
//  - plate: numpy.meshgrid(numpy.arange(0, 0.002 + dx, dx),
//    numpy.arange(-0.020, 0.02 + dx, dx)): 21 x 401 = 8 421 points.
// Numerics, as the example's: Monaghan viscosity alpha = 1.0, beta = 1.5,
// eta = 0.1 (hvi's av_eps = eta^2 = 0.01, PySPH's EPS = 0.01 h_ij^2), XSPH
// eps = 0.5, explicit predictor-corrector (PySPH EPEC, hvi midpoint: two
// right-hand-side evaluations per step), Monaghan (2000) artificial stress
// eps = 0.3, n = 4, W(r)/W(dx) (--artificial-stress, 0 switches it off).
// --pair-loop: symmetric (default, each pair evaluated once) or gather
// (sph_options::pairs; bench/pysph_compare.sh times both).
// --integrator: midpoint (default, two evaluations per step as PySPH's
// EPEC) or leapfrog (hvi::time_integrator::leapfrog, one evaluation per step
// at the same dt; its accuracy against the midpoint rule on this scene is in
// bench/PYSPH.md). --dt (default the example's 1 ns) and --final-positions
// serve that accuracy study; the JSON's projectile_vx_mps and
// plate_max_plastic_strain are its scalar measures.
//
// Materials (--materials):
//  - von-mises (default): elastic–perfectly plastic von Mises as the
//    example's VonMisesPlasticity2D, with the example's strength constants
//    read in the unit they are written in (kPa) and on the body they name
//    (the example gives the projectile the aluminium shear modulus and the
//    plate the steel one): steel G = 85.3 GPa, Y = 0.979 GPa; aluminium
//    G = 27.6 GPa, Y = 0.3 GPa. EOS: hvi's Mie–Grüneisen cards, C45 for the
//    steel and Al 2024-T4 for the aluminium (whose constants, 2785 kg/m^3,
//    5328 m/s, S = 1.338, Gamma = 2.0, are the example's aluminium ones).
//  - cards: hvi's cards as they are, cards::c45() (elastic, Mie–Grüneisen)
//    and cards::al2024_t4() (Steinberg–Guinan, pmin spall).
//
// Output: with --json one line on stdout, {"step_wall_s", "particles",
// "steps", "rhs_evaluations", "neighbour_rebuilds", "threads", ...};
// step_wall_s is the wall time of the stepping loop alone (scene building
// and the solver's construction excluded; the first neighbour build is in
// the first step, as PySPH's is in its "Run took").
//
// Restart (--checkpoint-every N --checkpoint-dir D, --restart FILE,
// --end-step N, --final-state FILE): a restart file is the scene (--steps,
// --materials) as its first text line, then the energy at the start and the
// CFL-exceeded count so far (the solver does not store it) and
// solver::save; a restarted run reproduces the uninterrupted one byte for
// byte (tests/cli_checks.sh). The run ends after step --steps (counted from
// the start of the run, also on restart) or --end-step. step_wall_s and
// particle_steps_per_s cover the steps taken by this process, without the
// time spent writing restart files.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "common.hpp"
#include "hvi/io/binary.hpp"
#include "hvi/io/json.hpp"
#include "hvi/kernel/gaussian.hpp"
#include "hvi/material/cards/cards.hpp"
#include "hvi/solver/solver.hpp"
#include "hvi/strength/von_mises.hpp"

namespace {

using namespace hvi;

struct options {
  // Scene (stored in restart files).
  long steps = 200;
  std::string materials = "von-mises";
  std::string pair_loop = "symmetric";
  double artificial_stress = 0.3;
  std::string integrator = "midpoint";
  double dt_s = 1e-9;
  // Run control and output (from the command line, also on restart).
  int threads = 0;
  std::string positions;
  std::string final_positions;
  hvi_examples::checkpoint_options ck;
  bool json = false;

  /// The scene part as a restart file's first line.
  std::string scene_line() const {
    std::ostringstream s;
    s.precision(17);
    s << "hvi-pysph-impact-checkpoint steps=" << steps << " materials=" << materials << " pair_loop=" << pair_loop
      << " artificial_stress=" << artificial_stress << " integrator=" << integrator << " dt=" << dt_s << "\n";
    return s.str();
  }
  /// Reads the scene part back from the first line of the restart file.
  void read_scene() {
    hvi_examples::read_restart_scene(ck.restart, "hvi-pysph-impact-checkpoint", "a pysph_impact restart file",
                                     [&](const std::string& k, const std::string& v) {
                                       if (k == "steps") steps = std::stol(v);
                                       else if (k == "materials" && (v == "von-mises" || v == "cards")) materials = v;
                                       else if (k == "pair_loop" && (v == "gather" || v == "symmetric")) pair_loop = v;
                                       else if (k == "artificial_stress") artificial_stress = std::stod(v);
                                       else if (k == "integrator" && (v == "midpoint" || v == "leapfrog")) integrator = v;
                                       else if (k == "dt") dt_s = std::stod(v);
                                       else return false;
                                       return true;
                                     });
  }
};

// The example's parameters (impact.py, "Parameters" and "general").
constexpr double dx = 0.0001;    // m
constexpr double hdx = 1.3;
constexpr double h = hdx * dx;   // m
constexpr double r = 0.005;      // disc radius [m]
constexpr double v_s = 3100.0;   // impact speed [m/s]
constexpr double dt_example = 1e-9;  // s (--dt; other values for accuracy studies only)

// numpy.arange(start, stop, step) for doubles: length ceil((stop - start)/step);
// a[0] = start, a[1] = start + step, then numpy's DOUBLE_fill:
// a[i] = start + i (a[1] - a[0]).
std::vector<double> np_arange(double start, double stop, double step) {
  const long n = static_cast<long>(std::ceil((stop - start) / step));
  std::vector<double> a;
  if (n <= 0) return a;
  a.push_back(start);
  if (n == 1) return a;
  const double second = start + step;
  const double delta = second - start;
  a.push_back(second);
  for (long i = 2; i < n; ++i) a.push_back(start + static_cast<double>(i) * delta);
  return a;
}

// One axis of numpy.mgrid[start:stop:step]: ceil((stop - start)/step)
// points i step + start.
std::vector<double> np_mgrid_axis(double start, double stop, double step) {
  const long n = static_cast<long>(std::ceil((stop - start) / step));
  std::vector<double> a;
  for (long i = 0; i < n; ++i) a.push_back(static_cast<double>(i) * step + start);
  return a;
}

// get_projectile_particles(): the disc, in numpy's ravel (C) order.
std::vector<vec<2>> disc_positions() {
  const auto g = np_mgrid_axis(-r, r, dx);
  const double shift = r + 2 * dx;
  std::vector<vec<2>> out;
  for (double x : g)    // first index: x
    for (double y : g)  // second index: y
      if (x * x + y * y <= r * r) out.emplace_back(x - shift, y);
  return out;
}

// get_plate_particles(): meshgrid(xarr, yarr) raveled, x varying fastest.
std::vector<vec<2>> plate_positions() {
  const auto xa = np_arange(0, 0.002 + dx, dx);
  const auto ya = np_arange(-0.020, 0.02 + dx, dx);
  std::vector<vec<2>> out;
  for (double y : ya)
    for (double x : xa) out.emplace_back(x, y);
  return out;
}

// Steel and aluminium of --materials von-mises (see the header).
using vm_material = material<eos::mie_gruneisen, strength::von_mises>;
vm_material von_mises_of(const cards::metal_hydro& eos_card, const char* name, units::pressure G, units::pressure Y) {
  auto m = cards::with_eos_of<vm_material>(eos_card);
  m.name = name;
  m.source = eos_card.source + "; von Mises G and Y: PySPH impact.py (Howell & Ball 2002), kPa read as kPa";
  m.strength = strength::von_mises::from(m.name, {.G = G, .Y = Y});
  return m;
}

template <class MS, class MA>
int run(const options& o, const MS& steel, const MA& aluminium) {
  body<2, MA> plate("plate", aluminium);
  body<2, MS> projectile("projectile", steel);
  const auto xp = plate_positions();
  const auto xd = disc_positions();
  for (const auto& x : xp) plate.add(x, vec<2>::Zero(), dx * dx * aluminium.rho0(), aluminium.rho0(), 0.0, h);
  for (const auto& x : xd) projectile.add(x, vec<2>(v_s, 0.0), dx * dx * steel.rho0(), steel.rho0(), 0.0, h);
  const std::size_t n = plate.size() + projectile.size();

  if (!o.positions.empty()) {
    std::ofstream f(o.positions);
    if (!f) throw parameter_error("positions", "parameter positions = '" + o.positions + "' cannot be written");
    f << "body,x,y\n";
    char line[96];
    auto put = [&](const char* name, const std::vector<vec<2>>& xs) {
      for (const auto& x : xs) {
        std::snprintf(line, sizeof line, "%s,%.17g,%.17g\n", name, x[0], x[1]);
        f << line;
      }
    };
    put("plate", xp);
    put("projectile", xd);
    if (!f) throw run_error("writing " + o.positions + " failed");
  }

  sph_options so;
  so.alpha = 1.0;   // avisc_alpha
  so.beta = 1.5;    // avisc_beta
  so.av_eps = 0.01; // avisc_eta^2 (PySPH: EPS = 0.01 h_ij^2)
  so.xsph = 0.5;    // xsph_eps
  so.dt_fixed = o.dt_s;
  so.integrator = o.integrator == "leapfrog" ? time_integrator::leapfrog : time_integrator::midpoint;
  so.pairs = o.pair_loop == "symmetric" ? pair_loop::symmetric : pair_loop::gather;
  // The example's MonaghanArtificialStress (eps = 0.3) and the n = 4,
  // wdeltap = W(dx, h) of its MomentumEquationWithStress: dp = dx = h/1.3.
  so.artificial_stress = o.artificial_stress;
  so.artificial_stress_n = 4;
  so.artificial_stress_spacing = 1.0 / hdx;
  so.variable_h = false;  // the example's UpdateSmoothingLengthFromVolume group is commented out
  // Bodies in the example's order: [plate, projectile].
  solver<policies<geometry::planar_2d, kernel::gaussian>, MA, MS> s(so, std::move(plate), std::move(projectile));
  double e0 = s.sum().energy();
  // The CFL-exceeded steps of the run before the restart (not in solver::save).
  std::int64_t cfl_before = 0;
  // Restart files: the scene line, this loop's own state, then the solver's state.
  if (!o.ck.restart.empty())
    hvi_examples::load_restart_state(o.ck.restart, [&](std::istream& in) {
      io::bin::get(in, e0);
      io::bin::get(in, cfl_before);
      s.load(in);
    });
  hvi_examples::checkpointer ck(o.ck, o.scene_line(), [&](std::ostream& out) {
    io::bin::put(out, e0);
    io::bin::put<std::int64_t>(out, cfl_before + s.cfl_exceeded());
    s.save(out);
  });
  const long steps0 = s.steps();

  const auto wall0 = std::chrono::steady_clock::now();
  while (s.steps() < o.steps) {
    if (ck.should_stop(s.steps())) break;
    s.step();
    ck.after_step(s.steps());
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() - ck.seconds_writing();
  ck.at_end(s.steps());

  const double e1 = s.sum().energy();
  // Measures for the integrators' accuracy study (bench/PYSPH.md): the
  // projectile's mass-weighted mean x-velocity, the plate's largest plastic
  // strain, and the final positions on request.
  const auto& bp = s.template get<0>();
  const auto& bd = s.template get<1>();
  double px = 0, md = 0, eps_max = 0;
  for (std::size_t i = 0; i < bd.size(); ++i) {
    px += bd.m[i] * bd.v[i][0];
    md += bd.m[i];
  }
  for (double ep : bp.eps_p) eps_max = std::max(eps_max, ep);
  if (!o.final_positions.empty()) {
    std::ofstream f(o.final_positions);
    if (!f) throw parameter_error("final-positions", "parameter final-positions = '" + o.final_positions + "' cannot be written");
    f << "body,x,y,vx,vy\n";
    char line[160];
    auto put = [&](const char* name, const auto& b) {
      for (std::size_t i = 0; i < b.size(); ++i) {
        std::snprintf(line, sizeof line, "%s,%.17g,%.17g,%.17g,%.17g\n", name, b.x[i][0], b.x[i][1], b.v[i][0], b.v[i][1]);
        f << line;
      }
    };
    put("plate", bp);
    put("projectile", bd);
    if (!f) throw run_error("writing " + o.final_positions + " failed");
  }
#ifdef _OPENMP
  const int threads = omp_get_max_threads();
#else
  const int threads = 1;
#endif
  const long steps_run = s.steps() - steps0;  // by this process
  const double particle_steps = static_cast<double>(n) * static_cast<double>(steps_run);
  io::json_object j;
  j.set("program", "pysph_impact")
      .set("materials", o.materials)
      .set("pair_loop", o.pair_loop)
      .set("artificial_stress", o.artificial_stress)
      .set("step_wall_s", wall)
      .set("particles", n)
      .set("steps", s.steps())
      .set("rhs_evaluations", s.rhs_evaluations())
      .set("neighbour_rebuilds", s.neighbour_rebuilds())
      .set("threads", threads)
      .set("integrator", o.integrator)
      .set("dt_s", o.dt_s)
      .set("t_end_s", s.time())
      .set("cfl_exceeded_steps", cfl_before + s.cfl_exceeded())
      .set("energy_rel_change", (e1 - e0) / e0)
      .set("projectile_vx_mps", px / md)
      .set("plate_max_plastic_strain", eps_max)
      .set("particle_steps_per_s", wall > 0.0 ? particle_steps / wall : 0.0);
  if (o.json) {
    std::cout << j.str() << "\n";
  } else {
    std::cout << "pysph_impact: " << n << " particles (plate " << xp.size() << ", projectile " << xd.size() << "), "
              << s.steps() << " steps of " << o.dt_s << " s (" << o.integrator << "), " << s.rhs_evaluations() << " rhs evaluations, "
              << s.neighbour_rebuilds() << " neighbour rebuilds, " << threads << " threads: " << wall
              << " s stepping, " << (wall > 0.0 ? particle_steps / wall : 0.0) << " particle-steps/s\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  options o;
  CLI::App app{"PySPH's solid_mech/impact.py scene (steel disc on aluminium plate, 3.1 km/s) in hvi, for timing",
               "pysph_impact"};
  app.add_option("--steps", o.steps, "number of steps of --dt")
      ->capture_default_str()
      ->check(CLI::Range(0L, 1000000000L));
  app.add_option("--threads", o.threads, "OpenMP threads (0: OMP_NUM_THREADS or the OpenMP default)")
      ->capture_default_str()
      ->check(CLI::Range(0, 4096));
  app.add_option("--materials", o.materials, "von-mises (the example's strength constants, in Pa) or cards")
      ->capture_default_str()
      ->check(CLI::IsMember({"von-mises", "cards"}));
  app.add_option("--pair-loop", o.pair_loop,
                 "symmetric (each pair once) or gather (each pair from both sides; thread-count independent)")
      ->capture_default_str()
      ->check(CLI::IsMember({"gather", "symmetric"}));
  app.add_option("--artificial-stress", o.artificial_stress,
                 "Monaghan artificial stress epsilon (the example's 0.3, n = 4, dp = dx; 0: off)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--integrator", o.integrator,
                 "midpoint (two rate evaluations per step, like PySPH's EPEC) or leapfrog (one; hvi::time_integrator)")
      ->capture_default_str()
      ->check(CLI::IsMember({"midpoint", "leapfrog"}));
  app.add_option("--dt", o.dt_s, "fixed time step [s] (the example's 1e-9; smaller for accuracy references)")
      ->capture_default_str()
      ->check(CLI::Range(1e-12, 1e-8));
  app.add_option("--final-positions", o.final_positions,
                 "write the final positions and velocities (CSV, 17 digits) to this file");
  app.add_option("--positions", o.positions, "write the initial particle positions (CSV, 17 digits) to this file");
  o.ck.add_to(app);
  app.add_flag("--json", o.json, "print one JSON object on stdout");
  return hvi_examples::run_program(app, argc, argv, [&] {
    if (!o.ck.restart.empty()) o.read_scene();
    hvi::require_in("", "steps", static_cast<double>(o.steps), 0.0, 1e9);
    o.ck.validate();
#ifdef _OPENMP
    if (o.threads > 0) omp_set_num_threads(o.threads);
#endif
    using namespace hvi::units;
    if (o.materials == "cards") return run(o, cards::c45(), cards::al2024_t4());
    const auto steel = von_mises_of(cards::as_hydro(cards::c45()), "C45 (von Mises)", 85.3 * GPa, 0.979 * GPa);
    const auto al = von_mises_of(cards::as_hydro(cards::al2024_t4()), "Al2024-T4 (von Mises)", 27.6 * GPa, 0.3 * GPa);
    return run(o, steel, al);
  });
}
