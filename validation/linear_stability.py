#!/usr/bin/python3
"""Table and plot of the linearised stability oracle (reference §6.5; validation/cases/
45_linear_stability.sh, which writes the CSV with tests/tools/linear_stability_table.cpp).

The CSV (block,metric,integration,gamma,nx,ny,ppt,state,min,max,maxIm) holds the eigenvalues of
M^-1 K, in G / (rho h^2), at homogeneous states of the blocks of tests/support/stability_block.hpp:
box and loaded in uniaxial compression F = diag(1, lambda_z) (state = lambda_z), shear in simple
shear F = [[1, gamma_xy], [0, 1]] (state = gamma_xy).

Writes validation/linear_stability.md (a table of the smallest eigenvalue per block: rows =
metric / gamma / integration / points per triangle, columns = states, negative values bold; the
threshold column is the state where the smallest eigenvalue first crosses zero, linearly
interpolated on the CSV's states, scanning from the undeformed state), validation/
linear_stability.png, and prints one JSON line with the headline numbers.

usage: /usr/bin/python3 validation/linear_stability.py [--csv validation/linear_stability.csv]
           [--md validation/linear_stability.md] [--png validation/linear_stability.png]
"""
import argparse
import csv
import json
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
BLOCKS = ["box", "loaded", "shear"]
METRICS = ["isotropic", "deformation", "elastic"]
SETTINGS = [("point", 1), ("consistent", 1), ("point", 4)]
# Columns of the markdown tables (the CSV may hold finer steps, used for the thresholds).
TABLE_STATES = {
    "box": [1.0, 0.95, 0.9, 0.85, 0.8, 0.75, 0.7, 0.65, 0.6, 0.55, 0.5],
    "loaded": [1.0, 0.95, 0.9, 0.85, 0.8, 0.75, 0.7, 0.65, 0.6, 0.55, 0.5],
    "shear": [0.0, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5],
}
# The blocks' material (tests/support/stability_block.hpp): plane-strain Hencky.
LAME_LAMBDA, SHEAR_MODULUS = 29e6, 7e6


def setting_name(integration, ppt):
    return integration if ppt == 1 else f"{integration}, {ppt} pts/tri"


def read(path):
    data = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            key = (r["block"], r["metric"], float(r["gamma"]), r["integration"], int(r["ppt"]))
            data.setdefault(key, {})[round(float(r["state"]), 6)] = float(r["min"])
    return data


def threshold(block, curve):
    """The state where min first turns negative, scanning away from the undeformed state;
    None if it stays >= 0 (or nan) throughout, the first state if already negative there."""
    states = sorted(curve, reverse=(block != "shear"))
    previous = None
    for s in states:
        v = curve[s]
        if math.isnan(v):
            continue
        if v < 0.0:
            if previous is None:
                return s
            s0, v0 = previous
            return s0 + (s - s0) * v0 / (v0 - v)
        previous = (s, v)
    return None


def scan_min(curve, lo, hi):
    vals = [v for s, v in curve.items() if lo - 1e-9 <= s <= hi + 1e-9 and not math.isnan(v)]
    return min(vals) if vals else float("nan")


# Legendre-Hadamard condition of plane-strain Hencky in simple shear: the smallest eigenvalue of
# the acoustic tensor A0_iJkL N_J N_L over unit reference normals N (A0 = dP/dF), in units of G.
def _kirchhoff(F):
    w, V = np.linalg.eigh(F @ F.T)
    e = 0.5 * V @ np.diag(np.log(w)) @ V.T
    return LAME_LAMBDA * np.trace(e) * np.eye(2) + 2.0 * SHEAR_MODULUS * e


def legendre_hadamard(gamma_xy):
    F = np.array([[1.0, gamma_xy], [0.0, 1.0]])
    h = 1e-7
    A = np.zeros((2, 2, 2, 2))
    for k in range(2):
        for L in range(2):
            d = np.zeros((2, 2))
            d[k, L] = h
            P = lambda G: _kirchhoff(G) @ np.linalg.inv(G).T  # noqa: E731
            A[:, :, k, L] = (P(F + d) - P(F - d)) / (2.0 * h)
    t = np.linspace(0.0, np.pi, 1441)
    N = np.stack([np.cos(t), np.sin(t)], axis=1)
    Q = np.einsum("iJkL,nJ,nL->nik", A, N, N)
    return np.linalg.eigvalsh(Q).min() / SHEAR_MODULUS


def legendre_hadamard_onset():
    lo, hi = 0.0, 4.0
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        if legendre_hadamard(mid) > 0.0:
            lo = mid
        else:
            hi = mid
    return lo


def last_finite(curve):
    finite = [s for s, v in curve.items() if not math.isnan(v)]
    if not finite:
        return "–"
    s = max(finite)
    return f"{curve[s]:.3g} at γ_xy = {s:g}"


def fmt(v):
    if v is None or math.isnan(v):
        return "–"
    s = f"{v:.3g}"
    return f"**{s}**" if v < 0 else s


def fmt_threshold(block, curve):
    t = threshold(block, curve)
    if t is None:
        finite = [s for s, v in curve.items() if not math.isnan(v)]
        lo, hi = min(finite), max(finite)
        return f"none (≥ 0 to {lo:g})" if block != "shear" else f"none (≥ 0 to {hi:g})"
    return f"**{t:.3f}**"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--csv", default=os.path.join(HERE, "linear_stability.csv"))
    ap.add_argument("--md", default=os.path.join(HERE, "linear_stability.md"))
    ap.add_argument("--png", default=os.path.join(HERE, "linear_stability.png"))
    args = ap.parse_args()
    data = read(args.csv)
    gammas = sorted({k[2] for k in data})
    lh_onset = legendre_hadamard_onset()
    lh_one = legendre_hadamard(1.0)

    def curve(block, metric, gamma, integration="point", ppt=1):
        return data.get((block, metric, gamma, integration, ppt), {})

    def thr(block, metric, gamma, integration="point", ppt=1):
        c = curve(block, metric, gamma, integration, ppt)
        return threshold(block, c) if c else None

    # ---- plot: rows = blocks, columns = integration settings.
    colours = {"isotropic": "tab:red", "deformation": "tab:blue", "elastic": "tab:green"}
    styles = {0.8: ":", 1.8: "-", 4.0: "--"}
    fig, axes = plt.subplots(3, 3, figsize=(13, 11), sharey="row")
    for i, block in enumerate(BLOCKS):
        for j, (integration, ppt) in enumerate(SETTINGS):
            ax = axes[i, j]
            for metric in METRICS:
                for gamma in gammas:
                    c = curve(block, metric, gamma, integration, ppt)
                    if not c:
                        continue
                    name = metric
                    if metric == "deformation" and c == curve(block, "elastic", gamma,
                                                              integration, ppt):
                        continue  # identical: drawn once, as "elastic = deformation"
                    if metric == "elastic" and c == curve(block, "deformation", gamma,
                                                          integration, ppt):
                        name = "elastic = deformation"
                    s = sorted(c)
                    ax.plot(s, [c[x] for x in s], color=colours[metric],
                            ls=styles.get(gamma, "-."), lw=1.4 if metric != "elastic" else 2.2,
                            alpha=0.85 if metric != "deformation" else 0.7,
                            label=f"{name}, γ = {gamma:g}")
            ax.axhline(0.0, color="k", lw=0.8)
            ax.set_yscale("symlog", linthresh=0.1)
            ax.grid(True, which="both", alpha=0.3)
            if block == "shear":
                ax.axvline(lh_onset, color="gray", ls="-.", lw=1)
                ax.text(lh_onset, 0.3, " LH onset\n (continuum)",
                        fontsize=7, color="gray", ha="right")
                ax.set_xlabel("simple shear γ_xy")
            else:
                ax.invert_xaxis()
                ax.set_xlabel("stretch λ_z")
            ax.set_title(f"{block}, {setting_name(integration, ppt)}", fontsize=10)
            if j == 0:
                ax.set_ylabel("min eigenvalue of M⁻¹K  [G/(ρh²)]")
    axes[0, 0].legend(fontsize=7, ncol=1, loc="lower left")
    fig.suptitle("Linearised stability oracle: smallest eigenvalue of M⁻¹K at homogeneous states "
                 "(symlog, linear within ±0.1)", fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    fig.savefig(args.png, dpi=110)

    # ---- numbers for the text and the JSON line.
    iso_box = {g: thr("box", "isotropic", g) for g in gammas}
    iso_loaded = {g: thr("loaded", "isotropic", g) for g in gammas}
    iso_shear = {g: thr("shear", "isotropic", g) for g in gammas}

    def worst(metric, gamma, integration, ppt, blocks=("box", "shear")):
        """min over box lambda_z 1..0.5 (and loaded if asked) and shear gamma_xy 0..1."""
        vals = []
        for b in blocks:
            c = curve(b, metric, gamma, integration, ppt)
            if c:
                vals.append(scan_min(c, 0.0, 1.0) if b == "shear" else scan_min(c, 0.5, 1.0))
        return min(vals) if vals else float("nan")

    summary = {
        "elastic_min": {f"g{g:g}_{i}_{p}": worst("elastic", g, i, p)
                        for g in gammas for i, p in SETTINGS},
        "deformation_min": {f"g{g:g}_{i}_{p}": worst("deformation", g, i, p)
                            for g in gammas for i, p in SETTINGS},
        "loaded_elastic_min": {f"g{g:g}_{i}_{p}": worst("elastic", g, i, p, blocks=("loaded",))
                               for g in gammas for i, p in SETTINGS},
        "isotropic_box_threshold_g1.8": iso_box.get(1.8) or 0.0,
        "thresholds": {f"{b}_{m}_g{g:g}_{i}_{p}": thr(b, m, g, i, p)
                       for b in BLOCKS for m in METRICS for g in gammas for i, p in SETTINGS},
        "legendre_hadamard_onset_gamma_xy": lh_onset,
        "legendre_hadamard_min_at_gamma_xy_1": lh_one,
    }

    def t(v, fmtstr="{:.2f}"):
        return "none" if v is None else fmtstr.format(v)

    # ---- markdown.
    out = []
    out.append("# Linearised stability oracle")
    out.append("")
    out.append("Written by `validation/linear_stability.py` from `validation/linear_stability.csv` "
               "(regenerated by `validation/cases/45_linear_stability.sh`, the tool "
               "`otmsoil_linear_stability` of `tests/tools/linear_stability_table.cpp`). "
               "The smallest eigenvalue of M⁻¹K (K by central differences of the code's own "
               "nodal forces over one explicit step, reference §6.5) in units of G/(ρh²), at "
               "homogeneous states of the blocks of `tests/support/stability_block.hpp`: dry "
               "plane-strain Hencky, λ = 29 MPa, G = 7 MPa (ν = 0.40), h = 0.1 m; **box**: smooth "
               "walls all round, 4 × 10 cells, F = diag(1, λ_z); **loaded**: walls left, right and "
               "below, the top loaded by the balancing traction, 4 × 10 cells; **shear**: top and "
               "bottom fixed, sides tied, 6 × 4 cells, F = [[1, γ_xy], [0, 1]]. Negative values "
               "(a statically unstable mode) are bold. *Threshold*: the state where the smallest "
               "eigenvalue first crosses zero, scanning from the undeformed state, linearly "
               "interpolated on the CSV's steps (0.01 in λ_z, 0.05 in γ_xy). Plot: "
               "[linear_stability.png](linear_stability.png).")
    out.append("")

    # Summary paragraphs, from the numbers (qualitative words chosen by the numbers too).
    def tl(values):
        return ", ".join(f"{t(v)} (γ = {g:g})" for v, g in zip(values, gammas))

    def ts(values):
        return ", ".join(t(v) for v in values)

    def th(block, metric, integration="point", ppt=1):
        return [thr(block, metric, g, integration, ppt) for g in gammas]

    same = all(curve(b, "deformation", g, i, p) == curve(b, "elastic", g, i, p)
               for b in BLOCKS for g in gammas for i, p in SETTINGS)
    out.append("Thresholds below are listed for γ = " + ", ".join(f"{g:g}" for g in gammas) +
               "; *none*: the smallest eigenvalue stays ≥ 0 over the scanned range.")
    out.append("")
    para = ["**Isotropic metric.** With the point integration the box turns unstable below "
            f"λ_z = {tl(th('box', 'isotropic'))}, the loaded block below "
            f"{ts(th('loaded', 'isotropic'))}, the sheared layer above γ_xy = "
            f"{ts(th('shear', 'isotropic'))}."]
    para.append("The other integrations move the box's onset to "
                f"{ts(th('box', 'isotropic', 'consistent', 1))} (consistent) and "
                f"{ts(th('box', 'isotropic', 'point', 4))} (4 points per triangle), the loaded "
                f"block's to {ts(th('loaded', 'isotropic', 'consistent', 1))} and "
                f"{ts(th('loaded', 'isotropic', 'point', 4))}.")
    out.append(" ".join(para))
    out.append("")

    box_pt = th("box", "elastic")
    para = ["**Deformation-following metrics.** The deformation and elastic metrics give "
            + ("identical numbers in every row of the CSV" if same else "different numbers in some rows (see the tables)") + "."]
    para.append(f"With the point integration the box's onset is {tl(box_pt)} (isotropic: "
                f"{ts(th('box', 'isotropic'))})")
    g18 = 1.8 in gammas
    if g18 and thr("box", "elastic", 1.8) is None:
        c = curve("box", "elastic", 1.8)
        para[-1] += (f": at γ = 1.8 every eigenvalue stays positive down to λ_z = {min(c):g} "
                     f"(smallest {scan_min(c, 0.5, 1.0):.3g}), where the isotropic metric is "
                     f"negative below {t(thr('box', 'isotropic', 1.8))}")
    para[-1] += "."
    out.append(" ".join(para))
    out.append("")

    if 0.8 in gammas:
        c0 = curve("box", "elastic", 0.8)
        out.append(f"**γ = 0.8.** The smallest eigenvalue of the undeformed box is only "
                   f"{c0.get(1.0, float('nan')):.3g} (γ = 1.8: "
                   f"{curve('box', 'elastic', 1.8).get(1.0, float('nan')):.3g}), and with the "
                   "point integration every metric turns negative within the first compression step of 0.01 "
                   f"(box onset {t(thr('box', 'elastic', 0.8))}, loaded "
                   f"{t(thr('loaded', 'elastic', 0.8))}, elastic metric). 4 points per triangle "
                   f"do not change that (box {t(thr('box', 'elastic', 0.8, 'point', 4))}); the "
                   "consistent integration keeps the box "
                   + ("positive" if thr("box", "elastic", 0.8, "consistent", 1) is None else
                      f"positive to {t(thr('box', 'elastic', 0.8, 'consistent', 1))}")
                   + f" (smallest {scan_min(curve('box', 'elastic', 0.8, 'consistent', 1), 0.5, 1.0):.3g}) "
                   f"but not the loaded block (onset {t(thr('loaded', 'elastic', 0.8, 'consistent', 1))}) "
                   f"nor the layer (above γ_xy = {t(thr('shear', 'elastic', 0.8, 'consistent', 1))}).")
        out.append("")

    big = [g for g in gammas if g >= 1.8]
    rest = []
    rest.append("box, point integration: onset " +
                ", ".join(f"{t(thr('box', 'elastic', g))} (γ = {g:g})" for g in big) +
                "; consistent: " + ", ".join(t(thr("box", "elastic", g, "consistent", 1)) for g in big) +
                "; 4 points per triangle: " + ", ".join(t(thr("box", "elastic", g, "point", 4)) for g in big))
    rest.append("loaded block (the surface mode), point: " +
                ", ".join(f"{t(thr('loaded', 'elastic', g))} (γ = {g:g})" for g in big) +
                "; consistent: " + ", ".join(t(thr("loaded", "elastic", g, "consistent", 1)) for g in big) +
                "; 4 points per triangle: " + ", ".join(t(thr("loaded", "elastic", g, "point", 4)) for g in big))
    rest.append("sheared layer, point: above γ_xy = " +
                ", ".join(f"{t(thr('shear', 'elastic', g))} (γ = {g:g})" for g in big) +
                "; consistent: " + ", ".join(t(thr("shear", "elastic", g, "consistent", 1)) for g in big) +
                "; 4 points per triangle: " + ", ".join(t(thr("shear", "elastic", g, "point", 4)) for g in big))
    mins = ", ".join(f"{worst('elastic', g, i, p):.3g} ({setting_name(i, p)}, γ = {g:g})"
                     for g in big for i, p in SETTINGS)
    out.append("**What is left at γ = " + ", ".join(f"{g:g}" for g in big) +
               " (elastic metric).** " + "; ".join(rest) + ". Smallest eigenvalue over box "
               f"λ_z 1–0.5 and layer γ_xy 0–1 (the rows of `make validate`): {mins}. "
               "For comparison, the continuum: plane-strain Hencky with this material "
               f"(ν = 0.40) satisfies the Legendre-Hadamard condition in simple shear up to "
               f"γ_xy = {lh_onset:.2f} (smallest eigenvalue of the acoustic tensor over reference "
               f"normals {lh_one:.2f} G at γ_xy = 1; computed by this script); the layer's smallest "
               "eigenvalue at the largest γ_xy scanned, consistent integration: " +
               ", ".join(f"{last_finite(curve('shear', 'elastic', g, 'consistent', 1))} (γ = {g:g})"
                         for g in big) + ".")
    out.append("")
    out.append("A cell \"–\": the tool could not build the LME shape functions at that state "
               "(a material point outside the convex hull of its neighbours).")
    out.append("")
    for block in BLOCKS:
        states = TABLE_STATES[block]
        label = "γ_xy" if block == "shear" else "λ_z"
        out.append(f"## {block}")
        out.append("")
        out.append(f"| metric | γ | integration | pts/tri | " +
                   " | ".join(f"{label} {s:g}" for s in states) + " | threshold |")
        out.append("|---|---|---|---|" + "---|" * len(states) + "---|")
        for metric in METRICS:
            for gamma in gammas:
                for integration, ppt in SETTINGS:
                    c = curve(block, metric, gamma, integration, ppt)
                    if not c:
                        continue
                    cells = [fmt(c.get(round(s, 6), float("nan"))) for s in states]
                    out.append(f"| {metric} | {gamma:g} | {integration} | {ppt} | " +
                               " | ".join(cells) + f" | {fmt_threshold(block, c)} |")
        out.append("")
    with open(args.md, "w") as f:
        f.write("\n".join(out))
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
