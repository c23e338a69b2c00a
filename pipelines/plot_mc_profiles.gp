# Plots <phi_local>(r), <Z>(r) and <n_b>(r) of two granocentric-mc profile CSVs (ad12 and
# non-adhesive) into one PNG, in compare's figure style (lib/compare/style.hpp: Okabe-Ito colours,
# the key outside the axes, axis labels saying what they show). Usage:
#   gnuplot -e "ad12='ad12.csv'; nonadh='nonadh.csv'; out='mc_profiles.png'" pipelines/plot_mc_profiles.gp
if (!exists("ad12")) ad12 = 'mc_ad12_profiles.csv'
if (!exists("nonadh")) nonadh = 'mc_nonadhesive_profiles.csv'
if (!exists("out")) out = 'mc_profiles.png'
set terminal pngcairo size 1800,640 font "sans,18" linewidth 1.5
set output out
set encoding utf8
set datafile separator ","
set datafile commentschars "#"
set key autotitle columnhead
set multiplot layout 1,3 title "granocentric-mc, log-normal σ = 0.4: the paper's two parameter sets (mean ± SE per size bin)"
set xlabel "r_p / r_{p0}  (radius / mean radius)"
set grid lc rgb '#d0d0d0'
set border 3
set tics nomirror out
set key outside below center horizontal box
ad = "#0072B2"; na = "#D55E00"
# columns: 1 r_over_r0, 2 count, 3 phi_mean, 4 phi_sem, 5 z_mean, 6 z_sem, 7 nb_mean, 8 nb_sem
set ylabel "⟨φ_{local}⟩  (local packing fraction)"
plot ad12 using 1:3:4 with yerrorlines lc rgb ad pt 7 title "Ad = 12", \
     nonadh using 1:3:4 with yerrorlines lc rgb na pt 5 title "non-adhesive"
set ylabel "⟨Z⟩  (contacts per particle)"
plot ad12 using 1:5:6 with yerrorlines lc rgb ad pt 7 title "Ad = 12", \
     nonadh using 1:5:6 with yerrorlines lc rgb na pt 5 title "non-adhesive"
set ylabel "⟨n_b⟩  (neighbours per particle)"
plot ad12 using 1:7:8 with yerrorlines lc rgb ad pt 7 title "Ad = 12", \
     nonadh using 1:7:8 with yerrorlines lc rgb na pt 5 title "non-adhesive"
unset multiplot
