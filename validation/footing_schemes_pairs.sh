# Shared by validation/cases/72_footing_schemes.sh and 73_footing_implicit_dt.sh (sourced after
# run_validation.sh's functions): the footing at 5 mm/s, timed single-thread runs, and one
# implicit-against-explicit pair with its rows.
slow_footing=(--set boundaries.footing.u_y.velocity=-5e-3 --set time.end=104.5
  --set output.interval=2)
# A probe every implicit step: the scenes' probe_every = 10 is for the explicit step, and ten
# implicit steps would leave the s/B windows of footing.py without samples.
implicit_scheme=(--set 'solver.scheme="implicit"' --set output.probe_every=1)

timed_run() {  # out-dir scene [otmsoil options]: runs, prints the wall seconds, 1 thread
  local out=$1 code=0 t0 t1
  shift
  t0=$(date +%s.%N)
  "$otmsoil" run "$1" --out "$out" --threads 1 "${@:2}" > "$out.log" 2>&1 || code=$?
  t1=$(date +%s.%N)
  [[ $code == 0 ]] || echo "validate: $out: exit $code (log $out.log)" >&2
  $py -c "print('%.1f' % ($t1 - $t0))"
  return $code
}

# One pair implicit (A) against explicit (B); rows for q and p; "$pair_json" keeps the JSON.
scheme_pair() {  # label tag scene spacing implicit-dt [otmsoil options for both]
  # ${fields[@]} (footing_schemes.py options, may be empty) and $up_to (default 0.5) apply.
  local label=$1 tag=$2 scene=$3 spacing=$4 dt=$5 ta tb code=0
  shift 5
  ta=$(timed_run "$results/footing_${tag}_implicit" "$root/input/$scene" \
    --set geometry.spacing="$spacing" "$@" "${implicit_scheme[@]}" --set time.dt="$dt") || code=1
  tb=$(timed_run "$results/footing_${tag}_explicit" "$root/input/$scene" \
    --set geometry.spacing="$spacing" "$@") || code=1
  row "$label" "both runs complete (0 = yes)" "$code" 0 "$($py -c "print(round($ta + $tb))")"
  [[ $code == 0 ]] || return 0
  pair_json=$($py "$here/footing_schemes.py" --out "$results/footing_$tag" \
    --png "$results/footing_${tag}_schemes.png" --spacing "$spacing" \
    --pair "$tag:$results/footing_${tag}_implicit:$results/footing_${tag}_explicit" \
    --names implicit,explicit --up-to "${up_to:-0.5}" "${fields[@]}")
  echo "$pair_json"
  local ratio
  ratio=$($py -c "print('%.2f' % ($ta / $tb))")
  echo "validate: $label: wall implicit $ta s, explicit $tb s, ratio $ratio"
  row "$label" "max abs(q_implicit / q_explicit - 1), s/B = 0.1-${up_to:-0.5} (wall implicit / explicit $ratio)" \
    "$(json_get "$pair_json" pairs "$tag" max_difference)" 0.03 "$($py -c "print(round($ta + $tb))")"
  local p_rel
  # none: no pore pressures; a NaN (a settlement without samples) makes the row fail
  p_rel=$($py -c "import json,math,sys; d=json.loads(sys.argv[1])['pairs']['$tag']['p_difference_over_q']
v = [abs(x) for x in d.values()]
print(('nan' if any(not math.isfinite(x) for x in v) else '%.4g' % max(v)) if v else 'none')" "$pair_json")
  [[ $p_rel == none || $tag == drained* ]] || row "$label" "max abs(p_implicit - p_explicit) / q_explicit under the footing, s/B = 0.1-${up_to:-0.5}" \
    "$p_rel" 0.02 "$($py -c "print(round($ta + $tb))")"
}

