# tier: validate full
# Rough rigid footing on Modified Cam-Clay (issue 26; docs/decisions/0021;
# validation/footing_cam_clay.py).
# Undrained (input/footing_undrained_mcc.json): q - q_s against the Tresca limit (2 + pi) s_u,
# s_u = M p'_f / sqrt(3) from the critical state of the undrained closed form; the band is
# -5% / +10% at s/B = 0.1-0.2. With solver.volume_smoothing = "nodal" (the scene's setting) the
# points under the footing stay at |ln J| <= 1e-3 and the failed soil sits at p'_f; the run
# stops (exit 3) where the soil beside the footing's corner is squeezed up, at s/B = 0.2-0.4.
# validate: h = 0.2 m to s/B = 0.2. full: also h = 0.1 m to s/B = 0.2, and for comparison both
# spacings with the point update (pressure and volume unsmoothed: it locks) and with the
# pressure projection instead of the volume smoothing, to s/B = 0.5 or the stop.
# Drained, normally consolidated (input/footing_drained_mcc.json): no reference value; q(s/B) in
# h and the range of J. validate: h = 0.2 and 0.1 m; full: also h = 0.05 m and the convergence
# of q at s/B = 0.4 and 0.5.
to_02=(--set time.end=2.125)
unsmoothed=(--set solver.volume_smoothing='"none"')
projection=(--set solver.volume_smoothing='"none"' --set solver.pressure_smoothing='"projection"')

footing_cam_clay_run() {  # label scene out [otmsoil options]; the exit code becomes a row
  local label=$1 scene=$2 out=$3 code=0
  shift 3
  "$otmsoil" run "$root/input/$scene" --out "$results/$out" "$@" || code=$?
  row "$label" "otmsoil exit code, run $out" "$code" 0 0
}

undrained() {  # spacing tag
  local label="Footing undrained Cam-Clay (h = $1)" t0 t1 json
  t0=$(date +%s)
  footing_cam_clay_run "$label" footing_undrained_mcc.json "footing_undrained_mcc_$2" \
    --set geometry.spacing="$1" "${to_02[@]}"
  t1=$(date +%s)
  json=$($py "$here/footing_cam_clay.py" "h$2=$results/footing_undrained_mcc_$2")
  echo "$json"
  local c="cases h$2"
  row "$label" "(q - q_s) / ((2 + pi) s_u) at s/B = 0.1-0.2, largest - 1.10" \
    "$($py -c "import json,sys; print('%.4g' % (json.loads(sys.argv[1])['cases']['h$2']['plateau_high'] - 1.10))" "$json")" 0 $((t1 - t0))
  row "$label" "0.95 - (q - q_s) / ((2 + pi) s_u) at s/B = 0.1-0.2, smallest" \
    "$($py -c "import json,sys; print('%.4g' % (0.95 - json.loads(sys.argv[1])['cases']['h$2']['plateau_low']))" "$json")" 0 $((t1 - t0))
  row "$label" "largest abs(ln J) under the footing" "$(json_get "$json" $c largest_log_J)" 1e-3 $((t1 - t0))
  row "$label" "abs(smallest p' / p'_f - 1) (p'_f = 79.4 kPa)" \
    "$($py -c "import json,sys; d=json.loads(sys.argv[1]); print('%.4g' % abs(d['cases']['h$2']['smallest_mean_effective_stress'] / d['critical_mean_effective_stress'] - 1))" "$json")" 0.01 $((t1 - t0))
  row_min "$label" "smallest dt / first dt" "$(json_get "$json" $c dt_smallest_fraction)" 0.1 $((t1 - t0))
}

drained_q=()
drained() {  # spacing tag
  local label="Footing drained Cam-Clay (h = $1)" t0 t1 json
  t0=$(date +%s)
  footing_cam_clay_run "$label" footing_drained_mcc.json "footing_drained_mcc_$2" \
    --set geometry.spacing="$1"
  t1=$(date +%s)
  json=$($py "$here/footing_cam_clay.py" --drained "h$2=$results/footing_drained_mcc_$2")
  echo "$json"
  row_min "$label" "smallest J" "$(json_get "$json" cases "h$2" smallest_J)" 0.5 $((t1 - t0))
  row "$label" "largest J" "$(json_get "$json" cases "h$2" largest_J)" 2 $((t1 - t0))
  drained_q+=("h$2=$results/footing_drained_mcc_$2")
}

undrained 0.2 02
drained 0.2 02
drained 0.1 01
if [[ $tier == full ]]; then
  undrained 0.1 01
  drained 0.05 005
  json=$($py "$here/footing_cam_clay.py" --drained --png "$here/footing_drained_mcc.png" "${drained_q[@]}")
  plot footing_drained_mcc.png
  echo "drained Cam-Clay footing convergence: $($py -c "import json,sys; print(json.dumps(json.loads(sys.argv[1])['convergence']))" "$json")"
  for sb in 0.4 0.5; do
    row "Footing drained Cam-Clay (h = 0.2, 0.1, 0.05)" \
      "s/B = $sb: abs(q_0.05 - q_0.1) / abs(q_0.1 - q_0.2) (below 1: converging)" \
      "$(json_get "$json" convergence "$sb" ratio)" 1 0
  done
  # The options side by side, each run to s/B = 0.5 or its stop (decision 0021's table).
  compared=()
  for h in 0.2 0.1; do
    tag=${h/./}
    "$otmsoil" run "$root/input/footing_undrained_mcc.json" --out "$results/footing_undrained_mcc_full_$tag" \
      --set geometry.spacing="$h" || true
    "$otmsoil" run "$root/input/footing_undrained_mcc.json" --out "$results/footing_undrained_mcc_none_$tag" \
      --set geometry.spacing="$h" "${unsmoothed[@]}" || true
    "$otmsoil" run "$root/input/footing_undrained_mcc.json" --out "$results/footing_undrained_mcc_projection_$tag" \
      --set geometry.spacing="$h" "${projection[@]}" || true
    compared+=("volume_h$tag=$results/footing_undrained_mcc_full_$tag"
      "none_h$tag=$results/footing_undrained_mcc_none_$tag"
      "projection_h$tag=$results/footing_undrained_mcc_projection_$tag")
  done
  $py "$here/footing_cam_clay.py" --png "$here/footing_undrained_mcc.png" "${compared[@]}"
  plot footing_undrained_mcc.png
fi
