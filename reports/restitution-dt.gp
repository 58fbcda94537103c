# Restitution study: largest ratio and bounce-height errors of the first impact against
# dt (max over e and the phase of impact), log-log.
# Variables set with -e:
#   data  CSV dt,arc_force,arc_impulse,height_force,height_impulse,event_force,event_impulse,
#         obstacle_event,arc_error_model ((1 + e) |g| dt / (2V), max over e and phase)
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
set format x "%g"
set xlabel "time step dt (s)"
set ylabel "largest error over e and phase (dimensionless)"
set yrange [1e-17:3]
set xrange [0.0007:0.15]
set key box opaque left center font ",10" spacing 1.1
set title "First impact on the ground (5 m drop) against dt: arcs distort at O(dt), events are exact"
plot data using 1:2 every ::1 with linespoints lw 2 pt 7 lc rgb "#c0392b" title "|arc ratio - e|, force (book)", \
     data using 1:3 every ::1 with linespoints lw 2 pt 5 lc rgb "#1f4e9a" title "|arc ratio - e|, impulse", \
     data using 1:4 every ::1 with linespoints lw 1.5 dt 2 pt 6 lc rgb "#c0392b" title "|h_{out}/h_{in} - e^2|, force", \
     data using 1:5 every ::1 with linespoints lw 1.5 dt 2 pt 4 lc rgb "#1f4e9a" title "|h_{out}/h_{in} - e^2|, impulse", \
     data using 1:9 every ::1 with lines lw 1 lc rgb "gray40" title "(1 + e) |g| dt / (2 V), V the approach speed", \
     data using 1:6 every ::1 with points pt 9 ps 1.3 lc rgb "#c0392b" title "|event ratio - e|, force", \
     data using 1:7 every ::1 with points pt 8 ps 1.3 lc rgb "#1f4e9a" title "|event ratio - e|, impulse", \
     data using 1:8 every ::1 with points pt 3 ps 1.3 lc rgb "#2e7d32" title "|event ratio - formula|, obstacles"
