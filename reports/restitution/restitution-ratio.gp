# Restitution study (studies/restitution.cpp): measured rebound/approach ratio minus the
# nominal e, for the ground (left) and an obstacle (right).
# Variables set with -e:
#   ground    CSV response,dt,e,phase_set,phase,approach_speed,event_ratio,event_error,h_in,h_out,
#             arc_ratio,arc_error,height_ratio,height_error,u_out,u_out_model
#   obstacle  CSV response,mass,dt,e,expected,vn_in,event_ratio,error
#   out       output path without extension; fmt "png" or "svg"
if (fmt eq "svg") { set terminal svg size 1100,520 dynamic font "sans,12"; set output out.".svg" } \
else { set terminal pngcairo size 1100,520 font "sans,11"; set output out.".png" }
set datafile separator ","
# No floating-point exception handler around each expression evaluated on a data row:
# gnuplot otherwise wraps every such expression in a sigsetjmp and two sigaction calls
# (system calls), a large share of its CPU time on long tables. Nothing here can raise
# SIGFPE: gnuplot tests integer division by zero itself (the row is undefined), and
# x86-64 runs with floating-point traps masked.
set datafile nofpe_trap
set grid lc rgb "#dddddd"
set key box opaque samplen 2 spacing 1.1 font ",9"
set xlabel "nominal restitution e"
set xrange [-0.03:1.03]
g(resp, step) = (strcol(1) eq resp && abs($2 - step) < 1e-12)
ob(resp, mass) = (strcol(1) eq resp && (mass > 1e300 ? $2 > 1e300 : abs($2 - mass) < 1e-9))
set multiplot layout 1,2 title "Restitution as realised: measured ratio minus nominal e (gravity 9.8 m/s^2, no drag)" font ",13"

set title "Ground, 5 m drop, every phase of impact"
set ylabel "measured ratio - e"
set yrange [-0.175:0.115]
set key left bottom
plot ground using (g("force", 0.1) ? $3 : NaN):12 every ::1 with points pt 7 ps 0.8 lc rgb "#c0392b" title "arc ratio, force (book), dt 0.1 s", \
     ground using (g("force", 0.01) ? $3 : NaN):12 every ::1 with points pt 6 ps 0.9 lc rgb "#c0392b" title "arc ratio, force, dt 0.01 s", \
     ground using (g("impulse", 0.1) ? $3 : NaN):12 every ::1 with points pt 5 ps 0.8 lc rgb "#1f4e9a" title "arc ratio, impulse, dt 0.1 s", \
     ground using (g("impulse", 0.01) ? $3 : NaN):12 every ::1 with points pt 4 ps 0.9 lc rgb "#1f4e9a" title "arc ratio, impulse, dt 0.01 s", \
     ground using 3:8 every ::1 with points pt 1 ps 1.2 lc rgb "black" title "event ratio -vn_{out}/vn_{in}, both, every dt"

set title "Obstacle (R = 20 m), drop 5 m off centre, event ratio"
set yrange [*:*]
set key left bottom
plot obstacle using (ob("impulse", 100) ? $4 : NaN):($5 - $4) every ::1 with lines lw 2 lc rgb "#2e7d32" title "(1+e)/(1+m/M) - 1 - e, M = 100 kg", \
     obstacle using (ob("impulse", 100) ? $4 : NaN):($7 - $4) every ::1 with points pt 7 ps 1.0 lc rgb "#2e7d32" title "impulse, M = 100 kg (every dt)", \
     obstacle using (ob("force", 100) ? $4 : NaN):($7 - $4) every ::1 with points pt 6 ps 1.5 lc rgb "#c0392b" title "force, M = 100 kg (every dt)", \
     obstacle using (ob("impulse", 1e308) ? $4 : NaN):($7 - $4) every ::1 with points pt 5 ps 0.9 lc rgb "#1f4e9a" title "impulse, M = inf", \
     obstacle using (ob("force", 1e308) ? $4 : NaN):($7 - $4) every ::1 with points pt 4 ps 1.4 lc rgb "#7b1fa2" title "force, M = inf"
unset multiplot
