# Speed against error for a failure load: wall time of each hard-refinement run against the
# distance of its peak from the finest run (h = 1 mm) of the same series. Call:
#   gnuplot -e "in='refinement_cost.csv'; out='fig'; tl='...'" fig_refinement_cost.gp
# Columns: series, h_mm, wall_seconds, peak_kN, error (|peak - peak(h = 1 mm)| / peak(h = 1 mm)).
set datafile separator ','
set logscale xy
set format x '10^{%L}'
set xlabel '|peak - peak(h = 1 mm)| / peak(h = 1 mm) of the same series [-]'
set ylabel 'wall time of the run [s]'
set key below
set grid
do for [term in 'pngcairo svg'] {
  if (term eq 'pngcairo') { set terminal pngcairo size 1100,700 font ',10'; set output out.'.png' }
  else { set terminal svg size 1100,700 font ',10'; set output out.'.svg' }
  set title tl noenhanced font ',9'
  plot in using (strcol(1) eq 'psm_G0' ? $5 : 1/0):3 skip 1 with linespoints pt 7 title 'particle-spring, G_ft = 0' noenhanced, \
       in using (strcol(1) eq 'psm_G10' ? $5 : 1/0):3 skip 1 with linespoints pt 5 title 'particle-spring, G_ft = 10 J/m2' noenhanced, \
       in using (strcol(1) eq 'fem_G0' ? $5 : 1/0):3 skip 1 with linespoints pt 6 dt 2 title 'FEM Rankine, G_ft = 0' noenhanced, \
       in using (strcol(1) eq 'fem_G10' ? $5 : 1/0):3 skip 1 with linespoints pt 4 dt 2 title 'FEM crack band, G_ft = 10 J/m2' noenhanced
}
