// whipple_shield: the Columbus-module stuffed Whipple shield of the thesis
// (chapter 12): a 6.0 mm Al 1100-O sphere at 6591 m/s onto a 2.5 mm
// Al 6061-T6 bumper, a Dyneema (DM1, DM2) or KFRP stuffing and a 4.75 mm
// Al 2024-T4 rear wall; 2D axisymmetric (x[0] = axial z, x[1] = r).
//
//   whipple_shield --json
//   whipple_shield --stuffing KFRP --snapshot-dir snaps --json
//   whipple_shield --scene my_shield.toml --json      (scene file: whipple_options.hpp)
//   whipple_shield --checkpoint-every 5000 --checkpoint-dir ck
//   whipple_shield --restart ck/checkpoint_00010000.bin
//
// Scene (all positions along the shot line z, t = 0 at first contact):
//  - projectile: sphere of --diameter (6.0 mm), Al 1100-O (Steinberg-Guinan),
//    its surface half a spacing in front of the bumper, moving at --velocity
//    (6591 m/s) along +z;
//  - bumper: --bumper-thickness (2.5 mm) Al 6061-T6, front face at z = 0,
//    radius --bumper-radius;
//  - stuffing: DM2 (default), DM1 (both 9.6 mm) or KFRP (5.7 mm), thickness
//    --stuffing-thickness, front face --stuffing-gap (70 mm) behind the
//    bumper's rear face, radius --radius; through-thickness axis (11) along z;
//  - rear wall: --wall-thickness (4.75 mm) Al 2024-T4, front face --wall-gap
//    (120 mm) behind the bumper's rear face, radius --radius.
//  Rims (the outermost two spacings of each layer): the metal walls are held
//  in both directions (clamped), the stuffing in z only (slip, as its
//  clamps). Maximum particle speed 10 km/s (sph_options::v_max, the thesis'
//  value); the capped kinetic energy is reported. The run ends at
//  --end-time (150 us = 0.15 ms, the thesis' run time).
//
// Numerics (sph_options; everything else is the library's default): cubic
// B-spline, Monaghan viscosity 1/2, h evolving with density, CFL 0.3,
// axisymmetric_form::conservative with energy_form::symmetric (--axisymmetric-
// form, --energy-form; with these two the semi-discrete scheme conserves
// axial momentum and total energy exactly), v_max = 10 km/s, and a minimum
// time step of --dt-min-fraction (0.3) x the undisturbed CFL step of the
// scene (at rest, no viscous term; 6.3 ns by default) with
// sph_options::freeze_below_dt_min: a particle whose own CFL step falls
// below it is frozen -- taken out of the dynamics (massless, at rest; its
// mass, kinetic and internal energy are accounted and reported) -- and the
// run goes on. Every EOS uses a constant Grueneisen coefficient below its
// reference density (--expansion-gamma constant; eos::expansion_gruneisen):
// with Autodyn's Gamma rho = const, hot debris expanded to a few percent of
// its solid density keeps several GPa and a sound speed of 1e5 m/s
// (tests/test_eos_cards.cpp). The thesis met collapsing time steps at this
// moment too (§12.3: DM1 and KFRP runs stopped at Autodyn's minimum time
// step; it lowered the minimum and went on).
//
// Why these forms (measured 2026-12-13 on the default DM2 scene, 150 us,
// energy change with the frozen particles' energy included; two runs side
// by side on the shared 2-core machine):
//   area-mass + per-particle (the earlier default)   +97%, rear wall not perforated
//   the same, isolated particles without hoop terms   +62%, rear wall perforated (1.2 g)
//   conservative + symmetric, same                     +1.1%, rear wall not perforated
// The area-mass form compresses and heats rings moving to the axis with no
// radial force acting on them (tests/test_axisymmetric.cpp, "two rings
// moving to the axis": +117% in 2 us); the conservative form's hoop force
// does the matching work. Its known defect is an inward drift in smooth
// compression near the axis, from its weighted artificial viscosity
// (solver.hpp, axisymmetric_form; test "the conservative form's drift in a
// smooth compression is its viscosity"). The earlier trial of the
// conservative form (+40%, 105505 velocity caps) failed on one lone stuffing
// particle near the axis that kept its hoop stress and was pumped to the
// cap, bouncing off the axis; isolated particles now get no cylindrical
// terms (geometry/axisymmetric.hpp).
// Frozen particles: 72 (0.245 g, 1.65 kJ = 25% of the impact energy),
// projectile and bumper debris that hits the stuffing's face at about 6 km/s
// and reaches a signal speed of 25 km/s (z = 72.4 mm, 1.4 rho0, h = 0.5 h0,
// t = 14.9 us). That energy leaves the run at the stuffing's face, so the
// stuffing is loaded by less than the full debris cloud: the flags below
// are for this model. A lower bound on h (tried: h >= h0/2) kept 60 of the
// 72 particles in the run, but the velocity cap then removed 7.4 kJ.
//
// Resolution (h = spacing, as Autodyn; per layer, each reduced slightly so
// that a whole number of spacings fills the thickness: the requested h is
// replaced by thickness / round(thickness / h)): projectile 0.3 mm (20
// particles across the diameter), bumper 0.3 mm (-> 0.3125 mm, 8 through),
// stuffing 0.6 mm (DM: 16 through; KFRP -> 0.57 mm, 10 through), wall 0.6 mm
// (-> 0.59375 mm, 8 through). The time step is set by the bumper (6.3 ns)
// at first, later by debris fragments flying away from the axis, whose h
// shrinks as sqrt(r0/r) (axisymmetric area rule at constant density): about
// 2 ns for most of the run, 72000 steps by default.
//
// RESOLUTION CHECK (this version): one step coarser in every layer
// (--h-projectile 0.375 --h-bumper 0.42 --h-stuffing 0.8 --h-wall 0.8,
// 2.6 min): DM2 keeps the flags, but the velocity cap removes 34.5 kJ
// (96 199 caps, 5x the impact energy) and the energy ends at -25%; KFRP keeps
// the flags and the energy (+0.3%, no caps), but its stuffing residual p_z
// is 2.30 kg m/s against 1.47. So the default layers are the coarsest
// tested that keep both the answer and the energy.
//
// Radii: the shield's layers are 100 mm (bumper) and 200 mm (stuffing and
// wall) in radius; the default run uses --bumper-radius 40 and --radius 50
// (3182 particles) to stay within 10 minutes. See RADIUS CHECK at the end
// of this comment.
//
// Measurements, from the particle states at the end (and every 10 us in the
// history arrays). Layers L = bumper, stuffing, rear wall with front face
// z_f(L), rear face z_r(L) (initial positions) and radius R_L. "Upstream
// material" of L = the particles of the projectile and of the layers up to
// and including L (material that can have passed L; the layers behind L
// were never in front of its rear face, so they are not counted although
// they may move forward behind it). "Through L" = z > z_r(L) and r < R_L
// (debris that flew around a layer's edge did not pass through it):
//  - <L>_residual_mass_kg, <L>_residual_px_kgms: mass and axial momentum
//    (sum m v_z; ring masses, so the full 3D values) of the upstream
//    material through L with v_z > 0. This includes a layer's own bulge
//    behind its rear face while it is still attached;
//  - <L>_primary_debris_mass_kg: the projectile and bumper part of it (the
//    primary debris cloud);
//  - <L>_peak_forward_mps: the largest v_z of the upstream material through
//    L (0 if none);
//  - <L>_peak_backward_mps: the largest -v_z of the particles of L itself
//    in front of its front face, z < z_f(L) (ejecta; 0 if none);
//  - <L>_detached_mass_kg: the part of the residual mass that is not
//    connected to the layer's clamped rim: fragments by friends-of-friends
//    (include/hvi/measure/fragments.hpp) over the upstream material with
//    linking length 1.5 h_L; the fragment holding the layer's held rim
//    particles is "attached" (the intact layer and its bulge), everything
//    else is detached (debris, plugs, spall, the layer's own fragments);
//  - <L>_perforated (the rule, the same for all three layers): the detached
//    residual mass is at least 1% of the projectile mass. For the rear wall
//    detached rear-face spall therefore counts as perforation (material
//    entering the module), a bulge that stays attached does not. For the
//    stuffing the detached mass includes its own fragments (the secondary
//    debris cloud of the thesis); whether primary debris got through is
//    stuffing_primary_debris_mass_kg;
//  - <L>_hole: the attached fragment holds no particle of L within 2 h_L of
//    the axis (a through-hole at the shot line), for information;
//  - capped_kinetic_energy_J (solver::capped_kinetic_energy()), frozen
//    particles/mass/kinetic/internal energy, energy_change_rel (total
//    energy at the end, the frozen particles' included, against the start),
//    particles per body, steps, time_us, wall_s, the spacings used,
//    expansion_gamma.
// Restart (--checkpoint-every N --checkpoint-dir D, --restart FILE,
// --end-step N, --final-state FILE): a restart file is the scene as
// scene-file text, this program's own state (energy at the start, snapshot
// and history bookkeeping) and solver::save; a restarted run reproduces the
// uninterrupted one byte for byte (tests/cli_checks.sh).
// With --snapshot-dir DIR, CSV particle snapshots (io::write_snapshot_csv)
// are written at 5, 20, 50, 100 us and at the end time, named
// whipple_t<us>us.csv; examples/plot_whipple.py draws them
// (examples/figures/whipple_shield_dm2.png is an earlier version's run).
//
// RADIUS CHECK (this version, partial): the DM2 scene at the shield's radii
// (--bumper-radius 100 --radius 200, 10742 particles) against the default
// (40/50 mm), residual p_z [kg m/s] computed from the CSV snapshots
// (upstream material through the layer, v_z > 0):
//                     t = 20 us       50 us
//   through bumper    0.706/0.705     0.099/0.104
//   through stuffing  0.205/0.205     1.108/1.149   (9.56/9.69 g)
// (default/full): within 5% to 50 us. The full-radius run was stopped at
// 93 us to free the shared machine (it needs about 50 CPU-min), so the
// rear-wall flag at full radius is not checked yet. (The previous version's
// check, area-mass form, was inconclusive: its full-radius energy grew 17.8x.)
//
// STUFFING COMPARISON, this version (default scene, 150 us; thesis
// §12.3-12.4: the rear wall is not perforated with any of the three
// stuffings):
//              bumper  stuffing               rear wall   energy   caps        frozen            wall
//   DM2        perf.   perf. (own fragments)  not perf.   +1.1%    12876/14 J  72 (0.245 g)      562 s
//   KFRP       perf.   perf. (own fragments)  not perf.   +0.3%    0           73 (0.259 g)      435 s
//   DM1        --      numerical runaway: 11 MJ removed by the velocity cap,
//                      176 frozen with -385 kJ of internal energy, "rear wall
//                      perforated" -- not a result.
//   DM2 (2026-12-13: von Mises inactive, in-plane kinking at 12 MPa;
//        tests/data/composite_design.md "DM2 after the Laessig runs")
//              perf.   perf. (own fragments)  not perf.   +0.19%   0           71 (0.259 g)      513 s
//   DM2 (2026-12-14: a cracked point carries the solid's stress on its
//        share of the plane; composite_design.md, last section)
//              perf.   perf. (own fragments)  not perf.   +1.16%   0           70 (0.258 g)      350 s
//   DM2 (2026-12-14: near the axis the cylindrical terms take the hoop
//        deviator drawn towards the radial one, solver::axis_hoop_deviator)
//              perf.   perf. (own fragments)  not perf.   +0.11%   0           68 (0.247 g)      416 s (1 thread)
// (wall: two runs side by side on the shared 2-core machine; the DM2 default alone on the idle machine: 8 min 22 s
// before the 2026-12-13 DM2 change; after it 513 s, 67 012 steps, beside other jobs; after the 2026-12-14
// change 350 s, 67 655 steps, mostly alone; after the axis change 416 s, 66 249 steps, one thread beside another
// single-threaded job. KFRP and DM1 were not re-run after the 2026-12-14 changes.) DM2 and KFRP
// agree with the thesis on every flag, with energy kept to about 1%. DM1's
// Chen-yield stuffing oscillates without bound, as in the Lassig scene and
// the material-point test (issue notes): its result is not physical.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "common.hpp"
#include "whipple_options.hpp"
#include "hvi/boundary/fixed_velocity.hpp"
#include "hvi/io/binary.hpp"
#include "hvi/io/json.hpp"
#include "hvi/io/progress.hpp"
#include "hvi/io/snapshot.hpp"
#include "hvi/io/svg.hpp"
#include "hvi/material/cards/cards.hpp"
#include "hvi/material/cards/composites.hpp"
#include "hvi/measure/fragments.hpp"
#include "hvi/scene/shapes.hpp"
#include "hvi/solver/solver.hpp"

namespace {

/// One layer of the shield: body index, faces, spacing, held rim particles.
struct layer {
  const char* name;
  std::size_t body;
  double z_front, z_rear, h, radius;
  std::vector<std::size_t> rim;
};

struct layer_measures {
  double residual_mass = 0, residual_px = 0, peak_forward = 0, peak_backward = 0, detached_mass = 0;
  double primary_mass = 0;
  bool perforated = false, hole = false;
};

/// A spacing that fills thickness t with a whole number (>= 1) of spacings, close to h.
double fit_spacing(double t, double h) { return t / static_cast<double>(std::max(1L, std::lround(t / h))); }

template <class S>
layer_measures measure_layer(const S& s, const layer& L, double m_proj, bool with_fragments) {
  layer_measures r;
  std::vector<hvi::vec<2>> x;
  std::vector<double> m;
  std::vector<char> behind;     // upstream residual particle (z > z_r, r < R_L, v_z > 0)
  std::vector<char> own_axis;   // particle of L within 2 h_L of the axis
  std::size_t rim_index = 0;    // index (in x) of a held rim particle of L
  s.for_each_body([&](const auto& b, std::size_t k) {
    if (k > L.body) return;
    for (std::size_t i = 0; i < b.size(); ++i) {
      const double z = b.x[i][0], vz = b.v[i][0];
      const bool through = z > L.z_rear && std::abs(b.x[i][1]) < L.radius;
      const bool res = through && vz > 0;
      if (res) {
        r.residual_mass += b.m[i];
        r.residual_px += b.m[i] * vz;
        if (k <= 1) r.primary_mass += b.m[i];
      }
      if (through) r.peak_forward = std::max(r.peak_forward, vz);
      if (k == L.body && z < L.z_front) r.peak_backward = std::max(r.peak_backward, -vz);
      if (with_fragments) {
        if (k == L.body && !L.rim.empty() && i == L.rim.front()) rim_index = x.size();
        x.push_back(b.x[i]);
        m.push_back(b.m[i]);
        behind.push_back(res);
        own_axis.push_back(k == L.body && std::abs(b.x[i][1]) < 2.0 * L.h);
      }
    }
  });
  if (with_fragments && !x.empty()) {
    const auto f = hvi::measure::find_fragments<2>(std::span<const hvi::vec<2>>(x), std::span<const double>(m),
                                                   1.5 * L.h);
    const auto attached = f.label[rim_index];
    r.hole = true;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (behind[i] && f.label[i] != attached) r.detached_mass += m[i];
      if (own_axis[i] && f.label[i] == attached) r.hole = false;
    }
    r.perforated = r.detached_mass >= 0.01 * m_proj;
  }
  return r;
}

template <class Stuffing>
int run(const Stuffing& stuffing_mat, const whipple::options& o) {
  using namespace hvi;
  using M = cards::metal_sg;
  const double mm = 1e-3;
  const double Rp = 0.5 * o.diameter_mm * mm, hp = o.h_projectile_mm * mm;
  const double tb = o.bumper_mm * mm, ts = o.stuffing_mm * mm, tw = o.wall_mm * mm;
  const double hb = fit_spacing(tb, o.h_bumper_mm * mm), hs = fit_spacing(ts, o.h_stuffing_mm * mm);
  const double hw = fit_spacing(tw, o.h_wall_mm * mm);
  const double Rb = o.bumper_radius_mm * mm, R = o.radius_mm * mm;
  const double zs = tb + o.stuffing_gap_mm * mm, zw = tb + o.wall_gap_mm * mm;

  const auto xg = o.expansion_gamma == "autodyn" ? eos::expansion_gruneisen::gamma_rho_constant
                                                  : eos::expansion_gruneisen::gamma_constant;
  auto with_expansion = [&](auto m) {
    if constexpr (requires { m.coupling; }) m.coupling.set_expansion(xg);
    else m.eos.set_expansion(xg);
    return m;
  };
  // --projectile-strength-scale: the Al 1100-O hardening constants are
  // unverified (cards/metals.hpp); K = 0.5 and 2 change no flag of the
  // coarse KFRP scene (tests/data/steinberg_al1100.md).
  body<2, M> proj("projectile",
                  with_expansion(cards::al1100_o_scaled(o.projectile_strength_scale, "projectile-strength-scale")));
  body<2, M> bumper("bumper", with_expansion(cards::al6061_t6()));
  body<2, Stuffing> stuff("stuffing", with_expansion(stuffing_mat));
  body<2, M> wall("rear_wall", with_expansion(cards::al2024_t4()));
  scene::fill_sphere<geometry::axisymmetric>(proj, vec<2>(-Rp - 0.5 * hp, 0), Rp, hp, vec<2>(o.velocity, 0), hp);
  scene::fill_plate<geometry::axisymmetric>(bumper, 0.0, tb, Rb, hb, hb);
  scene::fill_plate<geometry::axisymmetric>(stuff, zs, ts, R, hs, hs);
  scene::fill_plate<geometry::axisymmetric>(wall, zw, tw, R, hw, hw);
  double m_proj = 0;
  for (double m : proj.m) m_proj += m;
  std::vector<layer> layers{{"bumper", 1, 0.0, tb, hb, Rb, {}},
                            {"stuffing", 2, zs, zs + ts, hs, R, {}},
                            {"rear_wall", 3, zw, zw + tw, hw, R, {}}};
  layers[0].rim = scene::outer_ring<geometry::axisymmetric>(bumper, Rb - 2 * hb);
  layers[1].rim = scene::outer_ring<geometry::axisymmetric>(stuff, R - 2 * hs);
  layers[2].rim = scene::outer_ring<geometry::axisymmetric>(wall, R - 2 * hw);
  boundary::fixed_velocity bc;
  for (std::size_t i : layers[0].rim) bc.hold(1, i, 0b11);
  for (std::size_t i : layers[1].rim) bc.hold(2, i, 0b01);
  for (std::size_t i : layers[2].rim) bc.hold(3, i, 0b11);
  const std::size_t n_particles = proj.size() + bumper.size() + stuff.size() + wall.size();
  const std::size_t counts[4] = {proj.size(), bumper.size(), stuff.size(), wall.size()};

  sph_options so;
  so.v_max = 10000.0;
  so.energy = hvi_examples::energy_form_of(o.energy_form);
  so.axisymmetric = hvi_examples::axisymmetric_form_of(o.axisymmetric_form);
  using solver_type =
      solver<policies<geometry::axisymmetric, kernel::cubic_bspline, boundary::fixed_velocity>, M, M, Stuffing, M>;
  // The undisturbed CFL step (sound speeds of the scene at rest, no viscous term), from a probe copy.
  const double dt_ref = solver_type(so, proj, bumper, stuff, wall, bc).limit().dt;
  so.dt_min = o.dt_min_fraction * dt_ref;
  so.freeze_below_dt_min = !o.no_freeze;
  solver_type s(so, std::move(proj), std::move(bumper), std::move(stuff), std::move(wall), bc);
  const bool debug = std::getenv("WHIPPLE_DEBUG") != nullptr;

  const double t_end = o.end_time_us * 1e-6;
  std::vector<double> snap_times;
  if (!o.snapshot_dir.empty()) {
    std::filesystem::create_directories(o.snapshot_dir);
    for (double t_us : {5.0, 20.0, 50.0, 100.0})
      if (t_us * 1e-6 < t_end * (1 - 1e-9)) snap_times.push_back(t_us * 1e-6);
    snap_times.push_back(t_end);
  }
  auto write_snapshot = [&](double t_nominal) {
    char name[64];
    std::snprintf(name, sizeof name, "whipple_t%04.0fus.csv", t_nominal * 1e6);
    io::write_snapshot_csv(std::filesystem::path(o.snapshot_dir) / name, s);
    // The cross-section picture, the same window at every time.
    std::snprintf(name, sizeof name, "whipple_t%04.0fus.svg", t_nominal * 1e6);
    io::svg_options so_svg;
    char title[160];
    std::snprintf(title, sizeof title, "stuffed Whipple shield, %s stuffing, %.2f mm Al 1100-O at %.0f m/s: t = %.0f us",
                  o.stuffing.c_str(), o.diameter_mm, o.velocity, t_nominal * 1e6);
    so_svg.title = title;
    so_svg.lo0 = -2.0 * Rp - 5 * mm;
    so_svg.hi0 = zw + tw + 15 * mm;
    so_svg.hi1 = std::max(Rb, R) + 5 * mm;
    so_svg.lo1 = -so_svg.hi1;
    io::write_svg_cross_section(std::filesystem::path(o.snapshot_dir) / name, s,
                                {"projectile (Al 1100-O)", "bumper (Al 6061-T6)", "stuffing (" + o.stuffing + ")",
                                 "rear wall (Al 2024-T4)"},
                                so_svg);
  };
  std::vector<double> hist_t;
  std::vector<double> hist_px[3], hist_detached[3];
  auto record = [&] {
    hist_t.push_back(s.time() * 1e6);
    for (std::size_t l = 0; l < 3; ++l) {
      const auto r = measure_layer(s, layers[l], m_proj, true);
      hist_px[l].push_back(r.residual_px);
      hist_detached[l].push_back(r.detached_mass);
    }
  };

  io::progress prog(std::cerr, t_end);
  prog.set_quiet(o.quiet);
  double energy0 = s.sum().energy();
  const auto wall0 = std::chrono::steady_clock::now();
  std::uint64_t next_snap = 0;
  double next_record = 10e-6;
  // Restart files: the scene text, then this loop's own state (energy
  // budget, snapshot and history bookkeeping), then the solver's state.
  auto put_run_state = [&](std::ostream& out) {
    namespace b = io::bin;
    b::put(out, energy0);
    b::put(out, next_snap);
    b::put(out, next_record);
    b::put_vec(out, hist_t);
    for (std::size_t l = 0; l < 3; ++l) {
      b::put_vec(out, hist_px[l]);
      b::put_vec(out, hist_detached[l]);
    }
    s.save(out);
  };
  if (!o.ck.restart.empty()) {
    std::ifstream in(o.ck.restart, std::ios::binary);
    whipple::read_checkpoint_scene(in, o.ck.restart);
    namespace b = io::bin;
    try {
      b::get(in, energy0);
      b::get(in, next_snap);
      b::get(in, next_record);
      b::get_vec(in, hist_t);
      for (std::size_t l = 0; l < 3; ++l) {
        b::get_vec(in, hist_px[l]);
        b::get_vec(in, hist_detached[l]);
      }
      s.load(in);
    } catch (const std::exception& e) {
      throw parameter_error("restart", "parameter restart = '" + o.ck.restart + "': " + e.what());
    }
    if (in.peek() != std::char_traits<char>::eof())
      throw parameter_error("restart", "parameter restart = '" + o.ck.restart + "': trailing bytes after the state");
  }
  // The header the checkpointer writes first: tag, length, then the multi-line scene text.
  const std::string text = whipple::scene_text(o);
  hvi_examples::checkpointer ck(o.ck, std::string(whipple::checkpoint_tag) + " " + std::to_string(text.size()) + "\n" + text,
                                put_run_state);
  while (s.time() < t_end) {
    if (ck.should_stop(s.steps())) break;
    s.step();
    ck.after_step(s.steps());
    prog.update(s.steps(), s.time(), s.last_dt());
    if (debug && s.steps() % 500 == 0) {
      const auto lm = s.limit();
      std::cerr << "whipple_shield: t " << s.time() << " s, dt " << lm.dt << " s set by particle " << lm.particle
                << " of " << lm.body_name << ": c " << lm.c << " m/s, mu " << lm.mu << " m/s, h " << lm.h
                << " m, rho " << lm.rho << " kg/m^3, x (" << lm.x.transpose() << ") m\n";
    }
    while (next_snap < snap_times.size() && s.time() >= snap_times[next_snap] * (1 - 1e-12))
      write_snapshot(snap_times[next_snap++]);
    if (s.time() >= next_record && s.time() < t_end) {
      record();
      next_record += 10e-6;
    }
  }
  prog.finish(s.steps(), s.time());
  ck.at_end(s.steps());  // the last restart file and --final-state
  record();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  io::json_object j;
  j.set("stuffing", o.stuffing).set("diameter_mm", o.diameter_mm).set("velocity_mps", o.velocity);
  j.set("bumper_thickness_mm", o.bumper_mm).set("stuffing_thickness_mm", o.stuffing_mm);
  j.set("wall_thickness_mm", o.wall_mm).set("stuffing_gap_mm", o.stuffing_gap_mm).set("wall_gap_mm", o.wall_gap_mm);
  j.set("bumper_radius_mm", o.bumper_radius_mm).set("radius_mm", o.radius_mm);
  j.set("h_projectile_mm", hp / mm).set("h_bumper_mm", hb / mm).set("h_stuffing_mm", hs / mm);
  j.set("h_wall_mm", hw / mm).set("projectile_mass_kg", m_proj).set("expansion_gamma", o.expansion_gamma);
  j.set("projectile_strength_scale", o.projectile_strength_scale);
  j.set("energy_form", o.energy_form).set("axisymmetric_form", o.axisymmetric_form);
  j.set("time_us", s.time() * 1e6).set("end_time_us", o.end_time_us);
  std::vector<layer_measures> res;
  for (const auto& L : layers) {
    const auto r = measure_layer(s, L, m_proj, true);
    res.push_back(r);
    const std::string p = L.name;
    j.set(p + "_residual_mass_kg", r.residual_mass).set(p + "_residual_px_kgms", r.residual_px);
    j.set(p + "_peak_forward_mps", r.peak_forward).set(p + "_peak_backward_mps", r.peak_backward);
    j.set(p + "_primary_debris_mass_kg", r.primary_mass);
    j.set(p + "_detached_mass_kg", r.detached_mass).set(p + "_perforated", r.perforated).set(p + "_hole", r.hole);
  }
  j.set("capped_kinetic_energy_J", s.capped_kinetic_energy()).set("capped_count", s.capped_count());
  j.set("dt_reference_s", dt_ref).set("dt_min_s", so.dt_min);
  j.set("frozen_particles", s.frozen_count()).set("frozen_mass_kg", s.frozen_mass());
  j.set("frozen_kinetic_energy_J", s.frozen_kinetic_energy()).set("frozen_internal_energy_J", s.frozen_internal_energy());
  // Energy budget: what the particles hold now plus what frozen particles took out of the run.
  const double energy_end = s.scene_energy();
  j.set("energy_change_rel", (energy_end - energy0) / energy0);
  j.set("particles", static_cast<long>(n_particles));
  j.set("particles_projectile", static_cast<long>(counts[0])).set("particles_bumper", static_cast<long>(counts[1]));
  j.set("particles_stuffing", static_cast<long>(counts[2])).set("particles_rear_wall", static_cast<long>(counts[3]));
  j.set("steps", s.steps()).set("neighbour_rebuilds", s.neighbour_rebuilds()).set("wall_s", wall_s);
  j.set("history_t_us", hist_t);
  for (std::size_t l = 0; l < 3; ++l) {
    const std::string p = std::string("history_") + layers[l].name;
    j.set(p + "_residual_px_kgms", hist_px[l]).set(p + "_detached_mass_kg", hist_detached[l]);
  }
  if (o.json) {
    std::cout << j.str() << "\n";
  } else {
    std::cout << "stuffed Whipple shield, " << o.stuffing << " stuffing, " << o.diameter_mm << " mm Al 1100-O at "
              << o.velocity << " m/s, t = " << s.time() * 1e6 << " us (" << s.steps() << " steps, " << n_particles
              << " particles, " << wall_s << " s)\n";
    for (std::size_t l = 0; l < 3; ++l) {
      const auto& r = res[l];
      std::cout << "  " << layers[l].name << ": perforated " << (r.perforated ? "yes" : "no") << " (detached "
                << r.detached_mass * 1e3 << " g behind, hole " << (r.hole ? "yes" : "no") << "), residual "
                << r.residual_mass * 1e3 << " g, px " << r.residual_px << " kg m/s, peak forward "
                << r.peak_forward << " m/s, peak backward " << r.peak_backward << " m/s\n";
    }
    std::cout << "  projectile mass " << m_proj * 1e3 << " g, capped kinetic energy " << s.capped_kinetic_energy()
              << " J, frozen " << s.frozen_count() << " particles (" << s.frozen_mass() * 1e3 << " g, "
              << s.frozen_kinetic_energy() << " J), total energy change "
              << 100.0 * (energy_end - energy0) / energy0 << "% (frozen particles' energy included)\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Stuffed Whipple shield (thesis ch. 12): 6 mm Al 1100-O sphere onto bumper, stuffing, rear wall "
               "(2D axisymmetric)",
               "whipple_shield"};
  whipple::options o;
  whipple::add_options(app, o);
  return hvi_examples::run_program(app, argc, argv, [&] {
    if (!o.ck.restart.empty()) {
      std::ifstream in(o.ck.restart, std::ios::binary);
      if (!in) throw hvi::parameter_error("restart", "parameter restart = '" + o.ck.restart + "': cannot open the file");
      whipple::read_scene_text(whipple::read_checkpoint_scene(in, o.ck.restart), o);
    }
    whipple::validate(o);
    if (o.stuffing == "DM1") return run(hvi::cards::dm1(), o);
    if (o.stuffing == "KFRP") return run(hvi::cards::kfrp(), o);
    return run(hvi::cards::dm2(), o);
  });
}
