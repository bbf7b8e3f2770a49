#!/usr/bin/python3
"""Rough rigid footing on Modified Cam-Clay: undrained (input/footing_undrained_mcc.json, a 3 m x
2 m plate) against the Tresca limit (2 + pi) s_u, or drained on a normally consolidated soil
(input/footing_drained_mcc.json, 5 m x 5 m, no reference value: its convergence in h is the
result); the net footing pressure q - q_s, its convergence in h, and the checks that the run
stayed undrained and regular.

usage: /usr/bin/python3 validation/footing_cam_clay.py [--drained] [--png FILE]
                                                     CASE=RUN_DIR [CASE=RUN_DIR ...]

The undrained scene's soil: p'_0 = 100 kPa isotropic, p'_c0 = 150 kPa (R_0 = 1.5), lambda* = 0.1,
kappa* = 0.02, M = 1. Undrained, every point that fails ends on the critical state line at
p'_f = p'_0 (R_0 / 2)^Lambda with Lambda = 1 - kappa*/lambda* (docs/reference.md, Cam-Clay), so
the failed soil is a Tresca soil of s_u = M p'_f / sqrt(3) (plane strain: at critical state the
out-of-plane stress is the mean of the in-plane ones). A weightless Tresca soil under a rigid strip
gives q_u - q_s = (2 + pi) s_u, rough or smooth. The surcharge q_s = 100 kPa is the free surface's
load that balances the initial total stress.

For every case it prints, in one JSON document (cases.<CASE>):
  net_pressure_at     (q - q_s) / ((2 + pi) s_u) at s/B = 0.05 ... 0.5 (q: mean over s/B +- 0.01;
                      with --drained q - q_s in Pa)
  plateau_low / plateau_high  the smallest and largest (q - q_s) / ((2 + pi) s_u) over s/B in
                      [0.1, 0.2] (q averaged over windows of 0.01 B)
  limit_pressure      q - q_s at s/B = 0.5 [Pa]
  largest_log_J       max |ln J| over the frames with s/B <= 0.52 and the points starting under the
                      footing (x0 <= B/2, depth <= B/2): how undrained the run stayed
  smallest_J, largest_J  over all points and those frames
  smallest_mean_effective_stress  the smallest p' over the points and frames [Pa] (undrained:
                      p'_f once the soil under the footing has failed)
  reached_s_over_B    the settlement the run reached (a run that stops early ends short of 0.52;
                      the probes after a stop are left out)
  dt_smallest_fraction, reconnect_fallback_point_steps, status (from summary.json)
and, with three or more cases given coarse to fine (the last three), convergence.<s/B> of q at
s/B = 0.3, 0.4 and 0.5: the differences, their ratio, the observed order and the Richardson value
(as net_pressure_at). No inertia check: the scenes integrate consistently, and that correction
keeps momentum only up to the integration error (core/integration_correction.hpp), so the sum of
the reactions is no measure of the inertia here.
"""
import argparse
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vtu_frames  # noqa: E402
from footing import binned, read_probes, window_mean  # noqa: E402

B = 1.0
HALF_WIDTH = 0.5 * B
PLATE = {False: 2.0, True: 5.0}  # height of the plate [m] (undrained, drained)
SURCHARGE = 1e5
P0, R0, LAMBDA_STAR, KAPPA_STAR, M = 1e5, 1.5, 0.1, 0.02, 1.0
CRITICAL_P = P0 * (R0 / 2) ** (1 - KAPPA_STAR / LAMBDA_STAR)
UNDRAINED_STRENGTH = M * CRITICAL_P / math.sqrt(3)
TRESCA = (2 + math.pi) * UNDRAINED_STRENGTH
SETTLEMENTS = (0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5)


def frame_extremes(run_dir, times, settlement, plate):
    """max |ln J| under the footing, the smallest and largest J and the smallest p' over the
    frames up to s/B = 0.52 and the end of the valid probes."""
    out = {"largest_log_J": 0.0, "smallest_J": math.inf, "largest_J": 0.0,
           "smallest_mean_effective_stress": math.inf}
    for time, path in vtu_frames.read_frames(run_dir):
        if time > times[-1] or np.interp(time, times, settlement) > 0.52 * B:
            break
        xyz, fields = vtu_frames.read_points(path)
        x0 = xyz[:, :2] - fields["displacement"][:, :2]
        under = (x0[:, 0] <= HALF_WIDTH) & (x0[:, 1] >= plate - HALF_WIDTH)
        J, stress = fields["J"], fields["effective_stress"]
        mean = -(stress[:, 0] + stress[:, 4] + stress[:, 8]) / 3
        out["largest_log_J"] = max(out["largest_log_J"], float(np.max(np.abs(np.log(J[under])))))
        out["smallest_J"] = min(out["smallest_J"], float(J.min()))
        out["largest_J"] = max(out["largest_J"], float(J.max()))
        out["smallest_mean_effective_stress"] = min(out["smallest_mean_effective_stress"],
                                                    float(mean.min()))
    return out


def analyse(run_dir, drained):
    pr = read_probes(run_dir)
    s = -pr["footing_u_y"]
    # After a stop the probes may hold a last row of the failed step: keep the settlement rising.
    falling = np.nonzero(np.diff(s) < 0)[0]
    keep = falling[0] + 1 if falling.size else s.size
    pr = {k: v[:keep] for k, v in pr.items()}
    s = s[:keep]
    scale = 1.0 if drained else TRESCA
    net = -pr["footing_y"] / HALF_WIDTH - SURCHARGE
    result = {"run": run_dir, "reached_s_over_B": float(s[-1] / B)}
    result["net_pressure_at"] = {
        str(x): window_mean(s / B, net, x - 0.01, x + 0.01) / scale for x in SETTLEMENTS}
    centres, net_binned = binned(s, net, 0.01 * B)
    plateau = (centres / B >= 0.1) & (centres / B <= 0.2)
    result["plateau_low"] = float(net_binned[plateau].min() / scale) if plateau.any() else math.nan
    result["plateau_high"] = float(net_binned[plateau].max() / scale) if plateau.any() else math.nan
    result["limit_pressure"] = window_mean(s / B, net, 0.49, 0.51)

    result.update(frame_extremes(run_dir, pr["time"], s, PLATE[drained]))
    with open(f"{run_dir}/summary.json") as f:
        summary = json.load(f)
    for key in ("status", "dt_smallest_fraction", "reconnect_fallback_point_steps"):
        result[key] = summary[key]
    result["curve"] = (s / B, net / scale)
    return result


def convergence(values):
    d1, d2 = values[1] - values[0], values[2] - values[1]
    ratio = abs(d2 / d1) if d1 else math.inf
    order = -math.log2(ratio) if 0 < ratio < 1 else math.nan
    richardson = values[2] + d2 / (2**order - 1) if order == order else math.nan
    return {"q": values, "differences": [d1, d2], "ratio": ratio, "order": order,
            "richardson": richardson}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--drained", action="store_true")
    parser.add_argument("--png")
    parser.add_argument("cases", nargs="+", metavar="CASE=RUN_DIR")
    args = parser.parse_args()
    cases = dict(c.split("=", 1) for c in args.cases)
    results = {name: analyse(run, args.drained) for name, run in cases.items()}
    if args.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for name, r in results.items():
            ax.plot(*r["curve"], label=name)
        ax.set_xlabel("settlement s / B")
        ax.set_xlim(0, 0.52)
        if args.drained:
            ax.set_ylabel("q − q_s [Pa]")
            ax.set_title("Rough footing, drained normally consolidated Modified Cam-Clay")
        else:
            ax.axhline(1.0, color="k", lw=0.8, ls="--", label="(2 + π) s_u")
            ax.axhspan(0.95, 1.10, color="0.9", zorder=0, label="band −5% / +10%")
            ax.set_ylabel("(q − q_s) / ((2 + π) s_u)")
            ax.set_ylim(0, 1.8)
            ax.set_title("Rough footing, undrained Modified Cam-Clay, s_u = %.1f kPa"
                         % (UNDRAINED_STRENGTH / 1e3))
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(args.png, dpi=120)
    for r in results.values():
        del r["curve"]
    out = {"undrained_strength": UNDRAINED_STRENGTH, "tresca": TRESCA,
           "critical_mean_effective_stress": CRITICAL_P, "cases": results}
    if len(results) >= 3:
        last = list(results.values())[-3:]
        out["convergence"] = {x: convergence([r["net_pressure_at"][x] for r in last])
                              for x in ("0.3", "0.4", "0.5")}
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
