# Speed against error with LAMMPS (reports/lammps_section.sh): wall time of each
# five-distributions run against its larger apparent-modulus error, a series per line of the
# study (psm by calibration, LAMMPS). `in`: the study's tidy CSV, its columns read by name.
#   gnuplot -e "in='table1-lammps.csv'; out='fig'; commit='...'" fig_speed_error_lammps.gp
set datafile separator ','
set datafile columnheaders
set logscale xy
set format x '10^{%L}'; set format y '10^{%L}'
set xlabel 'max(|E2 error|, |nu2 error|) [-] (1e-16: round-off)'
set ylabel 'wall time of the run [s]'
set key outside right
set grid
larger(a, b) = a > b ? a : b
lift(e) = e < 1e-16 ? 1e-16 : e
pick(name) = (strcol('status') eq 'ok' && strcol('line') eq name) ? lift(larger(abs(column('E2_error')), abs(column('nu2_error')))) : 1/0
do for [term in 'pngcairo svg'] {
  if (term eq 'pngcairo') { set terminal pngcairo size 1100,600 font ',10'; set output out.'.png' }
  else { set terminal svg size 1100,600 font ',10'; set output out.'.svg' }
  set title sprintf("five-distributions (paper §3.2), h = 5, 2.5 mm: psm and LAMMPS; commit %s", commit)
  plot in using (pick('psm exact')):(column('wall_seconds')) pt 7 title 'psm exact, static', \
       in using (pick('psm dem')):(column('wall_seconds')) pt 5 title 'psm dem (kn, ks), static', \
       in using (pick('psm dem-normal')):(column('wall_seconds')) pt 9 title 'psm dem-normal (kn), static', \
       in using (pick('LAMMPS')):(column('wall_seconds')) pt 11 title 'LAMMPS (dem-normal bonds, minimize)'
}
