#!/usr/bin/env bash
# `suspension run` (what users run: default sampling, profile, running analysis) against
# LAMMPS on the same channel, and the time split stepping vs sampling + analysis (README.md).
#
#   libsuspension/bench/run_vs_lammps.sh BUILD_DIR [REPEATS] [CASES] [THREADS] [STEPS]
#     BUILD_DIR  a build tree with bin/suspension and bin/pd_lammps_setup
#                (cmake --build BUILD_DIR --target suspension pd_lammps_setup)
#     REPEATS    runs per case, alternating (default 3)
#     CASES      "N:c[:method] ..." scene fluid_particles, concentration and method (default
#                "10000:0 10000:0.3"; method pd (default), sph (solid_boundary paper, the
#                default) or sph-noslip (solid_boundary: no-slip))
#     THREADS    thread counts (default "1 2"): our OpenMP threads (-j); LAMMPS: MPI ranks
#     STEPS      the timed difference of run lengths (default 2e7 / N particle-steps' worth)
#   BASE=DIR     optional: a second build (e.g. main before a change) timed the same way, in
#                the same rotation, so that before/after are measured side by side
#   EXTRA=TEXT   optional: scene lines added to BUILD_DIR's scenes only (not BASE's), e.g.
#                EXTRA="pair_kernel: cluster" (a key the base build may not know)
#
# Ours: the wall (and user+sys CPU) seconds of two whole `suspension run` processes, of 500
# and 500 + STEPS steps; their difference excludes set-up, the first sample and the result
# file's writing. Particle-steps = N x STEPS (the scene's N; for c > 0 the discs' ring
# particles move as well). The split: the same pair with `sample_interval` = the run's
# length ("stepping": no sample, profile or analysis inside the timed steps); sampling +
# analysis = default - stepping. LAMMPS: pd_lammps_setup's pure-fluid channel at the same N
# (LAMMPS has no rigid discs here, so c > 0 compares against its pure fluid), "Loop time".
# `plots: false` (the PNGs are drawn once at the end: outside the difference anyway).
# SPH cases (issue 14: SPH >= 0.5 of PD's particle-steps/s): no LAMMPS run; the lazy
# equilibration runs in both lengths (so the difference excludes it) and is reported
# separately from the long run's result file (/parameters/sph equilibration_steps and
# equilibration_wall_seconds: eq_rate = N x steps / s, eq_s); at the end SPH / PD, the
# ratio of the median rates of each SPH case to the PD case of the same N, c and threads.
set -euo pipefail
build="${1:?usage: $0 BUILD_DIR [REPEATS] [CASES] [THREADS] [STEPS]}"
repeats="${2:-3}"
cases="${3:-10000:0 10000:0.3}"
threads_list="${4:-1 2}"
steps_arg="${5:-}"
base="${BASE:-}"
lmp="${LMP:-/usr/bin/lmp}"
setup="$build/bin/pd_lammps_setup"
for tool in "$build/bin/suspension" "$setup" "$lmp" ${base:+"$base/bin/suspension"}; do
  [[ -x "$tool" ]] || { echo "missing executable: $tool" >&2; exit 1; }
done
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
short=500
source "$(dirname "${BASH_SOURCE[0]}")/lammps_side.sh"

now() { date +%s.%N; }

# scene FILE N C STEPS SAMPLE_INTERVAL(empty: default) METHOD(pd, sph, sph-noslip) [EXTRA lines]
scene() {
  { echo "method: ${6%%-*}"; echo "fluid_particles: $2"; echo "concentration: $3"; echo "steps: $4"
    echo "plots: false"; [[ -n "$5" ]] && echo "sample_interval: $5"
    [[ "$6" == sph-noslip ]] && echo "solid_boundary: no-slip"; [[ -n "${7:-}" ]] && echo "$7"; true; } > "$1"
}
# attribute NAME of /parameters/sph in the last long run's result file
sph_attribute() { h5dump -a "/parameters/sph/$1" "$work/l.h5" | sed -n 's/^ *(0): *//p' | head -1; }
# run_ours BIN SCENE THREADS -> "wall cpu"
run_ours() {
  local t0 t1 cpu
  t0=$(now)
  cpu=$( { /usr/bin/time -f "%U %S" "$1" run -q --force -j "$3" -o "$work/out.h5" "$2" > /dev/null 2> "$work/time.err"; } 2>&1; tail -1 "$work/time.err")
  t1=$(now)
  awk -v a="$t0" -v b="$t1" -v c="$cpu" 'BEGIN {split(c, u, " "); printf "%.4f %.4f\n", b - a, u[1] + u[2]}'
}
# pair BIN N C STEPS THREADS INTERVAL METHOD -> "wall cpu" of the difference of the two lengths
pair() {
  local long=$(( short + $4 )) s l extra=""
  [[ "$1" == "$build/bin/suspension" ]] && extra="${EXTRA:-}"
  scene "$work/s.yaml" "$2" "$3" "$short" "${6:+$short}" "$7" "$extra"
  scene "$work/l.yaml" "$2" "$3" "$long" "${6:+$long}" "$7" "$extra"
  s=$(run_ours "$1" "$work/s.yaml" "$5")
  l=$(run_ours "$1" "$work/l.yaml" "$5")
  cp "$work/out.h5" "$work/l.h5"
  awk -v s="$s" -v l="$l" 'BEGIN {split(s, a, " "); split(l, b, " "); printf "%.4f %.4f\n", b[1] - a[1], b[2] - a[2]}'
}

echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "# ours: $build${EXTRA:+ (scenes + '$EXTRA')}${base:+; base: $base}; difference of $short and $short+STEPS steps; rates in particle-steps/s"
printf "%-6s %-4s %-10s %-3s %-3s %-6s %11s %11s %6s %11s %11s %7s %11s %7s %-6s\n" N c method thr run side wall_rate cpu_rate samp% lammps_wall lammps_cpu ratio eq_rate eq_s load1
declare -A acc
sides=(ours)
[[ -n "$base" ]] && sides+=(base)
for case in $cases; do
  IFS=: read -r n c method <<< "$case"; method="${method:-pd}"
  steps="${steps_arg:-$(( 20000000 / n ))}"
  dir="$work/lmp$n"
  [[ -d "$dir" ]] || "$setup" "$n" "$steps" "$dir" > "$dir.setup"
  fluid=$(sed -n 's/^fluid=\([0-9]*\).*/\1/p' "$dir.setup")
  key="$n:$c:$method"
  for t in $threads_list; do
    for r in $(seq 1 "$repeats"); do
      lw=nan; lc=nan
      if [[ "$method" == pd ]]; then
        read -r lw lc <<< "$(run_lammps "$dir" "$t" "$fluid" "$steps")"
        acc["$key:$t:lammps"]+="$lw "
        acc["$key:$t:lammps_cpu"]+="$lc "
      fi
      for side in "${sides[@]}"; do
        bin="$build/bin/suspension"; [[ "$side" == base ]] && bin="$base/bin/suspension"
        read -r dw dc <<< "$(pair "$bin" "$n" "$c" "$steps" "$t" "" "$method")"
        eqr=-; eqs=-
        if [[ "$method" != pd ]]; then
          eqs=$(sph_attribute equilibration_wall_seconds)
          eqr=$(awk -v n="$n" -v k="$(sph_attribute equilibration_steps)" -v w="$eqs" 'BEGIN {printf "%.4e", n * k / w}')
          acc["$key:$t:${side}_eqr"]+="$eqr "
          acc["$key:$t:${side}_eqs"]+="$eqs "
        fi
        read -r sw sc <<< "$(pair "$bin" "$n" "$c" "$steps" "$t" 1 "$method")"
        rate=$(awk -v n="$n" -v s="$steps" -v w="$dw" 'BEGIN {printf "%.4e", n * s / w}')
        crate=$(awk -v n="$n" -v s="$steps" -v w="$dc" 'BEGIN {printf "%.4e", n * s / w}')
        # sampling + analysis as a share of the stepping, from CPU seconds (less noisy under load)
        samp=$(awk -v d="$dc" -v s="$sc" 'BEGIN {printf "%.1f", 100 * (d - s) / s}')
        ratio=$(awk -v a="$rate" -v b="$lw" 'BEGIN {printf "%.2f", a / b}')
        printf "%-6s %-4s %-10s %-3s %-3s %-6s %11s %11s %6s %11s %11s %7s %11s %7s %-6s\n" "$n" "$c" "$method" "$t" "$r" "$side" "$rate" "$crate" "$samp" "$lw" "$lc" "$ratio" "$eqr" "$eqs" "$(cut -d' ' -f1 /proc/loadavg)"
        acc["$key:$t:$side"]+="$rate "
        acc["$key:$t:${side}_cpu"]+="$crate "
        acc["$key:$t:${side}_samp"]+="$samp "
        acc["$key:$t:${side}_ratio"]+="$ratio "
      done
    done
  done
done
echo
echo "# medians (wall rate ratio = ours / LAMMPS per run, then the median; samp% = (default - stepping)/stepping, CPU s)"
printf "%-6s %-4s %-10s %-3s %-6s %11s %11s %6s %11s %11s %7s %11s %7s\n" N c method thr side wall_rate cpu_rate samp% lammps_wall lammps_cpu ratio eq_rate eq_s
# m KEY -> the median of acc[KEY] (nan if empty)
m() { [[ -n "${acc[$1]:-}" ]] || { echo nan; return; }; tr ' ' '\n' <<< "${acc[$1]}" | grep . | median; }
for case in $cases; do
  IFS=: read -r n c method <<< "$case"; method="${method:-pd}"
  key="$n:$c:$method"
  for t in $threads_list; do
    ml=$(m "$key:$t:lammps"); mlc=$(m "$key:$t:lammps_cpu")
    for side in "${sides[@]}"; do
      printf "%-6s %-4s %-10s %-3s %-6s %11.4e %11.4e %6.1f %11.4e %11.4e %7.2f %11.4e %7.2f\n" "$n" "$c" "$method" "$t" "$side" \
        "$(m "$key:$t:$side")" "$(m "$key:$t:${side}_cpu")" "$(m "$key:$t:${side}_samp")" "$ml" "$mlc" \
        "$(m "$key:$t:${side}_ratio")" "$(m "$key:$t:${side}_eqr")" "$(m "$key:$t:${side}_eqs")"
    done
  done
done
# SPH / PD: each SPH case's median rates over those of the PD case of the same N, c, threads
# (when that case was run too).
header=0
for case in $cases; do
  IFS=: read -r n c method <<< "$case"; method="${method:-pd}"
  [[ "$method" == pd ]] && continue
  for t in $threads_list; do
    for side in "${sides[@]}"; do
      pd_wall=$(m "$n:$c:pd:$t:$side"); [[ "$pd_wall" == nan ]] && continue
      [[ $header == 1 ]] || { echo; echo "# SPH / PD (ratio of the medians; the target of issue 14: >= 0.5)"
        printf "%-6s %-4s %-10s %-3s %-6s %9s %9s\n" N c method thr side wall cpu; header=1; }
      printf "%-6s %-4s %-10s %-3s %-6s %9.3f %9.3f\n" "$n" "$c" "$method" "$t" "$side" \
        "$(awk -v a="$(m "$n:$c:$method:$t:$side")" -v b="$pd_wall" 'BEGIN {print a / b}')" \
        "$(awk -v a="$(m "$n:$c:$method:$t:${side}_cpu")" -v b="$(m "$n:$c:pd:$t:${side}_cpu")" 'BEGIN {print a / b}')"
    done
  done
done
echo "# load after: $(cut -d' ' -f1-3 /proc/loadavg)"
