# Speed against error with LAMMPS (reports/lammps_section.sh): wall time of each
# five-distributions run against its larger apparent-modulus error, psm by calibration and LAMMPS.
#   gnuplot -e "in='speed_vs_error_lammps.csv'; out='fig'; commit='...'" fig_speed_error_lammps.gp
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
  set title sprintf("five-distributions (paper §3.2), h = 5, 2.5 mm: psm and LAMMPS; commit %s", commit)
  plot in using (strcol(3) eq 'exact' ? $2 : 1/0):1 skip 1 pt 7 title 'psm exact, static', \
       in using (strcol(3) eq 'dem' ? $2 : 1/0):1 skip 1 pt 5 title 'psm dem (kn, ks), static', \
       in using (strcol(3) eq 'dem-normal' ? $2 : 1/0):1 skip 1 pt 9 title 'psm dem-normal (kn), static', \
       in using (strcol(3) eq 'lammps' ? $2 : 1/0):1 skip 1 pt 11 title 'LAMMPS (dem-normal bonds, minimize)'
}
