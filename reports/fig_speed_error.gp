# Speed against error: wall time of each five-distributions run against its larger apparent-
# modulus error, by calibration and solver. Call:
#   gnuplot -e "in='speed_vs_error.csv'; out='fig'; commit='...'" fig_speed_error.gp
set datafile separator ','
set logscale xy
set format x '10^{%L}'; set format y '10^{%L}'
set xlabel 'max(|E2 error|, |nu2 error|) [-] (1e-16: round-off)'
set ylabel 'wall time of the run [s]'
set key outside right
set grid
do for [term in 'pngcairo svg'] {
  if (term eq 'pngcairo') { set terminal pngcairo size 1100,600 font ',10'; set output out.'.png' }
  else { set terminal svg size 1100,600 font ',10'; set output out.'.svg' }
  set title sprintf("five-distributions (paper §3.2): speed against error, 5 distributions x h = 5, 2.5, 1.25 mm; commit %s", commit)
  plot in using (strcol(6) eq 'static' && strcol(5) eq 'exact' ? $2 : 1/0):1 skip 1 pt 7 title 'exact, static', \
       in using (strcol(6) eq 'static' && strcol(5) eq 'paper' ? $2 : 1/0):1 skip 1 pt 5 title 'paper (Eq. 16), static', \
       in using (strcol(6) eq 'static' && strcol(5) eq 'paper-fit8' ? $2 : 1/0):1 skip 1 pt 9 title 'paper-fit8, static', \
       in using (strcol(6) eq 'explicit' ? $2 : 1/0):1 skip 1 pt 11 title 'exact, explicit (h = 5 mm)', \
       in using (strcol(6) eq 'fem' ? $2 : 1/0):1 skip 1 pt 13 title 'FEM (deal.II, P1, direct)'
}
