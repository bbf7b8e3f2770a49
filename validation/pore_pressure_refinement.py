#!/usr/bin/python3
"""The embankments under refinement, for each pore-pressure option (docs/decisions/0014, the
refinement study): input/embankment_contractant.json (psi = -3), the same without softening
(soil.hardening = 0) and the dilatant main job input/embankment.json (psi = 5), at h = 0.45, 0.3
and 0.225 m, the scenes' 5 s of shaking, with solver.pressure_smoothing = none, nodal and
projection (full, and partial with M_f = 2G: projection_2G).

Per run: the crest settlement (-crest_y) and the excess pore pressure below the toe and below
the crest (the scene's probes) at the end of the shaking, the checkerboard indicator and the
largest neighbour jump of the excess pore pressure in the embankment body (the measure of
validation/embankment_checkerboard.py) on the frames at 5 s (the end of the shaking, where
issue 23's figures come from) and at 2.5 s, and the energy balance (summary.json energy.balance_error_level).

usage:
  pore_pressure_refinement.py run OTMSOIL OUT_DIR [--jobs N] [--spacings 0.45,0.3] [--only S]
      runs what OUT_DIR does not hold yet (N at a time, one thread each; default N = 2);
      --only keeps the variants whose name contains S
  pore_pressure_refinement.py table OUT_DIR MD PNG
      writes the table (markdown) and the plot, prints one JSON line with the figures
"""
import fcntl
import json
import os
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)

SCENES = {  # name: (scene file, extra overrides)
    "contractant": ("input/embankment_contractant.json", {}),
    "contractant_H0": ("input/embankment_contractant.json", {"soil.hardening": "0"}),
    "dilatant": ("input/embankment.json", {}),
}
# option name: solver overrides
OPTIONS = {"none": {"solver.pressure_smoothing": "none"},
           "nodal": {"solver.pressure_smoothing": "nodal"},
           "projection": {"solver.pressure_smoothing": "projection"},
           "projection_2G": {"solver.pressure_smoothing": "projection",
                             "solver.pressure_fluctuation_modulus": "2"}}
SPACINGS = (0.45, 0.3, 0.225)
FRAME_INTERVAL = 2.5  # frames at 0, 2.5 and 5 s


def run_name(scene, option, h):
    return f"{scene}_{option}_h{h:g}"


# The partial projection fails the checkerboard bar at h = 0.45 m (the decision record's
# table): not run at the finer spacings.
SPACINGS_OF = {"projection_2G": (0.45,)}


def jobs(spacings, only):
    for scene in SCENES:
        for option in OPTIONS:
            for h in spacings:
                if h not in SPACINGS_OF.get(option, SPACINGS):
                    continue
                name = run_name(scene, option, h)
                if only is None or only in name:
                    yield name, scene, option, h


def run_one(otmsoil, out, name, scene, option, h):
    d = os.path.join(out, name)
    summary = os.path.join(d, "summary.json")
    if os.path.exists(summary) and json.load(open(summary)).get("status") == "completed":
        return name, 0
    path, extra = SCENES[scene]
    overrides = {"geometry.spacing": f"{h:g}", **OPTIONS[option],
                 "output.interval": f"{FRAME_INTERVAL:g}", "output.vtu": "true", **extra}
    cmd = [otmsoil, "run", os.path.join(ROOT, path), "--out", d, "--threads", "1"]
    for k, v in overrides.items():
        cmd += ["--set", f"{k}={v}"]
    os.makedirs(d, exist_ok=True)
    # A runner holds a lock on log.txt while its run lasts: another runner on the same OUT_DIR
    # skips the run, and the claim of an interrupted runner dies with it (the run starts again).
    with open(os.path.join(d, "log.txt"), "a") as log:
        try:
            fcntl.flock(log, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            return name, "taken"
        log.truncate(0)
        code = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT).returncode
    return name, code


def run_all(otmsoil, out, n_jobs, spacings, only):
    todo = list(jobs(spacings, only))
    with ThreadPoolExecutor(max_workers=n_jobs) as pool:
        for name, code in pool.map(lambda j: run_one(otmsoil, out, *j), todo):
            print(f"{name}: exit {code}", flush=True)


def field_measure(run_dir, spacing, time):
    """The checkerboard measure of embankment_checkerboard.py on the frame at `time`."""
    import vtu_frames
    from embankment_checkerboard import FOUNDATION_TOP
    from scipy.spatial import cKDTree

    frames = vtu_frames.read_frames(run_dir)
    path = min(frames, key=lambda f: abs(f[0] - time))[1]
    xyz, f = vtu_frames.read_points(path)
    x0 = xyz[:, :2] - f["displacement"][:, :2]
    body = x0[:, 1] > FOUNDATION_TOP
    p = f["excess_pore_pressure"][body]
    neighbours = cKDTree(x0[body]).query_ball_point(x0[body], 1.5 * spacing)
    local = np.empty_like(p)
    jump = np.zeros_like(p)
    for i, near in enumerate(neighbours):
        others = [j for j in near if j != i]
        local[i] = p[others].mean() if others else p[i]
        jump[i] = np.max(np.abs(p[others] - p[i])) if others else 0.0
    return (float(np.sqrt(np.mean((p - local) ** 2) / np.mean(p**2))), float(jump.max()),
            (xyz[body, :2], p))


def plastic_measure(run_dir, time):
    """The largest equivalent plastic strain and its volume integral over every point, on the
    frame at `time`: a localising solution concentrates a growing strain in a band that
    narrows with h, so both grow under refinement; a diffuse one converges."""
    import vtu_frames

    frames = vtu_frames.read_frames(run_dir)
    _, f = vtu_frames.read_points(min(frames, key=lambda fr: abs(fr[0] - time))[1])
    strain = f["plastic_strain"]
    return float(strain.max()), float(np.sum(strain * f["volume"]))


def probe_at(probes, column, time):
    return float(np.interp(time, probes["time"], probes[column]))


def measure(out, name, h, fields=None):
    d = os.path.join(out, name)
    summary_path = os.path.join(d, "summary.json")
    if not os.path.exists(summary_path):
        return None
    summary = json.load(open(summary_path))
    entry = {"status": summary["status"], "time": summary["time"],
             "balance_error_level": summary["energy"]["balance_error_level"],
             "loop_seconds": summary.get("loop_seconds"), "points": summary.get("points")}
    if summary["status"] != "completed":
        return entry
    probes = np.genfromtxt(os.path.join(d, "probes.csv"), delimiter=",", names=True)
    end = float(probes["time"][-1])
    entry["crest_settlement"] = -probe_at(probes, "crest_y", end)
    entry["crest_settlement_2_5"] = -probe_at(probes, "crest_y", 2.5)
    entry["p_below_toe"] = probe_at(probes, "p_below_toe", end)
    entry["p_below_crest"] = probe_at(probes, "p_below_crest", end)
    entry["largest_plastic_strain"], entry["plastic_strain_integral"] = plastic_measure(d, end)
    for t, key in ((2.5, ""), (end, "_end")):
        cb, jump, field = field_measure(d, h, t)
        entry["checkerboard" + key], entry["largest_neighbour_jump" + key] = cb, jump
        if fields is not None and key == "":
            fields[name] = field
    return entry


def collect(out, fields=None):
    results = {}
    for name, scene, option, h in jobs(SPACINGS, None):
        m = measure(out, name, h, fields)
        if m is not None:
            results[name] = dict(m, scene=scene, option=option, h=h)
    return results


def stopped_at(run_dir):
    """Why a run has no summary: not started, or where its log says it stopped."""
    try:
        text = open(os.path.join(run_dir, "log.txt"), errors="replace").read()
    except OSError:
        return "not started"
    times = re.findall(r"\bt = ([0-9.eE+-]+) s", text)
    return f"stopped at t = {float(times[-1]):.2f} s of 5" if times else "not started"


def change(results, scene, option, h0, h1, key="crest_settlement"):
    a = results.get(run_name(scene, option, h0), {}).get(key)
    b = results.get(run_name(scene, option, h1), {}).get(key)
    return abs(b - a) / abs(a) if a and b is not None else None


TITLES = {"contractant": "contractant (ψ = −3°, H = −20 kPa)",
          "contractant_H0": "contractant without softening (ψ = −3°, H = 0)",
          "dilatant": "dilatant main job (ψ = 5°, H = −20 kPa)"}


def table(out, md, png):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    results = collect(out)
    lines = ["| scene | option | h [m] | crest settlement at 5 s [m] (change from the coarser h) | "
             "crest settlement at 2.5 s [m] | excess p below the toe [kPa] | excess p below the "
             "crest [kPa] | checkerboard at 5 s / 2.5 s | largest jump at 5 s / 2.5 s [kPa] | "
             "largest plastic strain at 5 s | ∫ plastic strain dV at 5 s [m²] | "
             "energy balance (of its level) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    convergence = {}
    for scene in SCENES:
        for option in OPTIONS:
            previous = None
            for h in SPACINGS:
                if h not in SPACINGS_OF.get(option, SPACINGS):
                    continue
                r = results.get(run_name(scene, option, h))
                if r is None:
                    lines.append(f"| {scene} | {option} | {h:g} | **not done** "
                                 f"({stopped_at(os.path.join(out, run_name(scene, option, h)))})"
                                 " | | | | | | | | |")
                    previous = None
                    continue
                if r["status"] != "completed":
                    lines.append(f"| {scene} | {option} | {h:g} | {r['status']} at t = "
                                 f"{r['time']:.3g} s | | | | | | | | |")
                    previous = None
                    continue
                s5 = r["crest_settlement"]
                rel = abs(s5 - previous) / abs(previous) if previous else None
                lines.append(
                    f"| {scene} | {option} | {h:g} | {s5:.4f} "
                    f"({'–' if rel is None else f'{100 * rel:.1f}%'}) | "
                    f"{r['crest_settlement_2_5']:.4f} | "
                    f"{r['p_below_toe'] / 1e3:.1f} | {r['p_below_crest'] / 1e3:.1f} | "
                    f"{r['checkerboard_end']:.3f} / {r['checkerboard']:.3f} | "
                    f"{r['largest_neighbour_jump_end'] / 1e3:.0f} / "
                    f"{r['largest_neighbour_jump'] / 1e3:.0f} | "
                    f"{r['largest_plastic_strain']:.3f} | {r['plastic_strain_integral']:.2f} | "
                    f"{r['balance_error_level']:.2e} |")
                previous = s5
            convergence[f"{scene}_{option}"] = {
                "change_045_03": change(results, scene, option, 0.45, 0.3),
                "change_03_0225": change(results, scene, option, 0.3, 0.225)}
    with open(md, "w") as f:
        f.write("# Pore pressure under refinement: the embankments\n\n")
        f.write("Written by `validation/pore_pressure_refinement.py` "
                "(`validation/cases/87_pore_pressure_refinement.sh`, tier full). Reproduce:\n\n"
                "```sh\n/usr/bin/python3 validation/pore_pressure_refinement.py run "
                "build/bin/otmsoil OUT\n/usr/bin/python3 validation/pore_pressure_refinement.py "
                "table OUT validation/pore_pressure_refinement.md "
                "validation/pore_pressure_refinement.png\n```\n\n"
                "Each run is the scene's 5 s of shaking at `--set geometry.spacing=h --set "
                "solver.pressure_smoothing=OPTION` (`contractant_H0` adds `--set "
                "soil.hardening=0`), on one thread. The crest settlement and the excess pore "
                "pressures are the scene's probes at the end of the shaking (the change is "
                "|s(h) − s(coarser h)| / s(coarser h)); the checkerboard indicator (RMS of p "
                "minus its 1.5 h-neighbourhood mean over RMS p) and the largest neighbour jump "
                "are those of `validation/embankment_checkerboard.py` on the embankment body, on "
                "the frames at 5 s (the end of the shaking) and 2.5 s; the largest equivalent "
                "plastic strain and its integral over the volume are over every point at 5 s "
                "(a band that localises concentrates a growing strain as h falls, so both grow; "
                "diffuse plastic flow converges); the energy balance is "
                "`summary.json` `balance_error_level`. Issue 23's table, which says \"frames at "
                "2.5 s\", has the figures of the end frame: at h = 0.45 m the point update's "
                "0.558 and 468 kPa are those at 5 s here (at 2.5 s: 0.153 and 28 kPa). Runs "
                "marked **not done** have no figures. What the completed runs show, and why the "
                "toe probe of the projection at h = 0.225 m reads inside a slip band, is in "
                "`docs/decisions/0014-pore-pressure-stabilisation.md`.\n\n")
        f.write("\n".join(lines) + "\n")
    fig, axes = plt.subplots(3, 3, figsize=(14, 10.5))
    for col, scene in enumerate(SCENES):
        for option, marker in zip(OPTIONS, "osDv"):
            hs, s, cb, plastic = [], [], [], []
            for h in SPACINGS:
                r = results.get(run_name(scene, option, h))
                if r and r["status"] == "completed":
                    hs.append(h), s.append(r["crest_settlement"])
                    cb.append(r["checkerboard_end"])
                    plastic.append(r["plastic_strain_integral"])
            axes[0, col].plot(hs, s, marker=marker, label=option)
            axes[1, col].plot(hs, cb, marker=marker, label=option)
            axes[2, col].plot(hs, plastic, marker=marker, label=option)
        axes[0, col].set_title(TITLES[scene], fontsize=9)
        axes[0, col].set_ylabel("crest settlement at 5 s [m]")
        axes[1, col].set_ylabel("checkerboard indicator at 5 s")
        axes[2, col].set_ylabel("∫ plastic strain dV at 5 s [m²]")
        axes[2, col].set_yscale("log")
        for row in range(3):
            axes[row, col].set_xlabel("h [m]")
            axes[row, col].set_xlim(0.47, 0.21)  # every h of the study, done or not
            axes[row, col].grid(alpha=0.3)
            axes[row, col].legend(fontsize=8)
        axes[0, col].set_yscale("log")
        axes[1, col].axhline(0.2, color="k", lw=0.6, ls="--")
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    print(json.dumps({"runs": results, "convergence": convergence}))


if __name__ == "__main__":
    args = sys.argv[1:]
    if args[:1] == ["run"]:
        opts = {"--jobs": "2", "--spacings": ",".join(f"{h:g}" for h in SPACINGS), "--only": None}
        rest = args[3:]
        for i in range(0, len(rest), 2):
            opts[rest[i]] = rest[i + 1]
        run_all(args[1], args[2], int(opts["--jobs"]),
                [float(h) for h in opts["--spacings"].split(",")], opts["--only"])
    elif args[:1] == ["table"]:
        table(*args[1:4])
    else:
        sys.exit(__doc__)
