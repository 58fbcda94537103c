# Stability study: measured stability limit of stiff drag (smoke, m = 1 g, r = 5 cm)
# over the linear prediction, per integrator.
# Variables set with -e:
#   data  CSV scene,integrator,criterion,k,m,v_eq,predicted_dt,measured_dt,ratio,
#         stable_side,unstable_side,grid_points,transitions (studies/stability_smoke.cpp)
#   out   output path without extension; fmt "png" or "svg"
if (fmt eq "svg") { set terminal svg size 900,620 dynamic font "sans,12"; set output out.".svg" } \
else { set terminal pngcairo size 900,620 font "sans,11"; set output out.".png" }
set datafile separator ","
# No floating-point exception handler around each expression evaluated on a data row:
# gnuplot otherwise wraps every such expression in a sigsetjmp and two sigaction calls
# (system calls), a large share of its CPU time on long tables. Nothing here can raise
# SIGFPE: gnuplot tests integer division by zero itself (the row is undefined), and
# x86-64 runs with floating-point traps masked.
set datafile nofpe_trap
set grid ytics lc rgb "#dddddd"
set xrange [0.4:4.6]
set yrange [0:*]
set xtics ("book" 1, "euler" 2, "heun" 3, "rk4" 4)
unset xlabel
set ylabel "measured limit dt / predicted limit dt*"
set bmargin 8
set key at screen 0.5, screen 0.02 center bottom horizontal maxrows 2 box font ",10" spacing 1.1 width 1
set title "Smoke: measured limits (scan over dt) over the linear prediction\n(dt* = m/(k v_{eq}); rk4: 1.3926 m/(k v_{eq}))"
set style fill solid 0.8 border -1
set boxwidth 0.22
idx(s) = s eq "book" ? 1 : (s eq "euler" ? 2 : (s eq "heun" ? 3 : 4))
sel(sc, c) = strcol(1) eq sc && strcol(3) eq c
plot data using (sel("smoke_wind", "equilibrium") ? idx(strcol(2)) - 0.25 : NaN):9 every ::1 with boxes lc rgb "#1f4e9a" title "equilibrium decays, 10 m/s wind", \
     data using (sel("smoke_fall", "equilibrium") ? idx(strcol(2)) : NaN):9 every ::1 with boxes lc rgb "#2e7d32" title "equilibrium decays, still air", \
     data using (sel("smoke_wind", "bounded_from_rest") ? idx(strcol(2)) + 0.25 : NaN):9 every ::1 with boxes lc rgb "#c0392b" title "first divergence from rest, 10 m/s wind", \
     data using (sel("smoke_wind", "equilibrium") ? idx(strcol(2)) - 0.25 : NaN):9:(sprintf("%.4f", $9)) every ::1 with labels offset 0,0.8 font ",9" notitle, \
     data using (sel("smoke_fall", "equilibrium") ? idx(strcol(2)) : NaN):9:(sprintf("%.4f", $9)) every ::1 with labels offset 0,1.6 font ",9" notitle, \
     data using (sel("smoke_wind", "bounded_from_rest") ? idx(strcol(2)) + 0.25 : NaN):9:(sprintf("%.3f", $9)) every ::1 with labels offset 0,0.8 font ",9" notitle, \
     1 with lines lw 2 dt 2 lc rgb "black" title "linear prediction"
