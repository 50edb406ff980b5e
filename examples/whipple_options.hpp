// The options of whipple_shield, shared by the program, its scene-file
// reader and the scene-file fuzz target (tests/fuzz/whipple_scene_fuzz.cpp).
//
// Scene files (--scene FILE): CLI11's config reader, a TOML subset. Each
// key is a long option name without the dashes, one per line:
//
//   # 8 mm at 7 km/s onto a KFRP-stuffed shield at full radius
//   diameter = 8.0
//   velocity = 7000
//   stuffing = "KFRP"
//   radius = 200
//
// Values are validated exactly like the command line (whipple::validate);
// an unknown key, a malformed line or a bad value is bad input (exit 1,
// naming the key); options given on the command line override the file.
#pragma once

#include <CLI/CLI.hpp>
#include <sstream>
#include <string>

#include "common.hpp"
#include "hvi/core/error.hpp"

namespace whipple {

/// Every scene and run option of whipple_shield (defaults: the default run).
struct options {
  std::string stuffing = "DM2", snapshot_dir = "whipple_shield_out", expansion_gamma = "constant";
  std::string energy_form = "symmetric", axisymmetric_form = "conservative";
  double diameter_mm = 6.0, velocity = 6591.0;
  double bumper_mm = 2.5, stuffing_mm = 9.6, wall_mm = 4.75;
  double stuffing_gap_mm = 70.0, wall_gap_mm = 120.0;
  double bumper_radius_mm = 40.0, radius_mm = 50.0;
  double h_projectile_mm = 0.3, h_bumper_mm = 0.3, h_stuffing_mm = 0.6, h_wall_mm = 0.6;
  double end_time_us = 150.0, dt_min_fraction = 0.3;
  double projectile_strength_scale = 1.0;
  bool json = false, quiet = false, no_freeze = false;
  // Run control (from the command line, also on restart; not part of the scene).
  hvi_examples::checkpoint_options ck;  ///< --checkpoint-every/-dir, --restart, --end-step, --final-state
  /// The --stuffing-thickness option (its default depends on --stuffing).
  CLI::Option* stuffing_thickness_option = nullptr;
};

/// Declares the options on `app` (all of them also as scene-file keys).
inline void add_options(CLI::App& app, options& o) {
  app.add_option("--diameter", o.diameter_mm, "projectile diameter [mm]")->capture_default_str();
  app.add_option("--velocity", o.velocity, "impact speed [m/s]")->capture_default_str();
  app.add_option("--stuffing", o.stuffing, "stuffing card: DM1, DM2 or KFRP")->capture_default_str();
  app.add_option("--bumper-thickness", o.bumper_mm, "Al 6061-T6 bumper thickness [mm]")->capture_default_str();
  o.stuffing_thickness_option = app.add_option("--stuffing-thickness", o.stuffing_mm,
                            "stuffing thickness [mm] (default 9.6 for DM1/DM2, 5.7 for KFRP)");
  app.add_option("--wall-thickness", o.wall_mm, "Al 2024-T4 rear wall thickness [mm]")->capture_default_str();
  app.add_option("--stuffing-gap", o.stuffing_gap_mm, "bumper rear face to stuffing front face [mm]")
      ->capture_default_str();
  app.add_option("--wall-gap", o.wall_gap_mm, "bumper rear face to rear wall front face [mm]")->capture_default_str();
  app.add_option("--bumper-radius", o.bumper_radius_mm, "bumper radius [mm] (the shield's: 100)")
      ->capture_default_str();
  app.add_option("--radius", o.radius_mm, "stuffing and rear wall radius [mm] (the shield's: 200)")
      ->capture_default_str();
  app.add_option("--h-projectile", o.h_projectile_mm, "projectile spacing = h [mm]")->capture_default_str();
  app.add_option("--h-bumper", o.h_bumper_mm, "bumper spacing [mm] (fitted to the thickness)")->capture_default_str();
  app.add_option("--h-stuffing", o.h_stuffing_mm, "stuffing spacing [mm] (fitted to the thickness)")
      ->capture_default_str();
  app.add_option("--h-wall", o.h_wall_mm, "rear wall spacing [mm] (fitted to the thickness)")->capture_default_str();
  app.add_option("--end-time", o.end_time_us, "end of the run after first contact [us]")->capture_default_str();
  app.add_option("--snapshot-dir", o.snapshot_dir,
                 "write pictures (SVG cross-sections) and CSV particle snapshots at 5, 20, 50, 100 us and the end "
                 "time into this directory (\"\": none)")
      ->capture_default_str();
  app.add_option("--dt-min-fraction", o.dt_min_fraction,
                 "minimum time step as a fraction of the undisturbed CFL step; a particle below it is frozen")
      ->capture_default_str();
  app.add_option("--expansion-gamma", o.expansion_gamma,
                 "Grueneisen coefficient of every EOS below its reference density: constant (Gamma = Gamma0) or "
                 "autodyn (Gamma rho = Gamma0 rho0, the thesis' equations)")
      ->capture_default_str();
  app.add_option("--energy-form", o.energy_form,
                 "energy equation: symmetric (default: the pair work split between the pair; with the conservative "
                 "axisymmetric form total energy is exact), own-stress (each side of a pair the work of its own stress; exact "
                 "too) or per-particle (each particle's own stress power, as Autodyn)")
      ->capture_default_str();
  app.add_option("--axisymmetric-form", o.axisymmetric_form,
                 "axisymmetric discretisation: conservative (default: momentum and energy exact) or area-mass "
                 "(hvi::axisymmetric_form)")
      ->capture_default_str();
  app.add_option("--projectile-strength-scale", o.projectile_strength_scale,
                 "factor on the Al 1100-O projectile's yield (Y0, Ymax, Y_p; sensitivity to its unverified "
                 "Steinberg-Guinan hardening constants), 0.1-10")
      ->capture_default_str();
  app.add_flag("--no-freeze", o.no_freeze, "stop the run (exit 2) instead of freezing particles below --dt-min");
  app.add_flag("--json", o.json, "print one JSON object on stdout");
  app.add_flag("--quiet", o.quiet, "no progress on stderr");
  o.ck.add_to(app);
  app.set_config("--scene", "", "TOML scene file: long option names without dashes as keys (key = value)")
      ->check(CLI::ExistingFile);
  app.allow_config_extras(CLI::config_extras_mode::error);
}

/// Validates every option (throws hvi::parameter_error naming it) and fills
/// the stuffing thickness default of the chosen card.
inline void validate(options& o) {
    using hvi::require_in;
    using hvi::detail::fmt;
    require_in("", "diameter", o.diameter_mm, 0.5, 50.0);
    require_in("", "velocity", o.velocity, 100.0, 15000.0);
    hvi_examples::require_one_of("stuffing", o.stuffing, {"DM1", "DM2", "KFRP"});
    hvi_examples::energy_form_of(o.energy_form);  // checks the name
    hvi_examples::require_one_of("axisymmetric-form", o.axisymmetric_form, {"area-mass", "conservative"});
    hvi_examples::require_one_of("expansion-gamma", o.expansion_gamma, {"constant", "autodyn"});
    if (o.stuffing_thickness_option == nullptr || o.stuffing_thickness_option->count() == 0) o.stuffing_mm = o.stuffing == "KFRP" ? 5.7 : 9.6;
    require_in("", "bumper-thickness", o.bumper_mm, 0.1, 100.0);
    require_in("", "stuffing-thickness", o.stuffing_mm, 0.1, 100.0);
    require_in("", "wall-thickness", o.wall_mm, 0.1, 100.0);
    require_in("", "stuffing-gap", o.stuffing_gap_mm, 0.0, 2000.0);
    require_in("", "wall-gap", o.wall_gap_mm, 0.0, 2000.0);
    if (o.wall_gap_mm < o.stuffing_gap_mm + o.stuffing_mm)
      throw hvi::parameter_error("wall-gap", "parameter wall-gap = " + fmt(o.wall_gap_mm) +
                                                 " mm puts the rear wall inside the stuffing: it must be at least "
                                                 "stuffing-gap + stuffing-thickness = " +
                                                 fmt(o.stuffing_gap_mm + o.stuffing_mm) + " mm");
    require_in("", "bumper-radius", o.bumper_radius_mm, 5.0, 1000.0);
    require_in("", "radius", o.radius_mm, 5.0, 1000.0);
    require_in("", "h-projectile", o.h_projectile_mm, 0.02, 0.5 * o.diameter_mm);
    require_in("", "h-bumper", o.h_bumper_mm, 0.02, o.bumper_mm);
    require_in("", "h-stuffing", o.h_stuffing_mm, 0.02, o.stuffing_mm);
    require_in("", "h-wall", o.h_wall_mm, 0.02, o.wall_mm);
    require_in("", "end-time", o.end_time_us, 0.01, 2000.0);
    require_in("", "dt-min-fraction", o.dt_min_fraction, 0.0, 0.9);
    require_in("", "projectile-strength-scale", o.projectile_strength_scale, 0.1, 10.0);
    o.ck.validate();
}

/// The scene part of `o` as scene-file text (the options that define the
/// run's physics, at full precision); restart files start with it.
inline std::string scene_text(const options& o) {
  std::ostringstream s;
  s.precision(17);
  s << "stuffing = \"" << o.stuffing << "\"\nexpansion-gamma = \"" << o.expansion_gamma << "\"\n";
  s << "energy-form = \"" << o.energy_form << "\"\naxisymmetric-form = \"" << o.axisymmetric_form << "\"\n";
  s << "diameter = " << o.diameter_mm << "\nvelocity = " << o.velocity << "\nbumper-thickness = " << o.bumper_mm
    << "\nstuffing-thickness = " << o.stuffing_mm << "\nwall-thickness = " << o.wall_mm
    << "\nstuffing-gap = " << o.stuffing_gap_mm << "\nwall-gap = " << o.wall_gap_mm
    << "\nbumper-radius = " << o.bumper_radius_mm << "\nradius = " << o.radius_mm
    << "\nh-projectile = " << o.h_projectile_mm << "\nh-bumper = " << o.h_bumper_mm
    << "\nh-stuffing = " << o.h_stuffing_mm << "\nh-wall = " << o.h_wall_mm << "\nend-time = " << o.end_time_us
    << "\ndt-min-fraction = " << o.dt_min_fraction
    << "\nprojectile-strength-scale = " << o.projectile_strength_scale << "\nno-freeze = " << (o.no_freeze ? "true" : "false") << "\n";
  return s.str();
}

/// Replaces the scene part of `o` by the one in `text` (scene_text's form),
/// validated; run-control options stay as they are.
inline void read_scene_text(const std::string& text, options& o) {
  CLI::App app{"restart", "whipple_shield"};
  options f;
  add_options(app, f);
  std::istringstream in(text);
  try {
    app.parse_from_stream(in);
  } catch (const CLI::Error& e) {
    throw hvi::parameter_error("restart", std::string("parameter restart: the file's scene is not readable: ") + e.what());
  }
  validate(f);
  f.json = o.json;
  f.quiet = o.quiet;
  f.snapshot_dir = o.snapshot_dir;
  f.ck = o.ck;
  f.stuffing_thickness_option = o.stuffing_thickness_option;
  o = f;
}

/// First line of a whipple_shield restart file; the scene text follows.
inline constexpr const char* checkpoint_tag = "hvi-whipple-checkpoint";

/// Reads the header of a restart file (tag, length, scene text) from `in`,
/// leaving it at the binary state. `path` names the file in errors.
inline std::string read_checkpoint_scene(std::istream& in, const std::string& path) {
  std::string tag;
  std::size_t n = 0;
  in >> tag >> n;
  if (!in || tag != checkpoint_tag || n > (1u << 20))
    throw hvi::parameter_error("restart", "parameter restart = '" + path + "' is not a whipple_shield restart file");
  in.get();  // the newline
  std::string text(n, '\0');
  if (!in.read(text.data(), static_cast<std::streamsize>(n)))
    throw hvi::parameter_error("restart", "parameter restart = '" + path + "' is truncated");
  return text;
}

}  // namespace whipple
