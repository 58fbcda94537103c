# Restitution study: energy at e = 1, a 10 m drop, dt = 0.01 s, 300 s (about 100 bounces),
# the impact at 16 phases of the step: the relative change of KE + PE at the top of the
# last arc, minimum, median and maximum over the phases, per integrator/collisions/response.
# Variables set with -e:
#   data  CSV index,label,min,median,max,abs_max,fewest_bounces
#   out   output path without extension; fmt "png" or "svg"
if (fmt eq "svg") { set terminal svg size 1200,560 dynamic font "sans,12"; set output out.".svg" } \
else { set terminal pngcairo size 1200,560 font "sans,11"; set output out.".png" }
set datafile separator ","
# No floating-point exception handler around each expression evaluated on a data row:
# gnuplot otherwise wraps every such expression in a sigsetjmp and two sigaction calls
# (system calls), a large share of its CPU time on long tables. Nothing here can raise
# SIGFPE: gnuplot tests integer division by zero itself (the row is undefined), and
# x86-64 runs with floating-point traps masked.
set datafile nofpe_trap
set grid lc rgb "#dddddd"
set xtics rotate by 50 right font ",9"
set bmargin 9
set multiplot layout 1,2 title "Energy at e = 1 over about 100 bounces, 16 impact phases (dt = 0.01 s)" font ",13"
set title "(E - E_0)/E_0: median, with min ... max over the phases"
set ylabel "relative energy change"
set offsets 0.6, 0.6, 0, 0
set yrange [-1.15:*]
plot data using 1:4:3:5:xticlabels(2) every ::1 with yerrorbars pt 7 ps 0.8 lw 1.5 lc rgb "#1f4e9a" notitle, \
     0 with lines lc rgb "black" notitle
set title "largest |E - E_0|/E_0 over the phases (log scale)"
set ylabel "|relative energy change|"
set logscale y
set yrange [1e-15:10]
set format y "10^{%T}"
plot data using 1:($6 > 0 ? $6 : 1e-17):xticlabels(2) every ::1 with impulses lw 6 lc rgb "#c0392b" notitle
unset multiplot
