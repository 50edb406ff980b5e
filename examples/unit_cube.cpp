// unit_cube: the thesis' unit-cube tests (§6.3.4, Figs 6.8, 7.1, 7.2, 7.7,
// 7.9, 7.12) on one composite material point, without the SPH solver.
//
//   unit_cube --material DM1 --test in-plane-tension --json
//   unit_cube --material DM0 --test through-thickness-compression --csv dm0.csv --json
//   unit_cube --material DM2 --test in-plane-tension --set yield_stress_Pa=1.5e8 --json
//
// Loading: in-plane tension loads 22, in-plane shear 23, through-thickness
// shear 12, through-thickness compression 11 (material frame = global
// frame: 11 through thickness). The loaded component follows a constant
// engineering strain rate (--rate, 1/s): the true strain increment of a
// normal test is ln((1 + e_{n+1})/(1 + e_n)); a shear test is pure shear
// (no spin), gamma = 2 e_ij engineering. The other normal stresses are kept
// at zero by Newton iteration on the lateral normal strains (lateral
// contraction free), as the thesis' cubes with free lateral faces. The
// stress reported is the Cauchy stress of the loaded component, positive in
// the loading sense (tension for tension, compression for compression);
// strains likewise (compressive strain positive in the compression test).
//
// JSON (one line on stdout): peak_stress_Pa (largest stress magnitude on the
// path), strain_at_peak, initial_modulus_Pa (secant over the first 0.1%
// strain), final_stress_Pa, plus material, test, rate_per_s, max_strain,
// length_m, steps, settings, first_yield_stress_Pa / first_yield_strain
// (first step with plastic flow; null when none), failure_strain (first step
// with damage, null when none), max_epsbar_p, final_damage,
// max_lateral_residual_Pa.
#include <CLI/CLI.hpp>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "common.hpp"
#include "hvi/io/json.hpp"
#include "hvi/material/cards/composites.hpp"

using hvi::unit_cube_options;
using hvi::unit_cube_sample;


int main(int argc, char** argv) {
  CLI::App app{"Unit-cube test of a composite material point (thesis §6.3.4, ch. 7)", "unit_cube"};
  std::string material;
  unit_cube_options o;
  double max_strain = -1.0;
  double length_mm = 1.0;
  std::vector<std::string> sets;
  std::string csv;
  bool json = false;
  app.add_option("--material", material, "composite card: DM0 DM1 DM2 IM1 IM2 IM3 IM4 KFRP HB26T")->required();
  app.add_option("--test", o.test, "in-plane-tension | in-plane-compression | in-plane-shear | "
                                   "through-thickness-shear | through-thickness-compression")
      ->required()
      ->check(CLI::IsMember({"in-plane-tension", "in-plane-compression", "in-plane-shear", "through-thickness-shear",
                             "through-thickness-compression"}));
  app.add_option("--rate", o.rate, "engineering strain rate [1/s] (default 1000)");
  app.add_option("--max-strain", max_strain,
                 "end strain (default 0.04 in-plane tension and compression, 0.2 through-thickness compression, 0.6 shear)");
  app.add_option("--length", length_mm, "characteristic length of the softening model [mm] (default 1)");
  app.add_option("--steps", o.steps, "number of load steps (default 4000)");
  app.add_option("--set", sets, "override a card constant, NAME=VALUE (describe() keys, SI)");
  app.add_option("--csv", csv, "write the stress-strain path to this CSV file");
  app.add_flag("--json", json, "print one JSON object on stdout");
  return hvi_examples::run_program(app, argc, argv, [&] {
    hvi::require_positive("", "rate", o.rate);
    hvi::require_in("", "length", length_mm, 1e-6, 1e6);
    hvi::require_in("", "steps", static_cast<double>(o.steps), 10.0, 1e7);
    o.length = length_mm * 1e-3;
    if (max_strain < 0.0) {
      o.max_strain = o.test == "in-plane-tension" || o.test == "in-plane-compression"
                         ? 0.04
                         : (o.test == "through-thickness-compression" ? 0.2 : 0.6);
    } else {
      o.max_strain = hvi::require_in("", "max-strain", max_strain, 1e-6, 0.9);
    }
    hvi::io::json_object settings;
    return hvi::cards::with_composite_spec(material, [&](auto spec) {
      hvi_examples::apply_sets(spec, sets, settings);
      const auto m = hvi::cards::build(spec);
      double resid = 0.0;
      const auto path = hvi::run_unit_cube(m, o, resid);
      double peak = 0.0, at_peak = 0.0, E0 = 0.0;
      for (const auto& p : path) {
        if (std::abs(p.stress) > std::abs(peak)) peak = p.stress, at_peak = p.strain;
      }
      for (std::size_t i = 1; i < path.size(); ++i) {
        if (path[i].strain >= 0.001 - 1e-15) {
          const auto& a = path[i - 1];
          const auto& b = path[i];
          const double t = (0.001 - a.strain) / (b.strain - a.strain);
          E0 = (a.stress + t * (b.stress - a.stress)) / 0.001;
          break;
        }
      }
      hvi::io::json_object j;
      j.set("material", material).set("test", o.test).set("rate_per_s", o.rate).set("max_strain", o.max_strain);
      j.set("length_m", o.length).set("steps", o.steps).set("settings", settings);
      j.set("peak_stress_Pa", std::abs(peak)).set("strain_at_peak", at_peak).set("initial_modulus_Pa", E0);
      j.set("final_stress_Pa", path.back().stress);
      const unit_cube_sample* fy = nullptr;
      const unit_cube_sample* ff = nullptr;
      for (const auto& p : path) {
        if (!fy && p.epsbar > 0.0) fy = &p;
        if (!ff && p.damage > 0.0) ff = &p;
      }
      if (fy) j.set("first_yield_stress_Pa", fy->stress).set("first_yield_strain", fy->strain);
      else j.set("first_yield_stress_Pa", nullptr).set("first_yield_strain", nullptr);
      if (ff) j.set("failure_strain", ff->strain).set("stress_at_failure_Pa", (ff - 1)->stress);
      else j.set("failure_strain", nullptr).set("stress_at_failure_Pa", nullptr);
      j.set("max_epsbar_p", path.back().epsbar).set("final_damage", path.back().damage);
      j.set("duration_s", o.max_strain / o.rate).set("max_lateral_residual_Pa", resid);
      if (!csv.empty()) {
        std::ofstream f(csv);
        if (!f) throw hvi::parameter_error("csv", "parameter csv = '" + csv + "' cannot be opened for writing");
        f << "strain,stress_Pa,lateral_a,lateral_b,lateral_c,epsbar_p,damage,pressure_Pa\n";
        f.precision(10);
        for (const auto& p : path) {
          f << p.strain << ',' << p.stress << ',' << p.lat[0] << ',' << p.lat[1] << ',' << p.lat[2] << ','
            << p.epsbar << ',' << p.damage << ',' << p.pressure << '\n';
        }
      }
      if (json) {
        std::cout << j.str() << "\n";
      } else {
        std::cout << material << " " << o.test << ": peak " << std::abs(peak) / 1e6 << " MPa at strain " << at_peak
                  << ", initial modulus " << E0 / 1e9 << " GPa, final " << path.back().stress / 1e6 << " MPa\n";
      }
      std::cerr << "unit_cube: " << material << " " << o.test << " done, " << o.steps
                << " steps, max lateral residual " << resid << " Pa\n";
      return 0;
    });
  });
}
