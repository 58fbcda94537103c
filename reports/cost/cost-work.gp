# Cost study (studies/cost.cpp): work-precision diagram. Max position error against the
# reference (m) over the cost, per integrator (lines over dt; adaptive over its tolerance)
# and for the reference over rtol; the Pareto front (counted-work plot only: it is chosen
# on counted work). Log-log.
# Variables set with -e:
#   data    CSV method,dt,tolerance,rtol,steps,substeps,evals_per_particle_second,work_wu,
#           time_min_measured_s,repeats,stable,max_error,rms_error,final_error,bound,resolved,
#           pareto,time_median_measured_s
#   front   CSV method,dt,tolerance,rtol,work_wu,error (the Pareto front by counted work)
#   xcol    8: counted work per particle per simulated second (the cost model, wu);
#           9: measured CPU time per particle per simulated second (minimum of the repetitions);
#           7: force / right-hand-side evaluations per particle per simulated second
#   target  the error target drawn as a line (m)
#   particles  number of particles (for the title)
#   out     output path without extension; fmt "png" or "svg"
if (fmt eq "svg") { set terminal svg size 1200,740 dynamic font "sans,12"; set output out.".svg" } \
else { set terminal pngcairo size 1200,740 font "sans,11"; set output out.".png" }
set datafile separator ","
# No floating-point exception handler around each expression evaluated on a data row:
# gnuplot otherwise wraps every such expression in a sigsetjmp and two sigaction calls
# (system calls), a large share of its CPU time on long tables. Nothing here can raise
# SIGFPE: gnuplot tests integer division by zero itself (the row is undefined), and
# x86-64 runs with floating-point traps masked.
set datafile nofpe_trap
set grid lc rgb "#dddddd"
set logscale xy
set format y "10^{%L}"
set format x "10^{%L}"
# Two panels, so that no key has more than eight entries: the first-order schemes (the
# book's and its stabilised variants) and the higher-order ones beside the reference. Both
# panels share the axes (the ranges are taken from all the data), and the key sits below.
if (xcol == 8) { \
  set xlabel "counted work per particle-second (wu, the cost model)"; \
  heading = sprintf("Work-precision: error against counted work (%d drag-fall particles; lower left is better)", particles) \
} else { if (xcol == 9) { \
  set xlabel "measured CPU s per particle-second (min. of repeats)"; \
  heading = sprintf("Measured: error against CPU time (%d drag-fall particles; lower left is better)", particles) \
} else { \
  set xlabel "force (RHS) evaluations per particle-second"; \
  heading = sprintf("Error against function evaluations (the same runs, %d particles; lower left is better)", particles) } }
set key below box opaque font ",9" spacing 1.05 samplen 2.5 maxrows 4
names = "book euler symplectic heun rk4 adaptive implicit substep reference"
colors = "#000000 #c0392b #e67e22 #2e7d32 #1f4e9a #8e44ad #16a085 #7f8c8d #b7950b"
points = "7 5 9 11 13 4 6 8 3"
panel1 = "1 2 3 7 8"
panel2 = "4 5 6 9"
translucent(c) = "#a0".c[2:7]
sel(i) = strcol(1) eq word(names, i) && $11 == 1
# The common ranges: every stable point's cost, its error and its bound.
stats data using (column(11) == 1 ? column(xcol) : NaN) every ::1 nooutput name "X"
stats data using ($11 == 1 ? ($16 == 1 ? $12 : $15) : NaN) every ::1 nooutput name "Y"
set xrange [10**floor(log10(X_min)) : 10**ceil(log10(X_max))]
set yrange [10**floor(log10(Y_min)) : 10**ceil(log10(Y_max))]
set multiplot layout 1,2 title heading font ",12"
do for [panel=1:2] {
  members = (panel == 1 ? panel1 : panel2)
  set title (panel == 1 ? "first order: the book's scheme and its variants" : "higher order, adaptive and the reference")
  if (panel == 1) { set ylabel "max position error against the reference (m)" } else { unset ylabel }
  plot front skip 1 using (xcol == 8 ? $5 : NaN):6 with lines lw 12 lc rgb translucent("#f1c40f") \
           title (xcol == 8 ? "Pareto front (all methods)" : ""), \
       for [k=1:words(members)] data using (sel(int(word(members, k))) ? column(xcol) : NaN):12 every ::1 \
           with linespoints lw 1.5 ps 1.0 pt int(word(points, int(word(members, k)))) \
           lc rgb word(colors, int(word(members, k))) title word(names, int(word(members, k))), \
       for [k=1:words(members)] data using (sel(int(word(members, k))) ? column(xcol) : NaN):15 every ::1 \
           with points pt 10 ps 1.1 lc rgb word(colors, int(word(members, k))) notitle, \
       NaN with points pt 10 lc rgb "black" title "below 10x reference estimate (bound)", \
       target with lines lw 1.5 dt 2 lc rgb "gray40" title sprintf("target %g m", target)
}
unset multiplot
