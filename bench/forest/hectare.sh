#!/usr/bin/env bash
# The hectare of aspen forest (examples/aspen-forest-1ha.yaml; docs/performance.md, "A hectare of forest"): the run
# under bench/memory/rss_by_stage.py (resident memory stage by stage and the peak), then from run.json the stage
# times, the estimate against the peak, and the largest BRF standard error of every band.
# Usage: bench/forest/hectare.sh   About 52 minutes and 19 GB on a 2-core machine (24 GB); outputs go to $OUT
# (/tmp/sylva-hectare).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
sylva="$here/build/apps/sylva/sylva"
out="${OUT:-/tmp/sylva-hectare}"
mkdir -p "$out"
echo "hectare.sh: about 52 minutes and 19 GB of memory; outputs in $out" >&2
/usr/bin/python3 "$here/bench/memory/rss_by_stage.py" -- "$sylva" run "$here/examples/aspen-forest-1ha.yaml" -o "$out/run" --force \
  | tee "$out/stages.txt"
/usr/bin/python3 - "$out/run/run.json" "$out/run/brf.csv" <<'PY'
import csv, json, sys
j = json.load(open(sys.argv[1]))
t, m, s = j["timing_s"], j["memory"], j["scene"]
print("patches {} elements {} triangles stored {} copies {}".format(s["patches"], s["elements"], s["triangles"], s["copies"]))
print(", ".join(f"{k} {v:.1f} s" for k, v in t.items()))
print("Embree {:.2f} GB, estimate {:.2f} GB, peak {:.2f} GB ({:+.1f}%)".format(
    m["ray_caster_bytes"] / 1e9, m["estimate_bytes"] / 1e9, m["peak_bytes"] / 1e9, 100 * (m["estimate_bytes"] / m["peak_bytes"] - 1)))
worst = {}
for r in csv.DictReader(open(sys.argv[2])):
    worst[r["band"]] = max(worst.get(r["band"], 0.0), float(r["stderr"]))
print("largest BRF stderr: " + ", ".join(f"{b} {e:.4f}" for b, e in worst.items()))
PY
