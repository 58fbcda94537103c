#!/usr/bin/env bash
# The command line's exit statuses and its promise to write nothing on failure
# (CONTRACT.md: 0 success, 2 bad input or usage, 3 unstable, FILE:LINE:COL messages).
# Usage: cli_exit_codes.sh EULERLAB SCENES_DIR
set -u
exe=$1
scenes=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/cli_checks.sh"

expect 0 "run a preset" -- "$exe" run "$scenes/book-code.toml" --t-end 1 -o "$work/ok.csv" --events "$work/ok-ev.csv"
[ "$(head -1 "$work/ok.csv")" = "t,id,x,y,vx,vy" ] && ok || { fail "trajectory header"; }
[ "$(head -1 "$work/ok-ev.csv")" = "t,id,kind,target,vn_in,vn_out" ] && ok || { fail "events header"; }
# 1000 particles x (10 steps + initial state) + header
[ "$(wc -l <"$work/ok.csv")" = 11001 ] && ok || { fail "row count $(wc -l <"$work/ok.csv")"; }

printf '[world]\nwidth = 10.0\n[run]\ndt = "fast"\n' >"$work/bad.toml"
expect 2 "wrong type in a scene" -- "$exe" run "$work/bad.toml" -o "$work/bad.csv"
expect_stderr "bad.toml:4:6:" "FILE:LINE:COL of a wrong type"
expect_no_file "$work/bad.csv" "bad scene"

expect 2 "bad --set" -- "$exe" run "$scenes/book-code.toml" --set ground.restitution=2 -o "$work/set.csv"
expect_stderr "ground.restitution" "override named"
expect_no_file "$work/set.csv" "bad override"

expect 2 "missing scene file" -- "$exe" run "$work/none.toml" -o "$work/none.csv"
expect_no_file "$work/none.csv" "missing scene"
expect 2 "unknown option" -- "$exe" run "$scenes/book-code.toml" --no-such-option
expect 2 "no subcommand" -- "$exe"
expect 2 "swept with the force response" -- "$exe" run "$scenes/book-code.toml" --collisions swept --response force -o "$work/sw.csv"
expect_no_file "$work/sw.csv" "swept+force"
expect 2 "split with the force response" -- "$exe" run "$scenes/book-code.toml" --collisions split --response force -o "$work/sp.csv"
expect_no_file "$work/sp.csv" "split+force"
expect 2 "t_end not a whole number of steps" -- "$exe" run "$scenes/book-code.toml" --t-end 1.05 -o "$work/te.csv"
expect 2 "sample-dt not a multiple of dt" -- "$exe" run "$scenes/book-code.toml" --sample-dt 0.15 -o "$work/sd.csv"
expect_no_file "$work/sd.csv" "bad sample-dt"

# Smoke in the book's 10 m/s wind at dt = 0.1 s: explicit drag is unstable (exit 3).
expect 3 "unstable run" -- "$exe" run "$scenes/smoke.toml" --set wind.speed=10 --set run.integrator=book -o "$work/smoke.csv" --events "$work/smoke-ev.csv"
expect_stderr "unstable: particle" "names the particle"
expect_stderr "drag stability limit" "names the cause"
expect_no_file "$work/smoke.csv" "unstable run trajectory"
expect_no_file "$work/smoke-ev.csv" "unstable run events"
expect 0 "the same scene with the implicit drag update" -- "$exe" run "$scenes/smoke.toml" --set wind.speed=10 --integrator implicit -o "$work/smoke-ok.csv"

# reference and compare (CONTRACT.md): same CSV formats; the summary's keys; bad options.
expect 0 "reference" -- "$exe" reference "$scenes/drop-ground.toml" --t-end 3 -o "$work/ref.csv" --events "$work/ref-ev.csv" --summary "$work/ref.json"
[ "$(head -1 "$work/ref.csv")" = "t,id,x,y,vx,vy" ] && ok || { fail "reference header"; }
[ "$(wc -l <"$work/ref.csv")" = 32 ] && ok || { fail "reference rows $(wc -l <"$work/ref.csv")"; }
expect 0 "compare" -- "$exe" compare "$scenes/drop-ground.toml" --t-end 3 --summary "$work/cmp.json" -o "$work/cmp.csv"
for key in max_position_error rms_position_error final_position_error max_velocity_error events_sim \
           events_reference first_event_time_error reference_error_estimate sim_seconds reference_seconds \
           integrator dt scalar collisions response rtol solver; do
    grep -q "\"$key\":" "$work/cmp.json" && ok || { fail "compare summary lacks $key"; }
done
# compare --budget: the table on stdout, six rows in the summary and in the CSV.
expect 0 "compare --budget" -- "$exe" compare "$scenes/drop-ground.toml" --t-end 3 --budget \
    --summary "$work/bud.json" --budget-csv "$work/bud.csv"
grep -q "^  fine_dt " "$work/out" && ok || { fail "compare --budget prints no fine_dt row"; }
[ "$(jq '.budget | length' "$work/bud.json")" = 6 ] && ok || { fail "budget rows in the summary"; }
[ "$(jq -r '.budget[0].name' "$work/bud.json")" = baseline ] && ok || { fail "budget starts with the baseline"; }
[ "$(wc -l <"$work/bud.csv")" = 7 ] && ok || { fail "budget CSV rows $(wc -l <"$work/bud.csv")"; }
# compare --growth --dist-plot: the horizon quantiles, the KS distances and the perturbed
# ensemble in the summary, the distribution figure's three files; a perturbation out of
# range is bad input and writes nothing.
expect 0 "compare --growth --dist-plot" -- "$exe" compare "$scenes/book-text.toml" --set particles.count=10 \
    --t-end 12 --growth --dist-plot "$work/dist" --summary "$work/growth.json"
for key in .horizon.median .horizon.p10 .horizon.p90 .distributions.final_x.ks_distance \
           .distributions.impacts.critical_5 .distributions.fast_impacts.p_value .growth.perturbation \
           .growth.growth_factor .growth.horizon.median; do
    jq -e "$key | numbers" "$work/growth.json" >/dev/null && ok || { fail "compare summary lacks $key"; }
done
for f in dist-distribution.csv dist-distribution.png dist-distribution.svg; do
    [ -s "$work/$f" ] && ok || { fail "compare --dist-plot wrote no $f"; }
done
grep -q "^  growth rate" "$work/out" && ok || { fail "compare --growth prints no growth rate"; }
expect 2 "perturbation out of range" -- "$exe" compare "$scenes/drop-ground.toml" --growth --perturbation 0 \
    --summary "$work/z.json"
expect_stderr "--perturbation 0: must be in" "names the perturbation"
expect_no_file "$work/z.json" "perturbation out of range"
expect 2 "unknown solver" -- "$exe" compare "$scenes/drop-ground.toml" --solver nope --summary "$work/x.json"
expect_no_file "$work/x.json" "unknown solver"
expect 2 "negative rtol" -- "$exe" reference "$scenes/drop-ground.toml" --rtol -1 -o "$work/y.csv"
expect_no_file "$work/y.csv" "negative rtol"

cli_summary cli_exit_codes
