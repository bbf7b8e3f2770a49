# tier: validate full
# Speed against accuracy on Terzaghi (validation/speed_accuracy.py): node spacing, LME gamma and
# CFL factor; error against the series, CPU time per one-thread run. Tier validate: h = 0.1,
# 0.05, 0.025 m (about 40 s of CPU); tier full adds h = 0.0125 m and every gamma and cfl at
# every h. The Terzaghi error is first order in h (measured 0.97 over h = 0.1 ... 0.025: the
# drained face with LME's weak Kronecker delta dominates), so the row asks for >= 0.8.
t0=$(date +%s)
json=$($py "$here/speed_accuracy.py" --tier "$tier" --otmsoil "$otmsoil" \
  --results "$results/speed_accuracy" --png-dir "$here" | tail -1)
t1=$(date +%s)
echo "$json"
plot speed_accuracy.png
# row passes when error <= tolerance, so an order >= 0.8 is written as -order <= -0.8.
row "Speed-accuracy" "-(observed order of the Terzaghi error in h) (pass: order >= 0.8)" \
  "$($py -c "print('%.4g' % -$(json_get "$json" terzaghi order))")" -0.8 $((t1 - t0))
row "Speed-accuracy" "Terzaghi RMS error (p - p_ref)/p0 at the finest h, gamma 1.8" \
  "$(json_get "$json" terzaghi finest_error)" 0.02 $((t1 - t0))
