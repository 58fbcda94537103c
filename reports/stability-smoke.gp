# Stability study: speed of a smoke particle (m = 1 g, r = 5 cm) over its equilibrium
# speed against time, for the book's scheme, the explicit schemes and the stable options
# (implicit drag, drag-limited substeps) at dt = 0.1 and 1 s. A line that stops went
# numerically unstable there.
# Variables set with -e:
#   data   CSV scene,integrator,dt,t,speed_over_v_eq (blank line after each run)
#   scene  "smoke_wind" (the book's 10 m/s wind, from rest) or "smoke_thrown" (20 m/s in still air)
#   out    output path without extension; fmt "png" or "svg"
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
set logscale y
set format y "10^{%L}"
set yrange [1e-2:1e12]
set xrange [0:4]
set xlabel "time t (s)   (stable runs go on unchanged to the end of the run)"
set ylabel "speed / equilibrium speed v_{eq}"
set key outside right top box opaque font ",10" spacing 1.1 title "integrator"
set label 9 "instability bound 10^9 m/s" at graph 0.98, first (1e9 / (scene eq "smoke_wind" ? 10.0 : 1.84)) right offset 0,0.7 font ",9" tc rgb "gray30"
if (scene eq "smoke_wind") { set title "Smoke (1 g, 5 cm) in the book's 10 m/s wind, from rest (v_{eq} = 10.0 m/s)\nbook and euler coincide; a line that stops went unstable" } \
else { set title "Smoke (1 g, 5 cm) thrown at 20 m/s in still air (v_{eq} = terminal speed 1.84 m/s)\nbook and euler coincide; a line that stops went unstable" }
names = "book euler heun rk4 implicit substep"
colors = "#000000 #c0392b #2e7d32 #1f4e9a #16a085 #8e44ad"
sel(i, d) = strcol(1) eq scene && strcol(2) eq word(names, i) && abs($3 - d) < 1e-9
plot for [i=1:6] data using (sel(i, 0.1) ? $4 : NaN):5 with linespoints lw 2 pt 7 ps 0.4 lc rgb word(colors, i) \
         title word(names, i), \
     for [i=1:6] data using (sel(i, 1.0) ? $4 : NaN):5 with linespoints lw 2 dt 2 pt 4 ps 0.8 lc rgb word(colors, i) notitle, \
     NaN with linespoints lw 2 pt 7 ps 0.4 lc rgb "gray40" title "dt = 0.1 s (solid)", \
     NaN with linespoints lw 2 dt 2 pt 4 ps 0.8 lc rgb "gray40" title "dt = 1 s (dashed)", \
     1e9 / (scene eq "smoke_wind" ? 10.0 : 1.84) with lines lw 1 dt 3 lc rgb "gray40" notitle
