# Checks shared by the CLI test scripts (sourced; needs $work, a scratch folder).
# Each check counts into $passes or $fails; a script ends with cli_summary.
passes=0
fails=0

ok() { passes=$((passes + 1)); }
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

expect() {  # expect STATUS DESCRIPTION -- COMMAND...: the command's exit status
    local want=$1 what=$2
    shift 3
    "$@" >"$work/out" 2>"$work/err"
    local got=$?
    if [ "$got" != "$want" ]; then
        fail "$what: exit $got, want $want"; sed 's/^/  stderr: /' "$work/err"
    else
        ok
    fi
}
expect_no_file() {  # expect_no_file PATH DESCRIPTION: nothing (not even a temporary) written
    if [ -e "$1" ] || compgen -G "$1.tmp.*" >/dev/null; then fail "$2: $1 was written"; else ok; fi
}
expect_stderr() {  # expect_stderr TEXT DESCRIPTION: the last command's stderr says TEXT
    if grep -q -- "$1" "$work/err"; then ok; else fail "$2: stderr lacks '$1'"; sed 's/^/  stderr: /' "$work/err"; fi
}
cli_summary() {  # cli_summary NAME: the closing line, and the script's status
    echo "$1: $passes passed, $fails failed"
    [ "$fails" = 0 ]
}
