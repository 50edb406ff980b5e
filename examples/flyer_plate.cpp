// flyer_plate: 1D planar impact of a flyer plate onto a target plate, with
// the shocked state measured at the target's mid-thickness and the rear
// free-surface velocity, beside the exact Rankine–Hugoniot state.
//
//   flyer_plate --flyer Al6061-T6 --target Al6061-T6 --velocity 2000 --hydro --json
//   flyer_plate --flyer C45 --target Al6061-T6 --velocity 2000 --checkpoint-every 500 --checkpoint-dir ck
//   flyer_plate --restart ck/checkpoint_00001000.bin --csv fp.csv --json
//
// Measurement definitions: see include/hvi/scene/flyer_plate.hpp. The scene,
// loop and measurements are those of hvi::scene::run_flyer_plate
// (hvi::scene::flyer_plate_run, which also saves and loads the loop's state).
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
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "common.hpp"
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
  std::string csv, vtp_dir;
  long snapshot_every = 0;
  hvi_examples::checkpoint_options ck;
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
  /// Reads the scene part back from the first line of the restart file.
  void read_scene() {
    hvi_examples::read_restart_scene(ck.restart, "hvi-flyer-plate-checkpoint", "a flyer_plate restart file",
                                     [&](const std::string& k, const std::string& v) {
                                       if (k == "flyer") flyer = v;
                                       else if (k == "target") target = v;
                                       else if (k == "velocity") velocity = std::stod(v);
                                       else if (k == "flyer_thickness_mm") flyer_mm = std::stod(v);
                                       else if (k == "target_thickness_mm") target_mm = std::stod(v);
                                       else if (k == "h_mm") h_mm = std::stod(v);
                                       else if (k == "hydro") hydro = v == "1";
                                       else return false;
                                       return true;
                                     });
  }
};

/// The flyer-plate run of hvi::scene::run_flyer_plate (hvi::scene::flyer_plate_run),
/// with progress, snapshots, checkpoints, restart and --end-step.
template <class FM, class TM>
int run(const FM& fm, const TM& tm, const options& o, const hvi::scene::flyer_plate_config& cfg) {
  using namespace hvi;
  const auto wall0 = std::chrono::steady_clock::now();
  const auto exact = measure::impedance_match(fm.eos, tm.eos, o.velocity);
  // Exact free-surface velocity: shocked target state released isentropically.
  const double ufs_exact = measure::free_surface_velocity(tm.eos, exact);

  // Restart files: the scene line, then the run's state (flyer_plate_run::save).
  scene::flyer_plate_run fp(fm, tm, cfg);
  if (!o.ck.restart.empty()) hvi_examples::load_restart_state(o.ck.restart, [&](std::istream& in) { fp.load(in); });
  hvi_examples::checkpointer ck(o.ck, o.scene_line(), [&](std::ostream& out) { fp.save(out); });

  // End time for the ETA: the run stops about 1.5 target transits of the shock after impact.
  io::progress prog(std::cerr, 1.5 * cfg.target_thickness / exact.us_target, 2.0, fp.solver().time());
  prog.set_quiet(o.quiet);
  // Snapshot files are named by zero-padded step, so name order is step order.
  auto snap = [&](const auto& s) {
    char name[64];
    std::snprintf(name, sizeof name, "flyer_plate_%08ld", s.steps());
    const auto base = std::filesystem::path(o.vtp_dir) / name;
    io::write_snapshot_vtp(base.string() + ".vtp", s);
    io::write_snapshot_csv(base.string() + ".csv", s);
  };
  bool first = o.ck.restart.empty();  // a restart file is written after the first step
  const bool completed = fp.advance(o.ck.end_step, [&](const auto& s, bool last) {
    prog.update(s.steps(), s.time(), s.last_dt());
    if (!o.vtp_dir.empty() && (first || last || (o.snapshot_every > 0 && s.steps() % o.snapshot_every == 0))) snap(s);
    first = false;
    ck.after_step(s.steps());
  });
  prog.finish(fp.solver().steps(), fp.history().back().t);
  ck.at_end(fp.solver().steps());
  const auto r = fp.result();  // measurements null when stopped by --end-step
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
  if (o.ck.end_step > 0) j.set("completed", completed);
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
  o.ck.add_to(app);
  app.add_flag("--json", o.json, "print one JSON object on stdout");
  app.add_flag("--quiet", o.quiet, "no progress on stderr");

  return hvi_examples::run_program(app, argc, argv, [&] {
    if (!o.ck.restart.empty()) {
      o.read_scene();
    } else {
      for (const auto* opt : {flyer_opt, target_opt, velocity_opt})
        if (opt->count() == 0) {
          const std::string name = opt->get_name().substr(2);
          throw hvi::parameter_error(name, "parameter " + name + " is required (unless --restart)");
        }
    }
    hvi::require_in("", "velocity", o.velocity, 1.0, 20000.0);
    hvi::require_in("", "snapshot-every", static_cast<double>(o.snapshot_every), 0.0, 1e12);
    o.ck.validate();
    hvi::scene::flyer_plate_config cfg;
    cfg.velocity = o.velocity;
    cfg.flyer_thickness = o.flyer_mm * 1e-3;
    cfg.target_thickness = o.target_mm * 1e-3;
    cfg.h = o.h_mm * 1e-3;
    cfg.validate();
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
