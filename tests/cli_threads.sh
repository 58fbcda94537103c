#!/usr/bin/env bash
# --threads (CONTRACT.md): run, reference and compare write the same files for 1 and 3
# threads (trajectory, events, errors), and a bad thread count is a usage error.
# Usage: cli_threads.sh EULERLAB SCENES_DIR
set -u
exe=$1
scenes=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/cli_checks.sh"

for t in 1 3; do
    expect 0 "run on $t threads" -- "$exe" run "$scenes/book-code.toml" --set particles.count=90 --t-end 8 \
        --set 'particles.spawn_min=[0.0,105.0]' --set 'particles.spawn_max=[1024.0,300.0]' \
        --set 'particles.velocity=[-40.0,-5.0]' \
        --threads "$t" -o "$work/run$t.csv" --events "$work/ev$t.csv" --summary "$work/sum$t.json"
    expect 0 "compare on $t threads" -- "$exe" compare "$scenes/book-text.toml" --set particles.count=9 --t-end 3 \
        --threads "$t" -o "$work/cmp$t.csv" --events "$work/cev$t.csv"
    expect 0 "reference on $t threads" -- "$exe" reference "$scenes/book-text.toml" --set particles.count=7 \
        --t-end 3 --threads "$t" -o "$work/ref$t.csv" --events "$work/rev$t.csv"
done
cmp -s "$work/run1.csv" "$work/run3.csv" && ok || fail "run: trajectories differ between 1 and 3 threads"
cmp -s "$work/ev1.csv" "$work/ev3.csv" && ok || fail "run: events differ between 1 and 3 threads"
[ "$(wc -l < "$work/ev1.csv")" -gt 1 ] && ok || fail "run: no events to compare"
[ "$(jq -r .threads "$work/sum3.json")" = 3 ] && ok || fail "run summary does not say 3 threads"
cmp -s "$work/cmp1.csv" "$work/cmp3.csv" && ok || fail "compare: errors differ between 1 and 3 threads"
cmp -s "$work/cev1.csv" "$work/cev3.csv" && ok || fail "compare: events differ between 1 and 3 threads"
cmp -s "$work/ref1.csv" "$work/ref3.csv" && ok || fail "reference: trajectories differ between 1 and 3 threads"
cmp -s "$work/rev1.csv" "$work/rev3.csv" && ok || fail "reference: events differ between 1 and 3 threads"

expect 2 "zero threads" -- "$exe" run "$scenes/book-text.toml" --threads 0 -o "$work/zero.csv"
expect_no_file "$work/zero.csv" "refused run"
expect 2 "run.threads = 0 in the scene" -- "$exe" run "$scenes/book-text.toml" --set run.threads=0 -o "$work/zero.csv"
expect_stderr "run.threads" "the message names the key"

cli_summary cli_threads
