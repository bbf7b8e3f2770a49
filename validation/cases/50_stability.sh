# tier: validate full
# Stability charts (reference §6.3) and the pore-pressure smoothing remedy (input/README.md,
# solver.pressure_smoothing): validation/stability.py, cheap sweeps in tier validate, the fine
# ones (3 spacings, 4000 steps per bisection run, 15 permeabilities, 4 K_w x 4 k) in tier full.
# Tier validate: h = 0.1, 0.05 (6 iterations, 2000 steps), 9 permeabilities, 4 K_w at k = 1e-6;
# about 40 s of CPU (4 min wall on the loaded 2-core machine).
t0=$(date +%s)
json=$($py "$here/stability.py" --tier "$tier" --otmsoil "$otmsoil" --results "$results/stability" \
  --png-dir "$here" | tail -1)
t1=$(date +%s)
echo "$json"
plot stability_dt.png
plot stability_drag.png
plot stability_smoothing.png
# (a) The power iteration converges to omega_max from below, so its dt_crit may overshoot the
# true limit slightly (measured: by up to 0.5% at gamma = 4, none at 0.8 and 1.8): the estimate
# must be within 2% of the bisected limit on both sides, so that cfl <= 0.95 is safe.
# The first bound is dt_stable / dt_crit >= 1 / 1.02 = 0.9804 (a lower bound: row_min).
row_min "Stability" "dt_stable / dt_crit (worst gamma and h; below 1: the estimate overshoots)" \
  "$(json_get "$json" dt min_ratio)" 0.9804 $((t1 - t0))
row "Stability" "dt_unstable / dt_crit - 1 (bound on the conservatism of the estimate)" \
  "$($py -c "print('%.4g' % ($(json_get "$json" dt max_ratio_unstable) - 1))")" 0.02 $((t1 - t0))
# (b) Explicit drag is stable only for alpha dt <= 2; the two implicit treatments never stop.
row "Drag" "explicit drag: largest alpha dt that ran stably" \
  "$(json_get "$json" drag explicit_max_stable_alpha_dt)" 2 $((t1 - t0))
row "Drag" "explicit drag: smallest alpha dt stopped by the guard (grid: 1.28, 2.14, 6.4)" \
  "$(json_get "$json" drag explicit_fails_at_alpha_dt)" 2.2 $((t1 - t0))
# ... and not before the theoretical limit alpha dt = 2 (reference §6.3).
row_min "Drag" "explicit drag: smallest alpha dt stopped by the guard, lower bound" \
  "$(json_get "$json" drag explicit_fails_at_alpha_dt)" 2 $((t1 - t0))
row "Drag" "trapezoidal + backward Euler: guard stops up to alpha dt = 6e3" \
  "$(json_get "$json" drag implicit_failures)" 0 $((t1 - t0))
row "Drag" "backward Euler: flicker (flux spectrum above omega dt = 2.2)" \
  "$(json_get "$json" drag backward_euler_max_flicker)" 0.05 $((t1 - t0))
row "Drag" "trapezoidal: flicker (flux spectrum above omega dt = 2.2)" \
  "$(json_get "$json" drag trapezoidal_max_flicker)" 0.05 $((t1 - t0))
# (c) Strip load at Q/D = 101, k = 1e-6 m/s: the checkerboard indicator with "nodal" smoothing.
row "Pressure smoothing" "checkerboard indicator nodal / none (Q/D = 101, k = 1e-6)" \
  "$(json_get "$json" smoothing checkerboard_ratio)" 0.3 $((t1 - t0))
