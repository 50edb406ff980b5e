// piekutowski: a 9.53 mm Al 2024-T4 sphere onto an Al 6061-T6 plate (thesis
// §5.2.2 after Piekutowski 1993), with the debris-cloud features measured in
// code (include/hvi/measure/debris_cloud.hpp) and normalised by 6.7 km/s.
//
//   piekutowski --thickness 0.8 --velocity 6680 --json
//
// Scene: 2D axisymmetric by default (x[0] along the shot line, x[1] = r);
// --geometry 3d runs a quarter model with symmetry planes y = 0 and z = 0.
// The plate's outer ring (the last two spacings) is held in both directions
// (clamped, as the thesis). Plate radius 40 mm by default: no wave from the
// clamped edge reaches the cloud before the snapshot (c t < 35 mm at 6.5 us);
// the thesis assumed 200 mm x 200 mm plates.
// Snapshot time: 6.5 us after impact for 0.8 mm at 6.68 km/s, 7.5 us for
// 2.225 mm at 6.64 km/s (the thesis' times), otherwise when the cloud's
// leading edge has travelled 40 mm beyond the plate's rear face.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "common.hpp"
#include "hvi/boundary/fixed_velocity.hpp"
#include "hvi/io/json.hpp"
#include "hvi/io/progress.hpp"
#include "hvi/io/snapshot.hpp"
#include "hvi/material/cards/cards.hpp"
#include "hvi/measure/debris_cloud.hpp"
#include "hvi/scene/shapes.hpp"
#include "hvi/solver/solver.hpp"

namespace {

struct options {
  // Scene (stored in checkpoints).
  double thickness_mm = 0.8, velocity = 6680.0, h_mm = 0.15, plate_radius_mm = 40.0, time_us = 0.0;
  std::string geometry = "axisymmetric";
  // Run control and output (taken from the command line, also on restart).
  std::string csv, snapshot_dir;
  hvi_examples::checkpoint_options ck;
  bool json = false, quiet = false;

  /// The scene part as the checkpoint's first line.
  std::string scene_line() const {
    std::ostringstream s;
    s.precision(17);
    s << "hvi-piekutowski-checkpoint thickness_mm=" << thickness_mm << " velocity=" << velocity << " h_mm=" << h_mm
      << " plate_radius_mm=" << plate_radius_mm << " time_us=" << time_us << " geometry=" << geometry << "\n";
    return s.str();
  }
  /// Reads the scene part back from the first line of the checkpoint.
  void read_scene() {
    hvi_examples::read_restart_scene(ck.restart, "hvi-piekutowski-checkpoint", "a piekutowski checkpoint",
                                     [&](const std::string& k, const std::string& v) {
                                       if (k == "thickness_mm") thickness_mm = std::stod(v);
                                       else if (k == "velocity") velocity = std::stod(v);
                                       else if (k == "h_mm") h_mm = std::stod(v);
                                       else if (k == "plate_radius_mm") plate_radius_mm = std::stod(v);
                                       else if (k == "time_us") time_us = std::stod(v);
                                       else if (k == "geometry") geometry = v;
                                       else return false;
                                       return true;
                                     });
  }
};

constexpr double sphere_diameter = 9.53e-3;
constexpr double v_norm = 6700.0;

template <class Geometry>
int run(const options& o) {
  using namespace hvi;
  constexpr int D = Geometry::dim;
  using M = cards::metal_sg;
  const double dx = o.h_mm * 1e-3, h = dx, t = o.thickness_mm * 1e-3, R = 0.5 * sphere_diameter;
  const double Rp = o.plate_radius_mm * 1e-3;
  body<D, M> proj("projectile", cards::al2024_t4()), plate("plate", cards::al6061_t6());
  vec<D> c = vec<D>::Zero(), v = vec<D>::Zero();
  c[0] = -R - 0.5 * dx;
  v[0] = o.velocity;
  scene::fill_sphere<Geometry>(proj, c, R, dx, v, h);
  scene::fill_plate<Geometry>(plate, 0.0, t, Rp, dx, h);
  sph_options so;
  if constexpr (D == 3) {
    // Quarter model: keep y > 0 and z > 0, mirror across y = 0 and z = 0.
    scene::keep_quarter(proj);
    scene::keep_quarter(plate);
    so.symmetry = {{1, 0.0}, {2, 0.0}};
  }
  boundary::fixed_velocity bc;
  for (std::size_t i : scene::outer_ring<Geometry>(plate, Rp - 2 * dx)) bc.hold(1, i, (1u << D) - 1);
  solver<policies<Geometry, kernel::cubic_bspline, boundary::fixed_velocity>, M, M> s(so, std::move(proj),
                                                                                      std::move(plate), bc);
  // Snapshot time.
  double t_end = o.time_us * 1e-6;
  if (t_end <= 0) {
    if (std::abs(o.thickness_mm - 0.8) < 1e-9 && std::abs(o.velocity - 6680.0) < 1.0) t_end = 6.5e-6;
    else if (std::abs(o.thickness_mm - 2.225) < 1e-9 && std::abs(o.velocity - 6640.0) < 1.0) t_end = 7.5e-6;
  }
  const bool until_front = t_end <= 0;
  const double t_guard = 40e-3 / (0.3 * o.velocity);  // the front moves at > 0.3 v0
  io::progress prog(std::cerr, until_front ? 40e-3 / o.velocity : t_end);
  prog.set_quiet(o.quiet);
  const auto wall0 = std::chrono::steady_clock::now();
  // Time is measured from first contact: the sphere starts half a spacing from the plate.
  auto debris = [&] {
    std::vector<measure::debris_particle> d;
    s.for_each_body([&](const auto& b, std::size_t k) {
      for (std::size_t i = 0; i < b.size(); ++i) {
        if (b.x[i][0] <= t || b.v[i][0] <= 0) continue;
        double r = 0, vr = 0;
        if constexpr (D == 2) r = b.x[i][1], vr = b.v[i][1];
        else {
          r = std::hypot(b.x[i][1], b.x[i][2]);
          vr = r > 0 ? (b.x[i][1] * b.v[i][1] + b.x[i][2] * b.v[i][2]) / r : 0.0;
        }
        d.push_back({b.x[i][0], r, b.v[i][0], vr, b.m[i], k == 0});
      }
    });
    return d;
  };
  // Restart: the state of a checkpoint replaces the freshly built one.
  if (!o.ck.restart.empty()) hvi_examples::load_restart_state(o.ck.restart, [&](std::istream& in) { s.load(in); });
  hvi_examples::checkpointer ck(o.ck, o.scene_line(), [&](std::ostream& out) { s.save(out); });
  const double energy0 = s.sum().energy();
  bool completed = false;
  while (true) {
    if (ck.should_stop(s.steps())) break;
    s.step();
    prog.update(s.steps(), s.time(), s.last_dt());
    ck.after_step(s.steps());
    if (!until_front && s.time() >= t_end) {
      completed = true;
      break;
    }
    if (until_front && s.steps() % 20 == 0) {
      double front = -1e9;
      for (const auto& p : debris()) front = std::max(front, p.z);
      if (front - t >= 40e-3) {
        completed = true;
        break;
      }
    }
    if (until_front && s.time() > t_guard) throw run_error("the debris cloud did not travel 40 mm within " + std::to_string(t_guard) + " s");
  }
  prog.finish(s.steps(), s.time());
  ck.at_end(s.steps());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const auto f = measure::measure_debris_features(debris(), 3.0 * h);
  if (!o.csv.empty()) io::write_snapshot_csv(o.csv, s);
  if (!o.snapshot_dir.empty()) {
    std::filesystem::create_directories(o.snapshot_dir);
    io::write_snapshot_vtp(std::filesystem::path(o.snapshot_dir) / "piekutowski_final.vtp", s);
  }
  io::json_object j;
  j.set("thickness_mm", o.thickness_mm).set("velocity_mps", o.velocity).set("h_mm", o.h_mm);
  j.set("geometry", o.geometry).set("plate_radius_mm", o.plate_radius_mm).set("time_us", s.time() * 1e6);
  j.set("v1_axial", f.v1_axial / v_norm).set("v2_axial", f.v2_axial / v_norm);
  j.set("v4_axial", f.v4_axial / v_norm).set("v910_radial", f.v910_radial / v_norm);
  j.set("v1_axial_mps", f.v1_axial).set("v2_axial_mps", f.v2_axial).set("v4_axial_mps", f.v4_axial);
  j.set("v910_radial_mps", f.v910_radial);
  j.set("z1_mm", f.z1 * 1e3).set("z2_mm", f.z2 * 1e3).set("z4_mm", f.z4 * 1e3).set("r910_mm", f.r910 * 1e3);
  j.set("z910_mm", f.z910 * 1e3);
  long n = 0;
  s.for_each_body([&](const auto& b, std::size_t) { n += static_cast<long>(b.size()); });
  j.set("particles", n).set("steps", s.steps()).set("wall_s", wall).set("completed", completed);
  j.set("neighbour_rebuilds", s.neighbour_rebuilds());
  // Energy budget of the run (or of the part since the restart), geometry's ring masses.
  j.set("energy_change_rel", (s.sum().energy() - energy0) / energy0);
  if (o.json) std::cout << j.str() << "\n";
  else
    std::cout << "v1 " << f.v1_axial / v_norm << "  v2 " << f.v2_axial / v_norm << "  v4 " << f.v4_axial / v_norm
              << "  v9/10 " << f.v910_radial / v_norm << "  (normalised by 6.7 km/s)\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Piekutowski debris cloud: 9.53 mm Al 2024-T4 sphere onto an Al 6061-T6 plate", "piekutowski"};
  options o;
  app.add_option("--thickness", o.thickness_mm, "plate thickness [mm]")->capture_default_str();
  app.add_option("--velocity", o.velocity, "impact speed [m/s]")->capture_default_str();
  app.add_option("--h", o.h_mm, "smoothing length = particle spacing [mm]")->capture_default_str();
  app.add_option("--geometry", o.geometry, "axisymmetric or 3d (quarter model)")->capture_default_str();
  app.add_option("--plate-radius", o.plate_radius_mm, "plate radius [mm]")->capture_default_str();
  app.add_option("--time", o.time_us, "snapshot time after impact [us] (default: see the program's header)");
  app.add_option("--csv", o.csv, "write the final particle state as CSV");
  app.add_option("--snapshot-dir", o.snapshot_dir, "write the final state as ParaView .vtp into this directory");
  o.ck.add_to(app);
  app.add_flag("--json", o.json, "print one JSON object on stdout");
  app.add_flag("--quiet", o.quiet, "no progress on stderr");
  return hvi_examples::run_program(app, argc, argv, [&] {
    if (!o.ck.restart.empty()) o.read_scene();
    o.ck.validate();
    hvi::require_in("", "thickness", o.thickness_mm, 0.01, 100.0);
    hvi::require_in("", "velocity", o.velocity, 1.0, 20000.0);
    hvi::require_in("", "h", o.h_mm, 0.005, 5.0);
    hvi::require_in("", "plate-radius", o.plate_radius_mm, 5.0, 1000.0);
    hvi::require_in("", "time", o.time_us, 0.0, 1000.0);
    if (o.thickness_mm < o.h_mm)
      throw hvi::parameter_error("h", "parameter h = " + hvi::detail::fmt(o.h_mm) +
                                          " mm is larger than the plate thickness " + hvi::detail::fmt(o.thickness_mm) +
                                          " mm: the plate needs at least one particle through its thickness");
    if (o.geometry == "axisymmetric") return run<hvi::geometry::axisymmetric>(o);
    if (o.geometry == "3d") return run<hvi::geometry::cartesian_3d>(o);
    throw hvi::parameter_error("geometry", "parameter geometry = '" + o.geometry + "' must be axisymmetric or 3d");
  });
}
