#!/usr/bin/python3
"""Zienkiewicz, Chang & Bettess (1980) dynamic consolidation column (reference validation.md §2):
steady-state amplitude |p(z)|/q of a 1D column (height H, drained loaded top at z = 0, fixed
impervious base at z = H) under a harmonic total traction, for the full u-w equations, the u-p
approximation and zone-I consolidation, from the closed-form complex-amplitude solutions of §2.3
(eigen-decomposition of the first-order system with the overflow-free scaling of §2.3). numpy only.

usage: /usr/bin/python3 validation/zcb.py --self-test
           checks the three solutions against every row of the §2.4 tables (1e-5 absolute) and
           the general solver against the closed-form consolidation profile (1e-9).
       /usr/bin/python3 validation/zcb.py RUN_DIR SCENE.json OUT.png [CASE]
           fits the numerical amplitudes of the pore-pressure probes of an otmsoil run
           (least-squares a + b sin(wt) + c cos(wt) over the last 3 periods), interpolates them
           linearly in depth to the §2.4 table depths, compares with the u-w solution there,
           plots all four, and prints one JSON line of errors (also point by point, and for
           the cell averages of the two points of each cell against u-w at the cell centre).
       /usr/bin/python3 validation/zcb.py --refine SCENE.json SPACING OUT.json
           writes SCENE.json with node spacing SPACING (column two cells wide) and a probe at
           every material point of its first cell column (for the resolved P3 run).

The scenes input/zcb_p*.json probe at every material point of the first cell column: the
rectangle mesher puts the two points of a cell at 1/3 and 2/3 of its height (triangle
barycentres), and the pore pressures of the two zigzag by a few per cent of q near the
drained top. With the default probe sampling ("interpolate", input/README.md) the probes read
a moving-least-squares fit over the points around them, which averages the zigzag out; with
"sample": "nearest" they read the points themselves (validation/probe_sampling.py compares).
"""
import json
import math
import re
import sys

import numpy as np

G_STANDARD = 9.81  # the code's g in drag = rho_w g / k_hyd (reference §0.2)


class Column:
    """Material and load frequency of a ZCB column; k_hyd in m/s, rho the mixture density."""

    def __init__(self, D, Q, rho, rho_w, n, k_hyd, omega, H):
        self.D, self.Q, self.rho, self.rho_w, self.n = D, Q, rho, rho_w, n
        self.kz = k_hyd / (rho_w * G_STANDARD)
        self.omega, self.H = omega, H

    @staticmethod
    def zcb(k_hyd, omega, H=10.0):
        """The §2.2 material: G = 312.5 MPa, nu = 0.2, n = 0.333, K_w = 1e4 MPa, rho = 3003."""
        G, nu, n, Kw = 312.5e6, 0.2, 0.333, 1e10
        D = 2 * G * (1 - nu) / (1 - 2 * nu)
        return Column(D, Kw / n, 3003.0, 1000.0, n, k_hyd, omega, H)


def _solve_first_order(M, bc_rows, bc_rhs, H, z):
    """X' = M X on [0, H]; X = sum_j c_j r_j exp(lambda_j (z - z_j)), z_j = H if Re lambda_j > 0
    else 0 (no overflow). bc_rows: list of (z_bc, row vector over X); returns X at z (4 x len z)."""
    lam, R = np.linalg.eig(M)
    zj = np.where(lam.real > 0, H, 0.0)
    A = np.zeros((4, 4), complex)
    for i, (zb, row) in enumerate(bc_rows):
        A[i] = row @ (R * np.exp(lam * (zb - zj)))
    c = np.linalg.solve(A, np.asarray(bc_rhs, complex))
    z = np.atleast_1d(z)
    return R @ (c[:, None] * np.exp(np.outer(lam, np.ones_like(z)) * (z[None, :] - zj[:, None])))


def pressure_uw(col, z, q=1.0):
    """Full u-w: A Y'' + B Y = 0, Y = [U, W], P = -Q (U' + W')."""
    D, Q, w = col.D, col.Q, col.omega
    A = np.array([[D + Q, Q], [Q, Q]], complex)
    B = w**2 * np.array([[col.rho, col.rho_w], [col.rho_w, col.rho_w / col.n]], complex)
    B[1, 1] -= 1j * w / col.kz
    M = np.zeros((4, 4), complex)
    M[0:2, 2:4] = np.eye(2)
    M[2:4, 0:2] = -np.linalg.solve(A, B)
    rows = [
        (0.0, np.array([0, 0, D + Q, Q])),  # total traction
        (0.0, np.array([0, 0, 1, 1])),  # p = 0 (drained top)
        (col.H, np.array([1, 0, 0, 0])),  # U = 0
        (col.H, np.array([0, 1, 0, 0])),  # W = 0 (impervious base)
    ]
    X = _solve_first_order(M, rows, [-q, 0, 0, 0], col.H, z)
    return -Q * (X[2] + X[3])


def pressure_up(col, z, q=1.0):
    """u-p: D U'' - P' + w^2 rho U = 0, P'' = w^2 rho_w U' + (i w / k_Z)(U' + P/Q); X = [U, P, U', P']."""
    D, Q, w = col.D, col.Q, col.omega
    M = np.zeros((4, 4), complex)
    M[0, 2] = M[1, 3] = 1
    M[2, 0], M[2, 3] = -(w**2) * col.rho / D, 1 / D
    M[3, 2] = w**2 * col.rho_w + 1j * w / col.kz
    M[3, 1] = 1j * w / (col.kz * Q)
    rows = [
        (0.0, np.array([0, -1, D, 0])),  # D U' - P = -q
        (0.0, np.array([0, 1, 0, 0])),  # P = 0
        (col.H, np.array([1, 0, 0, 0])),  # U = 0
        (col.H, np.array([0, 0, 0, 1])),  # P' = 0 (no flow)
    ]
    X = _solve_first_order(M, rows, [-q, 0, 0, 0], col.H, z)
    return X[1]


def _consolidation_matrix_solution(col, z, q=1.0):
    """Zone I by the general solver (rho = rho_w = 0 in the u-p system), to check the closed form."""
    inertia_free = Column(col.D, col.Q, 0.0, 1.0, col.n, 1.0, col.omega, col.H)
    inertia_free.rho_w, inertia_free.kz = 0.0, col.kz
    return pressure_up(inertia_free, z, q)


def pressure_consolidation(col, z, q=1.0):
    """Zone I: P/q = Q/(D+Q) [1 - cosh(kappa (H - z)) / cosh(kappa H)], kappa^2 = i w (1/D + 1/Q) / k_Z,
    the cosh ratio written with decaying exponentials."""
    D, Q, H = col.D, col.Q, col.H
    kappa = np.sqrt(1j * col.omega * (1 / D + 1 / Q) / col.kz)
    if kappa.real < 0:
        kappa = -kappa
    z = np.asarray(z, float)
    ratio = (np.exp(-kappa * z) + np.exp(-kappa * (2 * H - z))) / (1 + np.exp(-2 * kappa * H))
    return q * Q / (D + Q) * (1 - ratio)


# §2.4 reference amplitudes |p|/q, rows u-w, u-p, consolidation (P3: u-w = u-p only).
CASES = {
    "P1": dict(k=3.22e-2, omega=10.14),
    "P2": dict(k=3.22e-4, omega=10.14),
    "P3": dict(k=3.22e-6, omega=10.14),
    "P4": dict(k=3.22e-2, omega=101.4),
}
DEPTHS = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
TABLES = {
    "P1": (DEPTHS, {
        "uw": [0.035509, 0.067320, 0.095420, 0.119798, 0.140443, 0.157347, 0.170502, 0.179902, 0.185544, 0.187425],
        "up": [0.035137, 0.066589, 0.094354, 0.118426, 0.138802, 0.155478, 0.168451, 0.177720, 0.183281, 0.185135],
        "consolidation": [0.034822, 0.065969, 0.093446, 0.117256, 0.137399, 0.153878, 0.166694, 0.175847, 0.181339, 0.183170]}),
    "P2": (DEPTHS, {
        "uw": [0.483105, 0.777379, 0.940356, 1.016372, 1.039156, 1.033482, 1.016459, 0.998834, 0.986510, 0.982161],
        "up": [0.483074, 0.777296, 0.940237, 1.016244, 1.039044, 1.033403, 1.016417, 0.998825, 0.986524, 0.982182],
        "consolidation": [0.482968, 0.777060, 0.939889, 1.015819, 1.038577, 1.032920, 1.015935, 0.998350, 0.986054, 0.981715]}),
    "P3": ([0.1, 0.2, 0.3, 0.5, 0.7, 1.0], {
        "uw": [0.977379, 0.973295, 0.973246, 0.973364, 0.973442, 0.973486],
        "up": [0.977379, 0.973295, 0.973246, 0.973364, 0.973442, 0.973486]}),
    "P4": (DEPTHS, {
        "uw": [0.183655, 0.369377, 0.553411, 0.730612, 0.894993, 1.040293, 1.160533, 1.250506, 1.306188, 1.325038],
        "up": [0.228714, 0.442715, 0.639802, 0.817527, 0.973357, 1.104825, 1.209684, 1.286037, 1.332447, 1.348019],
        "consolidation": [0.200242, 0.375032, 0.526024, 0.654566, 0.761741, 0.848395, 0.915177, 0.962560, 0.990866, 1.000280]}),
}
SOLVERS = {"uw": pressure_uw, "up": pressure_up, "consolidation": pressure_consolidation}


def self_test():
    worst = 0.0
    failures = []
    for name, (depths, rows) in TABLES.items():
        col = Column.zcb(CASES[name]["k"], CASES[name]["omega"])
        z = np.array(depths) * col.H
        for kind, ref in rows.items():
            err = np.max(np.abs(np.abs(SOLVERS[kind](col, z)) - np.array(ref)))
            worst = max(worst, err)
            print(f"{name} {kind:13s} max |table - computed| = {err:.2e}")
            if not err <= 1e-5:
                failures.append(f"{name} {kind}: {err:.3e}")
        general = _consolidation_matrix_solution(col, z)
        err = np.max(np.abs(general - pressure_consolidation(col, z)))
        print(f"{name} consolidation closed form vs general solver = {err:.2e}")
        if not err <= 1e-9:
            failures.append(f"{name} closed form: {err:.3e}")
    if failures:
        print("FAIL: " + "; ".join(failures))
        return 1
    print(f"zcb self-test passed (worst table deviation {worst:.2e} <= 1e-5)")
    return 0


# ---- comparison with an otmsoil run --------------------------------------------------------


def load_scene(path):
    return json.loads(re.sub(r"//[^\n]*", "", open(path).read()))


def column_from_scene(scene):
    soil, water = scene["soil"], scene["water"]
    G = soil["shear_modulus"]
    if "lame_lambda" in soil:
        lam = soil["lame_lambda"]
    elif "poisson_ratio" in soil:
        lam = 2 * G * soil["poisson_ratio"] / (1 - 2 * soil["poisson_ratio"])
    else:
        lam = soil["bulk_modulus"] - 2 * G / 3
    n, rho_w = soil["porosity"], water.get("density", 1000.0)
    rho = n * rho_w + (1 - n) * soil["solid_density"]
    f = scene["loads"][0]["time_function"]["frequency"]
    H = scene["geometry"]["height"]
    return Column(lam + 2 * G, water["bulk_modulus"] / n, rho, rho_w, n, water["permeability"], 2 * math.pi * f, H)


def column_points(spacing, width, height):
    """Material points (barycentres) of the rectangle mesher in the first cell column, by depth."""
    pts = []
    for j in range(round(height / spacing)):
        # cell (0, j): diagonal bottom-left to top-right when j is even (geometry.cpp)
        offsets = [(2 / 3, 1 / 3), (1 / 3, 2 / 3)] if j % 2 == 0 else [(1 / 3, 1 / 3), (2 / 3, 2 / 3)]
        pts += [(bx * spacing, (j + by) * spacing) for bx, by in offsets]
    return sorted(pts, key=lambda p: -p[1])


def probes_for(spacing, width, height):
    return [{"name": f"p{i:03d}", "field": "pore_pressure", "point": [round(x, 9), round(y, 9)]}
            for i, (x, y) in enumerate(column_points(spacing, width, height))]


def write_scene(scene, comment, path):
    """The scene as JSON with one line per probe."""
    probes = scene["output"].pop("probes")
    text = json.dumps(scene, indent=2)
    lines = ",\n".join("      " + json.dumps(p) for p in probes)
    text = text.rstrip()[:-1].rstrip()[:-1].rstrip() + ',\n    "probes": [\n' + lines + "\n    ]\n  }\n}\n"
    scene["output"]["probes"] = probes
    with open(path, "w") as out:
        out.write(comment + text)


def refine(scene_path, spacing, out_path):
    scene = load_scene(scene_path)
    g = scene["geometry"]
    g["spacing"], g["width"] = spacing, 2 * spacing
    scene["output"]["probes"] = probes_for(spacing, g["width"], g["height"])
    comment = "".join(l + "\n" for l in open(scene_path).read().splitlines() if l.startswith("//"))
    write_scene(scene, comment + f"// Refined by validation/zcb.py --refine to h = {spacing} m.\n", out_path)


def fit_amplitudes(t, values, omega, periods=3.0):
    """|complex amplitude| of a + b sin(wt) + c cos(wt), least squares over the last `periods`."""
    mask = t >= t[-1] - periods * 2 * math.pi / omega
    basis = np.column_stack([np.ones(mask.sum()), np.sin(omega * t[mask]), np.cos(omega * t[mask])])
    coef, *_ = np.linalg.lstsq(basis, values[mask], rcond=None)
    return np.hypot(coef[1], coef[2])


def compare_run(run_dir, scene_path, png, case):
    scene = load_scene(scene_path)
    col = column_from_scene(scene)
    q = abs(scene["loads"][0]["traction"][1])
    top = scene["geometry"].get("origin", [0, 0])[1] + col.H
    probes = [p for p in scene["output"]["probes"] if p["field"] == "pore_pressure"]
    data = np.genfromtxt(f"{run_dir}/probes.csv", delimiter=",", names=True)
    t = data["t"] if "t" in data.dtype.names else data[data.dtype.names[0]]
    depth = np.array([top - p["point"][1] for p in probes])
    amp = np.array([fit_amplitudes(t, data[p["name"]], col.omega) for p in probes]) / q
    order = np.argsort(depth)
    depth, amp = depth[order], amp[order]
    zeta_points = depth / col.H
    # at the §2.4 table depths: linear interpolation of the point amplitudes (clamped at the ends)
    zeta = np.array(TABLES[case][0] if case in TABLES else DEPTHS)
    num = np.interp(zeta, zeta_points, amp)
    ref = np.abs(pressure_uw(col, zeta * col.H))
    up = np.abs(pressure_up(col, zeta * col.H))
    err = np.abs(num - ref)
    pointwise = np.abs(amp - np.abs(pressure_uw(col, depth)))
    # cell averages (the two points of each cell of the first column) against u-w at the cell
    # centre depth: free of the point-to-point zigzag, and they resolve the P3 boundary layer
    h = scene["geometry"]["spacing"]
    cell = np.floor(depth / h + 1e-9).astype(int)
    cells = np.unique(cell)
    cell_amp = np.array([amp[cell == c].mean() for c in cells])
    cell_depth = (cells + 0.5) * h
    cell_err = np.abs(cell_amp - np.abs(pressure_uw(col, cell_depth)))
    below = zeta >= 0.2 - 1e-9
    band = below & (zeta <= 0.5 + 1e-9)
    result = {"case": case, "max_error": float(err.max()), "max_error_below_0.2": float(err[below].max()),
              # > 0 where the run is nearer u-p than u-w somewhere in z/H = 0.2-0.5
              "nearer_up_than_uw_0.2_0.5": float(np.max(err[band] - np.abs(num - up)[band])),
              "pointwise_max_error": float(pointwise.max()),
              "pointwise_max_error_below_0.2": float(pointwise[zeta_points >= 0.2].max()),
              "cell_average_max_error": float(cell_err.max()),
              "errors": {f"{z:.1f}": round(float(e), 5) for z, e in zip(zeta, err)}}
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    zz = np.linspace(0, col.H, 801)
    fig, ax = plt.subplots(figsize=(4.5, 6))
    ax.plot(np.abs(pressure_uw(col, zz)), zz / col.H, "k-", label="u-w (analytic)")
    ax.plot(np.abs(pressure_up(col, zz)), zz / col.H, "b--", label="u-p (analytic)")
    ax.plot(np.abs(pressure_consolidation(col, zz)), zz / col.H, "g:", label="consolidation")
    ax.plot(amp, zeta_points, "r.", ms=3, label="otmsoil (material points)")
    ax.plot(cell_amp, cell_depth / col.H, "m-", lw=0.8, label="otmsoil, cell averages")
    ax.plot(num, zeta, "rs", mfc="none", ms=6, label="otmsoil at table depths")
    ax.invert_yaxis()
    ax.set_xlabel("|p| / q")
    ax.set_ylabel("z / H (from the loaded top)")
    ax.set_title(f"ZCB {case}: max error {err.max():.2g} q at the table depths\n"
                 f"({cell_err.max():.2g} q cell averages, {pointwise.max():.2g} q point by point)",
                 fontsize=9)
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    if len(sys.argv) == 2 and sys.argv[1] == "--self-test":
        sys.exit(self_test())
    if len(sys.argv) == 5 and sys.argv[1] == "--refine":
        refine(sys.argv[2], float(sys.argv[3]), sys.argv[4])
        sys.exit(0)
    if len(sys.argv) in (4, 5):
        sys.exit(compare_run(*sys.argv[1:4], sys.argv[4] if len(sys.argv) == 5 else "ZCB"))
    print(__doc__)
    sys.exit(2)
