# Tuning study (studies/tuning.cpp): max position error against the reference over all
# particles and samples, against dt, one line per integrator (dashed, dots: discrete
# collisions; solid, circles: swept; long dashes, squares: split), one panel per arithmetic (float, double; the
# book's scheme in the published program's arithmetic, listing, in the float panel, dotted); the tolerances as horizontal
# lines and the recommendation at each tolerance as a star. Keys: integrators (colours)
# under the float panel, contact modes (line styles) and marks under the double panel. substep draws over symplectic
# and rk4 over heun where they coincide (no drag limit binds; contacts dominate the error).
# Variables set with -e:
#   data    CSV scalar,integrator,collisions,response,divisor,dt,stable,tunnel_safe,abandoned,
#           max_error,rms_error,particle_steps,rhs_evals,contact_tests,cost_wu,cpu_measured_s,timed_runs
#           (max_error empty/nan when unstable or abandoned)
#   picks   CSV tolerance,scalar,integrator,collisions,dt,max_error  (the recommendations)
#   title   plot title
#   tol1, tol2   the tolerances (m)
#   out     output path without extension; fmt "png" or "svg"
if (fmt eq "svg") { set terminal svg size 1200,800 dynamic font "sans,12"; set output out.".svg" } \
else { set terminal pngcairo size 1200,800 font "sans,11"; set output out.".png" }
set datafile separator ","
# No floating-point exception handler around each expression evaluated on a data row:
# gnuplot otherwise wraps every such expression in a sigsetjmp and two sigaction calls
# (system calls), a large share of its CPU time on long tables. Nothing here can raise
# SIGFPE: gnuplot tests integer division by zero itself (the row is undefined), and
# x86-64 runs with floating-point traps masked.
set datafile nofpe_trap
set datafile missing "nan"
set grid lc rgb "#dddddd"
set logscale xy
set format x "%g"
set format y "10^{%L}"
set xrange [0.00007:0.14]
set yrange [0.002:3000]
set xlabel "time step dt (s)  (log scale)"

names = "book euler symplectic heun rk4 adaptive implicit substep"
colors = "#000000 #c0392b #1f4e9a #e67e22 #2e7d32 #8e44ad #16a085 #7f8c8d"
is(s, i, c) = (strcol(1) eq s && strcol(2) eq i && strcol(3) eq c)

set multiplot layout 1,2 title title font ",13"
do for [p = 1:2] {
  sc = (p == 1) ? "float" : "double"
  set title sprintf("%s arithmetic", sc)
  if (p == 1) { set ylabel "max position error over all particles and samples (m)" } else { unset ylabel }
  # Two short keys below the panels, never over data: the float panel's names the
  # integrators (colours), the double panel's the contact modes (line styles), the
  # tolerances and the recommendation; every data line is drawn without a title.
  set key outside below center horizontal box font ",9" spacing 1.0 maxrows 3 samplen 3 width 0
  plot data using ((p == 1 && is("listing", "book", "discrete")) ? $6 : NaN):10 every ::1 \
         with linespoints lw 1.6 dt 3 pt 2 ps 0.7 lc rgb "#000000" notitle, \
       for [i = 1:8] data using (is(sc, word(names, i), "discrete") ? $6 : NaN):10 every ::1 \
         with linespoints lw 1.2 dt (6,4) pt 7 ps 0.5 lc rgb word(colors, i) notitle, \
       for [i = 2:8] data using (is(sc, word(names, i), "swept") ? $6 : NaN):10 every ::1 \
         with linespoints lw 2 pt 6 ps 0.8 lc rgb word(colors, i) notitle, \
       for [i = 2:8] data using (is(sc, word(names, i), "split") ? $6 : NaN):10 every ::1 \
         with linespoints lw 1.6 dt (12,4) pt 4 ps 0.7 lc rgb word(colors, i) notitle, \
       tol1 with lines lw 1.2 lc rgb "#444444" dt 4 notitle, \
       tol2 with lines lw 1.2 lc rgb "#999999" dt 4 notitle, \
       picks using (strcol(2) eq sc ? $5 : NaN):6 every ::1 with points pt 3 ps 2.5 lw 2 lc rgb "#d4ac0d" notitle, \
       for [i = 1:(p == 1 ? 8 : 0)] NaN with lines lw 2.5 lc rgb word(colors, i) title word(names, i), \
       (p == 1 ? NaN : 1/0) with linespoints lw 1.6 dt 3 pt 2 lc rgb "#000000" title (p == 1 ? "book (listing)" : ""), \
       (p == 2 ? NaN : 1/0) with linespoints lw 1.2 dt (6,4) pt 7 lc rgb "gray30" title (p == 2 ? "discrete contacts" : ""), \
       (p == 2 ? NaN : 1/0) with linespoints lw 2 pt 6 lc rgb "gray30" title (p == 2 ? "swept contacts" : ""), \
       (p == 2 ? NaN : 1/0) with linespoints lw 1.6 dt (12,4) pt 4 lc rgb "gray30" title (p == 2 ? "split contacts" : ""), \
       (p == 2 ? NaN : 1/0) with lines lw 1.2 lc rgb "#444444" dt 4 title (p == 2 ? sprintf("tolerance %g m", tol1) : ""), \
       (p == 2 ? NaN : 1/0) with lines lw 1.2 lc rgb "#999999" dt 4 title (p == 2 ? sprintf("tolerance %g m", tol2) : ""), \
       (p == 2 ? NaN : 1/0) with points pt 3 ps 2.5 lw 2 lc rgb "#d4ac0d" title (p == 2 ? "recommended (per tolerance)" : "")
}
unset multiplot
