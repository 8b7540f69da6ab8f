# Curves of a study on one plot (absolute values, scaled): force-displacement or stress-strain.
# `in` is the study's ID.curves.dat (psm_verify: a block per line, its header "LINE" X Y, the
# columns read by name from each run's curve file, docs/harness.md). Call with
#   gnuplot -e "in='ID.curves.dat'; xs=1e3; ys=1e-3; xl='...'; yl='...'; tl='...'; out='fig'" fig_curves.gp
set key outside right noenhanced
set grid
set xlabel xl noenhanced; set ylabel yl noenhanced
stats in using 1 nooutput
n = STATS_blocks
do for [term in 'pngcairo svg'] {
  if (term eq 'pngcairo') { set terminal pngcairo size 1100,650 font ',10'; set output out.'.png' }
  else { set terminal svg size 1100,650 font ',10'; set output out.'.svg' }
  set title tl noenhanced
  plot for [i=0:n-1] in index i using (abs($1)*xs):(abs($2)*ys) with lines lw 2 title columnheader(1)
}
