#!/usr/bin/env bash
# Command-line checks of the example programs (run by .ci/run after the build):
# bad input exits 1 naming the parameter; restarted piekutowski, whipple_shield,
# lassig, flyer_plate, ifpi and pysph_impact runs equal the uninterrupted ones
# byte for byte; a restart file cut after its first line exits 1 naming
# restart; --json prints exactly one JSON line.
set -u
bin=${1:-build/examples}
fail=0
pass=0
expect_exit() {  # expected-status expected-substring command...
  local want=$1 text=$2; shift 2
  local out rc
  out=$("$@" 2>&1 >/dev/null); rc=$?
  if [ "$rc" -eq "$want" ] && grep -q -- "$text" <<<"$out"; then
    pass=$((pass + 1))
  else
    echo "FAIL: $* -> exit $rc (want $want), stderr: $out"; fail=$((fail + 1))
  fi
}
expect_exit 1 "parameter velocity" "$bin/lassig" --velocity -5
expect_exit 1 "parameter velocity" "$bin/lassig" --velocity nan
expect_exit 1 "parameter model" "$bin/lassig" --model DM9
expect_exit 1 "parameter dt-min" "$bin/lassig" --dt-min -1
expect_exit 1 "parameter h" "$bin/piekutowski" --h 0
expect_exit 1 "parameter thickness" "$bin/piekutowski" --thickness -1
expect_exit 1 "parameter geometry" "$bin/piekutowski" --geometry cone
expect_exit 1 "velocity" "$bin/flyer_plate" --flyer C45 --target Al6061-T6 --velocity nan
expect_exit 1 "velocity" "$bin/flyer_plate" --flyer C45 --target Al6061-T6 --velocity -5
expect_exit 1 "flyer" "$bin/flyer_plate" --flyer DM9 --target Al6061-T6 --velocity 1000
expect_exit 1 "velocity" "$bin/flyer_plate" --flyer C45 --target Al6061-T6 --velocity abc
expect_exit 1 "mb-gcm2" "$bin/ble" --model stuffed-whipple --velocity-kms 2 --angle-deg 0 --tw-cm 0.475 --rho-w 2.78 --rho-p 2.7 --standoff-cm 12 --sigma-ksi 47

# whipple_shield's scene file (--scene, TOML subset): bad keys and values exit 1 naming them.
tmp=$(mktemp -d)
printf 'diameterx = 5\n' >"$tmp/unknown.toml"
printf 'diameter = -5\n' >"$tmp/range.toml"
printf 'stuffing = "DM9"\n' >"$tmp/card.toml"
expect_exit 1 "diameterx" "$bin/whipple_shield" --scene "$tmp/unknown.toml"
expect_exit 1 "parameter diameter" "$bin/whipple_shield" --scene "$tmp/range.toml"
expect_exit 1 "parameter stuffing" "$bin/whipple_shield" --scene "$tmp/card.toml"
expect_exit 1 "scene" "$bin/whipple_shield" --scene "$tmp/missing.toml"
printf '# a scene\ndiameter = 5.0\nvelocity = 7000\nend-time = 0.05\n' >"$tmp/ok.toml"
out=$("$bin/whipple_shield" --scene "$tmp/ok.toml" --velocity 5000 --snapshot-dir "$tmp/snaps" --json --quiet 2>/dev/null)
if [ "$(printf '%s\n' "$out" | wc -l)" -eq 1 ] && printf '%s' "$out" | /usr/bin/python3 -c '
import json, sys
o = json.load(sys.stdin)
assert o["diameter_mm"] == 5.0 and o["velocity_mps"] == 5000.0, o  # file value, command line overrides
for k in ("bumper_perforated", "stuffing_perforated", "rear_wall_perforated"):
    assert isinstance(o[k], bool), k'; then pass=$((pass + 1)); else echo "FAIL: whipple_shield --scene: $out"; fail=$((fail + 1)); fi
expect_exit 1 "parameter expansion-gamma" "$bin/whipple_shield" --expansion-gamma ideal
expect_exit 1 "parameter projectile-strength-scale" "$bin/whipple_shield" --projectile-strength-scale 0
expect_exit 1 "parameter impactor-strength-scale" "$bin/lassig" --impactor-strength-scale 11
expect_exit 1 "pair-loop" "$bin/lassig" --pair-loop both
expect_exit 1 "energy-correction" "$bin/lassig" --energy-correction maybe
rm -rf "$tmp"

# --json: exactly one line on stdout, a JSON object with the documented keys.
out=$("$bin/flyer_plate" --flyer Al6061-T6 --target Al6061-T6 --velocity 1000 --hydro --json 2>/dev/null)
if [ "$(printf '%s\n' "$out" | wc -l)" -eq 1 ] && printf '%s' "$out" | /usr/bin/python3 -c '
import json, sys
o = json.load(sys.stdin)
for k in ("shocked_pressure_Pa", "particle_velocity_mps", "free_surface_velocity_mps"):
    assert isinstance(o[k], float), k
assert o["hydro"] is True'; then pass=$((pass + 1)); else echo "FAIL: flyer_plate --json output: $out"; fail=$((fail + 1)); fi

# lassig --json: one line with the keys issue 5 checks, perforated a JSON boolean.
out=$("$bin/lassig" --model DM2 --velocity 3100 --h 1 --radius 10 --end-time 5 --json --quiet 2>/dev/null)
if [ "$(printf '%s\n' "$out" | wc -l)" -eq 1 ] && printf '%s' "$out" | /usr/bin/python3 -c '
import json, sys
o = json.load(sys.stdin)
for k in ("v_res_mps", "v_peak_mps", "px_impactor_kgms", "rear_spall_mass_kg", "rear_bulge_mm", "wall_s"):
    assert isinstance(o[k], (int, float)), k
assert "v_front_mps" in o and isinstance(o["perforated"], bool), o
# the fastest particle: below the cap 1.5 v0 here, with its internal energy; the negative-e sum is <= 0
assert o["max_velocity_mps"] == 1.5 * 3100 and o["v_peak_at_cap"] is False, o
assert isinstance(o["v_peak_e_Jkg"], (int, float)) and o["negative_internal_energy_J"] <= 0, o
# no erosion by time step by default (dt_min 1e-15 s, no freezing); erosion by sound speed above 15 km/s
assert o["dt_min_s"] == 1e-15 and o["freeze_below_dt_min"] is False and o["erode_sound_speed_mps"] == 15000, o
# radius 10 mm: no grading (the default grades from 20 mm only where the radius exceeds it)
assert o["grade_from_mm"] == 0 and o["target_outer_spacing_mm"] == 1, o'; then
  pass=$((pass + 1)); else echo "FAIL: lassig --json output: $out"; fail=$((fail + 1)); fi
# lassig --dump-particle ROW: the JSON gains the material-point state of that CSV row (a DM1 target point
# here: rows after the impactor's); a row past the last particle is bad input, refused before the run.
out=$("$bin/lassig" --model DM1 --velocity 3100 --h 1 --radius 10 --end-time 0.5 --dump-particle 100 --json --quiet 2>/dev/null)
if [ "$(printf '%s\n' "$out" | wc -l)" -eq 1 ] && printf '%s' "$out" | /usr/bin/python3 -c '
import json, sys
o = json.load(sys.stdin)
q = o["particle_state"]
assert q["body"] == "target" and len(q["eps_d"]) == 6 and len(q["stress_Pa"]) == 6 and len(q["open"]) == 3, q
assert len(q["axes"]) == 9 and len(q["failure_fields"]) == 45 and q["solid_density_kgm3"] > 0, q'; then
  pass=$((pass + 1)); else echo "FAIL: lassig --dump-particle: $out"; fail=$((fail + 1)); fi
expect_exit 1 "parameter dump-particle = 99999999: not a particle row; valid 0.." "$bin/lassig" --model DM1 --velocity 3100 --h 1 --radius 10 --end-time 0.5 --dump-particle 99999999
expect_exit 1 "parameter dump-particle = -3: not a particle row" "$bin/lassig" --model DM1 --velocity 3100 --h 1 --radius 10 --end-time 0.5 --dump-particle -3
# The default radius (40 mm) is graded from 20 mm, coarser outside; --grade-from 0 is the uniform lattice.
out=$("$bin/lassig" --model DM2 --velocity 3100 --h 1 --end-time 0.5 --json --quiet 2>/dev/null)
out0=$("$bin/lassig" --model DM2 --velocity 3100 --h 1 --end-time 0.5 --grade-from 0 --json --quiet 2>/dev/null)
if printf '%s\n%s' "$out" "$out0" | /usr/bin/python3 -c '
import json, sys
g, u = (json.loads(l) for l in sys.stdin.read().splitlines())
assert g["grade_from_mm"] == 20 and g["target_outer_spacing_mm"] > 1 and g["particles"] < u["particles"], (g, u)
assert u["grade_from_mm"] == 0 and u["target_outer_spacing_mm"] == 1, u'; then
  pass=$((pass + 1)); else echo "FAIL: lassig grading: $out / $out0"; fail=$((fail + 1)); fi
expect_exit 1 "parameter grade-from = 50 is outside its valid range \[0, 40\]" "$bin/lassig" --grade-from 50
expect_exit 1 "parameter grade-max" "$bin/lassig" --grade-max 9
expect_exit 1 "parameter grade-growth" "$bin/lassig" --grade-growth 1
# --freeze-below-dt-min without --dt-min erodes at 1e-9 s x h / 0.15 mm.
out=$("$bin/lassig" --model DM2 --velocity 3100 --h 1 --radius 10 --end-time 1 --freeze-below-dt-min --json --quiet 2>/dev/null)
if printf '%s' "$out" | /usr/bin/python3 -c '
import json, sys
o = json.load(sys.stdin)
assert abs(o["dt_min_s"] - 1e-9 / 0.15) < 1e-21 and o["freeze_below_dt_min"] is True, o'; then
  pass=$((pass + 1)); else echo "FAIL: lassig --freeze-below-dt-min threshold: $out"; fail=$((fail + 1)); fi
# A threshold above every step stops the run with exit 2, naming the particle.
expect_exit 2 "particle" "$bin/lassig" --model DM2 --velocity 3100 --h 1 --radius 10 --end-time 5 --dt-min 1e-6 --quiet
# The energy guard: the plain midpoint step (no energy correction) creates 7e-4 of the impact energy in 100
# steps, so a 1e-6 bound stops it as failed; the default runs above pass the default bound of 1.
expect_exit 2 "energy balance lost" "$bin/lassig" --model DM2 --velocity 3100 --h 1 --radius 10 --end-time 5 --energy-correction false --max-energy-error 1e-6 --quiet
expect_exit 1 "parameter max-energy-error" "$bin/lassig" --max-energy-error 0
# Erosion by sound speed: its range, a bound inside the impact's own shock states refused (DM2 at
# 6591 m/s: the shocked target's wave speed is 10.8 km/s, so the floor is 1.25 x that), the bound and the
# shock speeds in the JSON.
expect_exit 1 "parameter erode-sound-speed" "$bin/lassig" --model DM2 --velocity 3100 --erode-sound-speed 500
expect_exit 1 "parameter erode-sound-speed = 12000 is outside its valid range \[13" "$bin/lassig" --model DM2 --velocity 6591 --erode-sound-speed 12000
out=$("$bin/lassig" --model DM2 --velocity 6591 --h 1 --radius 10 --end-time 1 --erode-sound-speed 15000 --json --quiet 2>/dev/null)
if printf '%s' "$out" | /usr/bin/python3 -c '
import json, sys
o = json.load(sys.stdin)
assert o["erode_sound_speed_mps"] == 15000 and 1.0e4 < o["impact_shock_sound_speed_target_mps"] < 1.2e4, o
assert o["impact_shock_sound_speed_impactor_mps"] > 5386, o'; then
  pass=$((pass + 1)); else echo "FAIL: lassig --erode-sound-speed: $out"; fail=$((fail + 1)); fi
# The default bound: 15 km/s, or 1.25 x the shock's sound speed where that is higher (DM2 at 8000 m/s:
# 12.3 km/s); "inf" turns erosion off.
out=$("$bin/lassig" --model DM2 --velocity 8000 --h 1 --radius 10 --end-time 0.2 --json --quiet 2>/dev/null)
out0=$("$bin/lassig" --model DM2 --velocity 3100 --h 1 --radius 10 --end-time 0.2 --erode-sound-speed inf --json --quiet 2>/dev/null)
if printf '%s\n%s' "$out" "$out0" | /usr/bin/python3 -c '
import json, sys
a, b = (json.loads(l) for l in sys.stdin.read().splitlines())
c = max(a["impact_shock_sound_speed_target_mps"], a["impact_shock_sound_speed_impactor_mps"])
assert c > 12000 and abs(a["erode_sound_speed_mps"] - 1.25 * c) < 1e-6 * c, a
assert b["erode_sound_speed_mps"] is None, b'; then
  pass=$((pass + 1)); else echo "FAIL: lassig default erosion bound: $out / $out0"; fail=$((fail + 1)); fi

# The validation report generator on a coarse, short set (seconds): it writes
# the report with every case and the must-show checks.
vtmp=$(mktemp -d)
if /usr/bin/python3 tests/validation/lassig_report.py --build-dir "$bin/.." --models DM2 KFRP --velocities 2052 6591 \
     --h 1.0 --radius 10 --end-time 3 --no-pictures --out "$vtmp" >/dev/null 2>"$vtmp/err" &&
   grep -q "KFRP" "$vtmp/report.md" && grep -q "6591" "$vtmp/results.csv"; then
  pass=$((pass + 1)); else echo "FAIL: lassig_report.py smoke run: $(tail -3 "$vtmp/err")"; fail=$((fail + 1)); fi
rm -rf "$vtmp"
# --picture-runs: each picture from a second run to the thesis' time (67 us at 6591 m/s) with
# lassig --run-to-end, which does not stop at stationarity; the picture table gives that time.
vtmp=$(mktemp -d)
if /usr/bin/python3 tests/validation/lassig_report.py --build-dir "$bin/.." --models DM2 --velocities 6591 \
     --h 1.0 --radius 10 --end-time 30 --picture-runs --out "$vtmp" >/dev/null 2>"$vtmp/err" &&
   /usr/bin/python3 -c '
import json, sys
d = sys.argv[1]
c = json.load(open(d + "/runs/DM2_v6591_t15mm.json"))["result"]
p = json.load(open(d + "/runs/DM2_v6591_t15mm_picture.json"))["result"]
assert c["stationary"] and c["time_us"] < 30 and not c["run_to_end"], c
assert p["run_to_end"] and abs(p["time_us"] - 67) < 0.1, p
assert "[t = 67.0 us](pictures/DM2_v6591_t15mm.png)" in open(d + "/report.md").read()' "$vtmp" &&
   test -s "$vtmp/pictures/DM2_v6591_t15mm.png"; then
  pass=$((pass + 1)); else echo "FAIL: lassig_report.py --picture-runs: $(tail -3 "$vtmp/err")"; fail=$((fail + 1)); fi
rm -rf "$vtmp"

# IFPI (composite material points inside the SPH solver): the first plateau of
# the witness plate lies between the UHMWPE's elastic (C11) and bulk-EOS
# impedance matches -- neither a pure fluid nor a pure elastic solid.
out=$("$bin/ifpi" --model DM2 --velocity 573 --h 0.1 --end-time 900 --json --quiet 2>/dev/null)
if printf '%s' "$out" | /usr/bin/python3 -c '
import json, sys
o = json.load(sys.stdin)
assert 1.1 * o["impedance_match_elastic_mps"] < o["first_plateau_mps"] < 0.9 * o["impedance_match_mps"], o'; then
  pass=$((pass + 1)); else echo "FAIL: ifpi first plateau outside its bounds: $out"; fail=$((fail + 1)); fi

# IFPI large jump (the compression reflected by the C45 base): it arrives
# when the card's own Hugoniot says, 2 Lp / Us1 after the breakout (within
# 15%: the first-order estimate ignores the faster reflected shock), far
# before the elastic C11 estimate. The thesis saw it near 4500 ns.
out=$("$bin/ifpi" --model DM2 --velocity 868 --h 0.1 --json --quiet 2>/dev/null)
if printf '%s' "$out" | /usr/bin/python3 -c '
import json, sys
o = json.load(sys.stdin)
assert abs(o["large_jump_ns"] / o["large_jump_eos_ns"] - 1) < 0.15, o
assert o["large_jump_ns"] < 0.6 * o["large_jump_elastic_ns"], o'; then
  pass=$((pass + 1)); else echo "FAIL: ifpi large jump not at the EOS shock round trip: $out"; fail=$((fail + 1)); fi

# Checkpoint and restart: A (straight to step 200) and B (stopped at 100, restarted) byte-identical.
tmp=$(mktemp -d)
"$bin/piekutowski" --thickness 0.8 --velocity 6680 --h 0.4 --end-step 200 --final-state "$tmp/A" --quiet >/dev/null
"$bin/piekutowski" --thickness 0.8 --velocity 6680 --h 0.4 --end-step 100 --checkpoint-every 100 --checkpoint-dir "$tmp/D" --quiet >/dev/null
"$bin/piekutowski" --restart "$tmp/D/checkpoint_00000100.bin" --end-step 200 --final-state "$tmp/B" --quiet >/dev/null
if cmp -s "$tmp/A" "$tmp/B" && ! cmp -s "$tmp/A" "$tmp/D/checkpoint_00000100.bin"; then
  pass=$((pass + 1))
else
  echo "FAIL: restarted piekutowski state differs from the uninterrupted run"; fail=$((fail + 1))
fi
head -n 1 "$tmp/A" >"$tmp/first_line.bin"
expect_exit 1 "parameter restart = .*unexpected end of file" "$bin/piekutowski" --restart "$tmp/first_line.bin"
rm -rf "$tmp"

# The same for whipple_shield (material-point stuffing, frozen particles, its own histories), KFRP scene.
tmp=$(mktemp -d)
"$bin/whipple_shield" --stuffing KFRP --end-step 200 --final-state "$tmp/A" --snapshot-dir "$tmp/snaps" --quiet >/dev/null
"$bin/whipple_shield" --stuffing KFRP --end-step 100 --checkpoint-every 100 --checkpoint-dir "$tmp/D" --snapshot-dir "$tmp/snaps" --quiet >/dev/null
"$bin/whipple_shield" --restart "$tmp/D/checkpoint_00000100.bin" --end-step 200 --final-state "$tmp/B" --snapshot-dir "$tmp/snaps" --quiet >/dev/null
if cmp -s "$tmp/A" "$tmp/B" && ! cmp -s "$tmp/A" "$tmp/D/checkpoint_00000100.bin" && grep -aq 'stuffing = "KFRP"' "$tmp/B"; then
  pass=$((pass + 1))
else
  echo "FAIL: restarted whipple_shield state differs from the uninterrupted run"; fail=$((fail + 1))
fi
# And for lassig (DM2 target, restarted after the convergence checks began, card override kept;
# the restart's --cfl is ignored: the scene, CFL factor included, is the file's).
la="--model DM2 --h 0.4 --radius 10 --thickness 5 --set yield_stress_Pa=2e8"
"$bin/lassig" $la --end-step 2000 --final-state "$tmp/LA" --quiet >/dev/null 2>&1
"$bin/lassig" $la --end-step 1000 --checkpoint-every 1000 --checkpoint-dir "$tmp/LD" --quiet >/dev/null 2>&1
"$bin/lassig" --restart "$tmp/LD/checkpoint_00001000.bin" --cfl 0.2 --end-step 2000 --final-state "$tmp/LB" --quiet >/dev/null 2>&1
if cmp -s "$tmp/LA" "$tmp/LB" && ! cmp -s "$tmp/LA" "$tmp/LD/checkpoint_00001000.bin"; then
  pass=$((pass + 1))
else
  echo "FAIL: restarted lassig state differs from the uninterrupted run"; fail=$((fail + 1))
fi
# The viscosity coefficients are scene too: a restart keeps the file's (its own --av-alpha is ignored),
# and they change the run.
lv="--model DM2 --h 0.8 --radius 10 --thickness 5 --av-alpha 2 --av-beta 3 --artificial-stress 0.3"
"$bin/lassig" $lv --end-step 600 --final-state "$tmp/LVA" --quiet >/dev/null
"$bin/lassig" $lv --end-step 300 --checkpoint-every 300 --checkpoint-dir "$tmp/LVD" --quiet >/dev/null
"$bin/lassig" --restart "$tmp/LVD/checkpoint_00000300.bin" --av-alpha 1 --end-step 600 --final-state "$tmp/LVB" --quiet >/dev/null
"$bin/lassig" --model DM2 --h 0.8 --radius 10 --thickness 5 --end-step 600 --final-state "$tmp/LVC" --quiet >/dev/null
if cmp -s "$tmp/LVA" "$tmp/LVB" && ! cmp -s "$tmp/LVA" "$tmp/LVC" && grep -aq 'av_alpha=2 av_beta=3 artificial_stress=0.2999' "$tmp/LVD/checkpoint_00000300.bin"; then
  pass=$((pass + 1))
else
  echo "FAIL: lassig --av-alpha/--av-beta/--artificial-stress: restart differs from the uninterrupted run, or the coefficients change nothing"; fail=$((fail + 1))
fi
# The same on a graded lattice: the restart file holds the grading (the restart's --grade-from is ignored).
lg="--model DM2 --h 0.8 --radius 30 --thickness 5 --grade-from 10"
"$bin/lassig" $lg --end-step 600 --final-state "$tmp/LGA" --quiet >/dev/null
"$bin/lassig" $lg --end-step 300 --checkpoint-every 300 --checkpoint-dir "$tmp/LGD" --quiet >/dev/null
"$bin/lassig" --restart "$tmp/LGD/checkpoint_00000300.bin" --grade-from 0 --end-step 600 --final-state "$tmp/LGB" --quiet >/dev/null
if cmp -s "$tmp/LGA" "$tmp/LGB" && ! cmp -s "$tmp/LGA" "$tmp/LGD/checkpoint_00000300.bin"; then
  pass=$((pass + 1))
else
  echo "FAIL: restarted graded lassig state differs from the uninterrupted run"; fail=$((fail + 1))
fi
expect_exit 1 "parameter restart" "$bin/lassig" --restart "$tmp/A"
head -n 1 "$tmp/LA" >"$tmp/lassig_first_line.bin"
expect_exit 1 "parameter restart = .*unexpected end of file" "$bin/lassig" --restart "$tmp/lassig_first_line.bin"
head -c 100 "$tmp/A" >"$tmp/truncated.bin"
expect_exit 1 "parameter restart" "$bin/whipple_shield" --restart "$tmp/truncated.bin"
printf 'not a checkpoint\n' >"$tmp/junk.bin"
expect_exit 1 "parameter restart" "$bin/whipple_shield" --restart "$tmp/junk.bin"
head -c 600 "$tmp/A" >"$tmp/cut_state.bin"   # the scene text whole, the binary state cut
expect_exit 1 "parameter restart" "$bin/whipple_shield" --restart "$tmp/cut_state.bin"
expect_exit 1 "parameter checkpoint-dir" "$bin/whipple_shield" --checkpoint-every 10
rm -rf "$tmp"

# Checkpoint and restart of flyer_plate (restarted between the shock's arrival
# at the mid gauge and at the rear surface), ifpi (after the breakout at the
# witness's rear, inside the plateau window) and pysph_impact (after the
# first neighbour build): final states byte-identical, reports equal but for
# the wall-clock keys.
same_report() {  # two JSON lines
  /usr/bin/python3 -c '
import json, sys
a, b = (json.loads(x) for x in sys.argv[1:3])
for k in ("wall_s", "step_wall_s", "particle_steps_per_s"):
    a.pop(k, None); b.pop(k, None)
sys.exit(0 if a == b else 1)' "$1" "$2" 2>/dev/null
}
tmp=$(mktemp -d)
fp="--flyer C45 --target Al6061-T6 --velocity 2000 --h 0.05"
ja=$("$bin/flyer_plate" $fp --end-step 600 --final-state "$tmp/FA" --json --quiet 2>/dev/null)
"$bin/flyer_plate" $fp --end-step 300 --checkpoint-every 300 --checkpoint-dir "$tmp/FD" --quiet >/dev/null
jb=$("$bin/flyer_plate" --restart "$tmp/FD/checkpoint_00000300.bin" --end-step 600 --final-state "$tmp/FB" --json --quiet 2>/dev/null)
jf=$("$bin/flyer_plate" $fp --json --quiet 2>/dev/null)
jr=$("$bin/flyer_plate" --restart "$tmp/FD/checkpoint_00000300.bin" --json --quiet 2>/dev/null)
if cmp -s "$tmp/FA" "$tmp/FB" && ! cmp -s "$tmp/FA" "$tmp/FD/checkpoint_00000300.bin" && same_report "$ja" "$jb" &&
  same_report "$jf" "$jr"; then
  pass=$((pass + 1))
else
  echo "FAIL: restarted flyer_plate state or report differs from the uninterrupted run: $jf / $jr"; fail=$((fail + 1))
fi
ifp="--model DM2 --velocity 573 --h 0.1 --end-time 900"
ja=$("$bin/ifpi" $ifp --end-step 500 --final-state "$tmp/IA" --json --quiet 2>/dev/null)
"$bin/ifpi" $ifp --end-step 250 --checkpoint-every 250 --checkpoint-dir "$tmp/ID" --quiet >/dev/null
jb=$("$bin/ifpi" --restart "$tmp/ID/checkpoint_00000250.bin" --end-step 500 --final-state "$tmp/IB" --json --quiet 2>/dev/null)
if cmp -s "$tmp/IA" "$tmp/IB" && ! cmp -s "$tmp/IA" "$tmp/ID/checkpoint_00000250.bin" && same_report "$ja" "$jb"; then
  pass=$((pass + 1))
else
  echo "FAIL: restarted ifpi state or report differs from the uninterrupted run: $ja / $jb"; fail=$((fail + 1))
fi
ja=$("$bin/pysph_impact" --pair-loop gather --end-step 20 --final-state "$tmp/PA" --json 2>/dev/null)
"$bin/pysph_impact" --pair-loop gather --end-step 10 --checkpoint-every 10 --checkpoint-dir "$tmp/PD" >/dev/null
jb=$("$bin/pysph_impact" --restart "$tmp/PD/checkpoint_00000010.bin" --end-step 20 --final-state "$tmp/PB" --json 2>/dev/null)
if cmp -s "$tmp/PA" "$tmp/PB" && ! cmp -s "$tmp/PA" "$tmp/PD/checkpoint_00000010.bin" && same_report "$ja" "$jb"; then
  pass=$((pass + 1))
else
  echo "FAIL: restarted pysph_impact state or report differs from the uninterrupted run: $ja / $jb"; fail=$((fail + 1))
fi
# pair_loop::symmetric: the same run twice on two threads is the same bit
# for bit, and a restart continues it bit for bit (the pair loop is part of
# the restart file's scene line).
ja=$(OMP_NUM_THREADS=2 "$bin/pysph_impact" --pair-loop symmetric --end-step 20 --final-state "$tmp/SA" --json 2>/dev/null)
OMP_NUM_THREADS=2 "$bin/pysph_impact" --pair-loop symmetric --end-step 20 --final-state "$tmp/SA2" >/dev/null 2>&1
OMP_NUM_THREADS=2 "$bin/pysph_impact" --pair-loop symmetric --end-step 10 --checkpoint-every 10 --checkpoint-dir "$tmp/SD" >/dev/null 2>&1
jb=$(OMP_NUM_THREADS=2 "$bin/pysph_impact" --restart "$tmp/SD/checkpoint_00000010.bin" --end-step 20 --final-state "$tmp/SB" --json 2>/dev/null)
if cmp -s "$tmp/SA" "$tmp/SA2" && cmp -s "$tmp/SA" "$tmp/SB" && ! cmp -s "$tmp/SA" "$tmp/PA" && same_report "$ja" "$jb"; then
  pass=$((pass + 1))
else
  echo "FAIL: pysph_impact --pair-loop symmetric is not reproducible on two threads, or its restart differs: $ja / $jb"; fail=$((fail + 1))
fi
# time_integrator::leapfrog: the restart file carries the rates the next
# step starts from, so a restart continues bit for bit (the integrator is
# part of the scene line), and the run differs from the midpoint rule's.
ja=$("$bin/pysph_impact" --integrator leapfrog --end-step 20 --final-state "$tmp/LA" --json 2>/dev/null)
"$bin/pysph_impact" --integrator leapfrog --end-step 10 --checkpoint-every 10 --checkpoint-dir "$tmp/LD" >/dev/null 2>&1
jb=$("$bin/pysph_impact" --restart "$tmp/LD/checkpoint_00000010.bin" --end-step 20 --final-state "$tmp/LB" --json 2>/dev/null)
if cmp -s "$tmp/LA" "$tmp/LB" && ! cmp -s "$tmp/LA" "$tmp/SA" && same_report "$ja" "$jb" &&
   printf '%s' "$jb" | grep -q '"integrator":"leapfrog"' && printf '%s' "$ja" | grep -q '"rhs_evaluations":21'; then
  pass=$((pass + 1))
else
  echo "FAIL: pysph_impact --integrator leapfrog restart differs from the uninterrupted run: $ja / $jb"; fail=$((fail + 1))
fi
expect_exit 1 "pair-loop" "$bin/pysph_impact" --pair-loop both
expect_exit 1 "integrator" "$bin/pysph_impact" --integrator euler
expect_exit 1 "integrator" "$bin/lassig" --model DM2 --velocity 3100 --integrator euler
expect_exit 1 "parameter cfl" "$bin/lassig" --model DM2 --velocity 3100 --cfl 0
expect_exit 1 "parameter av-alpha" "$bin/lassig" --model DM2 --velocity 3100 --av-alpha -1
expect_exit 1 "parameter av-beta" "$bin/lassig" --model DM2 --velocity 3100 --av-beta 21
expect_exit 1 "parameter artificial-stress" "$bin/lassig" --model DM2 --velocity 3100 --artificial-stress 2
expect_exit 1 "parameter restart" "$bin/flyer_plate" --restart "$tmp/IA"
expect_exit 1 "parameter restart" "$bin/ifpi" --restart "$tmp/FA"
expect_exit 1 "parameter restart" "$bin/pysph_impact" --restart "$tmp/IA"
for p in flyer_plate:FA ifpi:IA pysph_impact:PA; do  # restart files cut after their first line
  head -n 1 "$tmp/${p#*:}" >"$tmp/first_line.bin"
  expect_exit 1 "parameter restart = .*unexpected end of file" "$bin/${p%%:*}" --restart "$tmp/first_line.bin"
done
rm -rf "$tmp"
echo "cli: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
