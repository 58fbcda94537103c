# Stability study: the float round-off floor. The book's and the symplectic scheme on
# the drag fall in float (points) and in double (lines), with the a-priori round-off
# bound u N (Y + V T) of the float runs (dashed), log-log.
# Variables set with -e:
#   data  CSV as in stability-error.gp
#   floor_dt, floor_error  where the book's float error is smallest (s, m)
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
set ylabel "max position error against the reference (m)"
set bmargin 8
set key at screen 0.5, screen 0.02 center bottom horizontal maxrows 3 box font ",10" spacing 1.1 width 1
set label 1 sprintf("float floor: %.3g m at dt = %.3g s", floor_error, floor_dt) at floor_dt, floor_error / 2.5 center font ",10"
set title "Round-off floor: float stops improving, double goes on (drag fall)"
sel(n, s) = strcol(1) eq "drag" && strcol(2) eq n && strcol(3) eq s
plot data using (sel("book", "float") ? $4 : NaN):10 every ::1 with linespoints lw 2 pt 7 ps 1.2 lc rgb "#000000" title "book, float", \
     data using (sel("symplectic", "float") ? $4 : NaN):10 every ::1 with linespoints lw 1.5 pt 4 ps 1.4 lc rgb "#e67e22" title "symplectic, float", \
     data using (sel("book", "double") ? $4 : NaN):10 every ::1 with lines lw 2 lc rgb "#1f4e9a" title "book, double", \
     data using (sel("symplectic", "double") ? $4 : NaN):10 every ::1 with lines lw 1.5 dt 4 lc rgb "#16a085" title "symplectic, double", \
     data using (sel("book", "float") ? $4 : NaN):16 every ::1 with lines lw 1.5 dt 2 lc rgb "gray40" title "float round-off bound u N (Y + V T)", \
     "+" using (floor_dt):(floor_error) every ::0::0 with points pt 6 ps 3.5 lw 2 lc rgb "#c0392b" title "smallest float error"
