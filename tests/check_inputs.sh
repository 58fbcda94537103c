#!/usr/bin/env bash
# `eulerlab check` refuses input it cannot trust (exit 2, every message naming the file
# at fault, nothing written) instead of crashing, hanging or passing vacuously:
# summaries that are nested absurdly deep, FIFOs, directories; thresholds files that
# check nothing or hold a bad entry; thresholds naming a study or figure the results lack.
# Usage: check_inputs.sh EULERLAB
set -u
exe=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/cli_checks.sh"

res=$work/results
mkdir -p "$res/demo"
echo '{"study": "demo", "figures": {"rate": 0.5, "name": "x"}}' >"$res/demo/summary.json"
entry() {  # entry STUDY [FIGURE]: one threshold that holds for demo
    printf '[[threshold]]\nstudy = "%s"\nfigure = "%s"\nmax = 1.0\n' "$1" "${2:-rate}"
}
check() {  # check STATUS DESCRIPTION THRESHOLDS [TEXT]: exit status and stderr naming TEXT
    # `timeout` turns a hang into a failure (exit 124) instead of a stuck test.
    expect "$1" "$2" -- timeout 20 "$exe" check "$3" "$res" --junit "$work/j.xml"
    [ -n "${4:-}" ] && expect_stderr "$4" "$2"
    expect_no_file "$work/j.xml" "$2"
}

# Item 11: the summary.json of a study.
deep() {  # deep STUDY N: a summary nested N levels deep
    mkdir -p "$res/$1"
    { printf '{"figures": {"rate": '; head -c "$2" /dev/zero | tr '\0' '['; head -c "$2" /dev/zero | tr '\0' ']'; printf '}}'; } \
        >"$res/$1/summary.json"
}
deep deep 150000
entry deep >"$work/deep.toml"
check 2 "summary nested 150000 deep" "$work/deep.toml" "deep/summary.json:1:"
expect_stderr "nested deeper than 64 levels" "depth limit stated"
deep shallow 60
entry shallow >"$work/shallow.toml"
check 2 "summary nested 62 deep is read (its figure is an array)" "$work/shallow.toml" "is an array, not a number"
mkdir -p "$res/fifo" && mkfifo "$res/fifo/summary.json"
entry fifo >"$work/fifo.toml"
check 2 "a FIFO as summary.json" "$work/fifo.toml" "fifo/summary.json: is a FIFO, not a regular file"
mkdir -p "$res/dir/summary.json"
entry dir >"$work/dir.toml"
check 2 "a directory as summary.json" "$work/dir.toml" "dir/summary.json: is a directory, not a regular file"
mkdir -p "$res/broken" && printf '{"figures": {"rate": 0.5,\n  "x": tru}}' >"$res/broken/summary.json"
entry broken >"$work/broken.toml"
check 2 "invalid JSON" "$work/broken.toml" "broken/summary.json:2:"
# Found by fuzz_check: a number beyond double escaped as nlohmann's out_of_range (exit 1).
mkdir -p "$res/huge" && echo '{"figures": {"rate": 2e308}}' >"$res/huge/summary.json"
entry huge >"$work/huge.toml"
check 2 "a number beyond double" "$work/huge.toml" "huge/summary.json: invalid JSON: number overflow parsing '2e308'"
mkdir -p "$res/list" && echo '[1, 2]' >"$res/list/summary.json"
entry list >"$work/list.toml"
check 2 "a summary that is not an object" "$work/list.toml" "list/summary.json:1:1: a summary must be a JSON object"
# Every unreadable summary is listed, each naming its file.
cat "$work/fifo.toml" "$work/dir.toml" "$work/deep.toml" >"$work/three.toml"
check 2 "three bad summaries" "$work/three.toml" "3 problems"
for s in fifo dir deep; do expect_stderr "$s/summary.json" "three bad summaries: $s named"; done

# Item 12: a thresholds file that checks nothing.
: >"$work/empty.toml"
check 2 "empty thresholds file" "$work/empty.toml" "empty.toml: no \[\[threshold\]\] entries"
printf '# only a comment\n\n' >"$work/comment.toml"
check 2 "comment-only thresholds file" "$work/comment.toml" "comment.toml: no \[\[threshold\]\] entries"
printf '[threshold]\nstudy = "demo"\nfigure = "rate"\nmax = 1.0\n' >"$work/single.toml"
check 2 "[threshold] in single brackets" "$work/single.toml" "single.toml:1:1: threshold must be an array of tables"
printf 'threshold = 5\n' >"$work/five.toml"
check 2 "threshold = 5" "$work/five.toml" "five.toml:1:13: threshold must be an array of tables"
check 2 "a directory as the thresholds file" "$res" "results: is a directory, not a regular file"
check 2 "/dev/zero as the thresholds file" /dev/zero "/dev/zero: is a character device, not a regular file"
mkfifo "$work/t.fifo"
check 2 "a FIFO as the thresholds file" "$work/t.fifo" "t.fifo: is a FIFO"
check 2 "a missing thresholds file" "$work/none.toml" "none.toml: cannot open"

# Item 12: bad entries, each at its FILE:LINE:COL, all of them listed.
printf '[[threshold]]\nstudy = "demo"\nfigure = "rate"\nmin = 2.0\nmax = 1.0\n' >"$work/minmax.toml"
check 2 "min > max" "$work/minmax.toml" "minmax.toml:4:7: min = 2 is above max = 1"
{ entry demo; printf 'why = 3\n'; } >"$work/why.toml"
check 2 "a non-string why" "$work/why.toml" "why.toml:5:7: why must be a string"
{ entry demo; printf 'maximum = 3\n'; } >"$work/key.toml"
check 2 "an unknown key" "$work/key.toml" "key.toml:5:1: unknown key 'maximum'"
{ entry demo; printf 'max = true\n'; } | sed '4d' >"$work/bool.toml"
check 2 "a boolean bound" "$work/bool.toml" "bool.toml:4:7: max must be a number"
printf '[[threshold]]\nstudy = "demo"\nfigure = "rate"\nwhy = "no bound"\n' >"$work/nobound.toml"
check 2 "a threshold without bounds" "$work/nobound.toml" "nobound.toml:1:1: a threshold needs min and/or max"
entry ../demo >"$work/dotdot.toml"
check 2 "a study outside the results" "$work/dotdot.toml" "dotdot.toml:2:9: study '../demo' must name a folder"
{ entry demo; printf 'why = 3\n'; entry demo; printf 'foo = 1\n'; } >"$work/two.toml"
check 2 "two bad entries" "$work/two.toml" "2 problems"
expect_stderr "two.toml:5:7:" "two bad entries: first"
expect_stderr "two.toml:10:1:" "two bad entries: second"

# Item 12: the results must hold what the thresholds name.
{ entry demo; entry absent; } >"$work/absent.toml"
check 2 "a study without a summary" "$work/absent.toml" "absent.toml:6:9: study 'absent' has no summary"
{ entry demo; entry demo missing; } >"$work/missing.toml"
check 2 "a figure missing from the summary" "$work/missing.toml" "missing.toml:7:10: figure 'missing' is not in"
entry demo name >"$work/string.toml"
check 2 "a figure that is a string" "$work/string.toml" "string.toml:3:10: figure 'name' in .* is a string"
expect 2 "a missing results folder" -- "$exe" check "$work/absent.toml" "$work/none"
expect_stderr "none: the results folder does not exist" "missing results folder named"

# And what holds still passes.
entry demo >"$work/ok.toml"
expect 0 "a file that holds" -- "$exe" check "$work/ok.toml" "$res"
grep -q "check: 1 of 1 thresholds hold" "$work/out" && ok || fail "count line: $(cat "$work/out")"

cli_summary check_inputs
