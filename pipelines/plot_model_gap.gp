# The DEM-model gap of one case (scripts/model_gap.sh): <n_b>(r), <Z>(r), <phi_local>(r) of the DEM
# (mean ± SE per size bin) against granocentric-mc with the paper's Ad = 12 values, the fitted ones
# and the best variant, and the model's cone geometry on the DEM cells' own neighbours (phi_cone)
# against their tessellated phi_local. compare's figure style (lib/compare/style.hpp: Okabe-Ito
# colours, the key outside the axes). Usage:
#   gnuplot -e "dir='out/model-gap/CASE'; title='...'; out='x.png'" pipelines/plot_model_gap.gp
if (!exists("dir")) dir = '.'
if (!exists("title")) title = dir
if (!exists("out")) out = dir.'/model_gap.png'
set terminal pngcairo size 1500,1200 font "sans,16" linewidth 1.5
set output out
set encoding utf8
set datafile separator ","
set datafile commentschars "#"
set multiplot layout 2,2 title title
set grid lc rgb '#d0d0d0'
set border 3
set tics nomirror out
set key top left box opaque font ",13"
set xrange [0:2.1]
set xlabel "r_p / r_{p0}  (radius / mean radius)"
dem = dir.'/profiles.csv'
paper = dir.'/mc_paper.profiles.csv'; fitted = dir.'/mc_fitted.profiles.csv'; best = dir.'/mc_fitted-bias-hist-zmin1.profiles.csv'
cd = "#000000"; cp = "#E69F00"; cf = "#0072B2"; cb = "#009E73"
# DEM profiles: 1 r, 5 phi_mean, 6 phi_sem, 7 z_mean, 8 z_sem, 9 nb_mean, 10 nb_sem (localstats)
# model profiles: 1 r, 3 phi_mean, 5 z_mean, 7 nb_mean (granocentric-mc)
set ylabel "⟨n_b⟩  (neighbours per particle)"
plot dem u 1:9:10 every ::1 w yerrorbars lc rgb cd pt 7 t "DEM", \
     paper u 1:7 every ::1 w l lc rgb cp dt 2 t "model, paper (2.2π, 0.3, 1.28)", \
     fitted u 1:7 every ::1 w l lc rgb cf t "model, fitted", \
     best u 1:7 every ::1 w l lc rgb cb lw 2 t "fitted + --neighbour-bias K, d_s histogram, z_min 1"
set ylabel "⟨Z⟩  (contacts per particle)"
unset key
plot dem u 1:7:8 every ::1 w yerrorbars lc rgb cd pt 7 notitle, paper u 1:5 every ::1 w l lc rgb cp dt 2 notitle, \
     fitted u 1:5 every ::1 w l lc rgb cf notitle, best u 1:5 every ::1 w l lc rgb cb lw 2 notitle
set ylabel "⟨φ_{local}⟩  (local packing fraction)"
plot dem u 1:5:6 every ::1 w yerrorbars lc rgb cd pt 7 notitle, paper u 1:3 every ::1 w l lc rgb cp dt 2 notitle, \
     fitted u 1:3 every ::1 w l lc rgb cf notitle, best u 1:3 every ::1 w l lc rgb cb lw 2 notitle
# particles CSV, by column name (its columns depend on the inputs: z_dem, phi_cone_faces)
set datafile columnheaders
set xlabel "φ_{local} of the DEM cell (tessellated volume)"
set ylabel "φ_{cone}: the model's cones on the cell's own neighbours"
set key top left box opaque
set size ratio -1
set xrange [0:0.7]; set yrange [0:0.7]
plot dir.'/particles.csv' u (column("included") == 1 ? column("phi_local") : 1/0):(column("phi_cone")) w p pt 7 ps 0.4 lc rgb '#80000000' t "bulk cells", \
     x w l lc rgb cp lw 2 t "φ_{cone} = φ_{local}"
unset multiplot
