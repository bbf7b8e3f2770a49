# tier: validate full
# Seismic embankment (reference §5), the default scene at full resolution (h = 0.45 m, ~14,000
# points, geostatic stage + 5 s of shaking) for the dilatant (psi = 5) and the contractant
# (psi = -3) soil: the contractant soil builds more excess pore pressure in the embankment and
# settles more at the crest; the largest plastic strain is on the slip bands of the embankment,
# not at the tied lateral sides. Rows are written as "must be <= 0" differences.
t0=$(date +%s)
"$otmsoil" run "$root/input/embankment.json" --out "$results/embankment"
"$otmsoil" run "$root/input/embankment_contractant.json" --out "$results/embankment_contractant"
t1=$(date +%s)
json=$($py "$here/embankment_compare.py" "$results/embankment" \
  "$results/embankment_contractant" "$here/embankment")
echo "$json"
plot embankment_fields.png
plot embankment_histories.png
d='psi = 5° (dilatant)'
c='psi = −3° (contractant)'
pe=$($py -c "import json,sys; r=json.loads(sys.argv[1]); print(r['$d']['mean_excess_pore_pressure_embankment'] - r['$c']['mean_excess_pore_pressure_embankment'])" "$json")
row "Embankment" "excess p in the embankment, dilatant − contractant [Pa] (must be <= 0)" "$pe" 0 $((t1 - t0))
se=$($py -c "import json,sys; r=json.loads(sys.argv[1]); print(r['$d']['crest_settlement'] - r['$c']['crest_settlement'])" "$json")
row "Embankment" "crest settlement, dilatant − contractant [m] (must be <= 0)" "$se" 0 $((t1 - t0))
for k in "$d" "$c"; do
  ratio=$($py -c "import json,sys; r=json.loads(sys.argv[1])['$k']; print(r['plastic_strain_near_sides'] / r['peak_plastic_strain'])" "$json")
  row "Embankment $k" "plastic strain near the tied sides / peak" "$ratio" 0.1 $((t1 - t0))
done
