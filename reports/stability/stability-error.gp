# Stability study (studies/stability.cpp): max position error against the reference
# for every integrator against dt, one scene per plot, log-log.
# Variables set with -e:
#   data   CSV scene,integrator,scalar,dt,tolerance,h,steps,substeps,stable,max_error,
#          rms_error,final_error,bound,closed_form_max_error,reference_floor,
#          roundoff_bound,resolved,above_roundoff,in_fit
#   fits   CSV scene,integrator,scalar,h,error: the fitted line over each asymptotic
#          range, two rows per fit, blocks separated by blank lines
#   scene  "drag", "free", "impact[_swept|_split]" or "drag_bounce[_swept|_split]"
#   out    output path without extension; fmt "png" or "svg"
if (fmt eq "svg") { set terminal svg size 900,680 dynamic font "sans,12"; set output out.".svg" } \
else { set terminal pngcairo size 900,680 font "sans,11"; set output out.".png" }
set datafile separator ","
set grid lc rgb "#dddddd"
set logscale xy
set format y "10^{%L}"
set format x "%g"
set xrange [*:0.2]
set yrange [*:1e4]
set xlabel "time step dt (s)   [adaptive: mean time per step-doubling attempt]"
set ylabel "max position error against the reference (m)"
set key inside left top vertical maxrows 8 box opaque font ",9" spacing 1.05 samplen 2.5 width -2
mode = (strstrt(scene, "_swept") > 0 ? "swept contacts, impulse" : \
        (strstrt(scene, "_split") > 0 ? "split contacts, impulse" : "discrete (book: force; others: impulse)"))
set title (scene eq "drag" ? "Drag fall (m = 1 kg, r = 0.1 m, from rest, gravity + drag)" : \
           (scene eq "free" ? "Free fall (gravity only)" : \
            (scene[1:6] eq "impact" ? "10 m drop on the ground, e = 0.6, no drag: ".mode : \
             "10 m drop with drag and 2 m/s sideways, e = 0.6: ".mode)))
names = "book euler symplectic heun rk4 adaptive implicit substep"
colors = "#000000 #c0392b #e67e22 #2e7d32 #1f4e9a #8e44ad #16a085 #7f8c8d"
points = "7 5 9 11 13 4 6 8"
# ARGB: the fitted lines are drawn wide and see-through beneath the points.
translucent(c) = "#b0".c[2:7]
sel(i) = strcol(1) eq scene && strcol(2) eq word(names, i) && strcol(3) eq "double"
plot for [i=1:8] data using (sel(i) ? $6 : NaN):10 every ::1 with linespoints lw 1.5 ps 1.0 \
         pt int(word(points, i)) lc rgb word(colors, i) title word(names, i), \
     for [i=1:8] data using (sel(i) ? $6 : NaN):13 every ::1 with points pt 10 ps 1.1 lc rgb word(colors, i) notitle, \
     for [i=1:8] fits skip 1 using (sel(i) ? $4 : NaN):5 with lines lw 9 lc rgb translucent(word(colors, i)) notitle, \
     data using (strcol(1) eq scene && strcol(3) eq "double" ? $6 : NaN):15 every ::1 with lines lw 1.5 dt 2 lc rgb "gray50" title "10x reference estimate", \
     data using (sel(1) && $19 == 1 ? $6 : NaN):10 every ::1 with points pt 6 ps 2.2 lc rgb "gray30" title "asymptotic range (circled)", \
     for [i=2:8] data using (sel(i) && $19 == 1 ? $6 : NaN):10 every ::1 with points pt 6 ps 2.2 lc rgb "gray30" notitle, \
     data using (strcol(1) eq scene && strcol(3) eq "double" && $17 == 1 && $18 == 0 ? $6 : NaN):10 every ::1 with points pt 2 ps 2.0 lc rgb "gray30" title "below the round-off bound (x)", \
     NaN with points pt 10 lc rgb "black" title "below 10x reference estimate (bound)", \
     NaN with lines lw 9 lc rgb translucent("#000000") title "least-squares fit over the range"
