#!/usr/bin/env bash
# make validate: full-resolution validation runs with plots, and the validation/README.md table.
set -euo pipefail
build=${1:-build}
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
results="$here/results"
mkdir -p "$results"
otmsoil="$build/bin/otmsoil"
py=/usr/bin/python3
start=$(date +%s)
rows=()

row() {  # case quantity error tolerance seconds
  local pass
  pass=$($py -c "print('pass' if float('$3') <= float('$4') else 'FAIL')")
  rows+=("| $1 | $2 | $3 | $4 | $pass | $5 |")
  echo "validate: $1: $2 = $3 (tolerance $4): $pass"
}

# Terzaghi consolidation, 40 nodes over H (reference §1).
t0=$(date +%s)
"$otmsoil" run "$root/input/terzaghi.json" --out "$results/terzaghi" --set time.end=8.1 \
  --set output.interval=0.02
t1=$(date +%s)
json=$($py "$here/terzaghi.py" "$results/terzaghi" "$root/input/terzaghi.json" \
  "$here/terzaghi_isochrones.png")
echo "$json"
for tv in 0.1 0.2 0.5 1; do
  err=$($py -c "import json,sys; print('%.4f' % json.loads(sys.argv[1])['pressure_error']['$tv'])" "$json")
  row "Terzaghi" "max abs(p - p_ref)/p0 at T_v = $tv" "$err" 0.03 $((t1 - t0))
done
err=$($py -c "import json,sys; print('%.4f' % json.loads(sys.argv[1])['pressure_error']['0.05'])" "$json")
row "Terzaghi" "max abs(p - p_ref)/p0 at T_v = 0.05" "$err" 0.05 $((t1 - t0))
err=$($py -c "import json,sys; print('%.4f' % json.loads(sys.argv[1])['degree_error'])" "$json")
row "Terzaghi" "max abs(U - U_ref)" "$err" 0.02 $((t1 - t0))

# Undrained P-wave front speed (reference §2.5).
t0=$(date +%s)
"$otmsoil" run "$root/input/wave_column.json" --out "$results/wave_column"
t1=$(date +%s)
json=$($py "$here/wave_speed.py" "$results/wave_column" "$root/input/wave_column.json" \
  "$here/wave_speed.png")
echo "$json"
err=$($py -c "import json,sys; print('%.4f' % json.loads(sys.argv[1])['relative_error'])" "$json")
row "Undrained P-wave" "abs(front speed / V_c - 1)" "$err" 0.02 $((t1 - t0))

total=$(( $(date +%s) - start ))
{
  echo "# Validation results"
  echo
  echo "Written by \`make validate\` on $(date -u +%Y-%m-%d) ($(nproc) cores, load average"
  echo "$(cut -d' ' -f1-3 /proc/loadavg) at the end); total run time ${total} s."
  echo "Plots: [terzaghi_isochrones.png](terzaghi_isochrones.png),"
  echo "[wave_speed.png](wave_speed.png)."
  echo
  echo "| case | quantity | error | tolerance | result | run time [s] |"
  echo "|---|---|---|---|---|---|"
  printf '%s\n' "${rows[@]}"
} > "$here/README.md"
echo "validate: wrote $here/README.md in ${total} s"
if printf '%s\n' "${rows[@]}" | grep -q FAIL; then exit 1; fi
