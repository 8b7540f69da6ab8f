# UCS peak stress against the sliding friction angle psi (particle-spring), with the FEM's
# Mohr-Coulomb peak. `in`: the study's table of the peak by psi (ucs-failure.psi.table.csv, its
# first two columns); `facts`: the study's ID.facts.csv, whose row named fem_peak is the FEM's
# peak [MPa] (read by name). Call:
#   gnuplot -e "in='ucs-failure.psi.table.csv'; facts='ucs-failure.facts.csv'; out='fig'; tl='...'" fig_peak_psi.gp
set datafile separator ','
set datafile columnheaders
stats facts using (strcol('name') eq 'fem_peak' ? column('value') : 1/0) nooutput
fem = STATS_max
set grid
set xlabel 'sliding friction angle psi [deg]'; set ylabel 'peak stress F/W [MPa]'
set key bottom right
do for [term in 'pngcairo svg'] {
  if (term eq 'pngcairo') { set terminal pngcairo size 900,600 font ',10'; set output out.'.png' }
  else { set terminal svg size 900,600 font ',10'; set output out.'.svg' }
  set title tl noenhanced
  plot in using 1:2 with linespoints pt 7 lw 2 title 'particle-spring (static phi = 30 deg)', \
       fem with lines lw 2 dt 2 title sprintf('FEM Mohr-Coulomb: %.3f MPa', fem), \
       10.392 with lines lc rgb 'black' title '2c tan(45 + phi/2) = 10.392 MPa'
}
