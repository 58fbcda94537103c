# Cost study (studies/cost_bounce.h): work-precision through impacts. Max position error
# against the reference over the counted work per particle per simulated second (the cost
# model, wu), per integrator and collision mode (lines over dt = 0.1/k), log-log.
# Variables set with -e:
#   data    CSV integrator,collisions,label,dt,work_wu,error,bound,resolved,stable,time_measured_s
#   target  the error target drawn as a line (m)
#   out     output path without extension; fmt "png" or "svg"
if (fmt eq "svg") { set terminal svg size 1300,700 dynamic font "sans,12"; set output out.".svg" } \
else { set terminal pngcairo size 1300,700 font "sans,11"; set output out.".png" }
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
set xlabel "counted work per particle-second (wu)"
# One panel per contact mode (at most seven key entries each), on common axes taken
# from all the data, the key below.
set key below box opaque font ",9" spacing 1.05 samplen 2.5
integrators = "book euler symplectic heun rk4"
colors = "#000000 #c0392b #e67e22 #2e7d32 #1f4e9a"
modes = "discrete swept split"
points = "7 5 9 11 13"
sel(i, j) = strcol(1) eq word(integrators, i) && strcol(2) eq word(modes, j) && $9 == 1
stats data using ($9 == 1 ? $5 : NaN) every ::1 nooutput name "X"
stats data using ($9 == 1 ? ($8 == 1 ? $6 : $7) : NaN) every ::1 nooutput name "Y"
set xrange [10**floor(log10(X_min)) : 10**ceil(log10(X_max))]
set yrange [10**floor(log10(Y_min)) : 10**ceil(log10(Y_max))]
set multiplot layout 1,3 title "Work-precision through impacts: drops with drag onto the ground (e = 0.6); lower left is better" font ",12"
do for [j=1:3] {
  set title word(modes, j)." contacts"
  if (j == 1) { set ylabel "max position error against the reference (m)" } else { unset ylabel }
  plot for [i=1:5] data using (sel(i, j) ? $5 : NaN):6 every ::1 with linespoints lw 1.8 pt int(word(points, i)) \
           ps 0.9 lc rgb word(colors, i) title (i == 1 && j > 1 ? "" : word(integrators, i)), \
       for [i=1:5] data using (sel(i, j) ? $5 : NaN):7 every ::1 with points pt 10 ps 1.0 lc rgb word(colors, i) notitle, \
       NaN with points pt 10 lc rgb "black" title "below 10x reference (bound)", \
       target with lines lw 1.5 dt 2 lc rgb "gray40" title sprintf("target %g m", target)
}
unset multiplot
