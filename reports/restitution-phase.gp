# Restitution study: the first bounce against the phase of the impact within a step
# (the fraction of the last step travelled before crossing the contact line), e = 0.6.
# Variables set with -e:
#   ground  CSV response,dt,e,phase_set,phase,approach_speed,event_ratio,event_error,h_in,h_out,
#           arc_ratio,arc_error,height_ratio,height_error,u_out,u_out_model
#   out     output path without extension; fmt "png" or "svg"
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
set xlabel "phase of the impact within its step (fraction travelled before the contact line)"
set ylabel "measured / nominal"
set xrange [0:1]
set key box opaque top center maxrows 4 font ",9" spacing 1.05
set yrange [0.7:1.48]
set title "First bounce of a 5 m drop against the phase of impact, e = 0.6"
sel(resp, step) = (strcol(1) eq resp && abs($2 - step) < 1e-12 && abs($3 - 0.6) < 1e-12)
plot ground using (sel("force", 0.1) ? $5 : NaN):($11 / $3) every ::1 with linespoints lw 2 pt 7 lc rgb "#c0392b" title "arc ratio / e, force, dt 0.1 s", \
     ground using (sel("impulse", 0.1) ? $5 : NaN):($11 / $3) every ::1 with linespoints lw 2 pt 5 lc rgb "#1f4e9a" title "arc ratio / e, impulse, dt 0.1 s", \
     ground using (sel("force", 0.1) ? $5 : NaN):($13 / $3**2) every ::1 with linespoints lw 1.5 dt 2 pt 6 lc rgb "#c0392b" title "(h_{out}/h_{in}) / e^2, force, dt 0.1 s", \
     ground using (sel("impulse", 0.1) ? $5 : NaN):($13 / $3**2) every ::1 with linespoints lw 1.5 dt 2 pt 4 lc rgb "#1f4e9a" title "(h_{out}/h_{in}) / e^2, impulse, dt 0.1 s", \
     ground using (sel("force", 0.01) ? $5 : NaN):($11 / $3) every ::1 with linespoints lw 1 pt 9 lc rgb "#e67e22" title "arc ratio / e, force, dt 0.01 s", \
     ground using (sel("impulse", 0.01) ? $5 : NaN):($11 / $3) every ::1 with linespoints lw 1 pt 11 lc rgb "#16a085" title "arc ratio / e, impulse, dt 0.01 s", \
     ground using (sel("force", 0.1) ? $5 : NaN):($7 / $3) every ::1 with points pt 1 ps 1.5 lc rgb "black" title "event ratio / e (both, every dt)", \
     ground using (sel("impulse", 0.1) ? $5 : NaN):($7 / $3) every ::1 with points pt 1 ps 1.5 lc rgb "black" notitle
