#!/usr/bin/python3
"""Large-strain consolidation oracles (reference validation.md §3) and the comparison plot.

§3.1: exact final oedometric equilibrium of the neo-Hookean skeleton with compaction point
(§7.2): sigma_zz = [G(l^2 - 1) + f(l)] / l = -q, f(J) = lambda n0 J (J - 1)/(J - 1 + n0).
§3.2: finite-strain consolidation (Xie & Leo type; sigma' = ln(J)/m_v in Cauchy stress,
k = k0 J^2, incompressible constituents): r = J obeys dr/dt = c_v0 d2r/da2 exactly, so
u/q = ln[1 + (e^{m_v q} - 1) Phi(a/H, T_v)] / (m_v q), s = H (1 - e^{-m_v q}) U(T_v). Because
the equation for r is linear, a ramped load q(t) is superposed exactly (Duhamel):
r = 1 + int dr_top(t') [1 - Phi(zeta, T - T')], r_top = exp(-m_v q(t)).
Small strain (§1): Terzaghi with c_v = k D / gamma_w, settlement q H / D.

usage: /usr/bin/python3 validation/large_strain.py --self-test
       /usr/bin/python3 validation/large_strain.py RUN_DIR SCENE.json TRANSIENT_RUN_DIR \
           TRANSIENT_SCENE.json MVQ OUT.png
The second form reads an otmsoil run of input/large_strain_consolidation.json and one of
input/large_strain_transient.json run with the load q = MVQ * D, prints one JSON line of errors
against §3.1 and §3.2 and writes the plot (settlement against time with the §3.1 final value and
the small-strain answer; §3.2 isochrones and settlement against the run and the small-strain
answer).
"""
import json
import math
import sys

import numpy as np

from otm_runs import load_scene
from vtu_frames import last_frame, read_frames, read_points

GAMMA_W = 1000 * 9.81


def terzaghi_pressure(zeta, Tv, terms=400):
    """Phi = p / p0 at zeta = z / H from the drained top (§1)."""
    zeta = np.atleast_1d(np.asarray(zeta, dtype=float))
    if Tv <= 0:
        return np.where(zeta > 0, 1.0, 0.0)
    M = (2 * np.arange(terms) + 1) * math.pi / 2
    return np.sum(2 / M[:, None] * np.sin(np.outer(M, zeta)) * np.exp(-(M**2) * Tv)[:, None], axis=0)


def terzaghi_degree(Tv, terms=400):
    if Tv <= 0:
        return 0.0
    M = (2 * np.arange(terms) + 1) * math.pi / 2
    return float(1 - np.sum(2 / M**2 * np.exp(-(M**2) * Tv)))


# ---- §3.1 -------------------------------------------------------------------------------------
def neo_hookean_oedometric(q, lam=29e6, G=7e6, n0=0.42):
    """(lambda_z, s/H, Cauchy sigma_xx, final porosity) at total vertical stress -q."""
    f = lambda J: lam * n0 * J * (J - 1) / (J - 1 + n0)
    szz = lambda l: (G * (l * l - 1) + f(l)) / l
    lo, hi = 1 - n0 + 1e-14, 1.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if szz(mid) < -q:
            lo = mid
        else:
            hi = mid
    l = 0.5 * (lo + hi)
    return l, 1 - l, f(l) / l, 1 - (1 - n0) / l


# ---- §3.2 -------------------------------------------------------------------------------------
def xie_leo_pressure(zeta, Tv, mvq):
    """u / q for a step load."""
    phi = terzaghi_pressure(zeta, Tv)
    if mvq < 1e-12:
        return phi
    return np.log1p(np.expm1(mvq) * phi) / mvq


def xie_leo_settlement(Tv, mvq):
    """s / H for a step load."""
    return -math.expm1(-mvq) * terzaghi_degree(Tv)


def half_cosine(t, tr):
    return np.where(t < tr, 0.5 * (1 - np.cos(np.pi * np.minimum(t, tr) / tr)), 1.0)


def xie_leo_ramped(zeta, t, q, mv, cv, H, tr, samples=400):
    """(u(zeta, t) [Pa], s(t) [m]) for q(t) = q * half_cosine(t, tr), by Duhamel superposition."""
    zeta = np.atleast_1d(np.asarray(zeta, dtype=float))
    edges = np.linspace(0, min(t, tr), samples + 1)
    r = np.ones_like(zeta)
    s = 0.0
    r_top = np.exp(-mv * q * half_cosine(edges, tr))
    for i in range(samples):  # midpoint rule on each increment of r_top
        dr = r_top[i + 1] - r_top[i]
        Tv = cv * (t - 0.5 * (edges[i] + edges[i + 1])) / H**2
        r += dr * (1 - terzaghi_pressure(zeta, Tv))
        s += -dr * H * terzaghi_degree(Tv)
    load = q * float(half_cosine(np.array([t]), tr)[0])
    return load + np.log(r) / mv, s


def small_strain_ramped(t, q, D, cv, H, tr, samples=200):
    """Small-strain (Terzaghi) settlement [m] under q(t) = q * half_cosine(t, tr), superposed."""
    edges = np.linspace(0, min(t, tr), samples + 1)
    load = q * half_cosine(edges, tr)
    mid = 0.5 * (edges[1:] + edges[:-1])
    return float(sum(dq * H / D * terzaghi_degree(cv * (t - m) / H**2) for dq, m in zip(np.diff(load), mid)))


# ---- self-test -------------------------------------------------------------------------------
def self_test():
    failures = []

    def check(name, value, expected, tol):
        ok = abs(value - expected) <= tol
        print(f"{'ok  ' if ok else 'FAIL'} {name}: {value:.6f} (reference {expected:.6f})")
        if not ok:
            failures.append(name)

    table = {0.1e6: (0.997684, 0.002316, -0.067538, 0.418654),
             1e6: (0.977673, 0.022327, -0.683847, 0.406754),
             5e6: (0.904378, 0.095622, -3.590512, 0.358675),
             10e6: (0.839447, 0.160553, -7.537309, 0.309069),
             20e6: (0.760740, 0.239260, -16.123616, 0.237585),
             50e6: (0.670643, 0.329357, -44.256758, 0.135158)}
    for q, ref in table.items():
        l, s, sxx, n = neo_hookean_oedometric(q)
        check(f"§3.1 q = {q / 1e6:g} MPa lambda_z", l, ref[0], 1.5e-6)
        check(f"§3.1 q = {q / 1e6:g} MPa s/H", s, ref[1], 1.5e-6)
        check(f"§3.1 q = {q / 1e6:g} MPa sigma_xx [MPa]", sxx / 1e6, ref[2], 1.5e-6 * abs(ref[2]) + 1e-6)
        check(f"§3.1 q = {q / 1e6:g} MPa n", n, ref[3], 1.5e-6)
    values = {0.0: (0.423759, 0.735651, 0.949305), 0.5: (0.485738, 0.780341, 0.959703),
              1.0: (0.547044, 0.817158, 0.967430), 2.0: (0.655168, 0.870243, 0.977588)}
    for mvq, ref in values.items():
        u = xie_leo_pressure([0.25, 0.5, 1.0], 0.1, mvq)
        for z, got, want in zip((0.25, 0.5, 1.0), u, ref):
            check(f"§3.2 m_v q = {mvq:g} u/q at T_v = 0.1, zeta = {z:g}", got, want, 1.5e-6)
    check("§1 U(0.2)", terzaghi_degree(0.2), 0.504088, 1e-6)
    # Duhamel with a ramp short against the consolidation time tends to the step solution
    # (time origin shifted by t_r / 2).
    H, D, k0, q = 1.0, 43e6, 2e-3, 43e6
    mv, cv = 1 / D, k0 * D / GAMMA_W
    tr = 1e-4
    t = 0.1 * H**2 / cv + tr / 2
    u, s = xie_leo_ramped([0.25, 0.5, 1.0], t, q, mv, cv, H, tr)
    for z, got, want in zip((0.25, 0.5, 1.0), u / q, values[1.0]):
        check(f"ramped load -> step, u/q at zeta = {z:g}", got, want, 2e-4)
    check("ramped load -> step, s/H", s / H, xie_leo_settlement(0.1, 1.0), 2e-4)
    # Settlement = integral of (1 - J) over the Lagrangian depth.
    zeta = np.linspace(0, 1, 20001)
    r = np.exp(-1.0) * (1 + math.expm1(1.0) * terzaghi_pressure(zeta, 0.3))
    check("s/H = integral (1 - J) dzeta", float(np.trapz(1 - r, zeta)), xie_leo_settlement(0.3, 1.0), 1e-6)
    print("self-test:", "FAILED " + ", ".join(failures) if failures else "all passed")
    return 1 if failures else 0


# ---- run analysis and plot -------------------------------------------------------------------
def analyse(run_dir, scene_path, transient_run, transient_path, mvq, png):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    scene = load_scene(scene_path)
    soil, water = scene["soil"], scene["water"]
    lam, G, n0, k = soil["lame_lambda"], soil["shear_modulus"], soil["porosity"], water["permeability"]
    D = lam + 2 * G
    H = scene["geometry"]["height"]
    q = -scene["loads"][0]["traction"][1]
    tr = scene["loads"][0]["time_function"]["duration"]
    l, s_ref, sxx_ref, n_ref = neo_hookean_oedometric(q, lam, G, n0)
    s_ref *= H

    probes = np.genfromtxt(f"{run_dir}/probes.csv", delimiter=",", names=True)
    t, settlement = probes["time"], -probes["top_y"]
    _, frame = last_frame(run_dir)
    total_xx = frame["effective_stress"][:, 0] - frame["pore_pressure"]
    result = {
        "settlement_error": abs(settlement[-1] / s_ref - 1),
        "sigma_xx_error": float(np.max(np.abs(total_xx / sxx_ref - 1))),
        "porosity_error": float(np.max(np.abs(frame["porosity"] - n_ref))),
        "pore_pressure_over_q": float(np.max(np.abs(frame["pore_pressure"])) / q),
        "min_J": float(np.min(frame["J"])),
        "compaction_J": 1 - n0,
        "small_strain_settlement_over_H": q / D,
    }

    fig, axes = plt.subplots(1, 3, figsize=(16, 5))
    ax = axes[0]
    cv = k * D / GAMMA_W  # small strain, incompressible fluid
    t_line = np.linspace(0, t[-1], 400)
    small = [small_strain_ramped(x, q, D, cv, H, tr) for x in t_line]
    ax.plot(t * 1e3, settlement / H, "-", lw=1, label="otmsoil, neo-Hookean (seed)")
    ax.axhline(s_ref / H, color="k", ls="--", label=f"§3.1 exact final {s_ref / H:.4f}")
    ax.plot(t_line * 1e3, np.array(small) / H, "r:", label="small strain: Terzaghi (c_v from D), s_inf = qH/D")
    ax.set_xscale("log")
    ax.set_xlim(1, t[-1] * 1e3)
    ax.set_xlabel("t [ms]")
    ax.set_ylabel("settlement / H")
    ax.set_title(f"seed column, q = {q / 1e6:g} MPa: error {result['settlement_error']:.1e}")
    ax.legend(fontsize=8)

    tscene = load_scene(transient_path)
    Dt = tscene["soil"]["lame_lambda"] + 2 * tscene["soil"]["shear_modulus"]
    mvq = float(mvq)
    qt, mv = mvq * Dt, 1 / Dt
    Ht = tscene["geometry"]["height"]
    cv0 = tscene["water"]["permeability"] * Dt / GAMMA_W
    trt = tscene["loads"][0]["time_function"]["duration"]
    s_inf = Ht * -math.expm1(-mvq)
    frames = read_frames(transient_run)
    ax = axes[1]
    zeta_line = np.linspace(0, 1, 200)
    pressure_errors, settlement_errors = {}, {}
    for i, Tv in enumerate((0.05, 0.1, 0.2, 0.5, 1.0)):
        t_target = trt / 2 + Tv * Ht**2 / cv0
        tf, path = min(frames, key=lambda f: abs(f[0] - t_target))
        xyz, fields = read_points(path)
        zeta = (Ht - (xyz[:, 1] - fields["displacement"][:, 1])) / Ht
        u_ref, _ = xie_leo_ramped(zeta, tf, qt, mv, cv0, Ht, trt)
        p = fields["pore_pressure"]
        pressure_errors[f"{Tv:g}"] = float(np.max(np.abs(p - u_ref)) / qt)
        u_line, _ = xie_leo_ramped(zeta_line, tf, qt, mv, cv0, Ht, trt)
        Tv_eff = cv0 * (tf - trt / 2) / Ht**2
        ax.plot(u_line / qt, zeta_line, "-", color=f"C{i}", lw=1)
        ax.plot(terzaghi_pressure(zeta_line, Tv_eff), zeta_line, ":", color=f"C{i}", lw=1)
        order = np.argsort(zeta)
        ax.plot(p[order] / qt, zeta[order], ".", color=f"C{i}", ms=3, label=f"otmsoil, T_v = {Tv_eff:.3f}")
    ax.invert_yaxis()
    ax.set_xlabel("u / q")
    ax.set_ylabel("a / H (Lagrangian, from the drained top)")
    ax.set_title(f"isochrones, m_v q = {mvq:g}: §3.2 (solid), small strain (dotted)", fontsize=10)
    ax.legend(fontsize=8)

    ax = axes[2]
    probes_t = np.genfromtxt(f"{transient_run}/probes.csv", delimiter=",", names=True)
    tt, st = probes_t["time"], -probes_t["top_y"]
    pick = slice(None, None, max(1, len(tt) // 300))
    s_ref_t = np.array([xie_leo_ramped([0.5], x, qt, mv, cv0, Ht, trt)[1] for x in tt[pick]])
    mask = tt[pick] > trt
    settlement_errors = float(np.max(np.abs(st[pick][mask] - s_ref_t[mask])) / s_inf)
    T_axis = cv0 * (tt[pick] - trt / 2) / Ht**2
    ax.semilogx(T_axis[mask], st[pick][mask] / Ht, "-", label="otmsoil (hencky_cauchy, k = k0 J^2)")
    ax.semilogx(T_axis[mask], s_ref_t[mask] / Ht, "k--", label="§3.2 large strain")
    small_t = [small_strain_ramped(x, qt, Dt, cv0, Ht, trt) for x in tt[pick][mask]]
    ax.semilogx(T_axis[mask], np.array(small_t) / Ht, "r:", label="small strain, s_inf = qH/D")
    ax.set_xlabel("T_v = c_v0 (t - t_r/2) / H^2")
    ax.set_ylabel("settlement / H")
    ax.set_title(f"transient, m_v q = {mvq:g}: max |s - s_ref| / s_inf = {settlement_errors:.4f}", fontsize=10)
    ax.legend(fontsize=8)
    result["transient_pressure_error"] = pressure_errors
    result["transient_settlement_error"] = settlement_errors
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print(json.dumps(result))


if __name__ == "__main__":
    if sys.argv[1:] == ["--self-test"]:
        sys.exit(self_test())
    analyse(*sys.argv[1:7])
