#!/usr/bin/env bash
# Output files (README.md, "Exit status"): written through to anything that is not a
# regular file, through symbolic links to their targets, all committed or none, and
# removed when a fatal signal ends the command; run's closing line on stderr.
# Usage: cli_outputs.sh EULERLAB SCENES_DIR
set -u
exe=$1
scenes=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/cli_checks.sh"
scene="$scenes/drop-ground.toml"
header="t,id,x,y,vx,vy"
no_temps() {  # no_temps DESCRIPTION: no PATH.tmp.PID left in the work folder
    if compgen -G "$work/*.tmp.*" >/dev/null; then fail "$1: a temporary was left: $(ls "$work")"; else ok; fi
}

# A device is written through, never replaced (as root, rename would replace /dev/null).
if [ -c /dev/null ]; then
    expect 0 "outputs to /dev/null" -- "$exe" run "$scene" --t-end 1 -o /dev/null --events /dev/null
    [ -c /dev/null ] && ok || fail "/dev/null is no longer a character device"
else
    echo "note: /dev/null is not a character device on this machine; its check is skipped"
fi

# A FIFO is written through: its reader gets the CSV and the FIFO stays a FIFO.
mkfifo "$work/fifo"
timeout 20 cat "$work/fifo" >"$work/from-fifo" &
reader=$!
expect 0 "output to a FIFO" -- timeout 20 "$exe" run "$scene" --t-end 1 -o "$work/fifo"
wait "$reader"
[ -p "$work/fifo" ] && ok || fail "the FIFO was replaced"
[ "$(head -1 "$work/from-fifo")" = "$header" ] && ok || fail "the FIFO's reader did not get the CSV"
[ "$(wc -l <"$work/from-fifo")" = 12 ] && ok || fail "FIFO rows $(wc -l <"$work/from-fifo")"

# A symbolic link stays a link; its target gets the data and keeps its permissions.
echo old >"$work/target.csv"
chmod 640 "$work/target.csv"
ln -s target.csv "$work/link.csv"
expect 0 "output through a link" -- "$exe" run "$scene" --t-end 1 -o "$work/link.csv"
[ -L "$work/link.csv" ] && ok || fail "the link was replaced by a file"
[ "$(head -1 "$work/target.csv")" = "$header" ] && ok || fail "the link's target was not written"
[ "$(stat -c %a "$work/target.csv")" = 640 ] && ok || fail "mode $(stat -c %a "$work/target.csv"), want 640"
ln -s made.csv "$work/dangling.csv"
expect 0 "output through a dangling link" -- "$exe" run "$scene" --t-end 1 -o "$work/dangling.csv"
[ -L "$work/dangling.csv" ] && [ "$(head -1 "$work/made.csv")" = "$header" ] && ok || fail "dangling link target not created"
no_temps "links"

# All or none: a write error on one output (a full device) leaves none of the others.
if [ -c /dev/full ]; then
    expect 1 "one output cannot be written" -- "$exe" run "$scene" --t-end 1 -o /dev/full --events "$work/ev.csv"
    expect_stderr "/dev/full: write failed" "names the file"
    expect_no_file "$work/ev.csv" "the other output of a failed command"
fi

# A fatal signal removes the temporaries and the exit status is 128 + n (SIGINT is
# ignored by background jobs of a script, so SIGTERM and SIGHUP are sent).
for sig in TERM HUP; do
    "$exe" run "$scenes/book-code.toml" --t-end 3000 -o "$work/big.csv" --summary "$work/big.json" 2>"$work/err" &
    pid=$!
    for _ in $(seq 100); do compgen -G "$work/big.csv.tmp.*" >/dev/null && break; sleep 0.1; done
    compgen -G "$work/big.csv.tmp.*" >/dev/null && ok || fail "SIG$sig: no temporary appeared"
    kill -s "$sig" "$pid"
    wait "$pid"
    got=$?
    want=$((128 + $(kill -l "$sig")))
    [ "$got" = "$want" ] && ok || fail "SIG$sig: exit $got, want $want"
    expect_no_file "$work/big.csv" "SIG$sig trajectory"
    expect_no_file "$work/big.json" "SIG$sig summary"
done
# stdout closed early (SIGPIPE): the file output beside it is not left half-written.
"$exe" run "$scenes/book-code.toml" --t-end 30 -o - --events "$work/pipe-ev.csv" 2>/dev/null | head -1 >/dev/null
expect_no_file "$work/pipe-ev.csv" "events beside a closed stdout"
no_temps "signals"

# compare's plot (written by gnuplot) is committed with the other outputs.
expect 0 "compare with a plot" -- "$exe" compare "$scene" --t-end 3 --plot "$work/p" --summary "$work/p.json"
[ -s "$work/p.png" ] && [ -s "$work/p.svg" ] && [ -s "$work/p-compare.csv" ] && ok || fail "plot files missing: $(ls "$work")"
no_temps "plot"

# run says what it did, also when nothing is written.
# (drop-ground: the first impact at t = 2.02 s, so one event by t = 3 s, counted also
# when no events file is asked for)
expect 0 "run without outputs" -- "$exe" run "$scene" --t-end 3
grep -Eq '^run: 30 steps, 1 events, [0-9.e+-]+ s CPU; no output asked for' "$work/err" && ok ||
    { fail "no closing line"; sed 's/^/  stderr: /' "$work/err"; }
expect 0 "run with outputs" -- "$exe" run "$scene" --t-end 3 -o "$work/a.csv" --events "$work/a-ev.csv"
grep -Eq "^run: 30 steps, 1 events, .* s CPU; wrote $work/a.csv, $work/a-ev.csv\$" "$work/err" && ok ||
    { fail "closing line with outputs"; sed 's/^/  stderr: /' "$work/err"; }
expect 0 "--force is accepted" -- "$exe" reference "$scene" --t-end 1 --force -o "$work/f.csv"

cli_summary cli_outputs
