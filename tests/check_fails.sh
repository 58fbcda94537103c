#!/usr/bin/env bash
# `eulerlab check` must fail (exit 1) and name every figure outside its bounds (a null
# figure, written so when it was not finite, is outside every bound), and pass (exit 0)
# when all hold. A study or figure missing from the results is bad input (exit 2),
# tested in check_inputs.sh. Usage: check_fails.sh EULERLAB
set -u
exe=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/results/demo"
cat >"$work/results/demo/summary.json" <<'JSON'
{"study": "demo", "quick": true, "figures": {"order": 0.9, "rate": 0.5, "bad": null}}
JSON
cat >"$work/t.toml" <<'TOML'
[[threshold]]
study = "demo"
figure = "order"
min = 0.95
why = "test"
[[threshold]]
study = "demo"
figure = "rate"
max = 1.0
[[threshold]]
study = "demo"
figure = "bad"
max = 1.0
TOML
fails=0
"$exe" check "$work/t.toml" "$work/results" >"$work/out" 2>&1
rc=$?
[ $rc = 1 ] || { echo "FAIL: exit $rc, want 1"; fails=$((fails + 1)); }
for name in demo.order demo.bad; do
    grep -q "FAIL $name" "$work/out" || { echo "FAIL: $name not listed"; fails=$((fails + 1)); }
done
grep -q "FAIL demo.rate" "$work/out" && { echo "FAIL: demo.rate listed but holds"; fails=$((fails + 1)); }
grep -q "1 of 3 thresholds hold" "$work/out" || { echo "FAIL: count line"; cat "$work/out"; fails=$((fails + 1)); }
printf '[[threshold]]\nstudy = "demo"\nfigure = "rate"\nmin = 0.4\nmax = 0.6\n' >"$work/ok.toml"
"$exe" check "$work/ok.toml" "$work/results" >/dev/null 2>&1 || { echo "FAIL: holding thresholds fail"; fails=$((fails + 1)); }
printf '[[threshold]]\nstudy = "demo"\nfigure = 3\nmin = 0\n' >"$work/bad.toml"
"$exe" check "$work/bad.toml" "$work/results" >/dev/null 2>"$work/err"
rc=$?
[ $rc = 2 ] || { echo "FAIL: bad thresholds file exit $rc, want 2"; fails=$((fails + 1)); }
grep -q "bad.toml:3:10: figure must be a string" "$work/err" || { echo "FAIL: bad thresholds file position"; cat "$work/err"; fails=$((fails + 1)); }
if [ $fails = 0 ]; then echo "check_fails: 1 passed, 0 failed"; else echo "check_fails: 0 passed, 1 failed"; fi
[ $fails = 0 ]
