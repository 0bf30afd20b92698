#!/usr/bin/env bash
# pip install . from the repository root into a fresh venv made with --system-site-packages (numpy from
# Debian), with no network and no build isolation; then the installed module runs an experiment from a dict
# outside the source tree. Usage: pip_install.sh PYTHON SOURCE_DIR CMAKE_BUILD_DIR
set -euo pipefail
python=$1 source=$2 build=$3
work=$(mktemp -d /tmp/sylva-pip.XXXXXX)
trap 'rm -rf "$work"' EXIT
"$python" -m venv --system-site-packages "$work/venv"
SYLVA_CMAKE_BUILD_DIR="$build" "$work/venv/bin/python" -m pip install -q --no-build-isolation --no-index "$source" \
  > "$work/pip.log" 2>&1 || { cat "$work/pip.log"; exit 1; }
cd "$work"
"$work/venv/bin/python" - "$work" <<'PY'
import sys
import sylva
assert sylva.__file__.startswith(sys.argv[1] + "/venv/"), sylva.__file__
x = {"seed": 1, "bands": [{"name": "nir", "nm": 867}],
     "materials": {"soil": {"reflectance": [0.25]}},
     "scene": {"tile": [2, 2], "ground": {"facet": 0.5}},
     "radiosity": {"rays_per_side": 16}, "sensor": {"zenith": [0, 30], "rays": 256}}
r = sylva.run_experiment(x)
assert abs(r.brf.brf - 0.25).max() < 1e-9, r.brf.brf
assert issubclass(sylva.InputError, ValueError)
print("installed", sylva.__file__, "BRF", r.brf.brf.ravel().tolist())
PY
"$work/venv/bin/python" -m pip show sylva | grep -E "^(Name|Version|Location)"
