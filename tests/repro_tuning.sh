#!/usr/bin/env bash
# Reproducible decisions (README, "Output files"): the quick tuning study, the study that
# decides, run twice, the second time beside a CPU hog (a busy loop this script starts
# and kills), writes the same files, except the columns named as measured time
# (strip_measured.sh). Decisions on counted work cannot move with the machine's load.
# The first run is the one study.tuning made (RESULTS_DIR/tuning) when given, so that
# `make test` runs the study once less.
# Usage: repro_tuning.sh EULERLAB [RESULTS_DIR]
set -u
exe=$1
first=${2:-}
here=$(dirname "$0")
work=$(mktemp -d)
hog=
cleanup() { [ -n "$hog" ] && kill "$hog" 2>/dev/null; rm -rf "$work"; }
trap cleanup EXIT
. "$here/cli_checks.sh"

if [ -n "$first" ] && [ -f "$first/tuning/summary.json" ]; then
    mkdir -p "$work/a" && cp -r "$first/tuning" "$work/a/" && ok
else
    expect 0 "quick tuning study, first run" -- "$exe" study tuning --quick --out "$work/a"
fi
( while :; do :; done ) &
hog=$!
expect 0 "quick tuning study beside a CPU hog" -- "$exe" study tuning --quick --out "$work/b"
kill "$hog"
wait "$hog" 2>/dev/null
hog=

(cd "$work/a" && find . -type f | sort) >"$work/files-a"
(cd "$work/b" && find . -type f | sort) >"$work/files-b"
cmp -s "$work/files-a" "$work/files-b" && ok || { fail "the runs wrote different files"; diff "$work/files-a" "$work/files-b"; }
while read -r f; do
    [ -f "$work/b/$f" ] || continue
    if cmp -s <("$here/strip_measured.sh" "$work/a/$f") <("$here/strip_measured.sh" "$work/b/$f"); then
        ok
    else
        fail "$f differs beyond its measured columns:"
        diff <("$here/strip_measured.sh" "$work/a/$f") <("$here/strip_measured.sh" "$work/b/$f") | head -8 | sed 's/^/  /'
    fi
done <"$work/files-a"
cli_summary repro_tuning
