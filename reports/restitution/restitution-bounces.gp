# Restitution study: successive bounce heights of a 10 m drop against the bounce number,
# beside the ideal H e^(2n); left dt = 0.01 s, right the book's dt = 0.1 s.
# Variables set with -e:
#   data  CSV response,dt,e,n,t,h,h_ratio,e2,ideal_h
#   out   output path without extension; fmt "png" or "svg"
if (fmt eq "svg") { set terminal svg size 1100,560 dynamic font "sans,12"; set output out.".svg" } \
else { set terminal pngcairo size 1100,560 font "sans,11"; set output out.".png" }
set datafile separator ","
# No floating-point exception handler around each expression evaluated on a data row:
# gnuplot otherwise wraps every such expression in a sigsetjmp and two sigaction calls
# (system calls), a large share of its CPU time on long tables. Nothing here can raise
# SIGFPE: gnuplot tests integer division by zero itself (the row is undefined), and
# x86-64 runs with floating-point traps masked.
set datafile nofpe_trap
set grid lc rgb "#dddddd"
set logscale y
set format y "10^{%L}"
set yrange [1e-5:30]
set xrange [-0.5:40.5]
set xlabel "bounce number n"
set ylabel "rebound height h_n above the contact line (m)"
set key box opaque right bottom font ",9" spacing 1.05
sel(resp, step, ee) = (strcol(1) eq resp && abs($2 - step) < 1e-12 && abs($3 - ee) < 1e-12)
set multiplot layout 1,2 title "Bounce heights against H e^{2n} (10 m drop, no drag); rest rule: h < 1 mm (dotted)" font ",13"
do for [k = 1:2] {
  step = (k == 1) ? 0.01 : 0.1
  set title sprintf("dt = %g s", step)
  set arrow 1 from -0.5, 1e-3 to 40.5, 1e-3 nohead dt 3 lc rgb "gray30"
  plot data using (sel("force", step, 0.6) ? $4 : NaN):6 every ::1 with linespoints pt 7 ps 0.7 lc rgb "#c0392b" title "force (book), e = 0.6", \
       data using (sel("impulse", step, 0.6) ? $4 : NaN):6 every ::1 with linespoints pt 5 ps 0.7 lc rgb "#1f4e9a" title "impulse, e = 0.6", \
       data using (sel("force", step, 0.6) ? $4 : NaN):9 every ::1 with lines lw 2 dt 2 lc rgb "black" title "ideal, e = 0.6", \
       data using (sel("force", step, 0.9) ? $4 : NaN):6 every ::1 with linespoints pt 6 ps 0.7 lc rgb "#e67e22" title "force, e = 0.9", \
       data using (sel("impulse", step, 0.9) ? $4 : NaN):6 every ::1 with linespoints pt 4 ps 0.7 lc rgb "#16a085" title "impulse, e = 0.9", \
       data using (sel("force", step, 0.9) ? $4 : NaN):9 every ::1 with lines lw 2 dt 4 lc rgb "gray40" title "ideal, e = 0.9"
}
unset multiplot
