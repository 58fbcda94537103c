# Simulator against reference for a few particles: height against time (simulator
# samples as points over the reference as a line) and the position error against time.
# Fed by PREFIX-compare.csv of `eulerlab compare --plot PREFIX`:
#   data       rows t,id,x_sim,y_sim,x_ref,y_ref,position_error,velocity_error, one block
#              per particle (blocks apart by two blank lines: gnuplot's `index`)
#   particles  number of blocks
#   title, ref_error (the reference's own error estimate, m), out, fmt
#   table      (optional) write the plotted points as gnuplot tables to this file instead
#              of drawing: tests/check_plot_series.sh reads it to find broken series
if (exists("table")) { set table table } else { \
  if (fmt eq "svg") { set terminal svg size 1000,420 dynamic font "sans,11"; set output out.".svg" } \
  else { set terminal pngcairo size 1000,420 font "sans,10"; set output out.".png" }; \
  set termoption noenhanced; \
  set multiplot layout 1,2 title title font ",12" }
set datafile separator ","
# No floating-point exception handler around each expression evaluated on a data row:
# gnuplot otherwise wraps every such expression in a sigsetjmp and two sigaction calls
# (system calls), a large share of its CPU time on long tables. Nothing here can raise
# SIGFPE: gnuplot tests integer division by zero itself (the row is undefined), and
# x86-64 runs with floating-point traps masked.
set datafile nofpe_trap
set key outside below font ",9"
set title "height: simulator (points) over reference (line)"
set xlabel "t (s)"
set ylabel "y (m)"
plot for [k=0:particles-1] data index k using 1:6 with lines lw 1.5 lc k+1 title sprintf("particle %d", k), \
     for [k=0:particles-1] data index k using 1:4 with points pt 7 ps 0.45 lc k+1 notitle
set title "position error against time"
set xlabel "t (s)"
set ylabel "|p_sim - p_ref| (m)"
set format y "%.0e"
set logscale y
plot for [k=0:particles-1] data index k using 1:(($7 > 0) ? $7 : NaN) with lines lw 1.5 lc k+1 \
        title sprintf("particle %d", k), \
     ref_error with lines dt 2 lc rgb "black" title "10 x reference error estimate"
if (exists("table")) { unset table } else { unset multiplot }
