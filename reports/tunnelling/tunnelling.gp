# Tunnelling study (studies/tunnelling.cpp): fraction of particles that pass an obstacle
# without a response, measured (points) beside the geometric prediction (lines).
# Variables set with -e:
#   panel       "ratio": against the step ratio v dt/(2R); "impact": against b/(R + r)
#   data        CSV collisions,tolerance,kind,ratio,b,b_over_reach,particles,tunnelled,
#               fraction,predicted,abs_error,standard_error
#   prediction  ratio panel: CSV ratio,head_on_tol0,beam_tol0,head_on_tol1,beam_tol1
#               impact panel: CSV b_over_reach,ratio_0.25,ratio_1,ratio_5
#   out         output path without extension; fmt "png" or "svg"
if (fmt eq "svg") { set terminal svg size 900,620 dynamic font "sans,12"; set output out.".svg" } \
else { set terminal pngcairo size 900,620 font "sans,11"; set output out.".png" }
set datafile separator ","
# No floating-point exception handler around each expression evaluated on a data row:
# gnuplot otherwise wraps every such expression in a sigsetjmp and two sigaction calls
# (system calls), a large share of its CPU time on long tables. Nothing here can raise
# SIGFPE: gnuplot tests integer division by zero itself (the row is undefined), and
# x86-64 runs with floating-point traps masked.
set datafile nofpe_trap
set grid lc rgb "#dddddd"
set ylabel "tunnel fraction (passed without a response)"
set yrange [-0.03:1.03]
set key box opaque samplen 2.5 spacing 1.1 font ",10"

is(c, t, k) = (strcol(1) eq c && abs($2 - t) < 1e-9 && strcol(3) eq k)
at(c, ratio) = (strcol(1) eq c && abs($4 - ratio) < 1e-9)

# Each series is one key entry (line: the prediction, points: the measurement, drawn by a
# NaN plot in the same style), so that the key stays short and clear of the data.
if (panel eq "ratio") {
  set title "Tunnelling against the step ratio (R = 20 m, r = 0.1 m, dt = 0.1 s)\nlines: geometric prediction, points: discrete collisions"
  set xlabel "step ratio v dt / (2R)  (log scale)"
  set logscale x
  set xrange [0.04:25]
  set format x "%g"
  set key left top
  plot prediction using 1:2 every ::1 with lines lw 2 lc rgb "#1f4e9a" notitle, \
       prediction using 1:3 every ::1 with lines lw 2 lc rgb "#c0392b" notitle, \
       prediction using 1:4 every ::1 with lines lw 2 dt 2 lc rgb "#1f4e9a" notitle, \
       prediction using 1:5 every ::1 with lines lw 2 dt 2 lc rgb "#c0392b" notitle, \
       data using (is("discrete", 0, "fixed_b") ? $4 : NaN):9 every ::1 with points pt 7 ps 1.0 lc rgb "#1f4e9a" notitle, \
       data using (is("discrete", 0, "beam") ? $4 : NaN):9 every ::1 with points pt 5 ps 0.9 lc rgb "#c0392b" notitle, \
       data using (is("discrete", 1, "fixed_b") ? $4 : NaN):9 every ::1 with points pt 6 ps 1.3 lc rgb "#1f4e9a" notitle, \
       data using (is("discrete", 1, "beam") ? $4 : NaN):9 every ::1 with points pt 4 ps 1.2 lc rgb "#c0392b" notitle, \
       NaN with linespoints lw 2 pt 7 ps 1.0 lc rgb "#1f4e9a" title "head-on, tol 0", \
       NaN with linespoints lw 2 pt 5 ps 0.9 lc rgb "#c0392b" title "beam (b uniform in [0, R+r)), tol 0", \
       NaN with linespoints lw 2 dt 2 pt 6 ps 1.3 lc rgb "#1f4e9a" title "head-on, tol 1 m", \
       NaN with linespoints lw 2 dt 2 pt 4 ps 1.2 lc rgb "#c0392b" title "beam, tol 1 m", \
       data using (strcol(1) eq "swept" ? $4 : NaN):9 every ::1 with points pt 2 ps 1.0 lc rgb "black" title "swept (every series)"
} else {
  set title "Tunnelling against the impact parameter (tol 0, dt = 0.1 s)\nlines: geometric prediction, points: discrete collisions"
  set xlabel "impact parameter b / (R + r)"
  set xrange [-0.02:1.02]
  set key at graph 0.5, 0.27 center
  plot prediction using 1:2 every ::1 with lines lw 2 lc rgb "#2e7d32" notitle, \
       prediction using 1:3 every ::1 with lines lw 2 lc rgb "#1f4e9a" notitle, \
       prediction using 1:4 every ::1 with lines lw 2 lc rgb "#c0392b" notitle, \
       data using (at("discrete", 0.25) ? $6 : NaN):9 every ::1 with points pt 7 ps 1.0 lc rgb "#2e7d32" notitle, \
       data using (at("discrete", 1) ? $6 : NaN):9 every ::1 with points pt 5 ps 0.9 lc rgb "#1f4e9a" notitle, \
       data using (at("discrete", 5) ? $6 : NaN):9 every ::1 with points pt 9 ps 1.1 lc rgb "#c0392b" notitle, \
       NaN with linespoints lw 2 pt 7 ps 1.0 lc rgb "#2e7d32" title "v dt/(2R) = 0.25", \
       NaN with linespoints lw 2 pt 5 ps 0.9 lc rgb "#1f4e9a" title "v dt/(2R) = 1", \
       NaN with linespoints lw 2 pt 9 ps 1.1 lc rgb "#c0392b" title "v dt/(2R) = 5", \
       data using (strcol(1) eq "swept" ? $6 : NaN):9 every ::1 with points pt 2 ps 1.0 lc rgb "black" title "swept (all three)"
}
