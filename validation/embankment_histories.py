#!/usr/bin/python3
"""Embankment histories (reference validation.md §5): crest settlement and input acceleration
from an otmsoil probes.csv (the probes of input/embankment.json), plotted to a PNG; prints the
peak values as JSON.

usage: embankment_histories.py PROBES_CSV [OUT_PNG] [--label TEXT]
       embankment_histories.py --compare OUT_PNG LABEL=PROBES_CSV [LABEL=PROBES_CSV ...]
         (the last "=" of each argument separates the label from the path)

--compare draws the crest settlement and the excess pore pressure below the crest (and below
the toe) of several runs in one figure, e.g. the two Drucker-Prager embankments beside the
Modified Cam-Clay one (validation/embankment_mcc.png), and prints per run the settlement and
excess pore pressures at the end and their peaks as JSON.

Columns used: time, input_acceleration (a(t) [m/s^2]), crest_y (u_y at the crest centre,
settlement = -crest_y), crest_x, toe_right_x (horizontal displacements), p_below_toe
(excess pore pressure below the right toe) when present.
"""
import csv
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no rows")
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def peak(values):
    return max(values, key=abs) if values else None


def compare(argv):
    if len(argv) < 2 or any("=" not in a for a in argv[1:]):
        sys.exit(__doc__)
    png = argv[0]
    runs = [a.rsplit("=", 1) for a in argv[1:]]
    data = {label: read(path) for label, path in runs}
    for (label, path), d in zip(runs, data.values()):
        for needed in ("time", "crest_y"):
            if needed not in d:
                sys.exit(f"{path}: no column {needed}; columns: {', '.join(d)}")
    panels = [("crest settlement −u_y [m]", lambda d: [-v for v in d["crest_y"]], "crest_y"),
              ("excess pore pressure below the crest [kPa]",
               lambda d: [v / 1e3 for v in d["p_below_crest"]], "p_below_crest"),
              ("excess pore pressure below the toe [kPa]",
               lambda d: [v / 1e3 for v in d["p_below_toe"]], "p_below_toe")]
    panels = [p for p in panels if any(p[2] in d for d in data.values())]
    fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(8, 2.6 * len(panels)))
    for ax, (title, values, column) in zip(axes, panels):
        for label, d in data.items():
            if column in d:
                ax.plot(d["time"], values(d), label=label, linewidth=1)
        ax.set_ylabel(title, fontsize=8)
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="best", fontsize=8)
    axes[-1].set_xlabel("time [s]")
    axes[0].set_title("Embankment, base frame: crest histories")
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    result = {"png": png, "runs": {}}
    for (label, path), d in zip(runs, data.values()):
        settlement = [-v for v in d["crest_y"]]
        r = {"csv": path, "end_time": d["time"][-1], "final_crest_settlement": settlement[-1],
             "peak_crest_settlement": max(settlement)}
        for column in ("p_below_crest", "p_below_toe"):
            if column in d:
                r[f"final_{column}"] = d[column][-1]
                r[f"peak_{column}"] = peak(d[column])
        result["runs"][label] = r
    print(json.dumps(result, indent=2))


def main(argv):
    if len(argv) > 1 and argv[1] == "--compare":
        return compare(argv[2:])
    args = [a for a in argv[1:]]
    label = ""
    if "--label" in args:
        i = args.index("--label")
        label = args[i + 1]
        del args[i:i + 2]
    if not args:
        sys.exit(__doc__)
    csv_path = args[0]
    png = args[1] if len(args) > 1 else csv_path.rsplit(".", 1)[0] + "_histories.png"
    d = read(csv_path)
    for needed in ("time", "input_acceleration", "crest_y"):
        if needed not in d:
            sys.exit(f"{csv_path}: no column {needed}; columns: {', '.join(d)}")
    t = d["time"]
    settlement = [-v for v in d["crest_y"]]

    panels = [("input acceleration a(t) [m/s²]", d["input_acceleration"]),
              ("crest settlement −u_y [m]", settlement)]
    if "crest_x" in d:
        horizontal = [("crest", d["crest_x"])]
        if "toe_right_x" in d:
            horizontal.append(("right toe", d["toe_right_x"]))
        panels.append(("horizontal displacement u_x [m]", horizontal))
    if "p_below_toe" in d:
        panels.append(("excess pore pressure below the toe [kPa]",
                       [v / 1e3 for v in d["p_below_toe"]]))
    fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(8, 2.2 * len(panels)))
    for ax, (title, series) in zip(axes, panels):
        if series and isinstance(series[0], tuple):
            for name, values in series:
                ax.plot(t, values, label=name)
            ax.legend(loc="best", fontsize=8)
        else:
            ax.plot(t, series)
        ax.set_ylabel(title, fontsize=8)
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    axes[0].set_title("Embankment, base frame" + (f" ({label})" if label else ""))
    fig.tight_layout()
    fig.savefig(png, dpi=120)

    result = {
        "csv": csv_path,
        "png": png,
        "end_time": t[-1],
        "peak_input_acceleration": peak(d["input_acceleration"]),
        "peak_crest_settlement": max(settlement),
        "final_crest_settlement": settlement[-1],
    }
    if "crest_x" in d:
        result["peak_crest_horizontal"] = peak(d["crest_x"])
    if "toe_right_x" in d:
        result["peak_toe_horizontal"] = peak(d["toe_right_x"])
    if "p_below_toe" in d:
        result["peak_excess_pore_pressure_below_toe"] = peak(d["p_below_toe"])
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main(sys.argv)
