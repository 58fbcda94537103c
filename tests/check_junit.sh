#!/usr/bin/env bash
# `eulerlab check --junit FILE`: JUnit XML with one testcase per threshold (STUDY.FIGURE,
# the value, bounds and why in a failure's message, markup escaped), written atomically;
# and the README's recipe for gating a scene of one's own: `compare --summary` into
# RESULTS/NAME/summary.json, then `check` a thresholds file naming study NAME.
# Usage: check_junit.sh EULERLAB SCENES_DIR
set -u
exe=$1
scenes=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/cli_checks.sh"

xpath() {  # xpath FILE EXPR: the value of an XPath expression
    xmllint --xpath "$2" "$1" 2>/dev/null
}
want() {  # want DESCRIPTION GOT EXPECTED
    [ "$2" = "$3" ] && ok || fail "$1: '$2', want '$3'"
}

res=$work/results
mkdir -p "$res/demo"
echo '{"study": "demo", "figures": {"order": 0.9, "rate": 0.5, "bad": null}}' >"$res/demo/summary.json"
# A why full of markup, quotes, a tab and a control character that XML cannot hold.
cat >"$work/t.toml" <<'TOML'
[[threshold]]
study = "demo"
figure = "order"
min = 0.95
why = "measured 1.0 <at> quick & \"full\" size;	'2x' margin\u0001"

[[threshold]]
study = "demo"
figure = "rate"
min = 0.4
max = 0.6
why = "holds"

[[threshold]]
study = "demo"
figure = "bad"
max = 1.0
TOML
j="$work/out dir/check.xml"
mkdir -p "$work/out dir"
expect 1 "check with failures" -- "$exe" check "$work/t.toml" "$res" --junit "$j"
xmllint --noout "$j" 2>"$work/xmlerr" && ok || fail "not well-formed XML: $(cat "$work/xmlerr")"
want "testcases" "$(xpath "$j" 'count(//testsuite/testcase)')" 3
want "tests attribute" "$(xpath "$j" 'string(/testsuites/@tests)')" 3
want "failures attribute" "$(xpath "$j" 'string(/testsuites/@failures)')" 2
want "names in file order" "$(xpath "$j" 'string(//testcase[1]/@name)') $(xpath "$j" 'string(//testcase[2]/@name)') $(xpath "$j" 'string(//testcase[3]/@name)')" \
    "demo.order demo.rate demo.bad"
want "line of the entry" "$(xpath "$j" 'string(//testcase[2]/@line)')" 7
want "failures are the failing ones" "$(xpath "$j" 'count(//testcase[failure])') $(xpath "$j" 'count(//testcase[@name="demo.rate"]/failure)')" "2 0"
msg=$(xpath "$j" 'string(//testcase[1]/failure/@message)')
want "failure message: value, bounds, why (unescaped by the parser)" "$msg" \
    "demo.order = 0.9, bounds >= 0.95: below the minimum (measured 1.0 <at> quick & \"full\" size;	'2x' margin�)"
want "null figure" "$(xpath "$j" 'string(//testcase[3]/failure/@message)')" "demo.bad = null, bounds <= 1: not a finite number"
grep -q "summary: $res/demo/summary.json" "$j" && ok || fail "the summary file is not named in the XML"
compgen -G "$work/out dir/check.xml.tmp.*" >/dev/null && fail "temporary left behind" || ok

# The listing is the same with or without --junit; with --junit - the XML is all of stdout.
expect 1 "check without --junit" -- "$exe" check "$work/t.toml" "$res"
cp "$work/out" "$work/plain"
expect 1 "--junit -" -- "$exe" check "$work/t.toml" "$res" --junit -
xmllint --noout "$work/out" && ok || fail "--junit - stdout is not XML alone"
cmp -s "$work/plain" "$work/err" && ok || fail "--junit - listing differs on stderr"

# An existing report is replaced only by a complete one: a bad thresholds file leaves it as it was.
cp "$j" "$work/before.xml"
printf 'threshold = 5\n' >"$work/bad.toml"
expect 2 "bad thresholds with --junit" -- "$exe" check "$work/bad.toml" "$res" --junit "$j"
cmp -s "$j" "$work/before.xml" && ok || fail "a failed check changed the JUnit file"
expect 2 "--junit naming the thresholds file" -- "$exe" check "$work/t.toml" "$res" --junit "$work/t.toml"
grep -q 'study = "demo"' "$work/t.toml" && ok || fail "the thresholds file was overwritten"

# The recipe (README, "Gating your own scene"): compare's summary is a check input.
mine=$work/mine
mkdir -p "$mine/compare"
expect 0 "compare my scene" -- "$exe" compare "$scenes/drop-ground.toml" --integrator rk4 --dt 0.01 \
    --summary "$mine/compare/summary.json"
cat >"$work/mine.toml" <<'TOML'
[[threshold]]
study = "compare"
figure = "max_position_error"
max = 0.5
why = "test bound"

[[threshold]]
study = "compare"
figure = "raw_errors.rms_position_error"
max = 0.5

[[threshold]]
study = "compare"
figure = "events_sim"
min = 1
TOML
expect 0 "check my thresholds against compare's summary" -- "$exe" check "$work/mine.toml" "$mine" --junit "$work/mine.xml"
grep -q "check: 3 of 3 thresholds hold" "$work/out" && ok || fail "recipe count: $(cat "$work/out")"
want "recipe testcases" "$(xpath "$work/mine.xml" 'count(//testcase)')" 3
# The gate bites: a bound below the measured error fails, naming the figure.
sed -i 's/^max = 0.5$/max = 1e-9/' "$work/mine.toml"
expect 1 "my thresholds out of bounds" -- "$exe" check "$work/mine.toml" "$mine"
grep -q "FAIL compare.max_position_error = " "$work/out" && ok || fail "failing figure not listed: $(cat "$work/out")"
grep -q "FAIL compare.raw_errors.rms_position_error = " "$work/out" && ok || fail "nested figure not listed"

cli_summary check_junit
