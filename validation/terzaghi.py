#!/usr/bin/python3
"""Terzaghi consolidation (reference validation.md §1): numerical isochrones and degree of
consolidation from an otmsoil run against the series solution; writes a PNG and prints one
JSON line of errors.

usage: /usr/bin/python3 validation/terzaghi.py RUN_DIR SCENE.json OUT.png
"""
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from otm_runs import load_scene
from vtu_frames import read_frames, read_points


def series_pressure(zeta, Tv, terms=400):
    """p / p0 at zeta = z / H from the drained top."""
    m = np.arange(terms)
    M = (2 * m + 1) * math.pi / 2
    return np.sum(2 / M[:, None] * np.sin(np.outer(M, zeta)) * np.exp(-(M**2) * Tv)[:, None], axis=0)


def series_degree(Tv, terms=400):
    M = (2 * np.arange(terms) + 1) * math.pi / 2
    return 1 - np.sum(2 / M**2 * np.exp(-(M**2) * Tv))


def main():
    run_dir, scene_path, png = sys.argv[1:4]
    scene = load_scene(scene_path)
    soil, water = scene["soil"], scene["water"]
    K, G = soil["bulk_modulus"], soil["shear_modulus"]
    n, Kw, k = soil["porosity"], water["bulk_modulus"], water["permeability"]
    D = K + 4 * G / 3
    Q = 1 / (n / Kw + (1 - n) / soil.get("grain_bulk_modulus", 1e34))
    cv = (k / (water.get("density", 1000) * 9.81)) / (1 / D + 1 / Q)
    H = scene["geometry"]["height"]
    q = -scene["loads"][0]["traction"][1]
    ramp = scene["loads"][0]["time_function"]["duration"]
    p0 = q * Q / (D + Q)
    s0, s_inf = q * H / (D + Q), q * H / D

    frames = read_frames(run_dir)
    targets = [0.05, 0.1, 0.2, 0.5, 1.0]
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 5))
    errors = {}
    for Tv_target in targets:
        t_target = ramp / 2 + Tv_target * H * H / cv
        t, path = min(frames, key=lambda f: abs(f[0] - t_target))
        Tv = (t - ramp / 2) * cv / H**2
        xyz, fields = read_points(path)
        y0 = xyz[:, 1] - fields["displacement"][:, 1]
        zeta = (H - y0) / H
        p = fields["pore_pressure"] / p0
        ref = series_pressure(zeta, Tv)
        errors[f"{Tv_target:g}"] = float(np.max(np.abs(p - ref)))
        order = np.argsort(zeta)
        z_line = np.linspace(0, 1, 200)
        ax1.plot(series_pressure(z_line, Tv), z_line, "k-", lw=1)
        ax1.plot(p[order], zeta[order], ".", ms=3, label=f"T_v = {Tv:.3f}")
    ax1.invert_yaxis()
    ax1.set_xlabel("p / p0")
    ax1.set_ylabel("z / H (from the drained top)")
    ax1.set_title("Terzaghi isochrones: points (otmsoil) and series (lines)")
    ax1.legend(fontsize=8)

    # Degree of consolidation from the mean top displacement (nodes).
    probes = np.genfromtxt(f"{run_dir}/probes.csv", delimiter=",", names=True)
    t = probes["time"]
    settlement = -probes["top_y"]
    U = (settlement - s0) / (s_inf - s0)
    Tv = (t - ramp / 2) * cv / H**2
    mask = Tv > 0.01
    U_ref = np.array([series_degree(T) for T in Tv[mask]])
    degree_error = float(np.max(np.abs(U[mask] - U_ref))) if mask.any() else float("nan")
    ax2.semilogx(Tv[mask], U[mask], "-", label="otmsoil (top node)")
    T_line = np.logspace(-2, 0.2, 100)
    ax2.semilogx(T_line, [series_degree(T) for T in T_line], "k--", label="Terzaghi series")
    ax2.set_xlabel("T_v")
    ax2.set_ylabel("U")
    ax2.set_ylim(0, 1.05)
    ax2.legend()
    ax2.set_title(f"Degree of consolidation (max |U - U_ref| = {degree_error:.4f})")
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print(json.dumps({"pressure_error": errors, "degree_error": degree_error, "points": int(len(p))}))


if __name__ == "__main__":
    main()
