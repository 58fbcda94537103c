# Cost study (studies/cost_presets.h): work-precision on the book's two presets. Max
# position error against the reference over the counted work per particle per simulated
# second (the cost model, wu), per integrator and collision mode (lines over dt = 0.1/k), one panel per
# preset, log-log.
# Variables set with -e:
#   data       CSV preset,integrator,collisions,label,dt,work_wu,error,rms,bound,resolved,stable,time_measured_s
#   particles  particles per preset (for the title)
#   out        output path without extension; fmt "png" or "svg"
if (fmt eq "svg") { set terminal svg size 1400,680 dynamic font "sans,12"; set output out.".svg" } \
else { set terminal pngcairo size 1400,680 font "sans,11"; set output out.".png" }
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
integrators = "book symplectic heun rk4"
colors = "#000000 #e67e22 #2e7d32 #1f4e9a"
modes = "discrete swept split"
dashes = "1 2 1"
points = "7 6 13"
presets = "book-code book-text"
sel(p, i, j) = strcol(1) eq word(presets, p) && strcol(2) eq word(integrators, i) && strcol(3) eq word(modes, j) && $11 == 1
set multiplot layout 1,2 margins 0.06,0.77,0.12,0.9 spacing 0.07,0 \
    title sprintf("Work-precision on the presets (first %d particles, 30 s, double); lower left is better", particles)
set xlabel "counted work per particle-second (wu)"
set ylabel "max position error against the reference (m)"
do for [p=1:2] {
  set title word(presets, p).(p == 1 ? " (1 m overlap shell)" : "")
  if (p == 2) { set key at screen 0.995, 0.55 right center vertical box opaque font ",9" samplen 2.5 width -4 } else { unset key }
  # The key names colours (integrators) and line styles (contact modes) apart, eight
  # entries instead of one per combination; the data lines themselves carry no title.
  plot for [i=1:4] for [j=1:3] data using (sel(p, i, j) ? $6 : NaN):7 every ::1 with linespoints \
           lw (j == 3 ? 2.5 : 1.2) dt int(word(dashes, j)) pt int(word(points, j)) ps 0.9 lc rgb word(colors, i) notitle, \
       for [i=1:4] for [j=1:3] data using (sel(p, i, j) ? $6 : NaN):9 every ::1 with points pt 10 ps 1.0 lc rgb word(colors, i) notitle, \
       for [i=1:4] NaN with lines lw 2.5 lc rgb word(colors, i) title word(integrators, i), \
       for [j=1:3] NaN with linespoints lw (j == 3 ? 2.5 : 1.2) dt int(word(dashes, j)) pt int(word(points, j)) \
           lc rgb "gray30" title word(modes, j)." contacts", \
       NaN with points pt 10 lc rgb "black" title "below 10x reference estimate (bound)"
}
unset multiplot
