#!/usr/bin/env bash
# The same experiment and seed give byte-identical tables across runs and across thread counts.
# Usage: determinism.sh SYLVA EXPERIMENT OUTDIR
set -eu
sylva=$1 experiment=$2 out=$3
rm -rf "$out"
"$sylva" -q --threads 1 run "$experiment" -o "$out/t1"
"$sylva" -q --threads 2 run "$experiment" -o "$out/t2"
"$sylva" -q --threads 2 run "$experiment" -o "$out/t2_again"
for f in brf.csv fractions.csv energy.csv patches.csv brf_photon.csv energy_photon.csv; do
  cmp "$out/t1/$f" "$out/t2/$f"
  cmp "$out/t2/$f" "$out/t2_again/$f"
done
echo "identical: brf.csv fractions.csv energy.csv patches.csv brf_photon.csv energy_photon.csv over 1, 2 and 2 threads"
