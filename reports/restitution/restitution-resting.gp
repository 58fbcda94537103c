# Restitution study: a particle placed at rest on the ground (e = 0.6, dt = 0.1 s): its
# height above the contact line and its vertical speed, step by step.
# Variables set with -e:
#   data  CSV response,dt,t,y_minus_contact,vy
#   out   output path without extension; fmt "png" or "svg"
if (fmt eq "svg") { set terminal svg size 900,700 dynamic font "sans,12"; set output out.".svg" } \
else { set terminal pngcairo size 900,700 font "sans,11"; set output out.".png" }
set datafile separator ","
# No floating-point exception handler around each expression evaluated on a data row:
# gnuplot otherwise wraps every such expression in a sigsetjmp and two sigaction calls
# (system calls), a large share of its CPU time on long tables. Nothing here can raise
# SIGFPE: gnuplot tests integer division by zero itself (the row is undefined), and
# x86-64 runs with floating-point traps masked.
set datafile nofpe_trap
set grid lc rgb "#dddddd"
set key box opaque outside right top font ",10"
sel(resp) = (strcol(1) eq resp && abs($2 - 0.1) < 1e-12)
set multiplot layout 2,1 title "Resting contact at the book's dt = 0.1 s, e = 0.6 (samples at step ends)" font ",13"
set ylabel "y - (G + r) (m)"
set xlabel "time (s)"
plot data using (sel("force") ? $3 : NaN):4 every ::1 with linespoints pt 7 ps 0.6 lc rgb "#c0392b" title "force (book)", \
     data using (sel("impulse") ? $3 : NaN):4 every ::1 with linespoints pt 5 ps 0.6 lc rgb "#1f4e9a" title "impulse", \
     data using (sel("swept") ? $3 : NaN):4 every ::1 with linespoints pt 9 ps 0.7 lc rgb "#2e7d32" title "swept"
set ylabel "vy (m/s)"
plot data using (sel("force") ? $3 : NaN):5 every ::1 with linespoints pt 7 ps 0.6 lc rgb "#c0392b" title "force (book)", \
     data using (sel("impulse") ? $3 : NaN):5 every ::1 with linespoints pt 5 ps 0.6 lc rgb "#1f4e9a" title "impulse", \
     data using (sel("swept") ? $3 : NaN):5 every ::1 with linespoints pt 9 ps 0.7 lc rgb "#2e7d32" title "swept"
unset multiplot
