#!/usr/bin/env bash
# The closure commands end to end: `suspension closure eval|fit|plot` and `suspension demo`.
#   commands_test.sh <suspension executable> <scratch directory>
# Checks the acceptance numbers, that fit recovers the model a table was drawn from, that
# every product exists (PNG signature when gnuplot is there), and that bad input fails
# with exit status 1 and a message naming the bad key and value.
set -euo pipefail
exe="$1"
work="$2"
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

if echo 'set terminal pngcairo' | gnuplot > /dev/null 2>&1; then
  for png in kd-fit.png all.png files.png demo/closure-fit.png demo/regularization.png; do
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
