#!/usr/bin/env bash
# The corpus of bad inputs (tests/bad_inputs/*.case): each case must end with its exit
# status, say its message (at the scene file's LINE:COL where the file is at fault) and
# leave the folder it ran in exactly as it was: no output, no temporary.
#
# A case file holds "key: value" lines, then optionally a line "--- scene ---" followed by
# the scene (written to $scene, outside the folder the command runs in):
#   command: the command line, evaluated by bash with $exe, $scene and $scenes (the
#            shipped scenes) set; it runs inside an empty folder
#   setup:   (optional, repeatable) a shell command run in that folder first
#   exit:    the expected exit status
#   stderr:  a fragment the error message must contain
#   at:      (optional) LINE:COL: the message must start "eulerlab: $scene:LINE:COL: "
#   not:     (optional) a fragment the message must not contain
# Usage: bad_inputs.sh EULERLAB SCENES_DIR CORPUS_DIR
set -u
exe=$(realpath "$1")
scenes=$(realpath "$2")
corpus=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/cli_checks.sh"

field() {  # field FILE KEY: the values of KEY, one per line (header part only)
    sed -n '/^--- scene ---$/q; s/^'"$2"': //p' "$1"
}
listing() {  # every entry of the folder with its type, size, mode and content hash
    (cd "$1" && find . -mindepth 1 -printf '%p %y %s %m %l\n' | sort && find . -type f -exec md5sum {} + | sort)
}

cases=0
for case in "$corpus"/*.case; do
    name=$(basename "$case" .case)
    cases=$((cases + 1))
    dir="$work/$name"
    mkdir -p "$dir"
    scene="$work/$name.toml"
    sed -n '/^--- scene ---$/,$p' "$case" | tail -n +2 >"$scene"
    while IFS= read -r step; do
        [ -n "$step" ] && (cd "$dir" && eval "$step")
    done < <(field "$case" setup)
    before=$(listing "$dir")
    command=$(field "$case" command)
    (cd "$dir" && eval "$command") >"$work/out" 2>"$work/err"
    got=$?
    want=$(field "$case" exit)
    [ "$got" = "$want" ] && ok || { fail "$name: exit $got, want $want"; sed 's/^/  stderr: /' "$work/err"; }
    fragment=$(field "$case" stderr)
    grep -qF -- "$fragment" "$work/err" && ok || { fail "$name: stderr lacks '$fragment'"; sed 's/^/  stderr: /' "$work/err"; }
    at=$(field "$case" at)
    if [ -n "$at" ]; then
        head -1 "$work/err" | grep -qF -- "eulerlab: $scene:$at: " && ok ||
            { fail "$name: message not at $scene:$at"; sed 's/^/  stderr: /' "$work/err"; }
    fi
    never=$(field "$case" not)
    if [ -n "$never" ]; then
        grep -qF -- "$never" "$work/err" && { fail "$name: stderr says '$never'"; sed 's/^/  stderr: /' "$work/err"; } || ok
    fi
    after=$(listing "$dir")
    [ "$before" = "$after" ] && ok || { fail "$name: the folder changed"; diff <(echo "$before") <(echo "$after") | sed 's/^/  /'; }
done
[ "$cases" -gt 0 ] && ok || fail "no cases in $corpus"
echo "bad_inputs: $cases cases"
cli_summary bad_inputs
