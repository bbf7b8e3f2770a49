#!/usr/bin/python3
"""Pore-pressure oscillation and locking indicators of one otmsoil run (last VTU frame), for
the undrained-incompressible limit of equal-order u-w (input/README.md, solver.pressure_smoothing).

- checkerboard: RMS over the points of (p - mean of p over the other points within 1.5 h of the
  initial position) divided by RMS(p). A smooth field gives O(h^2 |lap p| / |p|) (plus a little
  at the boundaries); the checkerboard mode of an equal-order interpolation gives O(1).
- fluid_energy_fraction: the fluid storage energy sum (p - p0)^2 V / 2Q over the total stored
  energy (summary.json energy.stored). A locking-free undrained response deforms nearly
  isochorically, so the fraction is small (of order D/Q); volumetric locking forces the
  constraint energy into the fluid and the fraction grows towards 1.
- settlement: mean vertical displacement of the surface nodes with x <= strip_half_width (the
  loaded strip of input/default.json); a locked mesh is too stiff.

usage: /usr/bin/python3 validation/pore_pressure_indicators.py RUN_DIR SPACING [STRIP_HALF_WIDTH]
prints one JSON line.
"""
import json
import sys

import numpy as np

from vtu_frames import last_frame


def checkerboard(x, y, p, spacing):
    """RMS(p - neighbourhood mean) / RMS(p), neighbourhood = other points within 1.5 h."""
    d2 = (x[:, None] - x[None, :]) ** 2 + (y[:, None] - y[None, :]) ** 2
    near = (d2 <= (1.5 * spacing) ** 2) & ~np.eye(len(x), dtype=bool)
    count = near.sum(axis=1)
    local = np.where(count > 0, (near * p[None, :]).sum(axis=1) / np.maximum(count, 1), p)
    return float(np.sqrt(np.mean((p - local) ** 2) / np.mean(p**2)))


def indicators(run_dir, spacing, strip_half_width=1.0, water_bulk=None, grain_bulk=1e34):
    xyz, f = last_frame(run_dir, "points")
    x0 = xyz[:, 0] - f["displacement"][:, 0]
    y0 = xyz[:, 1] - f["displacement"][:, 1]
    out = {"checkerboard": checkerboard(x0, y0, f["pore_pressure"], spacing)}
    summary = json.load(open(f"{run_dir}/summary.json"))
    if water_bulk is not None:
        n = f["porosity"]
        Q = 1.0 / (n / water_bulk + (1 - n) / grain_bulk)
        excess = f["excess_pore_pressure"]
        fluid = float(np.sum(excess**2 * f["volume"] / (2 * Q)))
        stored = summary["energy"]["stored"]
        out["fluid_energy_fraction"] = fluid / stored if stored > 0 else float("nan")
    nxyz, nf = last_frame(run_dir, "nodes")
    nx0, ny0 = nxyz[:, 0] - nf["u"][:, 0], nxyz[:, 1] - nf["u"][:, 1]
    top = ny0 > ny0.max() - 1e-9
    strip = top & (nx0 <= strip_half_width + 1e-9)
    if strip.any():
        out["settlement"] = float(-np.mean(nf["u"][strip, 1]))
    out["status"] = summary["status"]
    return out


if __name__ == "__main__":
    run_dir, spacing = sys.argv[1], float(sys.argv[2])
    half = float(sys.argv[3]) if len(sys.argv) > 3 else 1.0
    print(json.dumps(indicators(run_dir, spacing, half)))
