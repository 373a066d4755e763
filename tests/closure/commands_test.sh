#!/usr/bin/env bash
# The closure commands end to end: `suspension closure eval|fit|plot` and `suspension demo`.
#   commands_test.sh <suspension executable> <scratch directory> [<frac1d executable>]
# Checks the acceptance numbers, that fit recovers the model a table was drawn from, that
# every product exists (PNG signature when gnuplot is there), and that bad input fails
# with exit status 1 and a message naming the bad key and value.
set -euo pipefail
exe="$1"
work="$2"
frac1d="${3:-}"
rm -rf "$work"
mkdir -p "$work"
cd "$work"
failures=0
fail() { echo "FAILED: $*" >&2; failures=$((failures + 1)); }
expect_in() {  # expect_in <text> <pattern> <what>
  grep -q -- "$2" <<<"$1" || fail "$3: '$2' not in output:"$'\n'"$1"
}
expect_error() {  # expect_error <pattern> <args...>: exit status 1, message matching pattern
  local pattern="$1"
  shift
  local out status=0
  out=$("$exe" "$@" 2>&1) || status=$?
  [[ $status -eq 1 ]] || fail "'$*' exited with $status, expected 1"
  grep -q -- "$pattern" <<<"$out" || fail "'$*': message '$out' does not match '$pattern'"
}
is_png() { [[ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" == "89504e470d0a1a0a" ]]; }

# eval: the issue's numbers, 10 significant digits
out=$("$exe" closure eval maron-pierce --c-star 0.77 -c 0.3)
expect_in "$out" "^0.3,2.684019919,11.42136136$" "eval maron-pierce"
out=$("$exe" closure eval maron-pierce --c-star 0.77 --cap 0.7 -c 0.9)
expect_in "$out" "regularised above c_cap = 0.7" "eval --cap header"
expect_in "$out" "^0.9,812.4285714,3457.142857$" "eval --cap tangent value"
out=$("$exe" closure eval einstein --dimension 3D -c 0.1)
expect_in "$out" "^0.1,1.25,2.5$" "eval einstein 3D"
out=$("$exe" closure eval krieger-dougherty --c-star 0.67)   # default range 0..0.6
[[ $(grep -c '^0\.[0-9]*,' <<<"$out") -eq 12 ]] || fail "default range: expected 12 rows:"$'\n'"$out"
"$exe" closure eval mooney --c-star 0.99 -c 0.1,0.2 -o eval.csv > /dev/null
[[ -s eval.csv ]] || fail "eval -o wrote no file"

expect_error "c = 0.8 is outside its domain" closure eval maron-pierce --c-star 0.77 -c 0.8
expect_error "key '--c-star'" closure eval maron-pierce -c 0.3
expect_error "is neither a file nor a model name" closure eval maron-peirce --c-star 0.77
expect_error "key 'c_cap'" closure eval maron-pierce --c-star 0.77 --cap 0.9

# fit: a table drawn from Krieger-Dougherty (c* = 0.67, A = 2, 1 % noise), with a header
cat > kd.csv <<'CSV'
# krieger-dougherty c* = 0.67, A = 2, plus 1 % Gaussian noise (python random.seed(4))
c,mu_r,sigma
0,1,0
0.05,1.10997,0.01110
0.1,1.24762,0.01242
0.15,1.39794,0.01404
0.2,1.61383,0.01608
0.25,1.88708,0.01870
0.3,2.22501,0.02216
0.35,2.73383,0.02692
0.4,3.35005,0.03380
0.45,4.45027,0.04447
0.5,6.23828,0.06283
0.55,9.94079,0.10019
0.6,20.59253,0.20630
CSV
out=$("$exe" closure fit kd.csv -o kd-closure.yaml --plot kd-fit.png --bootstrap 200 --mu0 0.05)
expect_in "$out" "best: krieger-dougherty" "fit picks krieger-dougherty"
[[ -s kd-closure.yaml && -s kd-closure-fit.txt ]] || fail "fit: closure or report missing"
grep -q "^model: krieger-dougherty" kd-closure.yaml || fail "fit: closure file model"
grep -q "table: kd.csv" kd-closure.yaml || fail "fit: provenance table"
grep -q "value: 0.05" kd-closure.yaml || fail "fit: mu0"
# the fitted closure file evaluates, with mu_s and the propagated error
out=$("$exe" closure eval kd-closure.yaml -c 0.3)
expect_in "$out" "mu_s\[Pa s\],mu_r_stderr" "eval of a fitted file: columns"
c_star=$(awk '/^  c_star:/ {print $2}' kd-closure.yaml)
awk -v x="$c_star" 'BEGIN { exit !(x > 0.665 && x < 0.675) }' || fail "fit: c* = $c_star, expected 0.67 +- 0.005"
# --models, --fit-A, --criterion
out=$("$exe" closure fit kd.csv --models maron-pierce,mooney --fit-A --criterion bic --bootstrap 0 -o two.yaml)
expect_in "$out" "ranked by bic" "fit --criterion"
[[ $(grep -c "^[12]    " <<<"$out") -eq 2 ]] || fail "fit --models: expected two rows"$'\n'"$out"

printf "c,mu_r,sigma\n0.1,1.3,0.01\n0.2,abc,0.01\n" > bad-number.csv
expect_error "bad-number.csv: key .line 3, column 2.: value .abc." closure fit bad-number.csv
expect_error "does not exist" closure fit no-such-table.csv
expect_error "sigma\[1\]" closure fit <(printf '0.1,1.3,0.01\n0.2,1.8,-1\n0.3,2.7,0.01\n')
printf 'model: maron-pierce\nparameters: {c_star: 1.5e}\nmu0: {value: 1, units: Pa s}\n' > bad.yaml
expect_error "bad.yaml: key 'parameters.c_star': value '1.5e'" closure eval bad.yaml

# plot: fits of all models, and given closure files
"$exe" closure plot kd.csv -o all.png > /dev/null
"$exe" closure plot kd.csv kd-closure.yaml two.yaml --log-y -o files.png > /dev/null

# plot --models: laws with parameters, bare laws without a table, closure files and tables
"$exe" closure plot --models kd-closure.yaml,eilers:c_star=0.6:A=2.5,thomas,boyer:mu2=0.8,kd.csv \
  --log-y --to 0.6 -o overlay.png > /dev/null
expect_error "key '--models': value 'boyr'" closure plot --models boyr -o x.png
expect_error "key 'c_star': value '<absent>' is required" closure plot --models maron-pierce -o x.png
expect_error "key 'A'" closure plot --models zarraga:A=2 -o x.png

# the laws of other codes, by name
out=$("$exe" closure eval boyer -c 0.3)
expect_in "$out" "^0.3,3.312777104," "eval boyer (default c* 0.585)"
out=$("$exe" closure eval thomas -c 0.3)
expect_in "$out" "^0.3,3.051645062," "eval thomas"
out=$("$exe" closure eval zarraga --c-star 0.62 -c 0.3)
expect_in "$out" "^0.3,3.604544631," "eval zarraga"

# where a closure holds: info, and eval's notes outside the valid range / on inconsistent fits
cat > ranged.yaml <<'YAML'
model: maron-pierce
parameters: {c_star: 0.77}
valid_range: [0.05, 0.6]
concentration_axis: effective
mu0: {value: 0.001, units: Pa s}
fit: {points: 12, dof: 11, chi2: 15.12, chi2_per_dof: 1.374, aic: 17.12, bic: 17.60,
      parameters: {c_star: {value: 0.77, stderr: 0.003, systematic: 0.012}}}
provenance: {table: hand-written, commit: none, date: 2026-01-01}
YAML
out=$("$exe" closure info ranged.yaml)
expect_in "$out" "^model: maron-pierce" "info model"
expect_in "$out" "c_star = 0.77 +- 0.003 (stat) +- 0.012 (syst)" "info errors"
expect_in "$out" "^dimension: 2D" "info dimension"
expect_in "$out" "^valid range: \[0.05, 0.6\] (from the file)" "info valid range"
expect_in "$out" "^concentration axis: effective" "info axis"
expect_in "$out" "provenance: table hand-written" "info provenance"
out=$("$exe" closure eval ranged.yaml -c 0.3,0.7 2>&1)
expect_in "$out" "1 of 2 concentrations lie outside the closure's valid range \[0.05, 0.6\]" "eval outside"
expect_in "$out" "^0.7,121," "eval outside still evaluates"
expect_in "$out" "fit statistics are inconsistent: fit.chi2_per_dof = 1.374" "eval inconsistent fit"
sed 's/stderr: 0.003/stderr: -5/' ranged.yaml > negative.yaml
expect_error "negative.yaml: key 'fit.parameters.c_star.stderr': value '-5' is out of range; allowed: \[0, inf)" \
  closure eval negative.yaml -c 0.3
sed 's/chi2_per_dof: 1.374/chi2_per_dof: 3/' ranged.yaml > contradicts.yaml
expect_error "key 'fit.chi2_per_dof': value '3' is inconsistent" closure info contradicts.yaml

# demo
# only the closure stages: the pd-campaign and frac1d stages take minutes and are the main job
out=$("$exe" demo -o demo --only closure-fit,regularization)
expect_in "$out" "demo done" "demo finishes"
expect_in "$out" "Maron-Pierce recovers c\*" "demo fit"
for f in synthetic-table.csv fit-report.txt closure.yaml; do
  [[ -s demo/$f ]] || fail "demo: $f missing"
done
grep -q "^model: maron-pierce" demo/closure.yaml || fail "demo: best closure is not maron-pierce"
"$exe" closure eval demo/closure.yaml -c 0.3 > /dev/null || fail "demo closure does not load"
out=$("$exe" demo --list)
expect_in "$out" "regularization" "demo --list"
expect_error "is not a demo stage" demo --only nothing -o demo2

# demo's frac1d stage: frac1d's default run as a library call with the closure files named
# (the shipped production closure; pd-campaign's fresh one when it ran): no frac1d process, so
# a copy of the suspension executable alone in a directory runs it.
mkdir -p alone
cp "$exe" alone/suspension
out=$(alone/suspension demo -o demo-frac1d --only frac1d)
expect_in "$out" "demo done" "demo --only frac1d finishes"
expect_in "$out" "frac1d closure file: .*/production-closure.yaml" "demo names the shipped closure"
for f in frac1d-demo.h5 frac1d-demo.txt; do
  [[ -s demo-frac1d/$f ]] || fail "demo: $f missing"
done
production=$(sed -n 's/^frac1d closure file: \(.*production-closure.yaml\)$/\1/p' <<<"$out")
if [[ -n "$frac1d" && -n "$production" ]]; then
  # the same runs as `frac1d run --closure <that file>`: the summary tables agree, wall times aside
  mkdir -p no-tables
  "$frac1d" run -o frac1d-run.h5 --tables no-tables --closure "$production" > frac1d-run.log
  # the wall-time column is the last but one (after it: c>valid %)
  strip_wall() { sed -E 's/ +[0-9.]+( +[0-9.e+-]+)$/\1/' "$1"; }
  diff <(strip_wall frac1d-run.txt) <(strip_wall demo-frac1d/frac1d-demo.txt) ||
    fail "demo's frac1d stage differs from frac1d run --closure $production"
fi

if echo 'set terminal pngcairo' | gnuplot > /dev/null 2>&1; then
  for png in kd-fit.png all.png files.png overlay.png demo/closure-fit.png demo/regularization.png \
             demo-frac1d/frac1d-demo-history.png demo-frac1d/frac1d-demo-profiles.png; do
    is_png "$png" || fail "$png is not a PNG"
  done
else
  echo "gnuplot/pngcairo not available: PNG checks skipped"
fi

if [[ $failures -ne 0 ]]; then
  echo "$failures command checks failed" >&2
  exit 1
fi
echo "all command checks passed"
