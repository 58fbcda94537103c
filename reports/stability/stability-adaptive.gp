# Stability study: the adaptive integrator (step doubling around semi-implicit Euler)
# swept over its tolerance at the outer dt = 0.1 s; max position error against the
# closed form (drag and free fall) or the reference (drop), log-log.
# Variables set with -e:
#   data  CSV as in stability-error.gp; rows with integrator "adaptive" are used
#   out   output path without extension; fmt "png" or "svg"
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
set logscale xy
set format y "10^{%L}"
set format x "10^{%L}"
set xlabel "run.adaptive\\_atol (per-step bound on the position (m) and velocity (m/s) error)"
set ylabel "max position error (m): against the closed form (falls), the reference (drop)"
set key below horizontal box font ",10" spacing 1.1 width 1
set title "Adaptive step doubling: error against its tolerance (outer dt = 0.1 s)"
scenes = "drag free impact"
labels = "drag\\ fall free\\ fall drop\\ on\\ ground"
colors = "#1f4e9a #c0392b #2e7d32"
sel(i) = strcol(1) eq word(scenes, i) && strcol(2) eq "adaptive"
plot for [i=1:3] data using (sel(i) && $23 == 1 ? $5 : NaN):21 every ::1 with linespoints lw 2 pt 7 lc rgb word(colors, i) \
         title word(scenes, i)." scene", \
     for [i=1:3] data using (sel(i) && $9 == 1 && $23 == 0 ? $5 : NaN):22 every ::1 with points pt 10 ps 1.2 lc rgb word(colors, i) notitle, \
     NaN with points pt 10 lc rgb "black" title "below the resolution floor (drawn at it)"
