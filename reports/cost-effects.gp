# Cost study: the cost of each effect on the book-code preset (1000 particles, float, book
# integrator, dt = 0.1 s). Left: time per particle-step as effects are added; right: time
# with an effect absent over the time with it present but doing nothing (below 1: an
# absent effect is never computed).
# Variables set with -e:
# Every number in it is measured CPU time (the file name says so: it changes from run to run).
#   effects  CSV config,particles,steps,time_per_particle_step_min_measured_ns,
#            time_per_particle_step_median_measured_ns,repeats
#   ratios   CSV kind,effect,numerator,denominator,time_measured_ratio
#   out      output path without extension; fmt "png" or "svg"
if (fmt eq "svg") { set terminal svg size 1000,560 dynamic font "sans,12"; set output out.".svg" } \
else { set terminal pngcairo size 1000,560 font "sans,11"; set output out.".png" }
set datafile separator ","
# No floating-point exception handler around each expression evaluated on a data row:
# gnuplot otherwise wraps every such expression in a sigsetjmp and two sigaction calls
# (system calls), a large share of its CPU time on long tables. Nothing here can raise
# SIGFPE: gnuplot tests integer division by zero itself (the row is undefined), and
# x86-64 runs with floating-point traps masked.
set datafile nofpe_trap
set style fill solid 0.8 border -1
set boxwidth 0.6
set multiplot layout 1,2 title "Measured cost of each effect, book-code preset (1000 particles, float, book integrator)"
set grid ytics lc rgb "#dddddd"
set bmargin 5
set yrange [0:*]
set format y "%g"
set ylabel "measured CPU time per particle-step (ns, minimum of the repetitions)"
set xtics rotate by -30 font ",10"
set xrange [-0.6:5.6]
set title "effects added one at a time"
cum = "none gravity +drag +wind +ground +obstacles"
idx(s) = s eq "none" ? 0 : s eq "gravity" ? 1 : s eq "+drag" ? 2 : s eq "+wind" ? 3 : s eq "+ground" ? 4 : s eq "+obstacles" ? 5 : NaN
set xtics ("none" 0, "gravity" 1, "+ drag" 2, "+ wind" 3, "+ ground" 4, "+ obstacles" 5)
plot effects using (idx(strcol(1))):4 every ::1 with boxes lc rgb "#1f4e9a" notitle, \
     effects using (idx(strcol(1))):4:(sprintf("%.2f", $4)) every ::1 with labels offset 0,0.8 font ",9" notitle
set format y "%.1f"
set ylabel "measured time, effect absent / present but idle"
set yrange [0:1.3]
set xrange [-0.6:4.6]
set title "absent effect vs the same effect doing nothing"
set xtics ("gravity\n(0, 0)" 0, "drag\nC_d = 0" 1, "wind\nspeed 0" 2, "ground\n10^6 m below" 3, "obstacles\n10^6 m away" 4) norotate
aidx(s) = s eq "gravity" ? 0 : s eq "drag" ? 1 : s eq "wind" ? 2 : s eq "ground" ? 3 : s eq "obstacles" ? 4 : NaN
plot ratios using (strcol(1) eq "absent" ? aidx(strcol(2)) : NaN):5 every ::1 with boxes lc rgb "#2e7d32" notitle, \
     ratios using (strcol(1) eq "absent" ? aidx(strcol(2)) : NaN):5:(sprintf("%.3f", $5)) every ::1 with labels offset 0,0.7 font ",9" notitle, \
     1 with lines lw 2 dt 2 lc rgb "black" title "equal cost"
unset multiplot
