#!/usr/bin/python3
"""Rigid footing on a (saturated) Drucker-Prager plate (reference validation.md §4): load-settlement
curves from otmsoil runs of input/footing_*.json, the limit pressure at s/B = 0.5 against
Prandtl's q_u = c N_c, the dilatancy ordering, the pore pressure under the footing at equal
settlement, the inertia of the run and the pore pressure next to the drained surface.

usage: /usr/bin/python3 validation/footing.py --out DIR --png FILE [--prandtl] [--spacing H]
                                              CASE=RUN_DIR [CASE=RUN_DIR ...]

For every case it writes DIR/footing_<CASE>_load_settlement.csv (settlement [m], s/B, mean
footing pressure q = -reaction_y / half-width [Pa], mean pore pressure under the footing [Pa]
(volume-weighted over the points starting at x0 <= B/2, depth <= B/2, from the VTU frames,
interpolated in settlement), (R_foot + R_base) / R_foot) and prints one JSON document:
  cases.<CASE>.limit_pressure        q at s/B = 0.5 [Pa]: mean of q over s/B in [0.48, 0.52]
  cases.<CASE>.inertia_ratio         max over s/B in [0.1, 0.5] of |R_foot + R_base| / |R_foot|,
                                     both vertical reactions averaged over windows of 0.02 B of
                                     settlement (vertical equilibrium: with no body force and no
                                     other vertical support, R_foot + R_base is the rate of the
                                     total vertical momentum, i.e. the inertia force)
  cases.<CASE>.collapse_s_over_B     the first s/B at which q falls below half its largest value
                                     so far (a load collapse: the contractant psi = -10 soil under
                                     the footing reaches the cone's apex, where the pore pressure
                                     takes the whole load), null if q never does
  cases.<CASE>.surface_pressure_ratio  max over the VTU frames with s/B >= 0.05 and before a load
                                     collapse of |p_s| / q_peak, q_peak the largest q so far (the
                                     same as q but for the frames of a falling load): the
                                     material points starting at x0 >= 0.5 + 2B = 2.5 m (two
                                     footing widths from its edge, beyond most of the Prandtl
                                     mechanism) are grouped in strips of
                                     width 2H in x0 and, per strip, in the layer within one
                                     spacing H of the drained surface (y0 >= 5 - H) and the
                                     layer below (5 - 2H <= y0 < 5 - H); p_s is the linear
                                     extrapolation of the two layers' volume-weighted mean
                                     pressures (at their mean depths) to the surface
  cases.<CASE>.top_layer_ratio       the same maximum of |top-layer strip mean| / q_peak, and
  cases.<CASE>.pointwise_ratio       of |p| / q_peak over the single top-layer points (these carry
                                     a sign-alternating pressure mode with zero local mean)
  cases.<CASE>.surface_pressure_ratio_current_q  the same divided by the current q
  cases.<CASE>.surface_pressure_ratio_after_collapse  max of |p_s| / q_peak over the frames from
                                     the collapse on (null without one): the collapse mechanism
                                     drives pore pressure towards the surface, but the footing no
                                     longer carries a load to compare it with
  cases.<CASE>.pressure_at / pore_pressure_at   q and the mean p under the footing at s/B = 0.1
                                     ... 0.5 (q: mean over s/B +- 0.01; p: interpolated)
  cases.<CASE>.largest_load_drop     the largest fall of q below its largest value so far, over
                                     s/B in [0.05, 0.52], relative to that value (q averaged over
                                     windows of 0.005 B first, so that single-sample ringing does
                                     not count), and largest_load_drop_s_over_B where it is reached:
                                     a sudden local failure beside the footing edge shows as a
                                     drop of several per cent
  cases.<CASE>.edge_x_at             the current x of the node starting at the footing's edge
                                     (B/2, 5) at s/B = 0.1 ... 0.5 (from the node VTU frames,
                                     interpolated in settlement): the half-width over which the
                                     footing's nodes carry the load. Under a smooth footing the
                                     soil slides inwards and takes the edge node with it, while q
                                     is still the force over B/2
  prandtl (with --prandtl): q_u, the limit pressure's relative error, pass within +15% / -5%
  ordering (with several cases named psi_*): reaction and pore-pressure ordering over psi.
"""
import argparse
import csv
import json
import math
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import vtu_frames

HALF_WIDTH = 0.5  # m, footing half-width of the half model
B = 2 * HALF_WIDTH  # m, footing width
PLATE = 5.0  # m, plate height (the surface is at y = PLATE)
COHESION = 100e3  # Pa
PHI = math.radians(20.0)
SURFACE_FROM = HALF_WIDTH + 2 * B  # m: surface points start two footing widths from its edge
SETTLEMENTS = [0.1, 0.2, 0.3, 0.4, 0.5]  # s/B where the curves are compared


def prandtl(c, phi):
    """Weightless soil, no surcharge: q_u = c N_c (reference §4.2)."""
    nq = math.exp(math.pi * math.tan(phi)) * math.tan(math.pi / 4 + phi / 2) ** 2
    return c * (nq - 1) / math.tan(phi)


def read_probes(run_dir):
    with open(f"{run_dir}/probes.csv") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array(rows[1:], dtype=float)
    return {name: data[:, i] for i, name in enumerate(header)}


def window_mean(s, values, lo, hi):
    mask = (s >= lo) & (s <= hi)
    return float(np.mean(values[mask])) if mask.any() else float("nan")


def binned(s, values, width):
    """Means of `values` over consecutive settlement windows of `width` [m]."""
    edges = np.arange(0.0, s.max() + width, width)
    index = np.digitize(s, edges)
    centres, means = [], []
    for k in np.unique(index):
        mask = index == k
        centres.append(float(np.mean(s[mask])))
        means.append(float(np.mean(values[mask])))
    return np.array(centres), np.array(means)


def read_frames(run_dir, spacing):
    """Per VTU frame: time, mean pore pressure under the footing (volume-weighted over the points
    that start at x0 <= 0.5, y0 >= 4.5) and the surface points' |p| (see the module doc)."""
    pvd = f"{run_dir}/points.pvd"
    if not os.path.exists(pvd):
        return []
    frames = []
    for time, path in vtu_frames.read_frames(run_dir):
        xyz, fields = vtu_frames.read_points(path)
        if "pore_pressure" not in fields:
            return []
        xy = xyz[:, :2]
        p = fields["pore_pressure"]
        volume = fields["volume"]
        x0 = xy - fields["displacement"][:, :2]
        under = (x0[:, 0] <= HALF_WIDTH) & (x0[:, 1] >= PLATE - HALF_WIDTH)
        frame = {"time": time,
                 "p_under": float(np.sum(p[under] * volume[under]) / np.sum(volume[under]))}
        if spacing is not None:
            band = (x0[:, 1] >= PLATE - 2 * spacing) & (x0[:, 0] >= SURFACE_FROM)
            depth = PLATE - x0[band, 1]
            top = depth <= spacing
            frame["top_points_p"] = np.abs(p[band][top])
            strip = np.floor((x0[band, 0] - HALF_WIDTH - B) / (2 * spacing)).astype(int)
            surface, top_mean = [], []
            for k in np.unique(strip):
                layers = []
                for mask in (top, ~top):
                    m = (strip == k) & mask
                    v = volume[band][m]
                    if v.sum() > 0:
                        layers.append((np.sum(p[band][m] * v) / v.sum(), np.sum(depth[m] * v) / v.sum()))
                if len(layers) == 2:
                    (p1, d1), (p2, d2) = layers
                    surface.append(abs(p1 - d1 * (p2 - p1) / (d2 - d1)))
                    top_mean.append(abs(p1))
            frame["surface_p"] = np.array(surface)
            frame["top_strip_p"] = np.array(top_mean)
        frames.append(frame)
    return frames


def read_edge_x(run_dir):
    """[(time, current x)] of the node starting at the footing's edge (B/2, PLATE), from the node
    VTU frames ([] without them)."""
    if not os.path.exists(f"{run_dir}/nodes.pvd"):
        return []
    history, edge = [], None
    for time, path in vtu_frames.read_frames(run_dir, "nodes"):
        xyz, fields = vtu_frames.read_points(path)
        if edge is None:  # the nodes keep their numbering from frame to frame
            start = xyz[:, :2] - fields["u"][:, :2]
            edge = int(np.argmin(np.hypot(start[:, 0] - HALF_WIDTH, start[:, 1] - PLATE)))
        history.append((time, float(xyz[edge, 0])))
    return history


def analyse(case, run_dir, out_dir, spacing):
    pr = read_probes(run_dir)
    t = pr["time"]
    s = -pr["footing_u_y"]  # footing settlement [m]
    q = -pr["footing_y"] / HALF_WIDTH  # mean footing pressure [Pa]
    momentum_rate = pr["footing_y"] + pr["base_y"]  # vertical equilibrium residual [N/m]
    result = {"run": run_dir, "final_settlement_over_B": float(s[-1] / B)}
    result["limit_pressure"] = window_mean(s / B, q, 0.48, 0.52)
    result["pressure_at"] = {str(x): window_mean(s / B, q, x - 0.01, x + 0.01) for x in SETTLEMENTS}
    # Inertia: |R_foot + R_base| / |R_foot| on settlement windows of 0.02 B.
    centres, foot = binned(s, pr["footing_y"], 0.02 * B)
    _, rate = binned(s, momentum_rate, 0.02 * B)
    in_range = (centres / B >= 0.1) & (centres / B <= 0.5)
    ratios = np.abs(rate[in_range]) / np.abs(foot[in_range])
    result["inertia_ratio"] = float(ratios.max()) if ratios.size else float("nan")
    raw = (s / B >= 0.1) & (s / B <= 0.5)
    result["inertia_ratio_unaveraged_rms"] = float(
        np.sqrt(np.mean(momentum_rate[raw] ** 2)) / np.mean(np.abs(pr["footing_y"][raw])))

    running_max = np.maximum.accumulate(q)
    collapsed = np.nonzero((q < 0.5 * running_max) & (s / B >= 0.05))[0]
    collapse_s = float(s[collapsed[0]]) if collapsed.size else None
    result["collapse_s_over_B"] = collapse_s / B if collapse_s is not None else None

    centres, q_binned = binned(s, q, 0.005 * B)
    considered = (centres / B >= 0.05) & (centres / B <= 0.52)
    if considered.any():
        q_seen = np.maximum.accumulate(q_binned)
        drop = np.where(considered, (q_seen - q_binned) / np.where(q_seen > 0, q_seen, 1.0), 0.0)
        worst_drop = int(np.argmax(drop))
        result["largest_load_drop"] = float(drop[worst_drop])
        result["largest_load_drop_s_over_B"] = (float(centres[worst_drop] / B)
                                                if drop[worst_drop] > 0 else None)
    edge_x = read_edge_x(run_dir)
    if edge_x:
        edge_s = np.interp([e[0] for e in edge_x], t, s)
        result["edge_x_at"] = {str(x): float(np.interp(x * B, edge_s, [e[1] for e in edge_x]))
                               for x in SETTLEMENTS}

    frames = read_frames(run_dir, spacing)
    frame_s = np.array([np.interp(f["time"], t, s) for f in frames])
    frame_p = np.array([f["p_under"] for f in frames]) if frames else None
    if frames:
        result["pore_pressure_at"] = {str(x): float(np.interp(x * B, frame_s, frame_p))
                                      for x in SETTLEMENTS}
    if frames and spacing is not None:
        worst = {"surface_pressure_ratio": 0.0, "top_layer_ratio": 0.0, "pointwise_ratio": 0.0,
                 "surface_pressure_ratio_current_q": 0.0,
                 "surface_pressure_ratio_after_collapse": None}
        for f, fs in zip(frames, frame_s):
            if fs / B < 0.05 or f["surface_p"].size == 0:
                continue
            q_peak = np.interp(f["time"], t, running_max)
            if collapse_s is not None and fs >= collapse_s:
                worst["surface_pressure_ratio_after_collapse"] = max(
                    worst["surface_pressure_ratio_after_collapse"] or 0.0,
                    float(np.max(f["surface_p"])) / q_peak)
                continue
            for key, values in (("surface_pressure_ratio", f["surface_p"]),
                                ("top_layer_ratio", f["top_strip_p"]),
                                ("pointwise_ratio", f["top_points_p"])):
                worst[key] = max(worst[key], float(np.max(values)) / q_peak)
            worst["surface_pressure_ratio_current_q"] = max(
                worst["surface_pressure_ratio_current_q"],
                float(np.max(f["surface_p"])) / np.interp(f["time"], t, q))
        result.update(worst)

    with open(f"{out_dir}/footing_{case}_load_settlement.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["settlement_m", "s_over_B", "footing_pressure_Pa",
                    "pore_pressure_under_footing_Pa", "momentum_rate_over_footing_force"])
        for i in range(len(t)):
            p_under = f"{np.interp(s[i], frame_s, frame_p):.6e}" if frames else ""
            ratio = momentum_rate[i] / pr["footing_y"][i] if pr["footing_y"][i] else 0.0
            w.writerow([f"{s[i]:.6e}", f"{s[i] / B:.6e}", f"{q[i]:.6e}", p_under, f"{ratio:.6e}"])
    return result, s, q, (frame_s, frame_p) if frames else None


def psi_of(case):
    m = re.fullmatch(r"psi_(m?)(\d+)", case)
    return None if m is None else (-1 if m.group(1) else 1) * int(m.group(2))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--png", required=True)
    ap.add_argument("--prandtl", action="store_true")
    ap.add_argument("--spacing", type=float, default=None)
    ap.add_argument("cases", nargs="+")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    report = {"cases": {}}
    curves = {}
    for item in a.cases:
        case, run_dir = item.split("=", 1)
        report["cases"][case], *curves[case] = analyse(case, run_dir, a.out, a.spacing)

    qu = prandtl(COHESION, PHI)
    if a.prandtl:
        rows = {}
        for case, r in report["cases"].items():
            error = r["limit_pressure"] / qu - 1
            rows[case] = {"limit_pressure": r["limit_pressure"], "relative_error": error,
                          "pass": -0.05 <= error <= 0.15}
        report["prandtl"] = {"q_u": qu, "cases": rows}

    psis = sorted((psi_of(c), c) for c in report["cases"] if psi_of(c) is not None)
    if len(psis) >= 2:
        order = {}
        for x in SETTLEMENTS:
            key = str(x)
            qs = [report["cases"][c]["pressure_at"][key] for _, c in psis]
            ps = [report["cases"][c].get("pore_pressure_at", {}).get(key, float("nan"))
                  for _, c in psis]
            order[key] = {"psi": [p for p, _ in psis], "pressure": qs, "pore_pressure": ps,
                          "pressure_nondecreasing_in_psi": all(b >= a_ for a_, b in zip(qs, qs[1:])),
                          "pore_pressure_decreasing_in_psi": all(b < a_ for a_, b in zip(ps, ps[1:]))}
        report["ordering"] = order

    saturated = any(v[2] is not None and np.any(v[2][1] != 0) for v in curves.values())
    fig, axes = plt.subplots(1, 2 if saturated else 1, figsize=(11 if saturated else 6.5, 4.6),
                             squeeze=False)
    ax = axes[0, 0]
    for case, (s, q, p) in curves.items():
        ax.plot(s / B, q / 1e3, lw=1.2, label=case.replace("psi_m", "psi = -").replace("psi_", "psi = "))
    if a.prandtl:
        ax.axhline(qu / 1e3, color="k", ls="--", lw=1, label=f"Prandtl c N_c = {qu / 1e3:.1f} kPa")
        ax.axhspan(0.95 * qu / 1e3, 1.15 * qu / 1e3, color="0.85", zorder=0, label="-5% / +15%")
        ax.axvline(0.5, color="0.5", lw=0.8, ls=":")
    # Axis range from the 99.5th percentile, so that a short collapse burst (psi = -10 near
    # s/B = 0.5) does not flatten the other curves; the CSV keeps every value.
    top = max([np.percentile(q, 99.5) for s, q, p in curves.values()] + [1.15 * qu if a.prandtl else 0])
    ax.set_ylim(-0.05 * top / 1e3, 1.1 * top / 1e3)
    ax.set_xlabel("settlement s / B")
    ax.set_ylabel("mean footing pressure q [kPa]")
    ax.set_title("load-settlement")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    if saturated:
        ax = axes[0, 1]
        for case, (s, q, p) in curves.items():
            if p is not None:
                ax.plot(p[0] / B, p[1] / 1e3, "o-", ms=3, lw=1.2, label=case)
        ax.set_xlabel("settlement s / B")
        ax.set_ylabel("mean pore pressure under the footing [kPa]")
        ax.set_title("pore pressure, x0 <= B/2 and depth <= B/2")
        ax.axhline(0, color="k", lw=0.6)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.png, dpi=110)
    print(json.dumps(report))


if __name__ == "__main__":
    main()
