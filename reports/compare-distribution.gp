# Book against reference as distributions over particles: the empirical CDF of each
# particle's final x, of its impacts (ground and obstacle), and of its impacts at
# min_speed or faster (2 g dt: bounces the book resolves), with the two-sample
# Kolmogorov-Smirnov distance of each pair. Fed by PREFIX-distribution.csv of
# `eulerlab compare --dist-plot PREFIX` (and the report):
#   data        rows value,cdf in six blocks (gnuplot's `index`): book final x, reference
#               final x, book impacts, reference impacts, book fast impacts, reference fast
#   title, ks_x, ks_impacts, ks_fast (the KS figures as text), min_speed (m/s), out, fmt
#   table       (optional) write the plotted points as gnuplot tables to this file
if (exists("table")) { set table table } else { \
  if (fmt eq "svg") { set terminal svg size 1200,430 dynamic font "sans,11"; set output out.".svg" } \
  else { set terminal pngcairo size 1200,430 font "sans,10"; set output out.".png" }; \
  set termoption noenhanced; \
  set multiplot layout 1,3 title title font ",12" }
set datafile separator ","
# No floating-point exception handler around each expression evaluated on a data row:
# gnuplot otherwise wraps every such expression in a sigsetjmp and two sigaction calls
# (system calls), a large share of its CPU time on long tables. Nothing here can raise
# SIGFPE: gnuplot tests integer division by zero itself (the row is undefined), and
# x86-64 runs with floating-point traps masked.
set datafile nofpe_trap
set key outside below font ",9"
set bmargin 6
set ylabel "share of particles"
set yrange [0:1.02]
set grid
set title "final x\n".ks_x font ",10"
set xlabel "x at t_end (m)"
plot data index 0 using 1:2 with steps lw 2 lc rgb "#c0392b" title "book", \
     data index 1 using 1:2 with steps lw 2 dt 2 lc rgb "#2c3e50" title "reference"
# From half a count below zero, so that counts all zero (no impact yet) still get an axis.
set xrange [-0.5:*]
set offsets 0, 0.5, 0, 0
set title "impacts per particle, all\n".ks_impacts font ",10"
set xlabel "ground and obstacle impacts"
plot data index 2 using 1:2 with steps lw 2 lc rgb "#c0392b" title "book", \
     data index 3 using 1:2 with steps lw 2 dt 2 lc rgb "#2c3e50" title "reference"
set title sprintf("impacts approaching at >= %.3g m/s (2 g dt)\n", min_speed).ks_fast font ",10"
set xlabel "ground and obstacle impacts"
plot data index 4 using 1:2 with steps lw 2 lc rgb "#c0392b" title "book", \
     data index 5 using 1:2 with steps lw 2 dt 2 lc rgb "#2c3e50" title "reference"
if (exists("table")) { unset table } else { unset multiplot }
