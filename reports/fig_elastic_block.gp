# Fig. 10 analogue: horizontal displacement u_x of the elastic block, particle-spring (the
# calibration given by `cal`) and CST FEM on the same 190 triangles, and their difference.
# Call: gnuplot -e "in='field.csv'; out='fig'; cal='paper'; commit='...'" fig_elastic_block.gp
set datafile separator ','
set size ratio -1
set xlabel 'x [m]'; set ylabel 'y [m]'
set palette rgbformulae 33,13,10
set key off
do for [term in 'pngcairo svg'] {
  if (term eq 'pngcairo') { set terminal pngcairo size 1500,520 font ',10'; set output out.'.png' }
  else { set terminal svg size 1500,520 font ',10'; set output out.'.svg' }
  set multiplot layout 1,3 title sprintf("elastic-block (paper §3.1): u_x [m], hex lattice h = 2 cm, 190 triangles, static solve, commit %s", commit)
  set title sprintf('particle-spring, calibration %s', cal)
  plot in using 2:3:4 skip 1 with points pt 7 ps 2 palette
  set title 'CST FEM on the same mesh (oracle)'
  plot in using 2:3:6 skip 1 with points pt 7 ps 2 palette
  set title 'difference (particle-spring - CST)'
  plot in using 2:3:($4-$6) skip 1 with points pt 7 ps 2 palette
  unset multiplot
}
