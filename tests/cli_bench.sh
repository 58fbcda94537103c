#!/usr/bin/env bash
# `eulerlab bench` (CONTRACT.md): on a small scene, the JSON has exactly the contract's
# keys and `isa` (README) and no others, the final states of the port and the fast path
# are bit-identical, EULERLAB_ISA=baseline forces the baseline path, and a scene the port
# cannot run is refused with exit 2. No timing is checked: speed figures are not tests.
# Usage: cli_bench.sh EULERLAB SCENES_DIR
set -u
exe=$1
scenes=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/cli_checks.sh"

expect 0 "bench a small scene on 2 threads" -- "$exe" bench "$scenes/book-code.toml" --particles 300 --steps 40 \
    --threads 2 --repetitions 3 --json "$work/b.json"
keys=$(jq -r 'keys_unsorted | sort | join(",")' "$work/b.json")
want="fast_mps,identical,isa,obstacles,particles,port_mps,ratio,repetitions,scalar,steps,threads"
[ "$keys" = "$want" ] && ok || fail "JSON keys '$keys', want '$want'"
[ "$(jq -r .identical "$work/b.json")" = true ] && ok || fail "final states not identical"
[ "$(jq -r .particles "$work/b.json")" = 300 ] && ok || fail "--particles not applied"
[ "$(jq -r .threads "$work/b.json")" = 2 ] && ok || fail "--threads not applied"
[ "$(jq -r .steps "$work/b.json")" = 40 ] && ok || fail "--steps not applied"
[ "$(jq -r .repetitions "$work/b.json")" = 3 ] && ok || fail "--repetitions not applied"
[ "$(jq -r .scalar "$work/b.json")" = listing ] && ok || fail "scalar is not the preset's listing"
jq -e '.port_mps > 0 and .fast_mps > 0 and .ratio > 0' "$work/b.json" >/dev/null && ok || fail "non-positive speed"
grep -q "bit-identical" "$work/out" && ok || fail "the printed table does not say bit-identical"
case "$(jq -r .isa "$work/b.json")" in baseline | avx2) ok ;; *) fail "isa is not baseline or avx2" ;; esac

expect 0 "EULERLAB_ISA=baseline forces the baseline path" -- env EULERLAB_ISA=baseline "$exe" bench \
    "$scenes/book-code.toml" --particles 100 --steps 10 --repetitions 1 --json "$work/base.json"
[ "$(jq -r .isa "$work/base.json")" = baseline ] && ok || fail "EULERLAB_ISA=baseline: isa is not baseline"
grep -q "ISA path *baseline" "$work/out" && ok || fail "the printed table does not name the baseline path"
expect 0 "an unknown EULERLAB_ISA runs the best path" -- env EULERLAB_ISA=sse9 "$exe" bench \
    "$scenes/book-code.toml" --particles 100 --steps 10 --repetitions 1
expect_stderr "EULERLAB_ISA=sse9" "the unknown value is named on stderr"

expect 0 "bench in double with --set" -- "$exe" bench "$scenes/book-text.toml" --particles 50 --steps 20 \
    --repetitions 1 --set 'run.scalar="double"' --json "$work/d.json"
[ "$(jq -r .identical "$work/d.json")" = true ] && ok || fail "double: final states not identical"

expect 2 "a scene the port does not implement" -- "$exe" bench "$scenes/book-code.toml" --set run.integrator=rk4 \
    --json "$work/no.json"
expect_stderr "literal port" "refusal names the reason"
expect_no_file "$work/no.json" "refused bench"

cli_summary cli_bench
