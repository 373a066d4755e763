#!/usr/bin/env bash
# install_test.sh BUILD_DIR WORK_DIR CMAKE CC CXX SOURCE_DIR [CONFIG]
# Installs BUILD_DIR into WORK_DIR/prefix, moves it to WORK_DIR/moved (relocatability), and
# builds and runs a CMake consumer, a pkg-config C consumer and the installed command
# against the moved tree only.
set -euo pipefail
build="$1" work="$2" cmake="$3" cc="$4" cxx="$5" here="$6" config="${7:-}"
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
         include/suspension/closure_export.h include/suspension/common/error.hpp bin/suspension; do
  [[ -e "$prefix/$f" ]] || { echo "not installed: $f" >&2; exit 1; }
done
config_file=$(find "$prefix" -name suspensionConfig.cmake | head -1)
pc_file=$(find "$prefix" -name suspension.pc | head -1)
[[ -n "$config_file" && -n "$pc_file" ]] || { echo "CMake package or suspension.pc missing" >&2; exit 1; }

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
echo "install test passed"
