# Failure pattern: the broken springs of a run (broken_springs.csv: edge,a,b,x,y,mode), at the
# midpoint of each broken edge, coloured by mode, over the particles (field.csv or none).
# Call: gnuplot -e "in='broken_springs.csv'; out='fig'; tl='...'" fig_failure_pattern.gp
set datafile separator ','
set size ratio -1
set xlabel 'x [m]'; set ylabel 'y [m]'
set key outside right
do for [term in 'pngcairo svg'] {
  if (term eq 'pngcairo') { set terminal pngcairo size 700,900 font ',10'; set output out.'.png' }
  else { set terminal svg size 700,900 font ',10'; set output out.'.svg' }
  set title tl noenhanced
  plot in using (strcol(6) eq 'tension' ? $4 : 1/0):5 skip 1 with points pt 7 ps 0.4 lc rgb 'red' title 'tension', \
       in using (strcol(6) eq 'shear' ? $4 : 1/0):5 skip 1 with points pt 7 ps 0.4 lc rgb 'blue' title 'shear'
}
