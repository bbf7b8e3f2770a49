# tier: validate full
# Zienkiewicz, Chang & Bettess dynamic consolidation P1-P4 (reference §2): amplitude |p(z)|/q
# fitted over the last 3 of 10 periods, against the closed-form u-w solution at the §2.4 table
# depths (validation/zcb.py). Tier validate: P1, P2, P4 and P3 at h = 0.25 m (40 nodes over H);
# tier full adds P3 with its top boundary layer resolved (h = 0.05 m, 200 nodes over H).
"$py" "$here/zcb.py" --self-test > "$results/zcb_self_test.txt"
for case in p1 p2 p3 p4; do
  CASE=$(echo "$case" | tr a-z A-Z)
  t0=$(date +%s)
  "$otmsoil" run "$root/input/zcb_$case.json" --out "$results/zcb_$case" --threads 1
  t1=$(date +%s)
  json=$($py "$here/zcb.py" "$results/zcb_$case" "$root/input/zcb_$case.json" \
    "$here/zcb_$case.png" "$CASE")
  echo "$json"
  plot "zcb_$case.png"
  if [[ $case == p3 ]]; then
    row "ZCB $CASE (h = 0.25 m)" "max abs(abs(p) - abs(p)_uw)/q, z/H >= 0.2" \
      "$(json_get "$json" max_error_below_0.2)" 0.05 $((t1 - t0))
  else
    row "ZCB $CASE" "max abs(abs(p) - abs(p)_uw)/q over depth" \
      "$(json_get "$json" max_error)" 0.05 $((t1 - t0))
  fi
  if [[ $case == p4 ]]; then
    row "ZCB P4" "nearer u-p than u-w at z/H = 0.2-0.5 (must be <= 0)" \
      "$(json_get "$json" nearer_up_than_uw_0.2_0.5)" 0 $((t1 - t0))
  fi
done
if [[ $tier == full ]]; then
  # P3 with the boundary layer (delta = 0.16 m) resolved: h = 0.05 m <= delta / 3.
  "$py" "$here/zcb.py" --refine "$root/input/zcb_p3.json" 0.05 "$results/zcb_p3_fine.json"
  t0=$(date +%s)
  "$otmsoil" run "$results/zcb_p3_fine.json" --out "$results/zcb_p3_fine" --threads 1
  t1=$(date +%s)
  json=$($py "$here/zcb.py" "$results/zcb_p3_fine" "$results/zcb_p3_fine.json" \
    "$here/zcb_p3_fine.png" P3)
  echo "$json"
  plot zcb_p3_fine.png
  row "ZCB P3 (h = 0.05 m)" "max abs(abs(p) - abs(p)_uw)/q over depth" \
    "$(json_get "$json" max_error)" 0.05 $((t1 - t0))
  # In the layer the two points of a cell zigzag about the exact value (0.14 q point by point);
  # their cell average is compared at the cell centre.
  row "ZCB P3 (h = 0.05 m)" "cell averages: max abs(abs(p) - abs(p)_uw)/q incl. boundary layer" \
    "$(json_get "$json" cell_average_max_error)" 0.05 $((t1 - t0))
fi
