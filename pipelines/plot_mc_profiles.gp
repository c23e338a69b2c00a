# Plots <phi_local>(r), <Z>(r) and <n_b>(r) of two granocentric-mc profile CSVs (ad12 and
# non-adhesive) into one PNG. Usage:
#   gnuplot -e "ad12='ad12.csv'; nonadh='nonadh.csv'; out='mc_profiles.png'" pipelines/plot_mc_profiles.gp
if (!exists("ad12")) ad12 = 'mc_ad12_profiles.csv'
if (!exists("nonadh")) nonadh = 'mc_nonadhesive_profiles.csv'
if (!exists("out")) out = 'mc_profiles.png'
set terminal pngcairo size 1500,450 font ",11"
set output out
set datafile separator ","
set datafile commentschars "#"
set key autotitle columnhead
set multiplot layout 1,3 title "granocentric-mc: size profiles (error bars: standard errors)"
set xlabel "r / r_{p0}"
set grid
# columns: 1 r_over_r0, 2 count, 3 phi_mean, 4 phi_sem, 5 z_mean, 6 z_sem, 7 nb_mean, 8 nb_sem
set ylabel "<{/Symbol f}_{local}>"
plot ad12 using 1:3:4 with yerrorlines title "Ad = 12", \
     nonadh using 1:3:4 with yerrorlines title "non-adhesive"
set ylabel "<Z>"
plot ad12 using 1:5:6 with yerrorlines title "Ad = 12", \
     nonadh using 1:5:6 with yerrorlines title "non-adhesive"
set ylabel "<n_b>"
plot ad12 using 1:7:8 with yerrorlines title "Ad = 12", \
     nonadh using 1:7:8 with yerrorlines title "non-adhesive"
unset multiplot
