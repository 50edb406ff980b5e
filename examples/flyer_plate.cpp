// flyer_plate: 1D planar impact of a flyer plate onto a target plate, with
// the shocked state measured at the target's mid-thickness and the rear
// free-surface velocity, beside the exact Rankine–Hugoniot state.
//
//   flyer_plate --flyer Al6061-T6 --target Al6061-T6 --velocity 2000 --hydro --json
//   flyer_plate --flyer C45 --target Al6061-T6 --velocity 2000 --checkpoint-every 500 --checkpoint-dir ck
//   flyer_plate --restart ck/checkpoint_00001000.bin --csv fp.csv --json
//
// Measurement definitions: see include/hvi/scene/flyer_plate.hpp. The loop
// is that of hvi::scene::run_flyer_plate, spelled out here so that it can be
// checkpointed.
//
// Restart (--checkpoint-every N --checkpoint-dir D, --restart FILE,
// --end-step N, --final-state FILE): a restart file is the scene (--flyer,
// --target, --velocity, --flyer-thickness, --target-thickness, --h,
// --hydro) as its first text line, then the loop's state (the gauge
// histories, the shock arrivals found so far, the initial energy and
// momentum) and solver::save; a restarted run reproduces the uninterrupted
// one byte for byte (tests/cli_checks.sh). A run stopped by --end-step
// before its end exits 0 with the measurements null and, in the JSON,
// `completed` false (`completed` is there whenever --end-step is given).
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "common.hpp"
#include "hvi/io/atomic_file.hpp"
#include "hvi/io/binary.hpp"
#include "hvi/io/csv.hpp"
#include "hvi/io/json.hpp"
#include "hvi/io/progress.hpp"
#include "hvi/io/snapshot.hpp"
#include "hvi/material/cards/cards.hpp"
#include "hvi/measure/impedance_match.hpp"
#include "hvi/scene/flyer_plate.hpp"

namespace {

struct options {
  // Scene (stored in restart files).
  std::string flyer, target;
  double velocity = 0, flyer_mm = 4.0, target_mm = 2.0, h_mm = 0.02;
  bool hydro = false;
  // Run control and output (from the command line, also on restart).
  std::string csv, vtp_dir, checkpoint_dir, restart, final_state;
  long snapshot_every = 0, checkpoint_every = 0, end_step = 0;
  bool json = false, quiet = false;

  /// The scene part as a restart file's first line (full precision).
  std::string scene_line() const {
    std::ostringstream s;
    s.precision(17);
    s << "hvi-flyer-plate-checkpoint flyer=" << flyer << " target=" << target << " velocity=" << velocity
      << " flyer_thickness_mm=" << flyer_mm << " target_thickness_mm=" << target_mm << " h_mm=" << h_mm
      << " hydro=" << (hydro ? 1 : 0) << "\n";
    return s.str();
  }
  /// Reads the scene part back from a restart file's first line.
  void parse_scene_line(const std::string& line) {
    std::istringstream s(line);
    std::string tag, kv;
    s >> tag;
    if (tag != "hvi-flyer-plate-checkpoint")
      throw hvi::parameter_error("restart", "parameter restart = '" + restart + "' is not a flyer_plate restart file");
    try {
      while (s >> kv) {
        const auto eq = kv.find('=');
        if (eq == std::string::npos) throw std::invalid_argument(kv);
        const std::string k = kv.substr(0, eq), v = kv.substr(eq + 1);
        if (k == "flyer") flyer = v;
        else if (k == "target") target = v;
        else if (k == "velocity") velocity = std::stod(v);
        else if (k == "flyer_thickness_mm") flyer_mm = std::stod(v);
        else if (k == "target_thickness_mm") target_mm = std::stod(v);
        else if (k == "h_mm") h_mm = std::stod(v);
        else if (k == "hydro") hydro = v == "1";
        else throw std::invalid_argument(kv);
      }
    } catch (const std::exception& e) {
      throw hvi::parameter_error("restart", "parameter restart = '" + restart + "': unreadable scene item '" +
                                                std::string(e.what()) + "'");
    }
  }
};

/// The flyer-plate run of hvi::scene::run_flyer_plate (same scene, loop and
/// measurements), with checkpoints, restart and --end-step.
template <class FM, class TM>
int run(const FM& fm, const TM& tm, const options& o, const hvi::scene::flyer_plate_config& cfg) {
  using namespace hvi;
  const auto wall0 = std::chrono::steady_clock::now();
  const auto exact = measure::impedance_match(fm.eos, tm.eos, o.velocity);
  // Exact free-surface velocity: shocked target state released isentropically.
  const double ufs_exact = measure::free_surface_velocity(tm.eos, exact);

  // The scene (as run_flyer_plate builds it).
  const real dx = cfg.h;
  const auto nf = static_cast<std::size_t>(std::llround(cfg.flyer_thickness / dx));
  const auto nt = static_cast<std::size_t>(std::llround(cfg.target_thickness / dx));
  body<1, FM> flyer{"flyer", fm};
  body<1, TM> target{"target", tm};
  scene::detail::fill_line(flyer, -static_cast<real>(nf) * dx, nf, dx, cfg.velocity, cfg.h);
  scene::detail::fill_line(target, 0.0, nt, dx, 0.0, cfg.h);
  solver<policies<geometry::planar_1d, kernel::cubic_bspline>, FM, TM> s(cfg.sph, std::move(flyer), std::move(target));

  const std::size_t mid = nt / 2, face = 0, rear = nt - 1;
  scene::flyer_plate_result r;
  r.particles = static_cast<long>(nf + nt);
  auto record = [&] {
    const auto& t = s.template get<1>();
    const auto tot = s.sum();
    real sxx = t.p[mid];
    if constexpr (std::remove_cvref_t<decltype(t)>::has_deviatoric) sxx -= t.S[mid](0, 0);
    r.history.push_back({s.time(), t.p[mid], sxx, t.v[mid][0], t.v[face][0], t.v[rear][0], tot.energy(), tot.momentum[0]});
  };
  const real t_fail = 20.0 * cfg.target_thickness / tm.eos.c0();
  real t_end = INFINITY;
  bool have_mid = false, have_rear = false;

  // Restart files: the scene line, this loop's own state (the initial
  // totals, the shock arrivals found so far, the gauge histories), then the
  // solver's state.
  auto put_run_state = [&](std::ostream& out) {
    namespace b = io::bin;
    b::put(out, r.energy_initial);
    b::put(out, r.momentum_initial);
    b::put<std::uint8_t>(out, have_mid ? 1 : 0);
    b::put<std::uint8_t>(out, have_rear ? 1 : 0);
    b::put(out, r.t_mid);
    b::put(out, r.t_rear);
    b::put(out, t_end);
    b::put<std::uint64_t>(out, r.history.size());
    for (const auto& m : r.history)
      for (real x : {m.t, m.p_mid, m.sxx_mid, m.u_mid, m.u_face, m.u_rear, m.energy, m.momentum}) b::put(out, x);
    s.save(out);
  };
  if (o.restart.empty()) {
    const auto tot0 = s.sum();
    r.energy_initial = tot0.energy();
    r.momentum_initial = tot0.momentum[0];
    record();
  } else {
    std::ifstream in(o.restart, std::ios::binary);
    std::string line;
    std::getline(in, line);
    try {
      namespace b = io::bin;
      std::uint8_t hm = 0, hr = 0;
      b::get(in, r.energy_initial);
      b::get(in, r.momentum_initial);
      b::get(in, hm);
      b::get(in, hr);
      have_mid = hm != 0;
      have_rear = hr != 0;
      b::get(in, r.t_mid);
      b::get(in, r.t_rear);
      b::get(in, t_end);
      std::uint64_t n = 0;
      b::get(in, n);
      if (n > (std::uint64_t{1} << 32)) throw std::runtime_error("checkpoint: implausible history length");
      r.history.resize(n);
      for (auto& m : r.history)
        for (real* x : {&m.t, &m.p_mid, &m.sxx_mid, &m.u_mid, &m.u_face, &m.u_rear, &m.energy, &m.momentum})
          b::get(in, *x);
      s.load(in);
      if (in.peek() != std::char_traits<char>::eof()) throw std::runtime_error("checkpoint: trailing bytes");
    } catch (const std::exception& e) {
      throw parameter_error("restart", "parameter restart = '" + o.restart + "': " + e.what());
    }
  }
  auto write_state = [&](const std::filesystem::path& path) {
    io::write_atomically(path, [&](std::ostream& out) {
      out << o.scene_line();
      put_run_state(out);
    });
  };
  auto checkpoint = [&] {
    char name[64];
    std::snprintf(name, sizeof name, "checkpoint_%08ld.bin", s.steps());
    write_state(std::filesystem::path(o.checkpoint_dir) / name);
  };

  // End time for the ETA: the run stops about 1.5 target transits of the shock after impact.
  io::progress prog(std::cerr, 1.5 * cfg.target_thickness / exact.us_target, 2.0, s.time());
  prog.set_quiet(o.quiet);
  // Snapshot files are named by zero-padded step, so name order is step order.
  auto snap = [&] {
    char name[64];
    std::snprintf(name, sizeof name, "flyer_plate_%08ld", s.steps());
    const auto base = std::filesystem::path(o.vtp_dir) / name;
    io::write_snapshot_vtp(base.string() + ".vtp", s);
    io::write_snapshot_csv(base.string() + ".csv", s);
  };
  bool first = o.restart.empty();  // a restart file is written after the first step
  long last_checkpoint = -1;
  while (s.time() < t_end) {
    if (o.end_step > 0 && s.steps() >= o.end_step) break;
    s.step();
    record();
    const auto& smp = r.history.back();
    if (!have_mid && smp.u_mid > 0.5 * smp.u_face && smp.u_face > 0) {
      have_mid = true;
      r.t_mid = smp.t;
    }
    if (have_mid && !have_rear && smp.u_rear > 0.5 * smp.u_face) {
      have_rear = true;
      r.t_rear = smp.t;
      t_end = r.t_rear + (r.t_rear - r.t_mid);
    }
    const bool last = s.time() >= t_end || (o.end_step > 0 && s.steps() >= o.end_step);
    prog.update(s.steps(), s.time(), s.last_dt());
    if (!o.vtp_dir.empty() && (first || last || (o.snapshot_every > 0 && s.steps() % o.snapshot_every == 0))) snap();
    first = false;
    if (o.checkpoint_every > 0 && s.steps() % o.checkpoint_every == 0) {
      checkpoint();
      last_checkpoint = s.steps();
    }
    if (!have_rear && s.time() > t_fail)
      throw run_error("flyer_plate: the shock did not reach the target's rear surface within " +
                      hvi::detail::fmt(t_fail) + " s");
  }
  const bool completed = s.time() >= t_end;
  prog.finish(s.steps(), r.history.back().t);
  if (o.checkpoint_every > 0 && last_checkpoint != s.steps()) checkpoint();  // the step where the run stopped
  if (!o.final_state.empty()) write_state(o.final_state);
  r.steps = s.steps();
  const auto tot1 = s.sum();
  r.energy_final = tot1.energy();
  r.momentum_final = tot1.momentum[0];

  if (completed) {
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
    r.shocked_pressure = scene::detail::median(ps);
    r.particle_velocity = scene::detail::median(us);
    r.free_surface_velocity = scene::detail::median(fs);
  } else {  // stopped by --end-step: no measurement yet
    r.shocked_pressure = r.particle_velocity = r.free_surface_velocity = NAN;
    if (!have_mid) r.t_mid = NAN;
    if (!have_rear) r.t_rear = NAN;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (!o.csv.empty()) {
    io::csv_writer out(o.csv, {"t_s", "p_mid_Pa", "sxx_mid_Pa", "u_mid_mps", "u_face_mps", "u_rear_mps", "energy_Jm2",
                               "momentum_kgm_s"});
    for (const auto& smp : r.history)
      out.row({smp.t, smp.p_mid, smp.sxx_mid, smp.u_mid, smp.u_face, smp.u_rear, smp.energy, smp.momentum});
  }
  io::json_object j;
  j.set("flyer", o.flyer).set("target", o.target).set("velocity_mps", o.velocity);
  j.set("hydro", o.hydro);
  j.set("flyer_strength", FM::strength_type::name);
  j.set("target_strength", TM::strength_type::name);
  j.set("shocked_pressure_Pa", r.shocked_pressure);
  j.set("particle_velocity_mps", r.particle_velocity);
  j.set("free_surface_velocity_mps", r.free_surface_velocity);
  j.set("rh_pressure_Pa", exact.pressure);
  j.set("rh_particle_velocity_mps", exact.up_target);
  j.set("rh_free_surface_velocity_mps", ufs_exact);
  j.set("pressure_error", r.shocked_pressure / exact.pressure - 1.0);
  j.set("particle_velocity_error", r.particle_velocity / exact.up_target - 1.0);
  j.set("free_surface_velocity_error", r.free_surface_velocity / ufs_exact - 1.0);
  j.set("shock_arrival_mid_s", r.t_mid).set("shock_arrival_rear_s", r.t_rear);
  j.set("energy_change_rel", (r.energy_final - r.energy_initial) / r.energy_initial);
  j.set("momentum_change_rel", (r.momentum_final - r.momentum_initial) / r.momentum_initial);
  j.set("particles", r.particles).set("steps", r.steps).set("h_mm", o.h_mm).set("wall_s", wall);
  if (o.end_step > 0) j.set("completed", completed);
  if (o.json) {
    std::cout << j.str() << "\n";
  } else {
    if (!completed) std::cout << "stopped at step " << r.steps << " before the end of the run (--end-step)\n";
    std::cout << "shocked pressure       " << r.shocked_pressure << " Pa (RH " << exact.pressure << ")\n"
              << "particle velocity      " << r.particle_velocity << " m/s (RH " << exact.up_target << ")\n"
              << "free-surface velocity  " << r.free_surface_velocity << " m/s (isentropic release " << ufs_exact
              << ")\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"1D planar flyer-plate impact: shocked state and free-surface velocity against Rankine-Hugoniot",
               "flyer_plate"};
  options o;
  auto* flyer_opt = app.add_option("--flyer", o.flyer, "flyer material card (required unless --restart)");
  auto* target_opt = app.add_option("--target", o.target, "target material card (required unless --restart)");
  auto* velocity_opt = app.add_option("--velocity", o.velocity, "impact speed [m/s] (required unless --restart)");
  app.add_option("--flyer-thickness", o.flyer_mm, "flyer thickness [mm] (>= target thickness)")->capture_default_str();
  app.add_option("--target-thickness", o.target_mm, "target thickness [mm]")->capture_default_str();
  app.add_option("--h", o.h_mm, "smoothing length = particle spacing [mm]")->capture_default_str();
  app.add_flag("--hydro", o.hydro, "pressure only: the cards' strength and failure models off");
  app.add_option("--csv", o.csv, "write gauge histories (mid gauge, impact face, rear surface) to this CSV file");
  app.add_option("--snapshot-dir", o.vtp_dir,
                 "write particle snapshots (ParaView .vtp and .csv) into this directory");
  app.add_option("--snapshot-every", o.snapshot_every,
                 "steps between snapshots (with --snapshot-dir; 0: the first and the last step only)");
  app.add_option("--checkpoint-every", o.checkpoint_every, "write a restart file every N steps (and at the last step)");
  app.add_option("--checkpoint-dir", o.checkpoint_dir, "directory of the restart files (checkpoint_<step>.bin)");
  app.add_option("--restart", o.restart, "continue the run stored in this restart file (scene and state come from it)");
  app.add_option("--end-step", o.end_step, "stop after this step");
  app.add_option("--final-state", o.final_state, "write the full final state (deterministic binary) to this file");
  app.add_flag("--json", o.json, "print one JSON object on stdout");
  app.add_flag("--quiet", o.quiet, "no progress on stderr");

  return hvi_examples::run_program(app, argc, argv, [&] {
    if (!o.restart.empty()) {
      std::ifstream in(o.restart, std::ios::binary);
      if (!in) throw hvi::parameter_error("restart", "parameter restart = '" + o.restart + "': cannot open the file");
      std::string line;
      std::getline(in, line);
      o.parse_scene_line(line);
    } else {
      for (const auto* opt : {flyer_opt, target_opt, velocity_opt})
        if (opt->count() == 0) {
          const std::string name = opt->get_name().substr(2);
          throw hvi::parameter_error(name, "parameter " + name + " is required (unless --restart)");
        }
    }
    hvi::require_in("", "velocity", o.velocity, 1.0, 20000.0);
    hvi::require_in("", "snapshot-every", static_cast<double>(o.snapshot_every), 0.0, 1e12);
    hvi::require_in("", "checkpoint-every", static_cast<double>(o.checkpoint_every), 0.0, 1e12);
    hvi::require_in("", "end-step", static_cast<double>(o.end_step), 0.0, 1e12);
    if (o.checkpoint_every > 0 && o.checkpoint_dir.empty())
      throw hvi::parameter_error("checkpoint-dir", "parameter checkpoint-dir is required with --checkpoint-every");
    hvi::scene::flyer_plate_config cfg;
    cfg.velocity = o.velocity;
    cfg.flyer_thickness = o.flyer_mm * 1e-3;
    cfg.target_thickness = o.target_mm * 1e-3;
    cfg.h = o.h_mm * 1e-3;
    cfg.validate();
    if (!o.checkpoint_dir.empty()) std::filesystem::create_directories(o.checkpoint_dir);
    if (!o.vtp_dir.empty()) std::filesystem::create_directories(o.vtp_dir);
    return hvi::cards::with_card(
        o.flyer,
        [&](const auto& fm_card) {
          return hvi::cards::with_card(
              o.target,
              [&](const auto& tm_card) {
                return o.hydro ? run(hvi::cards::as_hydro(fm_card), hvi::cards::as_hydro(tm_card), o, cfg)
                               : run(fm_card, tm_card, o, cfg);
              },
              "target");
        },
        "flyer");
  });
}
