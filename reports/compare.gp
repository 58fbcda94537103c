# Simulator against reference for a few particles: height against time (simulator
# samples as points over the reference as a line) and the position error against time. Fed by the CSV of `eulerlab compare --plot PREFIX`:
#   data    CSV t,id,x_sim,y_sim,x_ref,y_ref,position_error,velocity_error
#   ids     particle ids to draw, space separated
#   title, ref_error (the reference's own error estimate, m), out, fmt
if (fmt eq "svg") { set terminal svg size 1000,420 dynamic font "sans,11"; set output out.".svg" } \
else { set terminal pngcairo size 1000,420 font "sans,10"; set output out.".png" }
set datafile separator ","
set termoption noenhanced
set multiplot layout 1,2 title title font ",12"
set key top right font ",9"
set title "height: simulator (points) over reference (line)"
set xlabel "t (s)"
set ylabel "y (m)"
plot for [k=1:words(ids)] data using ((int($2) == int(word(ids, k))) ? $1 : NaN):6 every ::1 \
        with lines lw 1.5 lc k title sprintf("reference, particle %s", word(ids, k)), \
     for [k=1:words(ids)] data using ((int($2) == int(word(ids, k))) ? $1 : NaN):4 every ::1 \
        with points pt 7 ps 0.45 lc k notitle
set title "position error against time"
set key bottom right
set xlabel "t (s)"
set ylabel "|p_sim - p_ref| (m)"
set format y "%.0e"
set logscale y
plot for [k=1:words(ids)] data using ((int($2) == int(word(ids, k))) ? $1 : NaN):(($7 > 0) ? $7 : NaN) every ::1 \
        with lines lw 1.5 lc k title sprintf("particle %s", word(ids, k)), \
     ref_error with lines dt 2 lc rgb "black" title "10 x reference error estimate"
unset multiplot
