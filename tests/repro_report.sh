#!/usr/bin/env bash
# Reproducible report (README, "Output files": measured time): `eulerlab report --quick`
# run twice, the second time beside a CPU hog (a busy loop this script starts and kills),
# writes the same files with the same bytes once measured time is taken out
# (strip_measured.sh: columns and key figures named as measured, "(measured: ...)"
# parentheses, plots named -measured). Every decision rests on counted work, so none can
# move with the machine's load. The strip itself is checked to keep what is not measured.
# Usage: repro_report.sh EULERLAB FIRST_REPORT_DIR
#   FIRST_REPORT_DIR  a quick report written by this binary (the report.page test's, run
#                     first); when it is older than the binary the script writes its own
set -u
exe=$(readlink -f "$1")
first=$2
here=$(dirname "$0")
work=$(mktemp -d)
hog=
cleanup() { [ -n "$hog" ] && kill "$hog" 2>/dev/null; rm -rf "$work"; }
trap cleanup EXIT
. "$here/cli_checks.sh"

# The strip keeps what is not measured: a changed value in a plain column shows.
printf 'a,t_measured_s\n1,2\n' >"$work/s1.csv"
printf 'a,t_measured_s\n9,2\n' >"$work/s2.csv"
printf 'a,t_measured_s\n1,5\n' >"$work/s3.csv"
cmp -s <("$here/strip_measured.sh" "$work/s1.csv") <("$here/strip_measured.sh" "$work/s2.csv") \
    && fail "strip_measured.sh hides a plain column" || ok
cmp -s <("$here/strip_measured.sh" "$work/s1.csv") <("$here/strip_measured.sh" "$work/s3.csv") \
    && ok || fail "strip_measured.sh keeps a measured column"
printf 'x (measured: 1.5x) y\n' >"$work/p1.md"
printf 'x (measured: 2.5x) z\n' >"$work/p2.md"
cmp -s <("$here/strip_measured.sh" "$work/p1.md") <("$here/strip_measured.sh" "$work/p2.md") \
    && fail "strip_measured.sh hides prose outside a measured parenthesis" || ok

# The page test's report, when this binary wrote it; else a first run of our own.
if [ ! "$first/index.html" -nt "$exe" ]; then
    first=$work/a
    expect 0 "quick report, first run" -- "$exe" report --quick --out "$first"
fi
( while :; do :; done ) &
hog=$!
expect 0 "quick report beside a CPU hog" -- "$exe" report --quick --out "$work/b"
kill "$hog"
wait "$hog" 2>/dev/null
hog=

# Files of the report itself: written by this binary (a file older than it is left over
# from an earlier build in the same folder), not the screenshot the page test adds.
(cd "$first" && find . -type f -newer "$exe" ! -name index-screenshot.png | sort) >"$work/files-a"
(cd "$work/b" && find . -type f | sort) >"$work/files-b"
cmp -s "$work/files-a" "$work/files-b" && ok || { fail "the runs wrote different files"; diff "$work/files-a" "$work/files-b"; }
n=0
while read -r f; do
    [ -f "$work/b/$f" ] || continue
    n=$((n + 1))
    if cmp -s <("$here/strip_measured.sh" "$first/$f") <("$here/strip_measured.sh" "$work/b/$f"); then
        ok
    else
        fail "$f differs beyond its measured time:"
        diff <("$here/strip_measured.sh" "$first/$f") <("$here/strip_measured.sh" "$work/b/$f") | head -8 | sed 's/^/  /'
    fi
done <"$work/files-a"
echo "compared $n files"
cli_summary repro_report
