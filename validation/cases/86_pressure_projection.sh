# tier: full
# The drained and well-resolved cases with solver.pressure_smoothing = "projection" (the
# stabilisation of docs/decisions/0014): Terzaghi explicit and implicit (reference §1), ZCB
# P1-P4 explicit (P3 at h = 0.25 m and with its boundary layer resolved at h = 0.05 m) and
# implicit at dt = T/40 (§2), and the large-strain plate of §3.2 explicit and implicit (with the
# §3.1 column the oracle reads beside it), each with the tolerance of its case without the
# projection (10_terzaghi, 30_zcb, 32_zcb_implicit, 40_large_strain). The projection must leave
# them alone (docs/decisions/0014 gives the figures that moved). The large-strain columns run it
# with solver.integration = "consistent": under point integration the spurious mode that
# input/large_strain_consolidation.json describes (it grows once the column carries about G)
# grows under the projection even at gamma = 4, and the q = 10 MPa column ends with 0.6 q of
# pore pressure (docs/decisions/0014, "The large-strain columns").
projection=(--set solver.pressure_smoothing=projection)
large_strain_projection=("${projection[@]}" --set solver.integration=consistent)

for scheme in explicit implicit; do
  t0=$(date +%s)
  extra=()
  [[ $scheme == implicit ]] && extra=(--set 'solver.scheme="implicit"' --set time.dt=0.02 --set solver.newmark_gamma=0.6)
  "$otmsoil" run "$root/input/terzaghi.json" --out "$results/terzaghi_projection_$scheme" \
    --set time.end=8.1 --set output.interval=0.02 "${projection[@]}" "${extra[@]}"
  t1=$(date +%s)
  json=$($py "$here/terzaghi.py" "$results/terzaghi_projection_$scheme" "$root/input/terzaghi.json" \
    "$results/terzaghi_projection_$scheme.png")
  echo "$json"
  for tv in 0.1 0.2 0.5 1; do
    row "Terzaghi, projection ($scheme)" "max abs(p - p_ref)/p0 at T_v = $tv" "$(json_get "$json" pressure_error $tv)" 0.03 $((t1 - t0))
  done
  [[ $scheme == explicit ]] && row "Terzaghi, projection ($scheme)" "max abs(p - p_ref)/p0 at T_v = 0.05" "$(json_get "$json" pressure_error 0.05)" 0.05 $((t1 - t0))
  row "Terzaghi, projection ($scheme)" "max abs(U - U_ref)" "$(json_get "$json" degree_error)" 0.02 $((t1 - t0))
done

period() {  # the load period of a ZCB scene [s]
  $py -c "import sys; sys.path.insert(0, '$here'); import zcb
print(repr(1.0 / zcb.load_scene(sys.argv[1])['loads'][0]['time_function']['frequency']))" "$1"
}
"$py" "$here/zcb.py" --refine "$root/input/zcb_p3.json" 0.05 "$results/zcb_p3_fine_projection.json"
for case in p1 p2 p3 p4 p3_fine; do
  CASE=$(echo "${case%_fine}" | tr a-z A-Z)
  scene="$root/input/zcb_$case.json"
  [[ $case == p3_fine ]] && scene="$results/zcb_p3_fine_projection.json"
  for scheme in explicit implicit; do
    [[ $case == p3_fine && $scheme == implicit ]] && continue
    extra=()
    [[ $scheme == implicit ]] && extra=(--set 'solver.scheme="implicit"' \
      --set time.dt="$($py -c "print(repr($(period "$scene") / 40))")" \
      --set solver.newmark_gamma=0.6 --set output.probe_every=1 --set output.vtu=false)
    out="$results/zcb_${case}_projection_$scheme"
    t0=$(date +%s)
    "$otmsoil" run "$scene" --out "$out" --threads 1 "${projection[@]}" "${extra[@]}"
    t1=$(date +%s)
    json=$($py "$here/zcb.py" "$out" "$scene" "$out.png" "$CASE")
    echo "$json"
    label="ZCB $CASE, projection ($scheme)"
    [[ $scheme == explicit ]] || label="ZCB $CASE, projection ($scheme, dt = T/40)"
    if [[ $case == p3 ]]; then
      row "$label (h = 0.25 m)" "max abs(abs(p) - abs(p)_uw)/q, z/H >= 0.2" \
        "$(json_get "$json" max_error_below_0.2)" 0.05 $((t1 - t0))
    elif [[ $case == p3_fine ]]; then
      row "$label (h = 0.05 m)" "max abs(abs(p) - abs(p)_uw)/q over depth" \
        "$(json_get "$json" max_error)" 0.05 $((t1 - t0))
      row "$label (h = 0.05 m)" "cell averages: max abs(abs(p) - abs(p)_uw)/q incl. boundary layer" \
        "$(json_get "$json" cell_average_max_error)" 0.05 $((t1 - t0))
    else
      row "$label" "max abs(abs(p) - abs(p)_uw)/q over depth" "$(json_get "$json" max_error)" 0.05 $((t1 - t0))
    fi
    if [[ $case == p4 && $scheme == explicit ]]; then
      row "$label" "nearer u-p than u-w at z/H = 0.2-0.5 (must be <= 0)" \
        "$(json_get "$json" nearer_up_than_uw_0.2_0.5)" 0 $((t1 - t0))
    fi
  done
done

t0=$(date +%s)
"$otmsoil" run "$root/input/large_strain_consolidation.json" --out "$results/large_strain_projection" \
  --set geometry.width=0.2 --set 'output.probes.0.point=[0.1,1]' \
  --set 'output.probes.1.point=[0.1,0]' --set 'output.probes.2.point=[0.1,0.5]' \
  --set 'output.probes.3.point=[0.1,1]' --set 'output.probes.4.point=[0.1,0.5]' \
  --set output.interval=0.05 "${large_strain_projection[@]}"
for scheme in explicit implicit; do
  extra=()
  [[ $scheme == implicit ]] && extra=(--set 'solver.scheme="implicit"' --set time.dt=0.0005 --set solver.newmark_gamma=0.6)
  t1=$(date +%s)
  "$otmsoil" run "$root/input/large_strain_transient.json" \
    --out "$results/large_strain_transient_projection_$scheme" \
    --set geometry.spacing=0.0125 --set geometry.width=0.1 \
    --set 'output.probes.0.point=[0.05,1]' --set 'output.probes.1.point=[0.05,0]' \
    --set 'output.probes.2.point=[0.05,1]' --set time.end=0.125 --set output.interval=0.001 \
    "${large_strain_projection[@]}" "${extra[@]}"
  t2=$(date +%s)
  json=$($py "$here/large_strain.py" "$results/large_strain_projection" \
    "$root/input/large_strain_consolidation.json" "$results/large_strain_transient_projection_$scheme" \
    "$root/input/large_strain_transient.json" 1 "$results/large_strain_projection_$scheme.png")
  echo "$json"
  if [[ $scheme == explicit ]]; then
    row "Large strain (seed, q = 10 MPa), projection, consistent integration" "abs(s / s_ref - 1), final settlement" "$(json_get "$json" settlement_error)" 0.005 $((t1 - t0))
    row "Large strain (seed, q = 10 MPa), projection, consistent integration" "max abs(sigma_xx / ref - 1), lateral Cauchy stress" "$(json_get "$json" sigma_xx_error)" 0.01 $((t1 - t0))
    row "Large strain (seed, q = 10 MPa), projection, consistent integration" "max abs(n - n_ref), final porosity" "$(json_get "$json" porosity_error)" 0.002 $((t1 - t0))
  fi
  for tv in 0.05 0.1 0.2 0.5 1; do
    [[ $scheme == implicit && $tv == 0.05 ]] && continue
    row "Large strain (§3.2, m_v q = 1), projection, consistent integration ($scheme)" "max abs(p - p_ref)/q at T_v = $tv" "$(json_get "$json" transient_pressure_error $tv)" 0.03 $((t2 - t1))
  done
  row "Large strain (§3.2, m_v q = 1), projection, consistent integration ($scheme)" "max abs(s - s_ref)/s_inf" "$(json_get "$json" transient_settlement_error)" 0.02 $((t2 - t1))
done
