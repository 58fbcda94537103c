#!/usr/bin/env bash
# Prints a results file with its measured timings taken out (README, "Output files":
# measured columns), so that two runs of a study can be compared byte for byte:
#   CSV       columns whose header name ends in _measured_s
#   JSON      keys ending in _measured_s, at any depth
#   Markdown  table columns whose header cell ends in "(measured)"
# Anything else is printed as it is.
# Usage: strip_measured.sh FILE
set -eu
f=$1
case "$f" in
*.csv)
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) keep[i] = $i !~ /_measured_s$/ }
             { out = ""; n = 0
               for (i = 1; i <= NF; i++) if (keep[i]) { out = out (n++ ? "," : "") $i }
               print out }' "$f" ;;
*.json)
    jq -S 'walk(if type == "object" then with_entries(select(.key | endswith("_measured_s") | not)) else . end)' "$f" ;;
*.md)
    # A table starts at a "|" line after a line that is not one: its header.
    awk -F'|' '!/^\|/ { intable = 0; print; next }
               !intable { intable = 1; delete drop
                          for (i = 2; i < NF; i++) { c = $i; gsub(/^ +| +$/, "", c); drop[i] = c ~ /\(measured\)$/ } }
               { out = "|"; for (i = 2; i < NF; i++) if (!drop[i]) out = out $i "|"; print out }' "$f" ;;
*) cat "$f" ;;
esac
