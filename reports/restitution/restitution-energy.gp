# Restitution study: energy at e = 1 over 200 bounces of a 10 m drop (dt = 0.01 s), at the
# highest sample of each arc, relative to the start: the energy semi-implicit Euler keeps
# in flight, E* = KE + PE + dt m (v.g)/2, and the plain KE + PE.
# Variables set with -e:
#   data  CSV response,dt,bounce,t,e_star_rel,e_plain_rel
#   out   output path without extension; fmt "png" or "svg"
if (fmt eq "svg") { set terminal svg size 1100,520 dynamic font "sans,12"; set output out.".svg" } \
else { set terminal pngcairo size 1100,520 font "sans,11"; set output out.".png" }
set datafile separator ","
set grid lc rgb "#dddddd"
set xlabel "bounce number"
set ylabel "relative energy change (E - E_0)/E_0"
set key box opaque font ",10" spacing 1.1
sel(resp) = (strcol(1) eq resp && abs($2 - 0.01) < 1e-12)
set multiplot layout 1,2 title "Energy at e = 1, dt = 0.01 s: E* = KE + PE + dt m (v.g)/2 and plain KE + PE" font ",13"
set title "impulse response"
set key right top
plot data using (sel("impulse") ? $3 : NaN):5 every ::1 with lines lw 2 lc rgb "#1f4e9a" title "E*", \
     data using (sel("impulse") ? $3 : NaN):6 every ::1 with lines lw 1 dt 2 lc rgb "black" title "KE + PE"
set title "force response (book) and swept"
set key right center
set format y "%.3f"
plot data using (sel("force") ? $3 : NaN):5 every ::1 with lines lw 2 lc rgb "#c0392b" title "E*, force", \
     data using (sel("force") ? $3 : NaN):6 every ::1 with lines lw 1 dt 2 lc rgb "#7f1d1d" title "KE + PE, force", \
     data using (sel("swept") ? $3 : NaN):5 every ::1 with points pt 7 ps 0.4 lc rgb "#2e7d32" title "E*, swept", \
     data using (sel("swept") ? $3 : NaN):6 every ::1 with points pt 6 ps 0.5 lc rgb "#14532d" title "KE + PE, swept"
unset multiplot
