#!/usr/bin/env bash
# Prints a results file with its measured timings taken out (README, "Output files":
# measured time), so that two runs of a study or of the whole report can be compared
# byte for byte. What is measured time, and nothing else:
#   names     a CSV column, JSON key or key figure whose name ends in _measured_s,
#             _measured_ns or _measured_ratio
#   tables    a Markdown or HTML table column whose header ends in "(measured)"; in a key
#             figure table (figure | value | ...) the value of a row named as above
#   prose     a parenthesis that opens with "measured:", e.g. "(measured: 5.29x)"
#   figures   a plot whose file name ends in -measured (.png, .svg): it draws measured time
# Anything else is printed as it is.
# Usage: strip_measured.sh FILE
set -eu
f=$1
name_re='_measured_(s|ns|ratio)$'
# The prose rule, for awk and for jq (Oniguruma) alike.
span_re='[(]measured: [^)]*[)]'
case "$f" in
*-measured.png | *-measured.svg)
    echo "(measured figure)" ;;
*.csv)
    awk -F, -v re="$name_re" 'NR == 1 { for (i = 1; i <= NF; i++) keep[i] = $i !~ re }
             { out = ""; n = 0
               for (i = 1; i <= NF; i++) if (keep[i]) { out = out (n++ ? "," : "") $i }
               print out }' "$f" ;;
*.json)
    jq -S --arg re "$name_re" --arg span "$span_re" \
        'walk(if type == "object" then with_entries(select(.key | test($re) | not))
              elif type == "string" then gsub($span; "(measured)") else . end)' "$f" ;;
*.md)
    # A table starts at a "|" line after a line that is not one: its header.
    awk -F'|' -v re="$name_re" -v span="$span_re" '
        { gsub(span, "(measured)") }
        !/^\|/ { intable = 0; print; next }
        !intable { intable = 1; delete drop; figures = 0
                   for (i = 2; i < NF; i++) { c = $i; gsub(/^ +| +$/, "", c); drop[i] = c ~ /\(measured\)$/ }
                   c = $2; gsub(/^ +| +$/, "", c); figures = c == "figure" }
        { out = "|"; name = $2; gsub(/^ +| +$/, "", name)
          for (i = 2; i < NF; i++) if (!drop[i]) out = out (figures && i == 3 && name ~ re ? " (measured) " : $i) "|"
          print out }' "$f" ;;
*.html)
    # The report writes one table row per line: <tr><th>..</th>...</tr> heads a table.
    awk -v re="$name_re" -v span="$span_re" '
        function cells(line, arr,    n) {
            sub(/^<tr><t[hd]>/, "", line); sub(/<\/t[hd]><\/tr>$/, "", line)
            return split(line, arr, /<\/t[hd]><t[hd]>/)
        }
        { gsub(span, "(measured)") }
        /^<tr><th>/ { n = cells($0, h); delete drop
                      for (i = 1; i <= n; i++) drop[i] = h[i] ~ /\(measured\)$/
                      figures = h[1] == "figure" }
        /^<tr><td>/ { n = cells($0, d); out = "<tr>"
                      for (i = 1; i <= n; i++) if (!drop[i])
                          out = out "<td>" (figures && i == 2 && d[1] ~ re ? "(measured)" : d[i]) "</td>"
                      print out "</tr>"; next }
        /^<tr><th>/ { out = "<tr>"; for (i = 1; i <= n; i++) if (!drop[i]) out = out "<th>" h[i] "</th>"
                      print out "</tr>"; next }
        { print }' "$f" ;;
*) cat "$f" ;;
esac
