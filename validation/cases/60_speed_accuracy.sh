# tier: validate full
# Speed against accuracy (validation/speed_accuracy.py) on Terzaghi (reference §1) and ZCB P4
# (reference §2, zone III): node spacing, LME gamma and CFL factor; error against the oracle,
# CPU time per one-thread run; speed_accuracy.png has one panel per case.
# Tier validate: Terzaghi at h = 0.1, 0.05, 0.025 m (about 40 s of CPU), P4 at h = 0.5, 0.25,
# 0.125 m (about 40 s of CPU); tier full adds h = 0.0125 m (Terzaghi) and 0.0625 m (P4) and every
# gamma and cfl at every h. The Terzaghi error is first order in h (measured 0.97 over
# h = 0.1 ... 0.025: the drained face with LME's weak Kronecker delta dominates), so the row asks
# for >= 0.8. P4: see the rows below for the measured order.
t0=$(date +%s)
json=$($py "$here/speed_accuracy.py" --tier "$tier" --otmsoil "$otmsoil" \
  --results "$results/speed_accuracy" --png-dir "$here" --cases terzaghi,zcb_p4 | tail -1)
t1=$(date +%s)
echo "$json"
plot speed_accuracy.png
row_min "Speed-accuracy" "observed order of the Terzaghi error in h (least-squares slope, gamma 1.8)" \
  "$(json_get "$json" terzaghi order)" 0.8 $((t1 - t0))
row "Speed-accuracy" "Terzaghi RMS error (p - p_ref)/p0 at the finest h, gamma 1.8" \
  "$(json_get "$json" terzaghi finest_error)" 0.02 $((t1 - t0))
# ZCB P4 at gamma 1.8 (measured 2026-12-13: error 3.0e-3, 1.46e-3, 1.12e-3 q at h = 0.5, 0.25,
# 0.125 m, least-squares order 0.72, finest pair 0.38): the error levels off near 1e-3 q
# (gamma 4: 4.9e-4 and 1.3e-4 q at h = 0.25, 0.125 m, order 1.9; gamma 0.8 does not converge,
# 0.045-0.049 q), so the order row asks for >= 0.5 and the finest-h error for 10 times less
# than the ZCB tolerance of 30_zcb.sh.
row_min "Speed-accuracy" "observed order of the ZCB P4 error in h (least-squares slope, gamma 1.8)" \
  "$(json_get "$json" zcb_p4 order)" 0.5 $((t1 - t0))
row "Speed-accuracy" "ZCB P4 max abs(abs(p) - abs(p)_uw)/q at the finest h, gamma 1.8" \
  "$(json_get "$json" zcb_p4 finest_error)" 0.005 $((t1 - t0))
