# Failure pattern: the broken springs of a run (broken_springs.csv; its columns x, y, mode read by
# name), at the midpoint of each broken edge, coloured by mode.
# Call: gnuplot -e "in='broken_springs.csv'; out='fig'; tl='...'" fig_failure_pattern.gp
set datafile separator ','
set datafile columnheaders
set size ratio -1
set xlabel 'x [m]'; set ylabel 'y [m]'
set key outside right
do for [term in 'pngcairo svg'] {
  if (term eq 'pngcairo') { set terminal pngcairo size 700,900 font ',10'; set output out.'.png' }
  else { set terminal svg size 700,900 font ',10'; set output out.'.svg' }
  set title tl noenhanced
  plot in using (strcol('mode') eq 'tension' ? column('x') : 1/0):(column('y')) with points pt 7 ps 0.4 lc rgb 'red' title 'tension', \
       in using (strcol('mode') eq 'shear' ? column('x') : 1/0):(column('y')) with points pt 7 ps 0.4 lc rgb 'blue' title 'shear'
}
