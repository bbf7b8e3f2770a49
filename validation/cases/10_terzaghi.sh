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
