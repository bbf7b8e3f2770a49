#!/usr/bin/python3
"""Undrained P-wave front speed (reference validation.md §2.5) from the probes of an otmsoil run
of input/wave_column.json: the times at which the pore pressure at 3 m and 9 m depth first
reaches half the undrained step q Q / (D + Q) give the front speed, compared with V_c.

usage: /usr/bin/python3 validation/wave_speed.py RUN_DIR SCENE.json OUT.png
"""
import json
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main():
    run_dir, scene_path, png = sys.argv[1:4]
    scene = json.loads(re.sub(r"//[^\n]*", "", open(scene_path).read()))
    soil, water = scene["soil"], scene["water"]
    K, G, n = soil["bulk_modulus"], soil["shear_modulus"], soil["porosity"]
    D = K + 4 * G / 3
    Q = 1 / (n / water["bulk_modulus"] + (1 - n) / soil.get("grain_bulk_modulus", 1e34))
    rho = n * water.get("density", 1000) + (1 - n) * soil["solid_density"]
    Vc = ((D + Q) / rho) ** 0.5
    q = -scene["loads"][0]["traction"][1]
    ramp = scene["loads"][0]["time_function"]["duration"]
    H = scene["geometry"]["height"]
    p_half = 0.5 * q * Q / (D + Q)

    probes = np.genfromtxt(f"{run_dir}/probes.csv", delimiter=",", names=True)
    t = probes["time"]
    arrivals = {}
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for name, depth in (("p_3m", 3.0), ("p_9m", 9.0)):
        p = probes[name]
        k = int(np.argmax(p >= p_half))
        arrivals[depth] = t[k - 1] + (p_half - p[k - 1]) / (p[k] - p[k - 1]) * (t[k] - t[k - 1])
        ax.plot(t * 1e3, p / (2 * p_half), label=f"otmsoil, depth {depth:g} m")
        ax.axvline((ramp / 2 + depth / Vc) * 1e3, color="k", ls="--", lw=0.8)
    speed = (9.0 - 3.0) / (arrivals[9.0] - arrivals[3.0])
    ax.set_xlabel("t [ms]")
    ax.set_ylabel("p / (q Q / (D + Q))")
    ax.set_title(f"Undrained P-wave: front speed {speed:.1f} m/s, V_c = {Vc:.1f} m/s "
                 f"(dashed: t_r/2 + z/V_c)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print(json.dumps({"speed": speed, "Vc": Vc, "relative_error": abs(speed / Vc - 1), "column_height": H}))


if __name__ == "__main__":
    main()
