#!/usr/bin/env bash
# The background production of tables/ (issue 12): campaigns one after the other, each resuming where
# it stopped (the run files in tables/NAME.runs/ are the checkpoints), at nice 19, from one binary.
#
#   tables/scripts/run-campaigns.sh BINARY LANE          # LANE: pd or sph (one core each; names
#                                                        # of where each starts, see the lists below)
#
# Each lane is one worker (--cores 1), so the two lanes together keep both cores of the project
# machine busy while a session's builds and tests take what they need. Log: tables/campaign-LANE.log
# (the command, the binary's commit, start and end of every campaign).
#
# The machines are fresh every session: what survives is what is committed. At the end of a session
# the run files of every campaign are committed (tables/scripts/save-campaigns.sh), so that the next
# session's clone resumes them; the binary's commit is recorded in the log and in each run file.
set -uo pipefail
bin="${1:?usage: run-campaigns.sh BINARY pd|sph}"
lane="${2:?usage: run-campaigns.sh BINARY pd|sph}"
tables="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# The lanes share no campaign (each campaign holds its lock). The SPH lane's one campaign ends
# long before the PD production, so it goes on with the paper-law PD campaign's last runs, the small
# resolution and PD-against-SPH campaigns of session 11 (N = 2500, 4900) and the PD N = 4e4 campaigns
# (the costliest: one N = 4e4 run is ~8 N = 1e4 runs), so that both cores stay busy to the end. A
# finished campaign is a no-op when run again.
case "$lane" in
  pd) campaigns=(production production-ring-offset production-shear-x0.5 production-shear-x2
                 production-lattice) ;;
  sph) campaigns=(production-sph-no-slip production-disc-wall-paper methods-N2500 methods-N4900 resolution-pd-N2500
                  production-N40000 production-N40000-ring-offset) ;;
  *) echo "run-campaigns.sh: lane '$lane' is not one of pd, sph" >&2; exit 2 ;;
esac
log="$tables/campaign-$lane.log"
for name in "${campaigns[@]}"; do
  echo "$(date -u +%FT%TZ) start $name with $bin ($("$bin" --version 2>&1 | head -1))" >> "$log"
  nice -n 19 "$bin" campaign "$tables/scenes/$name.yaml" --cores 1 >> "$log" 2>&1
  status=$?
  echo "$(date -u +%FT%TZ) end $name: exit $status" >> "$log"
  # 130/143: stopped by a signal (the session ended); do not go on to the next campaign
  if [ "$status" -eq 130 ] || [ "$status" -eq 143 ]; then exit "$status"; fi
done
