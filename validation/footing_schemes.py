#!/usr/bin/python3
"""The footing with both schemes (reference §4.2 item 5): load-settlement curves q(s/B) and
the pore pressure under the footing of runs of input/footing_*.json, compared pair by pair, and
the velocity fields of two runs side by side at one settlement (the seed's slide "Implicit vs
Explicit scheme: 5 mm/s, comparison between velocities").

usage: /usr/bin/python3 validation/footing_schemes.py --out DIR --png FILE [--spacing H]
           [--names A,B] [--up-to S_OVER_B]
           [--fields-png FILE --fields-at S_OVER_B --vtu-prefix PREFIX]
           --pair LABEL:RUN_A:RUN_B [--pair ...]

Per pair (A the one compared, B the reference) it prints in one JSON document, under
pairs.<LABEL>:
  q_a, q_b                   q at s/B = 0.1 ... 0.5 (validation/footing.py pressure_at) [Pa]
  difference                 (q_a - q_b) / q_b at each s/B up to --up-to (default 0.5)
  fall_a, fall_b             the first s/B where q falls by more than 1% below its largest value
                             so far (footing.py largest_load_drop, on windows of 0.005 B), or null
  max_difference             the largest |difference| over the s/B below both falls
  p_a, p_b                   the mean pore pressure under the footing (footing.py
                             pore_pressure_at; points starting within B/2 of its base) [Pa]
  p_difference_over_q        (p_a - p_b) / q_b at each s/B
  probes                     the pore pressure at the probes under the centre (depth B/4, B/2, B)
                             at each s/B, A and B [Pa]
  wall_seconds_a, _b, wall_ratio   summary.json's wall_seconds and their ratio a / b
With --fields-png, the velocity magnitude of the first pair's two runs at the frame nearest
S_OVER_B, side by side on one colour scale, and (--vtu-prefix) those two frames copied to
PREFIX_a.vtu and PREFIX_b.vtu.
"""
import argparse
import json
import math
import os
import shutil

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import footing
import vtu_frames

SETTLEMENTS = footing.SETTLEMENTS
FALL = 0.01  # a fall of q by more than 1% below its largest value so far


def first_fall(s, q):
    """The first s/B in [0.05, 0.52] where q (on windows of 0.005 B) is more than FALL below its
    running maximum, or None."""
    centres, q_binned = footing.binned(s, q, 0.005 * footing.B)
    seen = np.maximum.accumulate(q_binned)
    for c, v, m in zip(centres, q_binned, seen):
        if 0.05 <= c / footing.B <= 0.52 and m > 0 and (m - v) / m > FALL:
            return float(c / footing.B)
    return None


def probe_pressures(run_dir, s):
    pr = footing.read_probes(run_dir)
    out = {}
    for name in ("p_centre_025", "p_centre_050", "p_centre_100"):
        if name in pr:
            out[name] = {str(x): float(np.interp(x * footing.B, s, pr[name])) for x in SETTLEMENTS}
    return out


def wall_seconds(run_dir):
    with open(f"{run_dir}/summary.json") as f:
        return json.load(f)["wall_seconds"]


def compare(label, a, b, out_dir, spacing, up_to=0.5):
    ra, sa, qa, _ = footing.analyse(f"{label}_a", a, out_dir, spacing)
    rb, sb, qb, _ = footing.analyse(f"{label}_b", b, out_dir, spacing)
    fa, fb = first_fall(sa, qa), first_fall(sb, qb)
    limit = min(x for x in (fa, fb, math.inf) if x is not None)
    result = {"run_a": a, "run_b": b, "fall_a": fa, "fall_b": fb,
              "q_a": ra["pressure_at"], "q_b": rb["pressure_at"], "difference": {},
              "p_a": ra.get("pore_pressure_at"), "p_b": rb.get("pore_pressure_at"),
              "p_difference_over_q": {}}
    worst = 0.0
    for x in (x for x in SETTLEMENTS if x <= up_to + 1e-9):
        k = str(x)
        d = (ra["pressure_at"][k] - rb["pressure_at"][k]) / rb["pressure_at"][k]
        result["difference"][k] = d
        if x + 0.01 < limit:
            # A settlement without samples (NaN) must not pass as a zero difference.
            worst = max(worst, abs(d)) if math.isfinite(d) else math.nan
        if result["p_a"] and result["p_b"]:
            result["p_difference_over_q"][k] = (result["p_a"][k] - result["p_b"][k]) / rb["pressure_at"][k]
    result["max_difference"] = worst
    result["probes"] = {"a": probe_pressures(a, sa), "b": probe_pressures(b, sb)}
    result["wall_seconds_a"], result["wall_seconds_b"] = wall_seconds(a), wall_seconds(b)
    result["wall_ratio"] = result["wall_seconds_a"] / result["wall_seconds_b"]
    return result, (sa, qa), (sb, qb)


def frame_at(run_dir, s_over_b):
    """(path, s/B) of the points frame nearest s_over_b."""
    pr = footing.read_probes(run_dir)
    t, s = pr["time"], -pr["footing_u_y"]
    frames = vtu_frames.read_frames(run_dir)
    best = min(frames, key=lambda f: abs(np.interp(f[0], t, s) / footing.B - s_over_b))
    return best[1], float(np.interp(best[0], t, s) / footing.B)


def velocity_fields(pair_label, a, b, s_over_b, png, vtu_prefix):
    panels = []
    for run in (a, b):
        path, at = frame_at(run, s_over_b)
        xyz, fields = vtu_frames.read_points(path)
        v = fields["velocity"]
        panels.append((run, path, at, xyz, np.hypot(v[:, 0], v[:, 1])))
    vmax = max(float(np.percentile(p[4], 99.5)) for p in panels)
    fig, axes = plt.subplots(1, 2, figsize=(11, 5), sharey=True)
    for ax, (run, path, at, xyz, speed), name in zip(axes, panels, ("A", "B")):
        im = ax.tripcolor(xyz[:, 0], xyz[:, 1], speed, vmin=0.0, vmax=vmax, shading="gouraud",
                          cmap="viridis")
        ax.set_aspect("equal")
        ax.set_xlim(0, 3)
        ax.set_ylim(2, 5.2)
        ax.set_title(f"{name}: {os.path.basename(run)}, s/B = {at:.3f}")
        ax.set_xlabel("x [m]")
    axes[0].set_ylabel("y [m]")
    fig.colorbar(im, ax=axes, label="|v| of the soil [m/s]", shrink=0.8)
    fig.suptitle(f"{pair_label}: velocity magnitude beside the footing")
    fig.savefig(png, dpi=110)
    plt.close(fig)
    if vtu_prefix:
        for (run, path, *_), name in zip(panels, ("a", "b")):
            shutil.copyfile(path, f"{vtu_prefix}_{name}.vtu")
    return {"frames": [p[1] for p in panels], "s_over_B": [p[2] for p in panels]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--png", required=True)
    ap.add_argument("--spacing", type=float)
    ap.add_argument("--pair", action="append", required=True)
    ap.add_argument("--names", default="A,B", help="the legend's names of runs A and B")
    ap.add_argument("--up-to", type=float, default=0.5,
                    help="compare at the settlements s/B <= this (runs that stop earlier)")
    ap.add_argument("--fields-png")
    ap.add_argument("--fields-at", type=float, default=0.3)
    ap.add_argument("--vtu-prefix")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    out = {"pairs": {}}
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    name_a, name_b = args.names.split(",")
    for spec in args.pair:
        label, a, b = spec.split(":")
        result, (sa, qa), (sb, qb) = compare(label, a, b, args.out, args.spacing, args.up_to)
        out["pairs"][label] = result
        line = axes[0].plot(sb / footing.B, qb / 1e3, "-", lw=1.2, label=f"{label}: {name_b}")[0]
        axes[0].plot(sa / footing.B, qa / 1e3, "--", lw=1.2, color=line.get_color(),
                     label=f"{label}: {name_a}")
        if result["p_a"] and result["p_b"]:
            xs = list(SETTLEMENTS)
            axes[1].plot(xs, [result["p_b"][str(x)] / 1e3 for x in xs], "o-",
                         color=line.get_color(), label=f"{label}: {name_b}")
            axes[1].plot(xs, [result["p_a"][str(x)] / 1e3 for x in xs], "s--",
                         color=line.get_color(), label=f"{label}: {name_a}")
    axes[0].set_xlabel("s/B")
    axes[0].set_ylabel("q [kPa]")
    axes[0].set_xlim(0, 0.53)
    axes[0].legend(fontsize=7)
    axes[0].set_title("mean footing pressure")
    axes[1].set_xlabel("s/B")
    axes[1].set_ylabel("mean p under the footing [kPa]")
    axes[1].legend(fontsize=7)
    axes[1].set_title("pore pressure within B/2 under the footing")
    fig.tight_layout()
    fig.savefig(args.png, dpi=110)
    plt.close(fig)
    if args.fields_png:
        label, a, b = args.pair[0].split(":")
        out["fields"] = velocity_fields(label, a, b, args.fields_at, args.fields_png, args.vtu_prefix)
    print(json.dumps(out))


if __name__ == "__main__":
    main()
