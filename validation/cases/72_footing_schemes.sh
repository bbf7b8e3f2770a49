# tier: validate full
# The footing with both schemes (docs/implicit.md "The footing with both schemes";
# validation/footing_schemes.py): the saturated footing at the seed's implicit rate, 5 mm/s, at
# the seed's k, to s/B = 0.52, run implicit (dt = 0.25 s, from the sweep of case 73) and
# explicit, and the drained footing both ways (implicit dt = 0.1 s). Rows: q(s/B) of the
# implicit run against the explicit one within 3% at s/B = 0.1 ... 0.5 (wherever neither run
# has a fall of q), and the mean pore pressure under the footing within 2% of q. The wall-time
# ratio implicit / explicit of each pair is in its row's text (one thread each, run one after
# the other).
# validate: psi = 20 at h = 0.3 m, the drained footing at h = 0.2 m.
# full: the drained footing at h = 0.2 m, psi = 20 and psi = 0 at h = 0.2 m, with the velocity
# fields of both schemes at s/B = 0.3 side by side (validation/footing_schemes_velocity.png; the
# two VTU frames under validation/results/); and 5 mm/s against the seed's explicit 2e-2 m/s,
# psi = 20 and 0 (q and the mean p under the footing printed; row for psi = 0: the slower rate
# drains more, so p must be smaller at each s/B. With psi = 20 the dilation's suction competes
# with the compression under the footing and no such ordering holds: measured 13.3 against
# 10.1 kPa at s/B = 0.3).
# shellcheck source=../footing_schemes_pairs.sh
source "$here/footing_schemes_pairs.sh"

fields=()
if [[ $tier == validate ]]; then
  scheme_pair "Footing schemes (psi = 20, 5 mm/s, h = 0.3)" psi20_h03 footing_psi_20.json 0.3 0.25 \
    "${slow_footing[@]}"
fi
scheme_pair "Footing schemes (drained, h = 0.2)" drained_h02 footing_drained.json 0.2 0.1

if [[ $tier == full ]]; then
  fields=(--fields-png "$here/footing_schemes_velocity.png" --fields-at 0.3
    --vtu-prefix "$results/footing_schemes_velocity")
  scheme_pair "Footing schemes (psi = 20, 5 mm/s, h = 0.2)" psi20_h02 footing_psi_20.json 0.2 0.25 \
    "${slow_footing[@]}"
  plot "footing_schemes_velocity.png"
  cp "$results/footing_psi20_h02_schemes.png" "$here/footing_schemes_psi20.png"
  plot "footing_schemes_psi20.png"
  fields=()
  scheme_pair "Footing schemes (psi = 0, 5 mm/s, h = 0.2)" psi0_h02 footing_psi_0.json 0.2 0.25 \
    "${slow_footing[@]}"

  # 5 mm/s against the seed's explicit 2e-2 m/s (the scene's own rate), explicit both.
  for psi in 20 0; do
    t=$(timed_run "$results/footing_psi${psi}_seed_rate" "$root/input/footing_psi_$psi.json" \
      --set geometry.spacing=0.2) || true
    rate_json=$($py "$here/footing_schemes.py" --out "$results/footing_rates_$psi" \
      --png "$results/footing_rates_psi$psi.png" --spacing 0.2 --names "5 mm/s,2e-2 m/s" \
      --pair "rate:$results/footing_psi${psi}_h02_explicit:$results/footing_psi${psi}_seed_rate")
    echo "$rate_json"
    cp "$results/footing_rates_psi$psi.png" "$here/footing_rates_psi$psi.png"
    plot "footing_rates_psi$psi.png"
    $py -c "import json,sys; d=json.loads(sys.argv[1])['pairs']['rate']
for k in sorted(d['q_a']): print('psi = $psi, s/B = %s: q %.1f kPa at 5 mm/s, %.1f at 2e-2 m/s; p under the footing %.2f kPa and %.2f kPa'
    % (k, d['q_a'][k] / 1e3, d['q_b'][k] / 1e3, d['p_a'][k] / 1e3, d['p_b'][k] / 1e3))" "$rate_json"
    if [[ $psi == 0 ]]; then
      row "Footing rates (psi = 0, h = 0.2)" "s/B of 0.1-0.5 where p under the footing at 5 mm/s >= at 2e-2 m/s (0 = none)" \
        "$($py -c "import json,sys; d=json.loads(sys.argv[1])['pairs']['rate']
print(sum(1 for k in d['p_a'] if d['p_a'][k] >= d['p_b'][k]))" "$rate_json")" 0 "$t"
    fi
  done

fi
