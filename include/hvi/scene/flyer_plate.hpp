#pragma once
/// \file
/// The 1D planar flyer-plate scene and its measurements.
///
/// A flyer of thickness Lf moving at +v hits a target of thickness Lt at rest
/// (uniaxial strain, 1D planar SPH). Both are lattices with spacing equal to
/// the smoothing length h (Autodyn's convention; with the cubic B-spline the
/// support is 2 spacings), touching at x = 0 at t = 0.
///
/// Measurements (documented definitions):
///  - Gauges are Lagrangian particles: the target particle nearest to its
///    mid-thickness ("mid gauge"), the target's first particle ("impact
///    face") and the target's last particle ("rear free surface").
///  - Shock arrival at a gauge is the first time its velocity exceeds half
///    the impact face's velocity at that time (t_mid, t_rear).
///  - `shocked_pressure_Pa` and `particle_velocity_mps` are the medians of
///    the mid gauge's pressure and velocity over the last 70% of
///    [t_mid, t_rear]: after the shock front has passed the gauge (the first
///    30% allows for its rise over a few h) and before any release can reach
///    it (the rear free surface releases only after t_rear, and the flyer's
///    rear release arrives later still because Lf >= Lt is required).
///  - `free_surface_velocity_mps` is the median velocity of the rear
///    free-surface particle over [t_rear + 0.3 dT, t_rear + dT], with
///    dT = t_rear - t_mid (the shock's transit of the target's rear half):
///    the first plateau after shock breakout, before any wave reflected
///    from the flyer side can arrive.
///  - The run ends at t_rear + dT, or fails (run_error) if the shock does not
///    reach the rear surface within 20 Lt / c0 (target).
/// The median is used instead of the mean so that SPH's post-shock ringing
/// does not bias the plateau.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hvi/core/error.hpp"
#include "hvi/io/binary.hpp"
#include "hvi/solver/solver.hpp"

namespace hvi::scene {

/// Parameters of a flyer-plate run (SI).
struct flyer_plate_config {
  real velocity = 1000.0;          ///< flyer speed [m/s]
  real flyer_thickness = 4.0e-3;   ///< flyer thickness Lf [m]
  real target_thickness = 2.0e-3;  ///< target thickness Lt [m]
  real h = 0.02e-3;                ///< smoothing length = particle spacing [m]
  sph_options sph{};               ///< SPH options

  /// Validates every parameter; messages name the command-line option.
  void validate() const {
    require_in("", "velocity", velocity, 1.0, 20000.0);
    require_in("", "flyer-thickness", flyer_thickness * 1e3, 1e-3, 1e3);
    require_in("", "target-thickness", target_thickness * 1e3, 1e-3, 1e3);
    require_in("", "h", h * 1e3, 1e-5, 1e2);
    if (flyer_thickness < target_thickness)
      throw parameter_error("flyer-thickness", "parameter flyer-thickness = " + detail::fmt(flyer_thickness * 1e3) +
                                                   " mm must be at least target-thickness = " +
                                                   detail::fmt(target_thickness * 1e3) +
                                                   " mm, so that the flyer's rear release cannot reach the gauges "
                                                   "during the measurement window");
    if (target_thickness / h < 20.0)
      throw parameter_error("h", "parameter h = " + detail::fmt(h * 1e3) + " mm is too coarse: the target needs at least 20 "
                                 "particles across (h <= " + detail::fmt(target_thickness * 1e3 / 20.0) + " mm)");
  }
};

/// One sample of the gauge histories.
struct flyer_plate_sample {
  real t;        ///< time since impact [s]
  real p_mid;    ///< mid-gauge pressure [Pa]
  real sxx_mid;  ///< mid-gauge longitudinal stress, compression positive (p - S_xx) [Pa]
  real u_mid;    ///< mid-gauge velocity [m/s]
  real u_face;   ///< impact-face velocity [m/s]
  real u_rear;   ///< rear free-surface velocity [m/s]
  real energy;   ///< total energy per unit area [J/m^2]
  real momentum; ///< total momentum per unit area [kg/(m s)]
};

/// Result of a flyer-plate run.
struct flyer_plate_result {
  real shocked_pressure = 0;       ///< shocked pressure at the mid gauge [Pa]
  real particle_velocity = 0;      ///< shocked particle velocity at the mid gauge [m/s]
  real free_surface_velocity = 0;  ///< first free-surface velocity plateau [m/s]
  real t_mid = 0;                  ///< shock arrival at the mid gauge [s]
  real t_rear = 0;                 ///< shock arrival at the rear surface [s]
  long steps = 0;                  ///< steps taken
  long particles = 0;              ///< particles in the scene
  real energy_initial = 0;         ///< total energy at t = 0 [J/m^2]
  real energy_final = 0;           ///< total energy at the end [J/m^2]
  real momentum_initial = 0;       ///< total momentum at t = 0 [kg/(m s)]
  real momentum_final = 0;         ///< total momentum at the end [kg/(m s)]
  std::vector<flyer_plate_sample> history;  ///< gauge histories, one sample per step
};

namespace detail {
inline real median(std::vector<real> v) {
  if (v.empty()) return NAN;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}
/// Appends a 1D lattice of n particles of spacing dx starting at x0.
template <class Body>
void fill_line(Body& b, real x0, std::size_t n, real dx, real v, real h) {
  const real rho0 = b.mat.rho0();
  for (std::size_t k = 0; k < n; ++k)
    b.add(vec<1>(x0 + (static_cast<real>(k) + 0.5) * dx), vec<1>(v), rho0 * dx, rho0, 0.0, h);
}
}  // namespace detail

/// A flyer-plate run in progress: the scene's solver and the loop's own
/// state (the gauge histories, the shock arrivals found so far, the end time
/// once the shock has reached the rear surface). run_flyer_plate is
/// "construct, advance to the end, result"; a program that checkpoints uses
/// the class itself: save() between steps, and on restart load() into a
/// freshly constructed run of the same scene (same materials, config and
/// kernel), then advance() again. A restarted run continues bit for bit.
template <class FlyerMat, class TargetMat, class Kernel = kernel::cubic_bspline>
class flyer_plate_run {
 public:
  /// The solver of the scene: 1D planar, flyer body 0, target body 1.
  using solver_type = hvi::solver<policies<geometry::planar_1d, Kernel>, FlyerMat, TargetMat>;

  /// Validates `cfg` (parameter_error), builds the scene and records the
  /// first sample (t = 0) and the initial totals.
  flyer_plate_run(const FlyerMat& flyer_mat, const TargetMat& target_mat, const flyer_plate_config& cfg)
      : s_(build(flyer_mat, target_mat, cfg, nt_)),
        mid_(nt_ / 2),
        rear_(nt_ - 1),
        t_fail_(20.0 * cfg.target_thickness / target_mat.eos.c0()) {
    r_.particles = static_cast<long>(s_.template get<0>().size() + nt_);
    const auto tot0 = s_.sum();
    r_.energy_initial = tot0.energy();
    r_.momentum_initial = tot0.momentum[0];
    record();
  }

  /// The loop: steps until the end of the run (completed()) or, with
  /// `end_step` > 0, until the solver has taken `end_step` steps, calling
  /// `on_step(solver, last)` after every step; `last` is true after the step
  /// where the loop stops. Throws run_error when the shock has not reached
  /// the rear surface within 20 Lt / c0 (target). Returns completed().
  template <class OnStep>
  bool advance(long end_step, OnStep&& on_step) {
    const auto at_end_step = [&] { return end_step > 0 && s_.steps() >= end_step; };
    while (s_.time() < t_end_) {
      if (at_end_step()) break;
      s_.step();
      record();
      const auto& smp = r_.history.back();
      if (!have_mid_ && smp.u_mid > 0.5 * smp.u_face && smp.u_face > 0) {
        have_mid_ = true;
        r_.t_mid = smp.t;
      }
      if (have_mid_ && !have_rear_ && smp.u_rear > 0.5 * smp.u_face) {
        have_rear_ = true;
        r_.t_rear = smp.t;
        t_end_ = r_.t_rear + (r_.t_rear - r_.t_mid);
      }
      on_step(std::as_const(s_), s_.time() >= t_end_ || at_end_step());
      if (!have_rear_ && s_.time() > t_fail_)
        throw run_error("flyer_plate: the shock did not reach the target's rear surface within " +
                        hvi::detail::fmt(t_fail_) + " s");
    }
    return completed();
  }

  /// True once the run has reached its end, t_rear + dT (the measurements exist).
  bool completed() const { return s_.time() >= t_end_; }
  /// The solver (time, steps, particles).
  const solver_type& solver() const { return s_; }
  /// The gauge histories so far, one sample per step and the one at t = 0.
  const std::vector<flyer_plate_sample>& history() const { return r_.history; }

  /// The result so far: steps and final totals as of now; the measurements
  /// of a completed run (run_error when its windows hold fewer than 3
  /// samples), NaN before; NaN arrival times for the gauges the shock has not
  /// reached yet.
  flyer_plate_result result() const {
    flyer_plate_result r = r_;
    r.steps = s_.steps();
    const auto tot1 = s_.sum();
    r.energy_final = tot1.energy();
    r.momentum_final = tot1.momentum[0];
    if (!completed()) {
      r.shocked_pressure = r.particle_velocity = r.free_surface_velocity = NAN;
      if (!have_mid_) r.t_mid = NAN;
      if (!have_rear_) r.t_rear = NAN;
      return r;
    }
    const real dT = r.t_rear - r.t_mid;
    std::vector<real> ps, us, fs;
    for (const auto& smp : r.history) {
      if (smp.t >= r.t_mid + 0.3 * dT && smp.t <= r.t_rear) {
        ps.push_back(smp.p_mid);
        us.push_back(smp.u_mid);
      }
      if (smp.t >= r.t_rear + 0.3 * dT && smp.t <= r.t_rear + dT) fs.push_back(smp.u_rear);
    }
    if (ps.size() < 3 || fs.size() < 3)
      throw run_error("flyer_plate: too few samples in the measurement windows (h too coarse for the plate thickness?)");
    r.shocked_pressure = detail::median(ps);
    r.particle_velocity = detail::median(us);
    r.free_surface_velocity = detail::median(fs);
    return r;
  }

  /// Writes the state (hvi::io::bin, deterministic): the initial totals, the
  /// shock arrivals found so far, the end time, the gauge histories, then
  /// solver::save.
  void save(std::ostream& out) const {
    namespace b = io::bin;
    b::put(out, r_.energy_initial);
    b::put(out, r_.momentum_initial);
    b::put<std::uint8_t>(out, have_mid_ ? 1 : 0);
    b::put<std::uint8_t>(out, have_rear_ ? 1 : 0);
    b::put(out, r_.t_mid);
    b::put(out, r_.t_rear);
    b::put(out, t_end_);
    b::put<std::uint64_t>(out, r_.history.size());
    for (const auto& m : r_.history)
      for (real x : {m.t, m.p_mid, m.sxx_mid, m.u_mid, m.u_face, m.u_rear, m.energy, m.momentum}) b::put(out, x);
    s_.save(out);
  }
  /// Reads a state written by save() into this run, which must hold the same
  /// scene; throws std::runtime_error for a stream that is truncated or does
  /// not match (solver::load's checks).
  void load(std::istream& in) {
    namespace b = io::bin;
    std::uint8_t hm = 0, hr = 0;
    b::get(in, r_.energy_initial);
    b::get(in, r_.momentum_initial);
    b::get(in, hm);
    b::get(in, hr);
    have_mid_ = hm != 0;
    have_rear_ = hr != 0;
    b::get(in, r_.t_mid);
    b::get(in, r_.t_rear);
    b::get(in, t_end_);
    std::uint64_t n = 0;
    b::get(in, n);
    if (n > (std::uint64_t{1} << 32)) throw std::runtime_error("checkpoint: implausible history length");
    r_.history.resize(n);
    for (auto& m : r_.history)
      for (real* x : {&m.t, &m.p_mid, &m.sxx_mid, &m.u_mid, &m.u_face, &m.u_rear, &m.energy, &m.momentum}) b::get(in, *x);
    s_.load(in);
  }

 private:
  static solver_type build(const FlyerMat& flyer_mat, const TargetMat& target_mat, const flyer_plate_config& cfg,
                           std::size_t& nt) {
    cfg.validate();
    const real dx = cfg.h;
    const auto nf = static_cast<std::size_t>(std::llround(cfg.flyer_thickness / dx));
    nt = static_cast<std::size_t>(std::llround(cfg.target_thickness / dx));
    body<1, FlyerMat> flyer{"flyer", flyer_mat};
    body<1, TargetMat> target{"target", target_mat};
    detail::fill_line(flyer, -static_cast<real>(nf) * dx, nf, dx, cfg.velocity, cfg.h);
    detail::fill_line(target, 0.0, nt, dx, 0.0, cfg.h);
    return solver_type(cfg.sph, std::move(flyer), std::move(target));
  }
  /// Appends the gauges' sample of now to the history.
  void record() {
    const auto& t = s_.template get<1>();
    const auto tot = s_.sum();
    real sxx = t.p[mid_];
    if constexpr (std::remove_cvref_t<decltype(t)>::has_deviatoric) sxx -= t.S[mid_](0, 0);
    r_.history.push_back({s_.time(), t.p[mid_], sxx, t.v[mid_][0], t.v[0][0], t.v[rear_][0], tot.energy(), tot.momentum[0]});
  }

  std::size_t nt_ = 0;  // target particles (set by build, before the members below)
  solver_type s_;
  std::size_t mid_, rear_;  // gauges: mid-thickness and rear surface (the impact face is particle 0)
  real t_fail_;
  real t_end_ = INFINITY;
  bool have_mid_ = false, have_rear_ = false;
  flyer_plate_result r_;  // history, arrivals, initial totals, particles
};

/// Runs the flyer-plate scene with the given flyer and target materials and
/// returns the measurements (flyer_plate_run from construction to its end).
/// `on_step(solver, last)` is called after every step (progress, snapshots);
/// `last` is true after the final step. Throws parameter_error for bad input
/// and run_error when the run fails.
template <class Kernel = kernel::cubic_bspline, class FlyerMat, class TargetMat, class OnStep>
flyer_plate_result run_flyer_plate(const FlyerMat& flyer_mat, const TargetMat& target_mat, const flyer_plate_config& cfg,
                                   OnStep&& on_step) {
  flyer_plate_run<FlyerMat, TargetMat, Kernel> run(flyer_mat, target_mat, cfg);
  run.advance(0, on_step);
  return run.result();
}

/// Overload without a per-step callback.
template <class Kernel = kernel::cubic_bspline, class FlyerMat, class TargetMat>
flyer_plate_result run_flyer_plate(const FlyerMat& f, const TargetMat& t, const flyer_plate_config& cfg) {
  return run_flyer_plate<Kernel>(f, t, cfg, [](const auto&, bool) {});
}

}  // namespace hvi::scene
