#!/usr/bin/env bash
# install_test.sh BUILD_DIR WORK_DIR CMAKE CC CXX SOURCE_DIR [CONFIG [PYTHON [FC]]]
# Installs BUILD_DIR into WORK_DIR/prefix, moves it to WORK_DIR/moved (relocatability), checks
# that only the targets a user can use are exported (closure, fortran, common), and builds
# and runs against the moved tree only: a CMake consumer, a pkg-config C consumer, the
# installed command, and frac1d built alone from its folder (cmake -S frac1d
# -DCMAKE_PREFIX_PATH=<prefix>: installed targets only), whose run must match the installed
# frac1d's; with PYTHON, the installed Python module `suspension` (pytest, test_python.py);
# with FC, a Fortran program built with exactly
#   gfortran prog.f90 $(pkg-config --cflags --libs suspension-fortran)
# SOURCE_DIR is tests/install of the source tree.
set -euo pipefail
build="$1" work="$2" cmake="$3" cc="$4" cxx="$5" here="$6" config="${7:-}" python="${8:-}" fc="${9:-}"
rm -rf "$work"
mkdir -p "$work"
cd "$work"
step() { echo "== $*"; }

step "cmake --install $build --prefix $work/prefix"
"$cmake" --install "$build" --prefix "$work/prefix" ${config:+--config "$config"} > install.log
mv "$work/prefix" "$work/moved"
prefix="$work/moved"
libdir=$(dirname "$(find "$prefix" -name 'libsuspension_closure.so' | head -1)")
[[ -n "$libdir" ]] || { echo "libsuspension_closure.so not installed" >&2; exit 1; }
for f in include/suspension/closure.h include/suspension/closure.hpp include/suspension/fit.hpp \
         include/suspension/closure_export.h include/suspension/common/error.hpp \
         include/suspension/common/hdf5.hpp include/suspension/common/yaml_reader.hpp \
         include/suspension/common/plot.hpp include/suspension/common/atomic_file.hpp \
         include/suspension/common/range.hpp include/suspension/common/temp_dir.hpp \
         include/suspension/core/error.hpp include/suspension/core/range.hpp \
         include/suspension/core/temp_dir.hpp include/suspension/io/hdf5.hpp \
         include/suspension/io/yaml_reader.hpp include/suspension/io/plot.hpp \
         include/suspension/io/atomic_file.hpp include/suspension/engine/parameter_table.hpp \
         include/suspension/engine/parameter_reader.hpp \
         include/suspension/version.hpp bin/suspension bin/frac1d; do
  [[ -e "$prefix/$f" ]] || { echo "not installed: $f" >&2; exit 1; }
done

# The installed header paths of the component `common` before issue 13 split it into core/
# and io/ still compile (forwarding headers): users' code includes them.
step "installed headers: the paths suspension/common/*.hpp compile (C++17)"
printf '#include <suspension/common/%s.hpp>\n' error range temp_dir atomic_file hdf5 plot yaml_reader \
  > common-paths.cpp
printf 'int main() { suspension::Error e("x"); return e.what()[0] == 0; }\n' >> common-paths.cpp
"$cxx" -std=c++17 -fsyntax-only -I"$prefix/include" common-paths.cpp
# The descriptions of scene keys (engine/parameter_table.hpp, installed with common: frac1d's
# scene table is one) compile in C++17, the standard the common target states, and stand alone.
step "installed headers: suspension/engine/parameter_table.hpp, a table and its README text (C++17)"
cat > parameter-table.cpp <<'CPP'
#include <suspension/engine/parameter_table.hpp>
struct P { double height = 20.0; long cells = 200; int scheme = 0; std::string name; };
int main() {
  using namespace suspension;
  const std::vector<engine::Parameter<P>> table = {
      engine::number<P, &P::height>("fracture.height", "fracture.height", "m", yaml::positive(), "h"),
      engine::integer<P, &P::cells>("solver.cells", "solver.cells", 4, 100000, "cells"),
      engine::choice<P, &P::scheme>("solver.scheme", "solver.scheme", {"a", "b"}, "scheme"),
      engine::text<P, &P::name>("name", "name", {}, "label").with_default_text("the stem")};
  return engine::markdown_table(table).empty() ? 1 : 0;
}
CPP
"$cxx" -std=c++17 -Wall -Wextra -Wpedantic -Werror -fsyntax-only -I"$prefix/include" parameter-table.cpp
config_file=$(find "$prefix" -name suspensionConfig.cmake | head -1)
pc_file=$(find "$prefix" -name suspension.pc | head -1)
[[ -n "$config_file" && -n "$pc_file" ]] || { echo "CMake package or suspension.pc missing" >&2; exit 1; }

step "exported targets: only those a user can use"
exported=$(cat "$(dirname "$config_file")"/suspension*Targets.cmake | \
           sed -n 's/^add_library(suspension::\([a-z_]*\) .*/\1/p' | sort | tr '\n' ' ')
echo "exported: $exported"
case "$exported" in
  "closure common "|"closure common fortran ") ;;
  *) echo "the package exports targets a user cannot use (allowed: closure, common, fortran): $exported" >&2
     exit 1 ;;
esac

step "CMake consumer: find_package(suspension CONFIG REQUIRED)"
"$cmake" -S "$here/consumer" -B consumer-build -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
  > consumer-configure.log
"$cmake" --build consumer-build > consumer-build.log
# The consumer must link the installed library, not the build tree's.
linked=$(ldd consumer-build/consumer | grep suspension_closure)
echo "consumer links: $linked"
grep -q "$libdir/" <<<"$linked" || { echo "the consumer does not link the installed library" >&2; exit 1; }
consumer-build/consumer "$work/closure.yaml"

step "C consumer: pkg-config --cflags --libs suspension"
export PKG_CONFIG_PATH="$(dirname "$pc_file")"
flags=$(pkg-config --cflags --libs suspension)
echo "pkg-config: $flags"
"$cc" -std=c11 -Wall -Wextra -Wpedantic -Werror "$here/consumer.c" $flags -lm -o c-consumer
LD_LIBRARY_PATH="$libdir" ./c-consumer

step "installed command"
out=$("$prefix/bin/suspension" closure eval maron-pierce --c-star 0.77 -c 0.3)
grep -q "^0.3,2.684019919,11.42136136$" <<<"$out" || { echo "installed command: $out" >&2; exit 1; }
"$prefix/bin/suspension" closure eval "$work/closure.yaml" -c 0.9 > /dev/null

# A closure file with everything a closure says about where it holds (issue 15).
cat > "$work/ranged-closure.yaml" <<'YAML'
model: maron-pierce
parameters: {c_star: 0.77}
dimension: 2D
concentration_axis: effective
valid_range: [0.05, 0.6]
mu0: {value: 0.001, units: Pa s}
fit:
  points: 12
  dof: 11
  chi2: 11
  aic: 13
  aicc: 13.4
  bic: 13.484906649788
  parameters:
    c_star: {value: 0.77, stderr: 0.003, systematic: 0.01, ci_low: 0.764, ci_high: 0.776}
  covariance: [9.0e-06]
provenance: {table: install-test, commit: none, date: 2026-01-01T00:00:00Z}
YAML

step "installed command: closure info"
"$prefix/bin/suspension" closure info "$work/ranged-closure.yaml" | tee info.txt
grep -q "valid range" info.txt && grep -q "2D" info.txt || { echo "closure info incomplete" >&2; exit 1; }

step "frac1d alone: cmake -S frac1d -B build-frac1d -DCMAKE_PREFIX_PATH=$prefix"
root="$(cd "$here/../.." && pwd)"
"$cmake" -S "$root/frac1d" -B build-frac1d -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
  > frac1d-configure.log
"$cmake" --build build-frac1d -j"$(nproc)" --target frac1d > frac1d-build.log
# Installed targets only: no compile or link line names the project's sources or build tree.
if grep -rlE -e "$root/libsuspension|$build/(lib|generated)/" build-frac1d/CMakeFiles --include='*.make' \
     --include='link.txt' --include='*.rsp'; then
  echo "frac1d built alone uses the project's tree, not only the installed package (files above)" >&2
  exit 1
fi
# The same program as the installed frac1d: the same scene gives the same output (the CVODE
# statistics, the summary table), the wall times aside.
strip_wall() { sed -E -e 's/; [0-9.e+-]+ s wall//' -e 's/ +[0-9.]+( +[0-9.e+-]+)$/\1/' -e '/^frac1d: wrote /d'; }
mkdir -p alone installed
(cd alone && "$work/build-frac1d/bin/frac1d" run "$root/frac1d/scenes/nordgren.yaml" -o r.h5 --no-plots) \
  | strip_wall > alone.txt
(cd installed && "$prefix/bin/frac1d" run "$root/frac1d/scenes/nordgren.yaml" -o r.h5 --no-plots) \
  | strip_wall > installed.txt
diff alone.txt installed.txt || { echo "frac1d built alone differs from the installed frac1d" >&2; exit 1; }
grep -q "CVODE BDF" alone.txt || { echo "frac1d alone: no run reported" >&2; exit 1; }
[[ -s alone/r.h5 ]] || { echo "frac1d alone wrote no result file" >&2; exit 1; }

if [[ -n "$python" ]]; then
  step "Python module from the install tree: $python -m pytest"
  pkgdir=$(find "$prefix" -type d -path '*/lib/python3/dist-packages/suspension' | head -1)
  [[ -n "$pkgdir" ]] || { echo "Python package not installed under lib/python3/dist-packages/suspension" >&2; exit 1; }
  # The test file is copied away from the source tree so only the installed module is found.
  cp "$here/test_python.py" "$work/test_python.py"
  (cd "$work" && PYTHONPATH="$(dirname "$pkgdir")" SUSPENSION_PREFIX="$prefix" \
     SUSPENSION_CLOSURE_FILE="$work/ranged-closure.yaml" \
     "$python" -m pytest -q -p no:cacheprovider test_python.py)
fi

if [[ -n "$fc" ]]; then
  step "Fortran consumer: gfortran prog.f90 \$(pkg-config --cflags --libs suspension-fortran)"
  pc_fortran=$(find "$prefix" -name suspension-fortran.pc | head -1)
  [[ -n "$pc_fortran" ]] || { echo "suspension-fortran.pc not installed" >&2; exit 1; }
  export PKG_CONFIG_PATH="$(dirname "$pc_fortran")"
  echo "pkg-config: $(pkg-config --cflags --libs suspension-fortran)"
  mkdir -p fortran && cp "$here/consumer.f90" fortran/prog.f90
  # Exactly the documented command line (gfortran from the directory of CMake's compiler).
  (cd fortran && PATH="$(dirname "$fc"):$PATH" && \
     gfortran prog.f90 $(pkg-config --cflags --libs suspension-fortran) && \
     env -u LD_LIBRARY_PATH ./a.out "$work/ranged-closure.yaml")
  # (No LD_LIBRARY_PATH: the .pc's rpath points into the moved prefix.)
fi
echo "install test passed"
