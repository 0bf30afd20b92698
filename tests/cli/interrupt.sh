#!/usr/bin/env bash
# Starts a long `sylva run`, sends it SIGNAL after DELAY seconds, and checks that it stops cleanly: the
# exit code, the message, no temporary file left behind, and an older output left as it was.
# Usage: interrupt.sh SYLVA EXPERIMENT OUTDIR SIGNAL EXPECTED_CODE [DELAY]
set -u
sylva=$1 experiment=$2 out=$3 sig=$4 expect=$5 delay=${6:-1}
rm -rf "$out"
mkdir -p "$out"
echo "an earlier run's table" >"$out/brf.csv"
touch -d '2000-01-01' "$out/brf.csv"
"$sylva" -q run "$experiment" -o "$out" --force >"$out.stdout" 2>"$out.stderr" &
pid=$!
sleep "$delay"
kill -s "$sig" "$pid"
wait "$pid"
rc=$?
fail() {
  echo "FAIL: $*"
  echo "--- stdout"; cat "$out.stdout"
  echo "--- stderr"; cat "$out.stderr"
  ls -la "$out"
  exit 1
}
[ "$rc" = "$expect" ] || fail "exit code $rc, expected $expect"
grep -Eq "^sylva: interrupted by SIG(INT|TERM) during .*; nothing was written in .*; not written: brf.csv, .*run.json \(.* still holds older copies of brf.csv\)" "$out.stderr" ||
  fail "unexpected message"
leftovers=$(find "$out" -name '*.tmp*')
[ -z "$leftovers" ] || fail "temporary files left: $leftovers"
[ "$(cat "$out/brf.csv")" = "an earlier run's table" ] || fail "the earlier brf.csv was changed"
# A sweep keeps the record of its completed combinations beside them, from which --resume continues.
[ "$(ls "$out" | grep -vx combinations)" = "brf.csv" ] || fail "files other than the earlier brf.csv: $(ls "$out")"
cat "$out.stderr"
echo "interrupted cleanly: exit code $rc"
