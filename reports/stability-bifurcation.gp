# Stability study (studies/stability_smoke.cpp): bifurcation diagram of the book scheme's
# drag map. Smoke (m = 1 g, r = 5 cm) in the book's 10 m/s wind, run from rest at every dt
# of the scan; the velocity along the equilibrium direction over v_eq for the last steps
# of each run (after the transient). A dt whose run left the simulator's bounds is marked
# at the top.
# Variables set with -e:
#   data     CSV scene,integrator,dt,dt_over_unit,bounded,period,u
#   limit    s: the linear limit m/(k v_eq); diverges: s, first dt at which a run from rest diverges
#   win_lo, win_hi  s: the first bounded window above it (NaN: none)
#   v_eq, k  m/s, kg/m: for the title
#   out      output path without extension; fmt "png" or "svg"
if (fmt eq "svg") { set terminal svg size 900,640 dynamic font "sans,12"; set output out.".svg" } \
else { set terminal pngcairo size 900,640 font "sans,11"; set output out.".png" }
set datafile separator ","
# No floating-point exception handler around each expression evaluated on a data row:
# gnuplot otherwise wraps every such expression in a sigsetjmp and two sigaction calls
# (system calls), a large share of its CPU time on long tables. Nothing here can raise
# SIGFPE: gnuplot tests integer division by zero itself (the row is undefined), and
# x86-64 runs with floating-point traps masked.
set datafile nofpe_trap
set grid lc rgb "#dddddd"
set xlabel "time step dt (s)"
set ylabel "velocity along the equilibrium direction / v_{eq}, after the transient"
set yrange [-1.2:2.6]
set bmargin 8
set xrange [0.015:0.105]
set key at screen 0.5, screen 0.02 center bottom horizontal maxrows 2 box font ",10" spacing 1.1 width 1
set title sprintf("Book scheme's drag map, smoke (1 g, 5 cm) from rest in the book's 10 m/s wind\nk = ½ρC_dA = %.3g kg/m, v_{eq} = %.4g m/s, linear limit dt* = m/(k v_{eq}) = %.4g s", k, v_eq, limit)
set arrow 1 from limit, graph 0 to limit, graph 1 nohead dt 2 lw 1.5 lc rgb "#1f4e9a"
set arrow 2 from diverges, graph 0 to diverges, graph 1 nohead dt 3 lw 1.5 lc rgb "#c0392b"
set arrow 3 from 0.1, graph 0 to 0.1, graph 1 nohead dt 4 lw 1.5 lc rgb "gray30"
set label 3 "book's dt = 0.1 s" at 0.099, 2.45 right font ",9"
if (win_lo == win_lo) { set object 1 rect from win_lo, graph 0 to win_hi, graph 1 fc rgb "#2e7d32" fs transparent solid 0.25 noborder behind }
# The book scheme's rows in the book's wind in one pass over the CSV, as a block of the
# columns drawn (their text as written, so the same numbers): dt, bounded, u. The three
# layers then read those rows alone instead of the whole file each.
set table $book separator comma
plot data using (strcol(3)):(strcol(5)):(strcol(7)) every ::1 with table \
     if (strcol(1) eq "smoke_wind" && strcol(2) eq "book")
unset table
plot $book using ($2 == 1 ? $1 : NaN):3 with dots lc rgb "#000000" notitle, \
     $book using ($2 == 1 ? $1 : NaN):3 with points pt 7 ps 0.15 lc rgb "#000000" title "speeds after the transient (bounded runs)", \
     $book using ($2 == 0 ? $1 : NaN):(2.3) with points pt 2 ps 0.4 lc rgb "#c0392b" title "run from rest diverged", \
     NaN with lines dt 2 lw 1.5 lc rgb "#1f4e9a" title "linear limit m/(k v_{eq})", \
     NaN with lines dt 3 lw 1.5 lc rgb "#c0392b" title "first divergence from rest", \
     NaN with boxes fs solid 0.25 lc rgb "#2e7d32" title "bounded again"
