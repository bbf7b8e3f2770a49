#!/usr/bin/python3
"""Stability charts of the explicit u-w scheme (reference validation.md §6.3) and the
pore-pressure oscillation remedy (input/README.md, solver.pressure_smoothing).

(a) Largest stable dt by bisection against the code's critical dt (power iteration), for LME
    gamma in {0.8, 1.8, 4} and several node spacings, on an elastic u-w column with low drag
    (input/terzaghi.json, k = 1e-2 m/s, step load). Stable = the run completes without a guard
    stop and the energy balance error (summary.json) stays below 5% over STEPS steps.
    -> stability_dt.csv, stability_dt.png: ratio dt_stable / dt_crit (>= 1: the estimate is safe).
(b) The three drag treatments (solver.drag) over k = 1e-2 ... 1e-7 m/s (alpha dt from << 1 to
    >> 2) on the same column at cfl 0.8: whether the guard stops the run, and a flicker
    indicator = the fraction of the spectral energy of the Darcy flux at a node near the drained
    top (the per-step increment of w_y) above omega dt = 2.2, where no resolved wave of central
    differences lives: ~0 for a physical flow, ~1 for a mode that flips sign every step. The
    plain fraction of sign changes is also written (it counts the wave ringing too).
    -> stability_drag.csv, stability_drag.png.
(c) Checkerboard and locking indicators (validation/pore_pressure_indicators.py) of the strip
    load of input/default.json (coarse, 0.3 s) over K_w (i.e. Q/D) and k, with
    solver.pressure_smoothing none and nodal.
    -> stability_smoothing.csv, stability_smoothing.png.

usage: /usr/bin/python3 validation/stability.py [--tier validate|full] [--parts abc]
           [--otmsoil build/bin/otmsoil] [--results DIR] [--png-dir validation]
prints one JSON line with the headline numbers (used by validation/cases/50_stability.sh).
"""
import argparse
import json
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import otm_runs
from pore_pressure_indicators import indicators

TERZAGHI = os.path.join(otm_runs.ROOT, "input", "terzaghi.json")
STRIP = os.path.join(otm_runs.ROOT, "input", "default.json")
STEP_LOAD = {"type": "constant"}
STABLE_BALANCE_ERROR = 0.05


def column_overrides(spacing, gamma, permeability):
    return {
        "geometry.spacing": spacing,
        "lme.gamma": gamma,
        "water.permeability": permeability,
        "loads.0.time_function": STEP_LOAD,
        "time.end": 1e3,
        "output.vtu": "false",
    }


# ---------------------------------------------------------------------------------------- (a)
def critical_dt(binary, results, spacing, gamma):
    o = column_overrides(spacing, gamma, 1e-2)
    o["time.max_steps"] = 1
    _, s = otm_runs.run(binary, TERZAGHI, f"{results}/crit", o)
    return s["dt_critical"]


def is_stable(binary, results, spacing, gamma, dt, steps):
    o = column_overrides(spacing, gamma, 1e-2)
    o.update({"time.dt": dt, "time.max_steps": steps, "output.probe_every": steps})
    rc, s = otm_runs.run(binary, TERZAGHI, f"{results}/bisect", o)
    ok = rc == 0 and s["energy"]["balance_error"] < STABLE_BALANCE_ERROR
    return ok, s


def largest_stable_ratio(binary, results, spacing, gamma, steps, iterations):
    dt_crit = critical_dt(binary, results, spacing, gamma)
    lo, hi = 0.9, 1.0
    while not is_stable(binary, results, spacing, gamma, lo * dt_crit, steps)[0]:
        hi, lo = lo, lo * 0.8
    while is_stable(binary, results, spacing, gamma, hi * dt_crit, steps)[0]:
        lo, hi = hi, hi * 1.25
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        if is_stable(binary, results, spacing, gamma, mid * dt_crit, steps)[0]:
            lo = mid
        else:
            hi = mid
    return dt_crit, lo, hi


def part_a(binary, results, png_dir, full):
    spacings = [0.1, 0.05, 0.025] if full else [0.1, 0.05]
    steps = 4000 if full else 2000
    iterations = 8 if full else 6
    rows = []
    for gamma in (0.8, 1.8, 4.0):
        for h in spacings:
            dt_crit, lo, hi = largest_stable_ratio(binary, results, h, gamma, steps, iterations)
            # The lower bracket is the largest dt shown stable; hi is the smallest shown unstable.
            rows.append({"gamma": gamma, "spacing": h, "dt_critical": dt_crit,
                         "dt_stable": lo * dt_crit, "ratio_stable": lo, "ratio_unstable": hi,
                         "steps": steps})
            print(f"(a) gamma {gamma} h {h}: dt_crit {dt_crit:.4g} s, stable up to {lo:.4f} "
                  f"dt_crit (unstable at {hi:.4f})", flush=True)
    otm_runs.write_csv(f"{png_dir}/stability_dt.csv", rows)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for gamma, marker, shift in ((0.8, "o", 0.97), (1.8, "s", 1.0), (4.0, "^", 1.03)):
        r = [x for x in rows if x["gamma"] == gamma]  # shifted sideways so that all show
        ax.errorbar([x["spacing"] * shift for x in r], [x["ratio_stable"] for x in r],
                    yerr=[[0] * len(r), [x["ratio_unstable"] - x["ratio_stable"] for x in r]],
                    marker=marker, capsize=3, label=f"LME gamma = {gamma}")
    ax.axhline(1.0, color="k", lw=0.8, ls="--")
    ax.set_xscale("log")
    ax.set_xlabel("node spacing h [m]")
    ax.set_ylabel("largest stable dt / dt_crit (power iteration)")
    ax.set_title(f"Elastic u-w column, k = 1e-2 m/s, step load, {steps} steps")
    ax.legend()
    fig.tight_layout()
    fig.savefig(f"{png_dir}/stability_dt.png", dpi=110)
    ratios = [x["ratio_stable"] for x in rows]
    return {"min_ratio": min(ratios), "max_ratio": max(ratios),
            "max_ratio_unstable": max(x["ratio_unstable"] for x in rows)}


# ---------------------------------------------------------------------------------------- (b)
def sign_changes(w):
    """Fraction of consecutive steps at which the increment of w (the mean flux of the step)
    changes sign; increments below 1e-9 of the largest are ignored. It also counts physical
    wave ringing, so it is reported but not used as the flicker indicator."""
    dw = np.diff(w)
    big = np.abs(dw) > 1e-9 * max(np.max(np.abs(dw)), 1e-300)
    s = np.sign(dw[big])
    return float(np.mean(s[1:] != s[:-1])) if len(s) > 2 else 0.0


def flicker(w):
    """Flicker indicator: the fraction of the spectral energy of the per-step flux (increments
    of w) at omega dt > 2.2 (frequencies above 0.35 per step). A resolved wave mode of central
    differences has omega dt <= 2 (cfl <= 1), so content there is the drag mode that flips
    sign from step to step (trapezoidal amplification -> -1 as alpha dt -> infinity, §6.3)."""
    dw = np.diff(w)
    if len(dw) < 8 or not np.any(dw):
        return 0.0
    power = np.abs(np.fft.rfft(dw - dw.mean())) ** 2
    f = np.fft.rfftfreq(len(dw))
    return float(power[f > 0.35].sum() / max(power.sum(), 1e-300))


def drag_rate(scene, permeability):
    n, rho_w, rho_s = scene["soil"]["porosity"], 1000.0, scene["soil"]["solid_density"]
    rho = n * rho_w + (1 - n) * rho_s
    return 9.81 / (permeability * (1 / n - rho_w / rho))  # reference §6.3


def part_b(binary, results, png_dir, full):
    scene = otm_runs.load_scene(TERZAGHI)
    ks = [1e-2, 3e-3, 1e-3, 5e-4, 3e-4, 1e-4, 1e-5, 1e-6, 1e-7]
    if full:
        ks = sorted(set(ks + [10 ** (-e / 2) for e in range(4, 15)]), reverse=True)
    steps = 5000 if full else 2000
    rows = []
    for drag in ("explicit", "trapezoidal", "backward_euler"):
        for k in ks:
            o = column_overrides(0.05, 1.8, k)
            o.update({"solver.drag": drag, "time.max_steps": steps, "time.cfl": 0.8,
                      "output.probes": [{"name": "w_top", "field": "w", "point": [0.05, 0.9]}]})
            out = f"{results}/drag_{drag}_{k:.0e}"
            rc, s = otm_runs.run(binary, TERZAGHI, out, o)
            w = otm_runs.probes(out)["w_top_y"]
            alpha_dt = drag_rate(scene, k) * s.get("dt_first", s["dt"])  # the launch step
            rows.append({"drag": drag, "permeability": k, "alpha_dt": alpha_dt,
                         "status": s["status"], "steps_done": s["steps"],
                         "flicker": flicker(w[: s["steps"] + 1]),
                         "sign_changes": sign_changes(w[: s["steps"] + 1])})
            print(f"(b) {drag:15s} k {k:.1e} alpha dt {alpha_dt:9.3g}: {s['status']:9s} "
                  f"after {s['steps']} steps, flicker {rows[-1]['flicker']:.4f}, sign changes "
                  f"{rows[-1]['sign_changes']:.3f}", flush=True)
    otm_runs.write_csv(f"{png_dir}/stability_drag.csv", rows)
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    for drag, marker in (("explicit", "o"), ("trapezoidal", "s"), ("backward_euler", "^")):
        r = [x for x in rows if x["drag"] == drag]
        a = np.array([x["alpha_dt"] for x in r])
        f = np.array([x["flicker"] for x in r])
        bad = np.array([x["status"] != "completed" for x in r])
        line, = ax.semilogx(a, f, marker=marker, label=drag)
        if bad.any():
            ax.semilogx(a[bad], f[bad], "x", color="red", ms=12, mew=2)
    ax.semilogx([], [], "x", color="red", ms=10, mew=2, label="guard stop (unstable)")
    ax.axvline(2.0, color="k", lw=0.8, ls="--")
    ax.set_xlabel("alpha dt (drag rate times step)")
    ax.set_ylabel("flicker: flux spectral fraction at omega dt > 2.2")
    ax.set_ylim(-0.02, 1.02)
    ax.set_title(f"Drag treatments, u-w column, cfl 0.8, {steps} steps")
    ax.legend()
    fig.tight_layout()
    fig.savefig(f"{png_dir}/stability_drag.png", dpi=110)

    def first(drag, pred):
        hits = [x["alpha_dt"] for x in rows if x["drag"] == drag and pred(x)]
        return min(hits) if hits else float("nan")

    return {
        "explicit_fails_at_alpha_dt": first("explicit", lambda x: x["status"] != "completed"),
        "explicit_max_stable_alpha_dt": max(
            [x["alpha_dt"] for x in rows if x["drag"] == "explicit" and x["status"] == "completed"]
            or [float("nan")]),
        "implicit_failures": sum(1 for x in rows if x["drag"] != "explicit" and x["status"] != "completed"),
        "trapezoidal_max_flicker": max(x["flicker"] for x in rows if x["drag"] == "trapezoidal"),
        "backward_euler_max_flicker": max(x["flicker"] for x in rows if x["drag"] == "backward_euler"),
    }


# ---------------------------------------------------------------------------------------- (c)
def part_c(binary, results, png_dir, full):
    scene = otm_runs.load_scene(STRIP)
    soil = scene["soil"]
    E, nu, n = soil["young_modulus"], soil["poisson_ratio"], soil["porosity"]
    D = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu))
    spacing, end = 0.4, 0.3
    bulks = [1e7, 1e8, 1e9, 2.2e9]
    ks = [1e-3, 1e-4, 1e-5, 1e-6] if full else [1e-6]
    rows = []
    for Kw in bulks:
        for k in ks:
            for smoothing in ("none", "nodal"):
                out = f"{results}/strip_{Kw:.1e}_{k:.0e}_{smoothing}"
                o = {"geometry.spacing": spacing, "water.bulk_modulus": Kw,
                     "water.permeability": k, "time.end": end, "output.interval": end,
                     "output.probe_every": 100, "solver.pressure_smoothing": smoothing}
                rc, s = otm_runs.run(binary, STRIP, out, o)
                ind = indicators(out, spacing, 1.0, water_bulk=Kw)
                rows.append({"water_bulk_modulus": Kw, "Q_over_D": Kw / n / D, "permeability": k,
                             "smoothing": smoothing, "status": s["status"],
                             "checkerboard": ind["checkerboard"],
                             "fluid_energy_fraction": ind["fluid_energy_fraction"],
                             "settlement": ind["settlement"], "wall_seconds": s["wall_seconds"]})
                print(f"(c) K_w {Kw:.1e} (Q/D {Kw / n / D:.3g}) k {k:.0e} {smoothing:5s}: "
                      f"checkerboard {ind['checkerboard']:.4f}, fluid energy fraction "
                      f"{ind['fluid_energy_fraction']:.4f}, settlement {ind['settlement']:.4g} m",
                      flush=True)
    otm_runs.write_csv(f"{png_dir}/stability_smoothing.csv", rows)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.5))
    for k in ks:
        for smoothing, ls in (("none", "-"), ("nodal", "--")):
            r = [x for x in rows if x["permeability"] == k and x["smoothing"] == smoothing]
            qd = [x["Q_over_D"] for x in r]
            ax1.loglog(qd, [x["checkerboard"] for x in r], ls, marker="o", label=f"k {k:.0e}, {smoothing}")
            ax2.semilogx(qd, [x["fluid_energy_fraction"] for x in r], ls, marker="o",
                         label=f"k {k:.0e}, {smoothing}")
    ax1.set_xlabel("Q / D")
    ax1.set_ylabel("checkerboard: RMS(p - local mean) / RMS(p)")
    ax2.set_xlabel("Q / D")
    ax2.set_ylabel("fluid storage energy / stored energy")
    ax1.set_title(f"Strip load, h = {spacing} m, t = {end} s")
    ax2.set_title("Locking indicator")
    ax1.legend(fontsize=7)
    ax2.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(f"{png_dir}/stability_smoothing.png", dpi=110)
    worst = max(rows, key=lambda x: x["Q_over_D"] * (x["smoothing"] == "none") / x["permeability"])
    after = next(x for x in rows if x["smoothing"] == "nodal" and x["water_bulk_modulus"] == worst["water_bulk_modulus"]
                 and x["permeability"] == worst["permeability"])
    return {"checkerboard_none": worst["checkerboard"], "checkerboard_nodal": after["checkerboard"],
            "checkerboard_ratio": after["checkerboard"] / worst["checkerboard"],
            "fluid_energy_fraction_none": worst["fluid_energy_fraction"],
            "fluid_energy_fraction_nodal": after["fluid_energy_fraction"],
            "settlement_ratio_nodal_over_none": after["settlement"] / worst["settlement"]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tier", default="validate", choices=["validate", "full"])
    ap.add_argument("--parts", default="abc")
    ap.add_argument("--otmsoil", default=otm_runs.default_binary())
    ap.add_argument("--results", default=os.path.join(otm_runs.HERE, "results", "stability"))
    ap.add_argument("--png-dir", default=otm_runs.HERE)
    a = ap.parse_args()
    full = a.tier == "full"
    out = {}
    if "a" in a.parts:
        out["dt"] = part_a(a.otmsoil, a.results, a.png_dir, full)
    if "b" in a.parts:
        out["drag"] = part_b(a.otmsoil, a.results, a.png_dir, full)
    if "c" in a.parts:
        out["smoothing"] = part_c(a.otmsoil, a.results, a.png_dir, full)
    print(json.dumps(out))


if __name__ == "__main__":
    main()
