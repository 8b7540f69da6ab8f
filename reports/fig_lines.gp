# Lines from a CSV: column 1 on x, every other column a line titled by its header (an empty cell
# is a missing point). Call:
#   gnuplot -e "in='t.csv'; out='fig'; tl='...'; xl='...'; yl='...'; logx=1" fig_lines.gp
set datafile separator ','
set datafile missing ''
set grid
set key below
if (exists('logx') && logx) { set logscale x; set xtics 2; set format x '%g' }
set autoscale xfix
set offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05
set xlabel xl noenhanced; set ylabel yl noenhanced
stats in skip 1 nooutput
n = STATS_columns
do for [term in 'pngcairo svg'] {
  if (term eq 'pngcairo') { set terminal pngcairo size 1100,700 font ',10'; set output out.'.png' }
  else { set terminal svg size 1100,700 font ',10'; set output out.'.svg' }
  set title tl noenhanced font ',7'
  plot for [i=2:n] in using 1:i with linespoints pt (i+4) lw 2 title columnheader(i) noenhanced
}
