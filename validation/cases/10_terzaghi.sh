# tier: validate full
# Terzaghi consolidation, 40 nodes over H (reference §1).
t0=$(date +%s)
"$otmsoil" run "$root/input/terzaghi.json" --out "$results/terzaghi" --set time.end=8.1 \
  --set output.interval=0.02
t1=$(date +%s)
json=$($py "$here/terzaghi.py" "$results/terzaghi" "$root/input/terzaghi.json" \
  "$here/terzaghi_isochrones.png")
echo "$json"
plot terzaghi_isochrones.png
for tv in 0.1 0.2 0.5 1; do
  row "Terzaghi" "max abs(p - p_ref)/p0 at T_v = $tv" "$(json_get "$json" pressure_error $tv)" 0.03 $((t1 - t0))
done
row "Terzaghi" "max abs(p - p_ref)/p0 at T_v = 0.05" "$(json_get "$json" pressure_error 0.05)" 0.05 $((t1 - t0))
row "Terzaghi" "max abs(U - U_ref)" "$(json_get "$json" degree_error)" 0.02 $((t1 - t0))
# The implicit scheme (README "Implicit scheme") on the same column: gamma = 0.6,
# beta = 0.3025, dt = 0.02 s (about 190 explicit critical steps); and its wall time against the
# explicit run above (the same machine, one after the other).
"$otmsoil" run "$root/input/terzaghi.json" --out "$results/terzaghi_implicit" --set time.end=8.1 \
  --set output.interval=0.02 --set 'solver.scheme="implicit"' --set time.dt=0.02 \
  --set solver.newmark_gamma=0.6
t2=$(date +%s)
json=$($py "$here/terzaghi.py" "$results/terzaghi_implicit" "$root/input/terzaghi.json" \
  "$here/terzaghi_isochrones_implicit.png")
echo "$json"
plot terzaghi_isochrones_implicit.png
for tv in 0.1 0.2 0.5 1; do
  row "Terzaghi implicit (dt = 0.02 s)" "max abs(p - p_ref)/p0 at T_v = $tv" "$(json_get "$json" pressure_error $tv)" 0.03 $((t2 - t1))
done
row "Terzaghi implicit (dt = 0.02 s)" "max abs(U - U_ref)" "$(json_get "$json" degree_error)" 0.02 $((t2 - t1))
explicit_seconds=$($py -c "import json; print(json.load(open('$results/terzaghi/summary.json'))['wall_seconds'])" 2>/dev/null || echo $((t1 - t0)))
implicit_seconds=$($py -c "import json; print(json.load(open('$results/terzaghi_implicit/summary.json'))['wall_seconds'])" 2>/dev/null || echo $((t2 - t1)))
row "Terzaghi implicit (dt = 0.02 s)" "wall time / explicit wall time" \
  "$($py -c "print('%.3g' % ($implicit_seconds / $explicit_seconds))")" 1 $((t2 - t1))
