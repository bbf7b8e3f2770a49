#!/usr/bin/python3
"""Dilatant against contractant embankment (reference validation.md §5, assertions 3 and 5).

usage: embankment_compare.py DILATANT_RUN CONTRACTANT_RUN OUT_PREFIX

Reads the last point frame and probes.csv of each run (input/embankment.json, psi = 5, and
input/embankment_contractant.json, psi = -3) and writes
  OUT_PREFIX_fields.png     equivalent plastic strain and excess pore pressure at the end,
  OUT_PREFIX_histories.png  input acceleration, crest settlement and excess pore pressure below
                            the toe of both runs,
and prints JSON: per run the crest settlement, the volume-averaged excess pore pressure in the
embankment body, the peak plastic strain and where it is (initial configuration), and the
largest plastic strain within 2 m of the tied lateral sides.
"""
import csv
import json
import os
import sys

import matplotlib
import numpy as np

import vtu_frames

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FOUNDATION_TOP = 10.0  # y of the foundation top of the scenes [m]


def last_frame(run):
    if not os.path.exists(os.path.join(run, "points.pvd")):
        sys.exit(f"{run}: no point frames")
    xyz, field = vtu_frames.last_frame(run)
    x = xyz[:, :2]
    return x, x - field["displacement"][:, :2], field


def probes(run):
    with open(os.path.join(run, "probes.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def summarise(run):
    x, x0, f = last_frame(run)
    p = probes(run)
    ep, dp, volume = f["plastic_strain"], f["excess_pore_pressure"], f["volume"]
    body = x0[:, 1] > FOUNDATION_TOP
    side = np.abs(x0[:, 0]).max()
    peak = int(np.argmax(ep))
    return {
        "crest_settlement": float(-p["crest_y"][-1]),
        "mean_excess_pore_pressure_embankment": float(np.sum(volume[body] * dp[body]) /
                                                      np.sum(volume[body])),
        "peak_plastic_strain": float(ep[peak]),
        "peak_plastic_strain_at": [float(x0[peak, 0]), float(x0[peak, 1])],
        "plastic_strain_near_sides": float(ep[np.abs(x0[:, 0]) > side - 2.0].max()),
        "end_time": float(p["time"][-1]),
    }, (x, ep, dp), p


def main(argv):
    if len(argv) != 4:
        sys.exit(__doc__)
    runs = {"psi = 5° (dilatant)": argv[1], "psi = −3° (contractant)": argv[2]}
    prefix = argv[3]
    result, fields, histories = {}, {}, {}
    for label, run in runs.items():
        result[label], fields[label], histories[label] = summarise(run)

    fig, axes = plt.subplots(2, 2, figsize=(15, 6.5))
    ep_max = max(np.percentile(f[1], 99.5) for f in fields.values())
    for row, (label, (x, ep, dp)) in enumerate(fields.items()):
        a = axes[row, 0].scatter(x[:, 0], x[:, 1], c=ep, s=1.5, cmap="viridis", vmin=0,
                                 vmax=ep_max)
        fig.colorbar(a, ax=axes[row, 0], label="equivalent plastic strain")
        b = axes[row, 1].scatter(x[:, 0], x[:, 1], c=dp / 1e3, s=1.5, cmap="coolwarm",
                                 vmin=-100, vmax=100)
        fig.colorbar(b, ax=axes[row, 1], label="excess pore pressure [kPa]")
        for ax in axes[row]:
            ax.set_aspect("equal")
            ax.set_title(f"{label}, t = {result[label]['end_time']:.2f} s (deformed)",
                         fontsize=9)
    fig.tight_layout()
    fig.savefig(prefix + "_fields.png", dpi=90)

    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(8, 7))
    for label, p in histories.items():
        axes[1].plot(p["time"], -p["crest_y"], label=label)
        if "p_below_toe" in p:
            axes[2].plot(p["time"], p["p_below_toe"] / 1e3, label=label)
    first = next(iter(histories.values()))
    axes[0].plot(first["time"], first["input_acceleration"], color="k")
    axes[0].set_ylabel("a(t) [m/s²]")
    axes[1].set_ylabel("crest settlement [m]")
    axes[2].set_ylabel("excess p below toe [kPa]")
    axes[2].set_xlabel("time [s]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    axes[1].legend(fontsize=8)
    axes[0].set_title("Seismic embankment, base frame: a = (g/2) sin(2πft)")
    fig.tight_layout()
    fig.savefig(prefix + "_histories.png", dpi=110)
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main(sys.argv)
