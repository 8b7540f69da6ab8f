# Table 1 as a figure: |E2| and |nu2| errors of the paper calibration (Eq. 15/16) against h, one
# line per distribution, from the tidy CSV of the study table1 (columns by name). Call:
#   gnuplot -e "in='study-table1.csv'; out='fig'; commit='...'" fig_table1.gp
set datafile separator ','
set logscale xy
set format y '10^{%L}'
set xlabel 'particle spacing h [m]'; set ylabel 'relative error [-]'
set key outside right noenhanced
set grid
set datafile columnheaders
pick(d) = (strcol('line') eq 'psm paper' && strcol('particles.distribution') eq d && strcol('status') eq 'ok') ? column('particles.spacing') : 1/0
do for [term in 'pngcairo svg'] {
  if (term eq 'pngcairo') { set terminal pngcairo size 1100,600 font ',10'; set output out.'.png' }
  else { set terminal svg size 1100,600 font ',10'; set output out.'.svg' }
  set title sprintf("Table 1 (paper §3.2): calibration paper (Eq. 15/16), psm static solve, plane strain, seed 1; the paper reports < 4 %%; commit %s", commit) noenhanced
  plot for [d in 'hex grid mesh packed jitter'] in using (pick(d)):(abs(column('E2_error'))) with linespoints title d.' E2', \
       for [d in 'hex grid mesh packed jitter'] in using (pick(d)):(abs(column('nu2_error'))) with linespoints dt 2 title d.' nu2', \
       0.04 with lines lw 2 lc rgb 'black' title 'paper: 4 %'
}
