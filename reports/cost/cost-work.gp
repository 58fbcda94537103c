# Cost study (studies/cost.cpp): work-precision diagram. Max position error against the
# reference (m) over the cost, per integrator (lines over dt; adaptive over its tolerance)
# and for the reference over rtol; the Pareto front (time plot only). Log-log.
# Variables set with -e:
#   data    CSV method,dt,tolerance,rtol,steps,substeps,evals_per_particle_second,time_min,
#           time_median,repeats,stable,max_error,rms_error,final_error,bound,resolved,pareto
#   front   CSV method,dt,tolerance,rtol,time_min,error (the Pareto front by time)
#   xcol    8: CPU time per particle per simulated second (minimum of the repetitions);
#           7: force / right-hand-side evaluations per particle per simulated second
#   target  the error target drawn as a line (m)
#   particles  number of particles (for the title)
#   out     output path without extension; fmt "png" or "svg"
if (fmt eq "svg") { set terminal svg size 900,680 dynamic font "sans,12"; set output out.".svg" } \
else { set terminal pngcairo size 900,680 font "sans,11"; set output out.".png" }
set datafile separator ","
set grid lc rgb "#dddddd"
set logscale xy
set format y "10^{%L}"
set format x "10^{%L}"
set ylabel "max position error against the reference (m)"
if (xcol == 8) { \
  set xlabel "CPU time per particle per simulated second (s, minimum of the repetitions)"; \
  set title sprintf("Work-precision: error against CPU time (%d drag-fall particles; lower left is better)", particles) \
} else { \
  set xlabel "force / right-hand-side evaluations per particle per simulated second"; \
  set title sprintf("Error against function evaluations (the same runs, %d particles)", particles) }
set key inside right bottom box opaque font ",9" spacing 1.05 samplen 2.5
set xrange [*:*]
set offsets 0, 0, 0, 0
if (xcol == 8) { set xrange [1e-8:1] } else { set xrange [3:1e8] }
names = "book euler symplectic heun rk4 adaptive implicit substep reference"
colors = "#000000 #c0392b #e67e22 #2e7d32 #1f4e9a #8e44ad #16a085 #7f8c8d #b7950b"
points = "7 5 9 11 13 4 6 8 3"
translucent(c) = "#a0".c[2:7]
sel(i) = strcol(1) eq word(names, i) && $11 == 1
plot front skip 1 using (xcol == 8 ? $5 : NaN):6 with lines lw 12 lc rgb translucent("#f1c40f") \
         title (xcol == 8 ? "Pareto front" : ""), \
     for [i=1:9] data using (sel(i) ? column(xcol) : NaN):12 every ::1 with linespoints lw 1.5 ps 1.0 \
         pt int(word(points, i)) lc rgb word(colors, i) title word(names, i), \
     for [i=1:9] data using (sel(i) ? column(xcol) : NaN):15 every ::1 with points pt 10 ps 1.1 lc rgb word(colors, i) notitle, \
     NaN with points pt 10 lc rgb "black" title "below 10x reference estimate (bound)", \
     target with lines lw 1.5 dt 2 lc rgb "gray40" title sprintf("target %g m", target)
