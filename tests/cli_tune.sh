#!/usr/bin/env bash
# `eulerlab tune` (CONTRACT.md): exit 0 when it ran, with a recommendation that meets the
# tolerance; exit 2 for bad input (a bad scene, a bad tolerance, a tolerance below what
# the reference resolves), with nothing written.
# Usage: cli_tune.sh EULERLAB SCENES_DIR
set -u
exe=$1
scenes=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/cli_checks.sh"

json() {  # json FILE FILTER: a value of the JSON file
    jq -r "$2" "$1"
}

# A loose tolerance on a one-particle scene: something passes, and its error is within it.
expect 0 "tune a small scene" -- "$exe" tune "$scenes/drop-obstacle.toml" --tolerance 0.5 --json "$work/t.json"
grep -q "^recommended: " "$work/out" && ok || fail "no recommendation line in the table"
grep -q "largest passing dt" "$work/out" && ok || fail "no table header"
err=$(json "$work/t.json" '.recommendation.max_position_error')
tol=$(json "$work/t.json" '.tolerance')
awk -v e="$err" -v t="$tol" 'BEGIN { exit !(e + 0 > 0 && e + 0 <= t + 0) }' && ok ||
    fail "recommended error '$err' not within the tolerance '$tol'"
n=$(json "$work/t.json" '.configurations | length')
[ "$n" = 22 ] && ok || fail "$n configurations, want 22 (8 discrete + 7 swept + 7 split)"

# Nothing meets a tolerance that a book preset over a few seconds cannot reach: still exit 0.
expect 0 "nothing meets the tolerance" -- "$exe" tune "$scenes/book-code.toml" --t-end 2 --particles 5 \
    --integrator book --no-swept --no-split --tolerance 1e-4
grep -q "^no configuration passes" "$work/out" && ok || fail "no 'no configuration passes' line"

printf '[world]\nwidth = 10.0\n[run]\ndt = "fast"\n' >"$work/bad.toml"
expect 2 "bad scene" -- "$exe" tune "$work/bad.toml" --tolerance 1 --json "$work/bad.json"
expect_stderr "bad.toml:4:6:" "FILE:LINE:COL of a wrong type"
expect_no_file "$work/bad.json" "bad scene"
expect 2 "missing scene" -- "$exe" tune "$work/none.toml" --tolerance 1
expect 2 "bad --set" -- "$exe" tune "$scenes/drop-ground.toml" --set ground.restitution=2 --tolerance 1

expect 2 "tolerance below the reference's resolution" -- "$exe" tune "$scenes/drop-ground.toml" --tolerance 1e-13 \
    --json "$work/fine.json"
expect_stderr "below what the reference resolves" "says why"
expect_no_file "$work/fine.json" "refused tolerance"
expect 2 "zero tolerance" -- "$exe" tune "$scenes/drop-ground.toml" --tolerance 0
expect 2 "negative tolerance" -- "$exe" tune "$scenes/drop-ground.toml" --tolerance -1
expect 2 "no tolerance" -- "$exe" tune "$scenes/drop-ground.toml"
expect 2 "unknown integrator" -- "$exe" tune "$scenes/drop-ground.toml" --tolerance 1 --integrator nope

cli_summary cli_tune
