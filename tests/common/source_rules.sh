#!/usr/bin/env bash
# source_rules.sh SOURCE_DIR: layering rules of issue 13 that a grep can check.
#  - no system( in the sources (C, C++) of libsuspension/src: no command goes through a shell (gnuplot is started
#    with posix_spawnp, io/plot.cpp; frac1d's stage of the demo is a library call);
#  - the closure's laws do not include the fit (laws.hpp/.cpp, closure.hpp: the law layer
#    sits below the fit; fit.hpp includes closure.hpp, never the other way round);
#  - the folders are layers that only point down (libsuspension/README.md, "Folders"): a
#    file of a folder includes headers of its own folder and of lower layers only, never
#    of its own layer or above, so there is no include circle; and no code of the project
#    includes the forwarding headers suspension/common/*.hpp (installed for users only).
#    Two headers of engine/ are filed lower: parameter_table.hpp in core (it includes core only)
#    and its reader parameter_reader.hpp in io (core and io only); both are installed with the
#    component common (frac1d describes and reads its scene keys with them).
set -euo pipefail
root="$1"
status=0
# Line comments are left out ("the channel system (...)" is prose, not a call).
found=0
while IFS= read -r -d '' f; do
  if sed 's|//.*||' "$f" | grep -nE '(^|[^A-Za-z0-9_])system[[:space:]]*\(' | sed "s|^|$f:|"; then found=1; fi
done < <(find "$root/libsuspension/src" \( -name '*.cpp' -o -name '*.hpp' -o -name '*.c' -o -name '*.h' \) -print0)
if [[ $found -eq 1 ]]; then
  echo "source rule: system( in libsuspension/src (lines above): start programs without a shell" >&2
  status=1
fi
for f in "$root/libsuspension/src/closure/laws.hpp" "$root/libsuspension/src/closure/laws.cpp" \
         "$root/libsuspension/include/suspension/closure.hpp"; do
  [[ -f "$f" ]] || { echo "source rule: $f is missing" >&2; status=1; continue; }
  if grep -n '#include.*fit\.hpp' "$f"; then
    echo "source rule: $f includes the fit (line above): the laws must not depend on the fit" >&2
    status=1
  fi
done

# The layers, bottom (0) to top: libsuspension/README.md, "Folders". frac1d is the fracture
# code built on the installed closure and common (core + io); the command runs its stage.
declare -A layer=([core]=0 [io]=1 [analysis]=1 [particles]=2 [closure]=2
                  [interactions]=3 [rigid]=3 [frac1d]=3 [engine]=4
                  [methods/pd]=5 [methods/sph]=5 [run]=5 [campaign]=6 [app]=7)
# The folder of a header named as it is included (suspension/...), in REPLY.
header_folder() {
  local p=${1#suspension/}
  case "$p" in
    closure.h | closure.hpp | closure_export.h | fit.hpp) REPLY=closure ;;
    version.hpp) REPLY=core ;;  # generated (cmake/version.hpp.in): includes nothing
    engine/parameter_table.hpp) REPLY=core ;;  # installed with common (frac1d uses it): on core only
    engine/parameter_reader.hpp) REPLY=io ;;   # its reader, installed with it: on core and io only
    common/*) REPLY=common ;;   # the forwarding headers of the old installed paths
    methods/*/*) p=${p#methods/}; REPLY="methods/${p%%/*}" ;;
    */*) REPLY="${p%%/*}" ;;
    *) REPLY="?" ;;
  esac
}
# The folder of a source file, from its path below the source tree, in REPLY.
file_folder() {
  local p=${1#"$root"/}
  case "$p" in
    libsuspension/include/*) header_folder "${p#libsuspension/include/}" ;;
    libsuspension/src/methods/*/*) p=${p#libsuspension/src/methods/}; REPLY="methods/${p%%/*}" ;;
    libsuspension/src/*/*) p=${p#libsuspension/src/}; REPLY="${p%%/*}" ;;
    frac1d/*) REPLY=frac1d ;;
    *) REPLY="?" ;;
  esac
}
edges=""
while IFS= read -r -d '' f; do
  file_folder "$f"; from=$REPLY
  [[ "$from" == common ]] && continue  # the forwarders include their new paths: not layered
  if [[ -z "${layer[$from]+x}" ]]; then
    echo "source rule: $f is in folder '$from', which has no layer (add it to source_rules.sh and the README)" >&2
    status=1
    continue
  fi
  while IFS= read -r header; do
    header_folder "$header"; to=$REPLY
    [[ "$to" == "$from" ]] && continue
    if [[ "$to" == common ]]; then
      echo "source rule: $f includes <$header>: the project includes the new paths (core/, io/)" >&2
      status=1
    elif [[ -z "${layer[$to]+x}" ]]; then
      echo "source rule: $f includes <$header> of folder '$to', which has no layer" >&2
      status=1
    elif (( layer[$to] >= layer[$from] )); then
      echo "source rule: $f ($from, layer ${layer[$from]}) includes <$header> ($to, layer ${layer[$to]}): layers point down only" >&2
      status=1
    else
      edges+="$from -> $to"$'\n'
    fi
  done < <(sed -nE 's@^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"](suspension/[^">]+)[">].*@\1@p' "$f")
done < <(find "$root/libsuspension/include" "$root/libsuspension/src" "$root/frac1d/include" "$root/frac1d/src" \
           \( -name '*.cpp' -o -name '*.hpp' -o -name '*.c' -o -name '*.h' \) -print0 2>/dev/null)
# Nor does any test include the old paths (tests/install compiles them against the install).
if grep -rnE '#[[:space:]]*include[[:space:]]*[<"]suspension/common/' "$root/tests" --include='*.cpp' \
     --include='*.hpp' --include='*.c' --include='*.h'; then
  echo "source rule: a test includes suspension/common/ (lines above): include core/ or io/" >&2
  status=1
fi
echo "folder-level include edges (each from a higher layer to a lower one):"
sort -u <<<"$edges" | sed '/^$/d; s/^/  /'

[[ $status -eq 0 ]] && echo "source rules hold"
exit $status
