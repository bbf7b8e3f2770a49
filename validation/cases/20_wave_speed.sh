# tier: validate full
# Undrained P-wave front speed (reference §2.5).
t0=$(date +%s)
"$otmsoil" run "$root/input/wave_column.json" --out "$results/wave_column"
t1=$(date +%s)
json=$($py "$here/wave_speed.py" "$results/wave_column" "$root/input/wave_column.json" \
  "$here/wave_speed.png")
echo "$json"
plot wave_speed.png
row "Undrained P-wave" "abs(front speed / V_c - 1)" "$(json_get "$json" relative_error)" 0.02 $((t1 - t0))
