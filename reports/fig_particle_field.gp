# A particle field (particles.csv of a failure run) as coloured points: the column named `col`
# (equivalent_shear_strain, Eq. 36; damage), x and y by name. Call:
#   gnuplot -e "in='particles.csv'; col='damage'; out='fig'; tl='...'" fig_particle_field.gp
set datafile separator ','
set datafile columnheaders
set size ratio -1
set xlabel 'x [m]'; set ylabel 'y [m]'
set palette rgbformulae 33,13,10
set key off
do for [term in 'pngcairo svg'] {
  if (term eq 'pngcairo') { set terminal pngcairo size 600,900 font ',10'; set output out.'.png' }
  else { set terminal svg size 600,900 font ',10'; set output out.'.svg' }
  set title tl noenhanced
  plot in using (column('x')):(column('y')):(column(col)) with points pt 7 ps 0.35 palette
}
