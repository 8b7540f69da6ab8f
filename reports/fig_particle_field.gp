# A particle field (particles.csv of a failure run) as coloured points: column `col` (7 =
# equivalent shear strain, Eq. 36; 6 = damage). Call:
#   gnuplot -e "in='particles.csv'; col=7; out='fig'; tl='...'" fig_particle_field.gp
set datafile separator ','
set size ratio -1
set xlabel 'x [m]'; set ylabel 'y [m]'
set palette rgbformulae 33,13,10
set key off
do for [term in 'pngcairo svg'] {
  if (term eq 'pngcairo') { set terminal pngcairo size 600,900 font ',10'; set output out.'.png' }
  else { set terminal svg size 600,900 font ',10'; set output out.'.svg' }
  set title tl noenhanced
  plot in using 2:3:(column(col)) skip 1 with points pt 7 ps 0.35 palette
}
