# Cost against error from a study's lines (psm_verify study writes ID.lines.dat: a block per
# line, its first row the line's name; columns x, x_min, x_max, y, along). Log-log, a line per
# method, the cost's range over the repetitions as horizontal bars. A point with error 0 (the
# reference line of a relative error) is drawn at `floor` when given. Call:
#   gnuplot -e "in='s.lines.dat'; out='fig'; tl='...'; xl='...'; yl='...'[; floor=1e-4]" fig_speed_lines.gp
set logscale xy
set format x '10^{%L}'; set format y '10^{%L}'
set grid
set key outside right noenhanced
set xlabel xl noenhanced; set ylabel yl noenhanced
stats in using 1 nooutput
n = STATS_blocks
lift(y) = (y > 0) ? y : (exists('floor') ? floor : 1/0)
do for [term in 'pngcairo svg'] {
  if (term eq 'pngcairo') { set terminal pngcairo size 1200,700 font ',10'; set output out.'.png' }
  else { set terminal svg size 1200,700 font ',10'; set output out.'.svg' }
  set title tl noenhanced font ',8'
  plot for [i=0:n-1] in index i using 1:(lift($4)):2:3 with xerrorlines pt (i % 13 + 1) ps 1.2 lw 2 dt i / 8 + 1 \
       title columnheader(1)
}
