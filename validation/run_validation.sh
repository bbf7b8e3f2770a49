#!/usr/bin/env bash
# make validate / make validate-full: runs every case script of validation/cases/ whose
# "# tier:" line names the tier (validate: the 30-minute budget; full: also the long runs),
# and writes the validation/README.md table (case, quantity, error, tolerance, result, time).
#
# A case script is sourced with: $otmsoil (the binary), $root, $here (validation/),
# $results (scratch output), $py (Debian's python3) and the function
#   row CASE QUANTITY ERROR TOLERANCE SECONDS
# which records one table row (pass when ERROR <= TOLERANCE), and
#   row_min CASE QUANTITY VALUE MINIMUM SECONDS
# for a lower bound (pass when VALUE >= MINIMUM; the tolerance column shows ">= MINIMUM").
set -euo pipefail
build=${1:-build}
tier=${2:-validate}
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
results="$here/results"
mkdir -p "$results"
otmsoil="$(cd "$build" && pwd)/bin/otmsoil"
py=/usr/bin/python3
start=$(date +%s)
rows=()
plots=()

row() {  # case quantity error tolerance seconds
  local pass
  pass=$($py -c "print('pass' if float('$3') <= float('$4') else 'FAIL')")
  rows+=("| $1 | $2 | $3 | $4 | $pass | $5 |")
  echo "validate: $1: $2 = $3 (tolerance $4): $pass"
}
row_min() {  # case quantity value minimum seconds
  local pass
  pass=$($py -c "print('pass' if float('$3') >= float('$4') else 'FAIL')")
  rows+=("| $1 | $2 | $3 | >= $4 | $pass | $5 |")
  echo "validate: $1: $2 = $3 (minimum $4): $pass"
}
plot() { plots+=("[$1]($1)"); }  # a PNG under validation/, listed above the table

# Reads one number out of a JSON document: json_get "$json" key [key ...].
json_get() {
  $py -c "import json,sys; d=json.loads(sys.argv[1])
for k in sys.argv[2:]: d=d[k]
print('%.4g' % d)" "$@"
}

for script in "$here"/cases/*.sh; do
  tiers=$(sed -n 's/^# tier: *//p' "$script" | head -1)
  if [[ " $tiers " != *" $tier "* ]]; then continue; fi
  echo "validate: case $(basename "$script")"
  # shellcheck source=/dev/null
  source "$script"
done

total=$(( $(date +%s) - start ))
readme="$here/README.md"
[[ $tier == validate ]] || readme="$here/README-full.md"
{
  echo "# Validation results (make $( [[ $tier == validate ]] && echo validate || echo validate-full ))"
  echo
  echo "Written on $(date -u +%Y-%m-%d) ($(nproc) cores, load average"
  echo "$(cut -d' ' -f1-3 /proc/loadavg) at the end); total run time ${total} s."
  echo "Plots: $(IFS=,; echo "${plots[*]}" | sed 's/,/, /g')."
  echo
  echo "| case | quantity | error | tolerance | result | run time [s] |"
  echo "|---|---|---|---|---|---|"
  printf '%s\n' "${rows[@]}"
} > "$readme"
echo "validate: wrote $readme in ${total} s"
if printf '%s\n' "${rows[@]}" | grep -q FAIL; then exit 1; fi
