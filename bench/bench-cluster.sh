#!/usr/bin/env bash
# The MPI backend's two figures on this machine:
#  - a sweep of 12 small runs (examples/sweep_lhs.json) on 1 rank and on 2 ranks (one worker
#    each), each from the same store holding only the packing the runs share, so both time the
#    runs and nothing else; repeated, with the machine's load before each;
#  - the scheduling overhead per run (graincal bench --scheduling) on threads and on ranks.
# Usage: bench/bench-cluster.sh [REPEATS]   (GRAINCAL_BIN: the binary, Release by default)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${GRAINCAL_BIN:-build-release/app/graincal}
repeats=${1:-3}
mpirun=(mpirun --oversubscribe)
[[ $(id -u) -eq 0 ]] && mpirun+=(--allow-run-as-root)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo '{"test": "packing", "sample": {"width_mm": 20, "height_mm": 40, "porosity": 0.18}}' \
  > "$work/packing.json"
"$bin" run "$work/packing.json" --db "$work/seed.sqlite" --out "$work/packing.out.json" 2> /dev/null

# The wall time, and the CPU time of all the job's processes: on a shared machine the second
# says whether the ranks did the same work, whatever share of the cores the others left them.
for repeat in $(seq 1 "$repeats"); do
  for ranks in 1 2; do
    cp "$work/seed.sqlite" "$work/sweep.sqlite"
    command=("$bin" sweep examples/sweep_lhs.json --db "$work/sweep.sqlite" --workers 1
             --out "$work/sweep.json")
    ((ranks > 1)) && command=("${mpirun[@]}" -np "$ranks" "${command[@]}")
    load=$(cut -d' ' -f1 /proc/loadavg)
    /usr/bin/time -f '%e %U' -o "$work/time" "${command[@]}" 2> "$work/sweep.log"
    read -r wall user < "$work/time"
    ok=$(sqlite3 "$work/sweep.sqlite" "SELECT COUNT(*) FROM runs WHERE status = 'ok'")
    printf 'repeat %d  ranks %d  %6.1f s wall  %6.1f s CPU  (%s runs ok, load before %s)\n' \
      "$repeat" "$ranks" "$wall" "$user" "$ok" "$load"
  done
done

echo "scheduling, 1 rank x 2 workers:"
"$bin" bench --scheduling --workers 2 --json
echo "scheduling, 2 ranks x 1 worker:"
"${mpirun[@]}" -np 2 "$bin" bench --scheduling --workers 1 --json
