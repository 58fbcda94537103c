# Reads gnuplot `set table` output and fails when a plotted curve has no two connected
# points (no two consecutive in-range samples): the sign of a `with lines` series that
# draws nothing. Prints one line per broken curve and a summary; exit 1 on any.
/^# Curve [0-9]+ of/ { finish(); curve = $3; run = 0; best = 0; points = 0; next }
/^# Curve title:/ { title = substr($0, 16); next }
/^#/ { next }
/^[[:space:]]*$/ { run = 0; next }
{ points++; if ($NF == "i") { run++; if (run > best) best = run } else run = 0 }
function finish() {
    if (curve == "") return
    curves++
    if (best < 2) { broken++; printf "broken curve %s (%s): %d points, longest connected run %d\n", curve, title, points, best }
}
END { finish(); printf "%d curves, %d broken\n", curves, broken; exit (broken > 0 || curves == 0) }
