#!/usr/bin/env bash
# `eulerlab check` must fail (exit 1) and name every figure outside its bounds, and pass
# (exit 0) when all hold. Usage: check_fails.sh EULERLAB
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
figure = "missing"
max = 1.0
[[threshold]]
study = "demo"
figure = "bad"
max = 1.0
[[threshold]]
study = "absent"
figure = "x"
min = 0
TOML
fails=0
"$exe" check "$work/t.toml" "$work/results" >"$work/out" 2>&1
rc=$?
[ $rc = 1 ] || { echo "FAIL: exit $rc, want 1"; fails=$((fails + 1)); }
for name in demo.order demo.missing demo.bad absent.x; do
    grep -q "FAIL $name" "$work/out" || { echo "FAIL: $name not listed"; fails=$((fails + 1)); }
done
grep -q "FAIL demo.rate" "$work/out" && { echo "FAIL: demo.rate listed but holds"; fails=$((fails + 1)); }
grep -q "1 of 5 thresholds hold" "$work/out" || { echo "FAIL: count line"; cat "$work/out"; fails=$((fails + 1)); }
printf '[[threshold]]\nstudy = "demo"\nfigure = "rate"\nmin = 0.4\nmax = 0.6\n' >"$work/ok.toml"
"$exe" check "$work/ok.toml" "$work/results" >/dev/null 2>&1 || { echo "FAIL: holding thresholds fail"; fails=$((fails + 1)); }
printf '[[threshold]]\nstudy = "demo"\nfigure = 3\nmin = 0\n' >"$work/bad.toml"
"$exe" check "$work/bad.toml" "$work/results" >/dev/null 2>"$work/err"
rc=$?
[ $rc = 2 ] || { echo "FAIL: bad thresholds file exit $rc, want 2"; fails=$((fails + 1)); }
grep -q "bad.toml:1:1:" "$work/err" || { echo "FAIL: bad thresholds file position"; cat "$work/err"; fails=$((fails + 1)); }
if [ $fails = 0 ]; then echo "check_fails: 1 passed, 0 failed"; else echo "check_fails: 0 passed, 1 failed"; fi
[ $fails = 0 ]
