#!/usr/bin/env bash
# The acceptance checks at the paper's sizes (label `full` in verification/checks.yaml), for the
# report: prints the Markdown section on stdout. Called by make_report.sh when PSM_REPORT_FULL=1:
#   full_section.sh RESULTS REPORT COMMIT
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
results=$1 report=$2 commit=$3
bin=${PSM_BUILD_DIR:-$root/build}
echo "report: full checks (psm_verify run --label full)" >&2
v=$results/verify-full
mkdir -p "$v"
"$bin/verification/psm_verify" run --label full --out "$v" > "$v.log" 2>&1 || true
[[ -f $v/checks.md ]] || { tail -5 "$v.log" >&2; echo "full_section: no check table" >&2; exit 1; }
cp "$v/checks.csv" "$report/full-checks.csv"
cat <<MD

## Acceptance checks at the paper's sizes

\`PSM_REPORT_FULL=1\`: the checks labelled \`full\` (\`psm_verify run --label full\`), at commit
\`$commit\`: $(cat "$v/checks.tally.md"). CSV: [full-checks.csv](full-checks.csv).

$(cat "$v/checks.md")
MD
