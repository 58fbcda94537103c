#!/usr/bin/env bash
# The comparison figure draws what it claims: every curve of reports/compare.gp, fed by
# `eulerlab compare --plot`, has connected points (checked on gnuplot's `set table`
# output), and the checker itself catches a series that is only isolated points.
# Usage: plot_series.sh EULERLAB SCENES_DIR REPORTS_DIR
set -u
exe=$1
scenes=$2
reports=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/cli_checks.sh"
checker="$(dirname "$0")/check_plot_series.awk"

expect 0 "compare --plot" -- "$exe" compare "$scenes/book-code.toml" --set particles.count=4 --t-end 5 \
    --plot "$work/cmp"
tabulate() {  # tabulate DATA PARTICLES TABLE: the script's curves as gnuplot tables
    gnuplot -e "data='$1'; particles=$2; ref_error=1e-6; title=''; out=''; fmt='png'; table='$3'" \
        "$reports/compare.gp"
}
tabulate "$work/cmp-compare.csv" 4 "$work/table.txt" && ok || fail "gnuplot table"
if awk -f "$checker" "$work/table.txt" >"$work/check.txt"; then ok; else fail "broken series"; cat "$work/check.txt"; fi
# 4 reference lines + 4 point sets + 4 error lines + the estimate line
grep -q "^13 curves, 0 broken" "$work/check.txt" && ok || { fail "curve count"; cat "$work/check.txt"; }

# The distribution figure (reports/compare-distribution.gp): six CDF step curves, each connected.
expect 0 "compare --dist-plot" -- "$exe" compare "$scenes/book-text.toml" --set particles.count=8 --t-end 12 \
    --dist-plot "$work/cmp"
gnuplot -e "data='$work/cmp-distribution.csv'; title=''; ks_x=''; ks_impacts=''; ks_fast=''; min_speed=1.96; \
    out=''; fmt='png'; table='$work/dist-table.txt'" "$reports/compare-distribution.gp" && ok || fail "gnuplot table (distribution)"
if awk -f "$checker" "$work/dist-table.txt" >"$work/dist-check.txt"; then ok; else fail "broken distribution series"; cat "$work/dist-check.txt"; fi
grep -q "^6 curves, 0 broken" "$work/dist-check.txt" && ok || { fail "distribution curve count"; cat "$work/dist-check.txt"; }

# Positive control: one particle's samples interleaved with another's and filtered out
# (the old layout) leave isolated points, which the checker must flag.
awk -F, 'NR > 1 && !/^#/ && NF > 1 { print; print "" }' "$work/cmp-compare.csv" >"$work/isolated.csv"
tabulate "$work/isolated.csv" 1 "$work/isolated-table.txt" && ok || fail "gnuplot table (control)"
if awk -f "$checker" "$work/isolated-table.txt" >/dev/null; then fail "checker passed isolated points"; else ok; fi
cli_summary plot_series
