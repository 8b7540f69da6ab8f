# Shared by the report's section scripts (sourced after root, results, report are set): the
# harness, the studies file, the run store, and gnuplot.
verify=${PSM_BUILD_DIR:-$root/build}/verification/psm_verify
s=$results/studies
studies=${PSM_STUDIES:-$root/reports/studies.yaml}  # a smaller file with the same study ids: a quick look
gp() { gnuplot -e "$1" "$root/reports/$2" 2>> "$report/gnuplot.log"; }
# A figure title for gnuplot's double quotes: lines of at most 170 characters joined by \n, no quotes.
gp_title() { local t; t=$(cat); t=${t//[\"\']/}; t=$(fold -s -w 170 <<< "$t"); printf '%s' "${t//$'\n'/\\n}"; }
