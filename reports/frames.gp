# Frames of a preset like the chapter's Figures 8-1 to 8-4: ground line, obstacles and
# particles at four times, in world coordinates (metres, origin lower left).
# Fed by CSV written by `eulerlab report`; variables set with -e:
#   particles  CSV t,id,x,y,vx,vy (four sample times)
#   obstacles  CSV id,x,y,radius
#   times      the four sample times, space separated
#   ground, width, height, title, out (without extension), fmt ("png" or "svg")
if (fmt eq "svg") { set terminal svg size 1000,780 dynamic font "sans,11"; set output out.".svg" } \
else { set terminal pngcairo size 1000,780 font "sans,10"; set output out.".png" }
set datafile separator ","
# No floating-point exception handler around each expression evaluated on a data row:
# gnuplot otherwise wraps every such expression in a sigsetjmp and two sigaction calls
# (system calls), a large share of its CPU time on long tables. Nothing here can raise
# SIGFPE: gnuplot tests integer division by zero itself (the row is undefined), and
# x86-64 runs with floating-point traps masked.
set datafile nofpe_trap
set multiplot layout 2,2 title title font ",13"
set xrange [0:width]
set yrange [0:height]
set size ratio -1
set xlabel "x (m)"
set ylabel "y (m)"
set key off
do for [k=1:4] {
  tk = word(times, k) + 0.0
  set title sprintf("t = %g s", tk)
  set arrow 1 from 0,ground to width,ground nohead lw 2 lc rgb "black"
  plot obstacles using 2:3:4 every ::1 with circles lc rgb "#4a6fa5" fs solid 0.35 border lc rgb "#1f3b66", \
       particles using ((abs($1 - tk) < 1e-9) ? $3 : NaN):4 every ::1 with points pt 7 ps 0.35 lc rgb "#c0392b"
}
unset multiplot
