#!/usr/bin/env bash
# One rank with two threads against two ranks with one thread each (docs/distributed.md, "Measured here"):
# wall time and peak memory of every process (/usr/bin/time), rank 0's stage times, hit-list bytes and bytes
# received from run.json, and whether brf.csv and energy.csv are the same bytes.
# Usage: bench/distributed/compare_ranks.sh [EXPERIMENT...]   (default: the paper's scenes and the 27 m stand;
# the stand takes about 4 + 5 minutes and 6.5 + 2 x 5.9 GB on a 2-core machine). Outputs go to $OUT (/tmp/sylva-ranks).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
sylva="$here/build/apps/sylva/sylva"
out="${OUT:-/tmp/sylva-ranks}"
[ "$(id -u)" = 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
experiments=("$@")
[ ${#experiments[@]} -gt 0 ] || experiments=(examples/paper-aspen-soil.yaml examples/paper-aspen-grass.yaml
                                             examples/paper-simplified-aspen.yaml examples/aspen-stand-27m.yaml)
cd "$here"
for x in "${experiments[@]}"; do
  n=$(basename "$x" .yaml)
  rm -rf "$out/$n-1x2" "$out/$n-2x1"
  mkdir -p "$out"
  /usr/bin/time -f "1 rank x 2 threads, $n: wall %e s, peak %M KB" "$sylva" -q -j2 run "$x" -o "$out/$n-1x2" \
    > /dev/null 2> "$out/$n-1x2.err"
  tail -1 "$out/$n-1x2.err"
  mpirun -np 2 --bind-to none /usr/bin/time -f "2 ranks x 1 thread, $n, one rank: wall %e s, peak %M KB" \
    "$sylva" -q -j1 run "$x" -o "$out/$n-2x1" > /dev/null 2> "$out/$n-2x1.err"
  grep "2 ranks" "$out/$n-2x1.err"
  for f in brf.csv energy.csv; do
    cmp -s "$out/$n-1x2/$f" "$out/$n-2x1/$f" && echo "  $f: the same bytes" || echo "  $f: DIFFERENT"
  done
  for c in 1x2 2x1; do
    /usr/bin/python3 - "$out/$n-$c/run.json" "$c" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); r = j["radiosity"]; t = j["timing_s"]
orders = r["iterations"] + 1  # the orders propagated, and the final exchange of the solution
print(f"  {sys.argv[2]}: " + ", ".join(f"{k} {v:.2f} s" for k, v in t.items()) +
      f"; hit lists {r['form_factor_bytes'] / 1e6:.2f} MB; received {r['exchanged_bytes']['form_factors'] / 1e6:.2f} MB"
      f" for the hit lists, {r['exchanged_bytes']['iteration'] / orders / 1e6:.2f} MB an order")
PY
  done
done
