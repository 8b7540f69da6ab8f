# Peak load of the dog-bone against the particle spacing h: particle-spring and FEM, G_ft = 0
# and > 0. Call: gnuplot -e "in='refinement.csv'; out='fig'; tl='...'" fig_refinement.gp
# Columns: h_mm, psm_G0_kN, psm_G10_kN, fem_G0_kN, fem_G10_kN.
set datafile separator ','
set grid
set logscale x
set xlabel 'particle spacing h [mm]'; set ylabel 'peak force on the top edge [kN/m]'
set key below
set xrange [0.9:4.5]
set xtics ('1' 1, '1.5' 1.5, '2' 2, '3' 3, '4' 4)
do for [term in 'pngcairo svg'] {
  if (term eq 'pngcairo') { set terminal pngcairo size 1100,700 font ',10'; set output out.'.png' }
  else { set terminal svg size 1100,700 font ',10'; set output out.'.svg' }
  set title tl noenhanced font ',9'
  plot in using 1:2 skip 1 with linespoints pt 7 lw 2 title 'particle-spring, G_ft = 0' noenhanced, \
       in using 1:3 skip 1 with linespoints pt 5 lw 2 title 'particle-spring, G_ft = 10 J/m2 (Eq. 30)' noenhanced, \
       in using 1:4 skip 1 with linespoints pt 6 lw 2 dt 2 title 'FEM Rankine, G_ft = 0' noenhanced, \
       in using 1:5 skip 1 with linespoints pt 4 lw 2 dt 2 title 'FEM Rankine crack band, G_ft = 10 J/m2' noenhanced, \
       75 with lines lc rgb 'black' dt 3 title 'sigma_t W t = 75 kN' noenhanced, \
       86.603 with lines lc rgb 'gray' dt 3 title 'Mohr-Coulomb cap 86.6 kN' noenhanced
}
