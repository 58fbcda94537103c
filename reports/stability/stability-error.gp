# Stability study (studies/stability.cpp): max position error of every integrator against
# dt, one scene per plot, log-log, with the local slope between neighbouring points below.
# The yardstick is the closed form on the drag and free falls, the reference elsewhere.
# Variables set with -e:
#   data    CSV scene,integrator,scalar,dt,tolerance,h,steps,substeps,stable,max_error,
#           rms_error,final_error,bound,closed_form_max_error,reference_floor,
#           roundoff_bound,resolved,above_roundoff,in_fit,yardstick,yard_error,yard_floor,yard_ok
#   fits    CSV scene,integrator,scalar,h,error: the fitted line over each asymptotic
#           range, two rows per fit, blocks separated by blank lines
#   slopes  CSV scene,integrator,scalar,h,slope,in_fit: local slopes, one block per series
#   scene   "drag", "free", "impact[_swept|_split]" or "drag_bounce[_swept|_split]"
#   note    a second title line (what coincides), may be empty
#   out     output path without extension; fmt "png" or "svg"
if (fmt eq "svg") { set terminal svg size 1000,900 dynamic font "sans,12"; set output out.".svg" } \
else { set terminal pngcairo size 1000,900 font "sans,11"; set output out.".png" }
set datafile separator ","
# No floating-point exception handler around each expression evaluated on a data row:
# gnuplot otherwise wraps every such expression in a sigsetjmp and two sigaction calls
# (system calls), a large share of its CPU time on long tables. Nothing here can raise
# SIGFPE: gnuplot tests integer division by zero itself (the row is undefined), and
# x86-64 runs with floating-point traps masked.
set datafile nofpe_trap
names = "book euler symplectic heun rk4 adaptive implicit substep"
colors = "#000000 #c0392b #e67e22 #2e7d32 #1f4e9a #8e44ad #16a085 #7f8c8d"
points = "7 5 9 11 13 4 6 8"
# ARGB: the fitted lines are drawn wide and see-through beneath the points.
translucent(c) = "#b0".c[2:7]
sel(i) = strcol(1) eq scene && strcol(2) eq word(names, i) && strcol(3) eq "double"
# This scene's double rows in one pass over the CSV, as a block of the columns the error
# panel reads (their text as written, so the same numbers): integrator (its number in
# names), h, stable, in_fit, yard_error, yard_floor, yard_ok. Its passes then read a
# fraction of the rows instead of the whole file each.
which(n) = sum [j=1:8] (n eq word(names, j) ? j : 0)
set table $rows separator comma
plot data using (which(strcol(2))):(strcol(6)):(strcol(9)):(strcol(19)):(strcol(21)):(strcol(22)):(strcol(23)) \
     every ::1 with table if (strcol(1) eq scene && strcol(3) eq "double")
unset table
row(i) = $1 == i
closed = (scene eq "drag" || scene eq "free")
yard = closed ? "the closed form" : "the reference"
mode = (strstrt(scene, "_swept") > 0 ? "swept contacts, impulse" : \
        (strstrt(scene, "_split") > 0 ? "split contacts, impulse" : "discrete (book: force; others: impulse)"))
head = (scene eq "drag" ? "Drag fall (m = 1 kg, r = 0.1 m, from rest, gravity + drag)" : \
        (scene eq "free" ? "Free fall (gravity only)" : \
         (scene[1:6] eq "impact" ? "10 m drop on the ground, e = 0.6, no drag: ".mode : \
          "10 m drop with drag and 2 m/s sideways, e = 0.6: ".mode)))
xlo = 5e-5
xhi = 0.3
set multiplot
# ---- top: errors
set lmargin at screen 0.10
set rmargin at screen 0.74
set tmargin at screen 0.92
set bmargin at screen 0.38
set title head.(strlen(note) > 0 ? "\n".note : "") font ",11"
set grid lc rgb "#dddddd"
set logscale xy
set format y "10^{%L}"
set format x ""
set xrange [xlo:xhi]
set yrange [*:1e4]
unset xlabel
set ylabel "max position error against ".yard." (m)"
set key outside right top vertical box font ",10" spacing 1.1 title "integrator"
guide(x, p, a) = x >= 1e-4 && x <= 0.2 && a * (x / 0.2)**p > 1e-12 ? a * (x / 0.2)**p : NaN
set samples 50
plot for [i=1:8] $rows using (row(i) && $7 == 1 ? $2 : NaN):5 with linespoints lw 1.5 ps 1.0 \
         pt int(word(points, i)) lc rgb word(colors, i) title word(names, i), \
     for [i=1:8] $rows using (row(i) && $3 == 1 && $7 == 0 ? $2 : NaN):6 with points pt 10 ps 1.1 lc rgb word(colors, i) notitle, \
     for [i=1:8] fits skip 1 using (sel(i) ? $4 : NaN):5 with lines lw 9 lc rgb translucent(word(colors, i)) notitle, \
     $rows using (row(2) ? $2 : NaN):6 with lines lw 1.5 dt 2 lc rgb "gray50" notitle, \
     for [i=1:8] $rows using (row(i) && $4 == 1 ? $2 : NaN):5 with points pt 6 ps 2.2 lc rgb "gray30" notitle, \
     guide(x, 1, 30.0) with lines dt 4 lw 1.2 lc rgb "black" notitle, \
     guide(x, 2, 3e-2) with lines dt 4 lw 1.2 lc rgb "black" notitle, \
     guide(x, 4, 3e-6) with lines dt 4 lw 1.2 lc rgb "black" notitle
# ---- bottom: local slopes
set tmargin at screen 0.36
set bmargin at screen 0.08
unset title
set logscale x
unset logscale y
set format y "%g"
set format x "%g"
set yrange [-2:5.5]
set ytics 0, 1, 5
set xlabel "time step dt (s)   [adaptive: mean time per step-doubling attempt]"
set ylabel "local slope d log(err) / d log(dt)"
set key outside right top vertical box font ",10" spacing 1.1 title "marks (both panels)"
plot for [i=1:8] slopes skip 1 using (sel(i) ? $4 : NaN):5 with linespoints lw 1.5 ps 0.8 pt int(word(points, i)) lc rgb word(colors, i) notitle, \
     1 with lines dt 4 lw 1.2 lc rgb "black" title "orders 1, 2, 4 (guides)", \
     2 with lines dt 4 lw 1.2 lc rgb "black" notitle, \
     4 with lines dt 4 lw 1.2 lc rgb "black" notitle, \
     NaN with points pt 6 ps 2.2 lc rgb "gray30" title "in the asymptotic range", \
     NaN with lines lw 9 lc rgb translucent("#000000") title "least-squares fit", \
     NaN with lines lw 1.5 dt 2 lc rgb "gray50" title "resolution floor", \
     NaN with points pt 10 lc rgb "black" title "below it (drawn at it)"
unset multiplot
