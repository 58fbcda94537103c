#!/usr/bin/env bash
# What the report's files must not hold and what a run must not hide: no machine path
# (the project's absolute source path) in any results file, and plain progress lines
# when stderr is not a terminal.
# Usage: report_hygiene.sh EULERLAB RESULTS_DIR SOURCE_DIR
set -u
exe=$1
results=$2
source_dir=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/cli_checks.sh"

if grep -rl --exclude='*.png' -- "$source_dir" "$results" >"$work/hits"; then
    fail "machine path $source_dir in:"; sed 's/^/  /' "$work/hits"
else
    ok
fi

expect 0 "a study with stderr to a file" -- "$exe" study tunnelling --quick --out "$work/results"
expect_stderr "tunnelling: started" "start line"
expect_stderr "tunnelling: done" "end line"
cli_summary report_hygiene
