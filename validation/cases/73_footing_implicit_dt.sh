# tier: full
# The implicit footing's dt and the drained footing at h = 0.1 m (docs/implicit.md "Choosing
# dt"; validation/footing_schemes.py, validation/footing_schemes_pairs.sh).
# The dt sweep: the saturated footing psi = 20 at 5 mm/s, h = 0.2 m, implicit at dt = 1, 0.5,
# 0.25 and 0.125 s (row: q at dt = 0.25 within 1% of q at dt = 0.125 at s/B = 0.1 ... 0.5; the
# wall seconds of each are printed: a longer step needs more fresh tangents, so dt = 0.25 s is
# also the cheapest, and case 72 uses it).
# The drained footing at h = 0.1 m both ways, to s/B = 0.41 (time.end = 8.45 s): the
# associated soil's corner points dilate without a bound beyond s/B = 0.4 (decision 0002), and
# there Newton halves its step to 1/8 of dt, 31 s a step (measured: 1,900 s to s/B = 0.46
# against 92 s for the whole explicit run). The rows read q at s/B = 0.1 ... 0.4.
# shellcheck source=../footing_schemes_pairs.sh
source "$here/footing_schemes_pairs.sh"

fields=()
# The dt sweep.
for dt in 1 0.5 0.25 0.125; do
  t=$(timed_run "$results/footing_psi20_h02_dt$dt" "$root/input/footing_psi_20.json" \
    --set geometry.spacing=0.2 "${slow_footing[@]}" "${implicit_scheme[@]}" --set time.dt="$dt") || true
  echo "validate: footing psi = 20 implicit at dt = $dt s: $t s wall"
done
fine="$results/footing_psi20_h02_dt0.125"
sweep=$($py "$here/footing_schemes.py" --out "$results/footing_dt_sweep" \
  --png "$results/footing_dt_sweep.png" --spacing 0.2 --names "dt,dt = 0.125 s" \
  --pair "dt1:$results/footing_psi20_h02_dt1:$fine" \
  --pair "dt05:$results/footing_psi20_h02_dt0.5:$fine" \
  --pair "dt025:$results/footing_psi20_h02_dt0.25:$fine")
echo "$sweep"
row "Footing implicit dt sweep (psi = 20, h = 0.2)" "max abs(q_dt=0.25 / q_dt=0.125 - 1) (dt = 1: $(json_get "$sweep" pairs dt1 max_difference), dt = 0.5: $(json_get "$sweep" pairs dt05 max_difference))" \
  "$(json_get "$sweep" pairs dt025 max_difference)" 0.01 0

up_to=0.4
scheme_pair "Footing schemes (drained, h = 0.1, to s/B = 0.41)" drained_h01 footing_drained.json \
  0.1 0.1 --set time.end=8.45
up_to=0.5
