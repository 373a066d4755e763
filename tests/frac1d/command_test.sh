#!/usr/bin/env bash
# The frac1d command: default run (every closure, table, PNGs, HDF5), a scene file, the
# convergence report (quick), and a bad scene (exit 1, message naming the key).
set -euo pipefail
frac1d="$1"; scenes="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"; cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

# closure_file MODEL C_STAR PATH: a fitted closure file in the closure format
closure_file() {
  printf 'model: %s\nparameters: {c_star: %s}\ndimension: 2D\nmu0: {value: 1.0, units: Pa s}\n' "$1" "$2" > "$3"
}

# a fitted closure file where the default run looks for them (--tables)
mkdir -p tables
closure_file maron-pierce 0.8 tables/test-fit-closure.yaml
"$frac1d" run -o default.h5 --tables "$work/tables" > default.log
for f in default.h5 default.txt default-history.png default-profiles.png; do
  [ -s "$f" ] || fail "default run did not write $f"
done
for closure in einstein maron-pierce krieger-dougherty test-fit-closure; do
  grep -q "^$closure " default.txt || fail "no $closure line in the table"
done
grep -q "CVODE BDF:" default.log || fail "no solver statistics printed"

# a closure that diverges below the default packing limit 0.6 (a fitted Krieger-Dougherty
# with c* = 0.56), given by --closure: its run packs at 0.95 c* instead of failing, and a
# closure given twice (the tables directory and --closure) runs once
closure_file krieger-dougherty 0.56 tables/low-cstar-closure.yaml
"$frac1d" run -o low.h5 --tables "$work/tables" --closure "$work/tables/low-cstar-closure.yaml" > low.log 2> low.err
grep -q "packs at 0.95 c\* = 0.532" low.err || fail "low c*: no note that the run packs at 0.95 c*"
[ "$(grep -c '^low-cstar-closure .*completed' low.txt)" -eq 1 ] || fail "low c*: the run did not complete exactly once"

"$frac1d" run "$scenes/nordgren.yaml" -o nordgren.h5 > nordgren.log
[ -s nordgren.h5 ] && [ -s nordgren-history.png ] || fail "scene run did not write its results"
grep -q "completed" nordgren.log || fail "the Nordgren scene did not complete"

"$frac1d" convergence --quick -o conv > conv.log
for f in work_precision.csv work_precision.txt work_precision.png; do
  [ -s "conv/$f" ] || fail "convergence did not write $f"
done
grep -q "observed order" conv/work_precision.txt || fail "no orders in the report"

sed 's/height: 20.0/height: -1.0/' "$scenes/nordgren.yaml" > bad.yaml
set +e
"$frac1d" run bad.yaml -o bad.h5 2> bad.err
status=$?
set -e
[ "$status" -eq 1 ] || fail "bad scene: exit status $status, expected 1"
grep -q "fracture.height" bad.err || fail "bad scene: the error does not name the key"
[ ! -e bad.h5 ] || fail "bad scene: a result file was written"
echo "frac1d command test passed"
