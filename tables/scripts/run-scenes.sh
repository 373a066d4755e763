#!/usr/bin/env bash
# Single runs one after the other at nice 19, each resumed from its checkpoint when its result file
# exists and is not finished (a session ended): the experiments of tables/README.md that are runs,
# not campaigns (session 11: the disc-wall runs).
#
#   tables/scripts/run-scenes.sh BINARY OUTDIR SCENE.yaml [SCENE.yaml ...]
#
# OUTDIR/NAME.h5 (and NAME.h5md for scenes with snapshots) per scene NAME.yaml; log OUTDIR/run-scenes.log.
set -uo pipefail
bin="${1:?usage: run-scenes.sh BINARY OUTDIR SCENE...}"
out="${2:?usage: run-scenes.sh BINARY OUTDIR SCENE...}"
shift 2
mkdir -p "$out"
log="$out/run-scenes.log"
for scene in "$@"; do
  name="$(basename "$scene" .yaml)"
  result="$out/$name.h5"
  status=""
  if [ -f "$result" ]; then status="$(h5dump -d /status "$result" 2>/dev/null | grep -o '"[a-z]*"' | head -1 | tr -d '"')"; fi
  if [ "$status" = "finished" ]; then continue; fi
  echo "$(date -u +%FT%TZ) start $name with $bin ($("$bin" --version 2>&1 | head -1))${status:+, resuming ($status)}" >> "$log"
  if [ -f "$result" ]; then
    nice -n 19 "$bin" run --resume "$result" -q >> "$log" 2>&1
  else
    nice -n 19 "$bin" run "$scene" -o "$result" -q >> "$log" 2>&1
  fi
  code=$?
  echo "$(date -u +%FT%TZ) end $name: exit $code" >> "$log"
  if [ "$code" -eq 130 ] || [ "$code" -eq 143 ]; then exit "$code"; fi
done
