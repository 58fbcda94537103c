# Stability study (studies/stability_smoke.cpp): the real-axis stability function |R(z)|
# of explicit Euler (= the book's semi-implicit Euler on the drag equation: the same
# velocity update), Heun and RK4, z = lambda dt, with each smoke case's z at the book's
# dt = 0.1 s marked (lambda = -2 k v_eq/m, k = ½ rho Cd A, v_eq the equilibrium speed).
# Variables set with -e:
#   data   CSV z,euler_and_book,heun,rk4
#   marks  CSV scene,k,m,v_eq,dt,z,euler_and_book,heun,rk4
#   out    output path without extension; fmt "png" or "svg"
if (fmt eq "svg") { set terminal svg size 900,640 dynamic font "sans,12"; set output out.".svg" } \
else { set terminal pngcairo size 900,640 font "sans,11"; set output out.".png" }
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
set xrange [-6.5:0.5]
set yrange [1e-2:1e2]
set xlabel "z = λ dt,  λ = -2 k v_{eq}/m  (k = ½ρC_dA, v_{eq} the equilibrium speed)"
set ylabel "|R(z)|: growth of a perturbation per step"
set key below horizontal maxrows 3 box font ",10" spacing 1.1 width 1
set title "Real-axis stability functions; stable where |R| <= 1\nmarked: the smoke's z at the book's dt = 0.1 s"
set arrow 1 from -2, graph 0 to -2, graph 1 nohead dt 3 lc rgb "gray50"
set arrow 2 from -2.7853, graph 0 to -2.7853, graph 1 nohead dt 3 lc rgb "#1f4e9a"
set label 1 "-2" at -2, 1.4e-2 left offset 0.3,0 font ",9"
set label 2 "-2.785" at -2.7853, 1.4e-2 right offset -0.3,0 font ",9"
sel(s) = strcol(1) eq s
plot data using 1:2 every ::1 with lines lw 2 lc rgb "#000000" title "explicit Euler = book (semi-implicit) Euler: 1 + z", \
     data using 1:3 every ::1 with lines lw 2 lc rgb "#2e7d32" title "Heun: 1 + z + z²/2", \
     data using 1:4 every ::1 with lines lw 2 lc rgb "#1f4e9a" title "RK4: 1 + z + z²/2 + z³/6 + z⁴/24", \
     1 with lines dt 2 lw 1.5 lc rgb "#c0392b" title "|R| = 1", \
     marks using (sel("smoke_wind") ? $6 : NaN):7 every ::1 with points pt 7 ps 1.6 lc rgb "#000000" title "smoke, book's wind (v_{eq} = 10 m/s)", \
     marks using (sel("smoke_wind") ? $6 : NaN):8 every ::1 with points pt 7 ps 1.6 lc rgb "#2e7d32" notitle, \
     marks using (sel("smoke_wind") ? $6 : NaN):9 every ::1 with points pt 7 ps 1.6 lc rgb "#1f4e9a" notitle, \
     marks using (sel("smoke_fall") ? $6 : NaN):7 every ::1 with points pt 4 ps 1.6 lw 2 lc rgb "#000000" title "smoke, still air or relative wind (v_{eq} = vt = 1.84 m/s)", \
     marks using (sel("smoke_fall") ? $6 : NaN):8 every ::1 with points pt 4 ps 1.6 lw 2 lc rgb "#2e7d32" notitle, \
     marks using (sel("smoke_fall") ? $6 : NaN):9 every ::1 with points pt 4 ps 1.6 lw 2 lc rgb "#1f4e9a" notitle, \
     marks using (sel("smoke_wind") ? $6 : NaN):7:(sprintf("z = %.2f", $6)) every ::1 with labels offset 0,1.5 font ",9" notitle, \
     marks using (sel("smoke_fall") ? $6 : NaN):8:(sprintf("z = %.2f", $6)) every ::1 with labels offset 0,1.5 font ",9" notitle
