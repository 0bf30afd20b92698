#!/usr/bin/env bash
# The 27 m stand with every tree grown, and with N grown and the others planted as copies (scene.plants[].distinct;
# docs/performance.md, "Trees planted as copies"): wall time and peak memory (/usr/bin/time), the stage times,
# Embree's bytes, the estimate and the peak from run.json, and the two BRFs side by side.
# Usage: bench/forest/copies.sh [N]   (default 10). About 3.5 + 3.5 minutes and 6.2 + 3.5 GB on a 2-core machine;
# outputs go to $OUT (/tmp/sylva-copies).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
sylva="$here/build/apps/sylva/sylva"
out="${OUT:-/tmp/sylva-copies}"
n="${1:-10}"
mkdir -p "$out"
stand="$here/examples/aspen-stand-27m.yaml"
sed "s/^      lai: 3.1$/      lai: 3.1\n      distinct: $n/" "$stand" > "$out/stand-distinct-$n.yaml"
grep -q "distinct: $n" "$out/stand-distinct-$n.yaml" || { echo "copies.sh: could not set distinct in $stand" >&2; exit 1; }
for x in "$stand" "$out/stand-distinct-$n.yaml"; do
  name=$(basename "$x" .yaml)
  rm -rf "${out:?}/$name"
  /usr/bin/time -f "$name: wall %e s, peak %M KB" "$sylva" -q run "$x" -o "$out/$name" > /dev/null 2> "$out/$name.err"
  tail -1 "$out/$name.err"
  /usr/bin/python3 - "$out/$name/run.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
t, m, s = j["timing_s"], j["memory"], j["scene"]
print("  patches {} elements {} triangles stored {} copies {}".format(s["patches"], s["elements"], s["triangles"], s["copies"]))
print("  " + ", ".join(f"{k} {v:.1f} s" for k, v in t.items()))
print("  Embree {:.2f} GB, estimate {:.2f} GB, peak {:.2f} GB ({:+.1f}%)".format(
    m["ray_caster_bytes"] / 1e9, m["estimate_bytes"] / 1e9, m["peak_bytes"] / 1e9, 100 * (m["estimate_bytes"] / m["peak_bytes"] - 1)))
PY
done
/usr/bin/python3 - "$out/aspen-stand-27m/brf.csv" "$out/stand-distinct-$n/brf.csv" <<'PY'
import csv, sys
a, b = (list(csv.DictReader(open(f))) for f in sys.argv[1:3])
print("band  vza   all grown (stderr)   copies (stderr)")
for x, y in zip(a, b):
    if float(x["vza_deg"]) % 20 == 5 or x["vza_deg"] in ("0", "-0"):
        print(f"{x['band']:5} {float(x['vza_deg']):4.0f}  {float(x['brf']):.4f} ({float(x['stderr']):.4f})     {float(y['brf']):.4f} ({float(y['stderr']):.4f})")
PY
