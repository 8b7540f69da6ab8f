# Table 1 as a figure: E2 and nu2 errors of the paper calibration (Eq. 15/16) against h, one
# line per distribution. Call: gnuplot -e "in='table.csv'; out='fig'; commit='...'" fig_table1.gp
set datafile separator ','
set logscale xy
set format y '10^{%L}'
set xlabel 'particle spacing h [m]'; set ylabel 'relative error [-]'
set key outside right
set grid
set datafile columnheaders
do for [term in 'pngcairo svg'] {
  if (term eq 'pngcairo') { set terminal pngcairo size 1100,600 font ',10'; set output out.'.png' }
  else { set terminal svg size 1100,600 font ',10'; set output out.'.svg' }
  set title sprintf("Table 1 (paper §3.2): calibration paper (Eq. 15/16), static solve, plane strain; the paper reports < 4 %%; commit %s", commit)
  plot for [d in 'hex grid mesh packed jitter'] in using (strcol('distribution') eq d && strcol('calibration') eq 'paper' && strcol('method') eq 'static' ? column('spacing') : 1/0):(column('E2_error')) with linespoints title d.' E2', \
       for [d in 'hex grid mesh packed jitter'] in using (strcol('distribution') eq d && strcol('calibration') eq 'paper' && strcol('method') eq 'static' ? column('spacing') : 1/0):(column('nu2_error')) with linespoints dt 2 title d.' nu2', \
       0.04 with lines lw 2 lc rgb 'black' title 'paper: 4 %'
}
