# Restitution study: time to rest over the Zeno time t1 (1+e)/(1-e) against e, per dt and
# response; the ideal ball under the same rest rule as a line. A missing point: that run
# never met the rest rule (rebound below 1 mm) within 2 T_zeno + 2 s.
# Variables set with -e:
#   data  CSV response,dt,e,zeno_time,ideal_rule_time,rest_time,rest_over_zeno,ideal_rule_over_zeno,contacts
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
set grid lc rgb "#dddddd"
set xlabel "restitution e"
set ylabel "time to rest / Zeno time t_1(1+e)/(1-e)"
set xrange [0:1]
set key box opaque left bottom font ",10" spacing 1.1
set title "Time to rest of a 10 m drop (rest: first rebound below 1 mm; missing = never rests)"
sel(resp, step) = (strcol(1) eq resp && abs($2 - step) < 1e-12)
plot data using (sel("force", 0.001) ? $3 : NaN):8 every ::1 with lines lw 2 lc rgb "black" title "ideal ball, same rule", \
     data using (sel("force", 0.001) ? $3 : NaN):7 every ::1 with linespoints pt 7 lc rgb "#c0392b" title "force (book), dt 0.001 s", \
     data using (sel("force", 0.01) ? $3 : NaN):7 every ::1 with linespoints pt 9 lc rgb "#e67e22" title "force, dt 0.01 s", \
     data using (sel("force", 0.1) ? $3 : NaN):7 every ::1 with linespoints pt 11 lc rgb "#8e44ad" title "force, dt 0.1 s", \
     data using (sel("impulse", 0.001) ? $3 : NaN):7 every ::1 with linespoints pt 5 lc rgb "#1f4e9a" title "impulse, dt 0.001 s", \
     data using (sel("impulse", 0.01) ? $3 : NaN):7 every ::1 with linespoints pt 4 lc rgb "#16a085" title "impulse, dt 0.01 s", \
     data using (sel("impulse", 0.1) ? $3 : NaN):7 every ::1 with linespoints pt 13 lc rgb "#2e7d32" title "impulse, dt 0.1 s"
