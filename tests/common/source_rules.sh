#!/usr/bin/env bash
# source_rules.sh SOURCE_DIR: layering rules of issue 13 that a grep can check.
#  - no system( in the sources (C, C++) of libsuspension/src: no command goes through a shell (gnuplot is started
#    with posix_spawnp, io/plot.cpp; frac1d's stage of the demo is a library call);
#  - the closure's laws do not include the fit (laws.hpp/.cpp, closure.hpp: the law layer
#    sits below the fit; fit.hpp includes closure.hpp, never the other way round).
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
[[ $status -eq 0 ]] && echo "source rules hold"
exit $status
