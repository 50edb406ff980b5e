#!/usr/bin/env bash
# Peer in one run (issue 6, item 4): PySPH's examples/solid_mech/impact.py and
# hvi's examples/pysph_impact.cpp (the same scene, particle for particle), in
# turn on this machine, both with OpenMP, and the ratio of their costs per
# particle-step and per right-hand-side evaluation. bench/PYSPH.md records
# the results and what the two codes compute.
#
#   bench/pysph_compare.sh            # one PySPH run, one hvi run
#   RUNS=2 bench/pysph_compare.sh     # alternate PySPH, hvi twice
#
# hvi runs the example's artificial stress (eps 0.3, n 4) with its symmetric
# pair loop (the default of pysph_impact) and the integrator INTEGRATOR
# (leapfrog: one right-hand-side evaluation per step; PySPH's EPEC makes
# two); each run also times hvi's other integrator (the midpoint rule, two
# evaluations per step like EPEC), hvi's gather pair loop, and a copy of the example without its artificial stress (the
# two MonaghanArtificialStress equations removed and wdeltap = -1, which
# switches the term off in MomentumEquationWithStress) against hvi with
# --artificial-stress 0; NO_ART_STRESS=0 skips that pair.
#
# Environment: THREADS (2), RUNS (1), NO_ART_STRESS (1), INTEGRATOR
# (leapfrog or midpoint), BUILD
# (<repo>/build-pysph), PYTHON (/usr/bin/python3, which must import pysph:
# apt-get install python3-pysph).
# A manual benchmark, not part of CI (a PySPH run takes about a minute, its
# first run another half minute to compile its Cython extensions, cached in
# ~/.pysph).
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${BUILD:-$ROOT/build-pysph}
THREADS=${THREADS:-2}
RUNS=${RUNS:-1}
NO_ART_STRESS=${NO_ART_STRESS:-1}
INTEGRATOR=${INTEGRATOR:-leapfrog}
PYTHON=${PYTHON:-/usr/bin/python3}
TF=2e-7      # PySPH --tf: 200 steps of its fixed dt = 1 ns
STEPS=200

NPROC=$(nproc --all)  # before OMP_NUM_THREADS is set: nproc honours it
export OMP_NUM_THREADS=$THREADS OMP_WAIT_POLICY=PASSIVE

IMPACT=$("$PYTHON" -c 'import os, pysph; print(os.path.join(os.path.dirname(pysph.__file__), "examples", "solid_mech", "impact.py"))') || {
  echo "pysph_compare: $PYTHON cannot import pysph (apt-get install python3-pysph)" >&2
  exit 1
}
[ -f "$IMPACT" ] || { echo "pysph_compare: $IMPACT not found" >&2; exit 1; }
PYSPH_VERSION=$("$PYTHON" -c 'import pysph; print(pysph.__version__)')
# PySPH compiles and caches its generated extensions under $HOME/.pysph.
if [ ! -w "${HOME:-/nonexistent}" ]; then
  HOME=$(mktemp -d)
  export HOME
fi

WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

echo "== building hvi's pysph_impact (Release, $BUILD)" >&2
cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DHVI_BUILD_TESTS=OFF -DHVI_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$BUILD" --target pysph_impact -j2 >/dev/null
HVI="$BUILD/examples/pysph_impact"

echo "== checking that hvi's particles are PySPH's (positions bit for bit)" >&2
"$HVI" --steps 0 --positions "$WORK/hvi_positions.csv" --json >/dev/null
"$PYTHON" - "$IMPACT" "$WORK/hvi_positions.csv" <<'EOF'
import contextlib, io, os, sys
sys.path.insert(0, os.path.dirname(sys.argv[1]))
with contextlib.redirect_stdout(io.StringIO()):
    import impact
    ref = {'plate': impact.get_plate_particles(), 'projectile': impact.get_projectile_particles()}
got = {'plate': [], 'projectile': []}
with open(sys.argv[2]) as f:
    next(f)
    for line in f:
        b, x, y = line.strip().split(',')
        got[b].append((float(x), float(y)))
for b, pa in ref.items():
    want = list(zip(pa.x.tolist(), pa.y.tolist()))
    if want != got[b]:
        sys.exit(f"pysph_compare: hvi's {b} positions differ from PySPH's ({len(got[b])} against {len(want)} particles)")
print(f"positions identical: plate {len(got['plate'])}, projectile {len(got['projectile'])}", file=sys.stderr)
EOF

# The example without artificial stress (a copy in $WORK; the edits are checked).
"$PYTHON" - "$IMPACT" "$WORK/impact_no_art_stress.py" <<'EOF'
import sys
s = open(sys.argv[1]).read()
n0 = s.count("MonaghanArtificialStress(dest=")
s = "".join(l for l in s.splitlines(True) if "MonaghanArtificialStress(dest=" not in l)
n1 = s.count("pa.add_constant('wdeltap', wdeltap)")
s = s.replace("pa.add_constant('wdeltap', wdeltap)", "pa.add_constant('wdeltap', -1.0)")
if (n0, n1) != (2, 2):
    sys.exit(f"pysph_compare: impact.py is not the expected file ({n0} artificial-stress equations, {n1} wdeltap lines)")
open(sys.argv[2], "w").write(s)
EOF

run_pysph() {  # $1: tag, $2: script; prints: run_s steps evaluations particles
  local out="$WORK/pysph_out_$1"
  "$PYTHON" "$2" --openmp --disable-output --tf "$TF" -d "$out" >"$WORK/pysph_$1.log" 2>&1 || {
    cat "$WORK/pysph_$1.log" >&2
    echo "pysph_compare: PySPH failed" >&2
    exit 1
  }
  "$PYTHON" - "$WORK/pysph_$1.log" "$out/profile_info.csv" <<'EOF'
import csv, re, sys
log = open(sys.argv[1]).read()
run = float(re.search(r"Run took: ([0-9.eE+-]+) secs", log).group(1))
n = int(re.search(r"Total: (\d+)", log).group(1))
calls = {row['function']: int(row['calls']) for row in csv.DictReader(open(sys.argv[2]))}
steps = calls['Integrator.stage1']  # EPEC: one predictor stage per step
evals = calls['acceleration_eval_0'] + calls.get('Integrator.initial_acceleration', 0)
print(run, steps, evals, n)
EOF
}

{
  echo "machine: $NPROC CPUs, $(lscpu | sed -n 's/^Model name: *//p' | head -1); load: $(uptime | sed 's/.*load average: //')"
  echo "date: $(date -u +%Y-%m-%dT%H:%MZ); hvi commit: $(git -C "$ROOT" rev-parse --short HEAD)$(git -C "$ROOT" diff --quiet HEAD -- include examples || echo ' (+ local changes)')"
  echo "PySPH $PYSPH_VERSION ($IMPACT), OMP_NUM_THREADS=$OMP_NUM_THREADS OMP_WAIT_POLICY=$OMP_WAIT_POLICY; hvi integrator: $INTEGRATOR"
} | tee "$WORK/header"

best_p=""; best_h=""
for k in $(seq 1 "$RUNS"); do
  read -r p_s p_steps p_evals p_n < <(run_pysph "$k" "$IMPACT")
  # symmetric pair loop, artificial stress 0.3, integrator $INTEGRATOR
  h_json=$("$HVI" --steps "$STEPS" --threads "$THREADS" --integrator "$INTEGRATOR" --json)
  read -r h_s h_steps h_evals h_n h_rebuilds < <("$PYTHON" -c '
import json, sys
j = json.loads(sys.argv[1])
print(j["step_wall_s"], j["steps"], j["rhs_evaluations"], j["particles"], j["neighbour_rebuilds"])' "$h_json")
  if [ "$p_steps" != "$h_steps" ] || [ "$p_n" != "$h_n" ]; then
    echo "pysph_compare: PySPH ran $p_steps steps of $p_n particles, hvi $h_steps steps of $h_n" >&2
    exit 1
  fi
  "$PYTHON" - "$k" "$p_s" "$p_steps" "$p_evals" "$h_s" "$h_steps" "$h_evals" "$h_n" "$h_rebuilds" <<'EOF'
import sys
k = sys.argv[1]
p_s, p_steps, p_evals, h_s, h_steps, h_evals, n, rb = map(float, sys.argv[2:])
ps = n * p_steps
print(f"run {k}: PySPH {p_s:.3f} s ({p_steps:.0f} steps, {p_evals:.0f} evaluations, {n:.0f} particles): "
      f"{p_s / ps * 1e9:.0f} ns/particle-step, {p_s / (n * p_evals) * 1e9:.0f} ns/particle-evaluation")
print(f"run {k}: hvi   {h_s:.3f} s ({h_steps:.0f} steps, {h_evals:.0f} evaluations, {rb:.0f} neighbour rebuilds): "
      f"{h_s / ps * 1e9:.0f} ns/particle-step, {h_s / (n * h_evals) * 1e9:.0f} ns/particle-evaluation")
print(f"run {k}: hvi faster per particle-step: {p_s / h_s:.2f}x; "
      f"per right-hand-side evaluation: {(p_s / p_evals) / (h_s / h_evals):.2f}x")
EOF
  # hvi's other integrator (the midpoint rule: two evaluations per step, as PySPH's EPEC).
  if [ "$INTEGRATOR" = leapfrog ]; then OTHER=midpoint; else OTHER=leapfrog; fi
  m_json=$("$HVI" --steps "$STEPS" --threads "$THREADS" --integrator "$OTHER" --json)
  "$PYTHON" -c '
import json, sys
k, other = sys.argv[1], sys.argv[2]
p, pe, h = map(float, sys.argv[3:6])
j = json.loads(sys.argv[6])
m, me = j["step_wall_s"], j["rhs_evaluations"]
print(f"run {k}: hvi {other} integrator {m:.3f} s ({me:.0f} evaluations, {m / h:.2f}x the {sys.argv[7]} run): "
      f"hvi faster per particle-step {p / m:.2f}x, per right-hand-side evaluation {(p / pe) / (m / me):.2f}x")' \
    "$k" "$OTHER" "$p_s" "$p_evals" "$h_s" "$m_json" "$INTEGRATOR"
  # hvi's other pair loop (gather: each pair from both sides), same scene.
  g_s=$("$HVI" --steps "$STEPS" --threads "$THREADS" --integrator "$INTEGRATOR" --pair-loop gather --json | "$PYTHON" -c 'import json, sys; print(json.load(sys.stdin)["step_wall_s"])')
  "$PYTHON" -c '
import sys
k = sys.argv[1]
p, g, h = map(float, sys.argv[2:])
print(f"run {k}: hvi gather pair loop {g:.3f} s ({g / h:.2f}x the symmetric loop): hvi faster per particle-step {p / g:.2f}x")' \
    "$k" "$p_s" "$g_s" "$h_s"
  if [ "$NO_ART_STRESS" != 0 ]; then
    read -r q_s q_steps q_evals q_n < <(run_pysph "${k}_nas" "$WORK/impact_no_art_stress.py")
    n_s=$("$HVI" --steps "$STEPS" --threads "$THREADS" --integrator "$INTEGRATOR" --artificial-stress 0 --json | "$PYTHON" -c 'import json, sys; print(json.load(sys.stdin)["step_wall_s"])')
    "$PYTHON" -c '
import sys
k = sys.argv[1]
q, qe, p, h, he = map(float, sys.argv[2:])
print(f"run {k}: without artificial stress in both: PySPH {q:.3f} s ({100 * (1 - q / p):.0f}% less than with it), hvi {h:.3f} s: "
      f"hvi faster per particle-step {q / h:.2f}x, per right-hand-side evaluation {(q / qe) / (h / he):.2f}x")' \
      "$k" "$q_s" "$q_evals" "$p_s" "$n_s" "$h_evals"
  fi
  best_p=$("$PYTHON" -c 'import sys; a=[float(x) for x in sys.argv[1:] if x]; print(min(a))' $best_p "$p_s")
  best_h=$("$PYTHON" -c 'import sys; a=[float(x) for x in sys.argv[1:] if x]; print(min(a))' $best_h "$h_s")
  last_p_evals=$p_evals; last_h_evals=$h_evals
done
if [ "$RUNS" -gt 1 ]; then
  "$PYTHON" -c '
import sys
p, h, pe, he = map(float, sys.argv[1:])
print(f"best of runs: PySPH {p:.3f} s, hvi {h:.3f} s: hvi faster per particle-step {p / h:.2f}x, "
      f"per right-hand-side evaluation {(p / pe) / (h / he):.2f}x")' "$best_p" "$best_h" "$last_p_evals" "$last_h_evals"
fi
echo "load after: $(uptime | sed 's/.*load average: //')"
