"""Helpers shared by validation/stability.py and validation/speed_accuracy.py: run otmsoil with
--set overrides into a scratch directory and read its summary.json, probes.csv and scene."""
import json
import os
import re
import resource
import subprocess

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def load_scene(path):
    return json.loads(re.sub(r"//[^\n]*", "", open(path).read()))


def run(otmsoil, scene, out_dir, overrides, threads=1):
    """Runs `otmsoil run scene --out out_dir --set k=v ...`; returns (exit code, summary dict
    plus "cpu_seconds").
    Exit code 3 is the stability guard (status "unstable"), reported, not raised."""
    os.makedirs(out_dir, exist_ok=True)
    cmd = [otmsoil, "run", scene, "--out", out_dir, "--threads", str(threads)]
    for key, value in overrides.items():
        cmd += ["--set", f"{key}={value if not isinstance(value, (dict, list)) else json.dumps(value)}"]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    proc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode not in (0, 3):
        raise RuntimeError(f"{' '.join(cmd)} failed ({proc.returncode}): {proc.stderr[-2000:]}")
    with open(f"{out_dir}/summary.json") as f:
        summary = json.load(f)
    # CPU seconds of the run (user + system): on a shared, loaded machine the wall time of
    # summary.json measures the load more than the code; on an idle one they agree (1 thread).
    summary["cpu_seconds"] = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return proc.returncode, summary


def probes(out_dir):
    return np.genfromtxt(f"{out_dir}/probes.csv", delimiter=",", names=True)


def write_csv(path, rows):
    """rows: list of dicts with the same keys."""
    keys = list(rows[0].keys())
    with open(path, "w") as f:
        f.write(",".join(keys) + "\n")
        for r in rows:
            f.write(",".join(f"{r[k]:.6g}" if isinstance(r[k], float) else str(r[k]) for k in keys) + "\n")


def default_binary():
    return os.path.join(ROOT, "build", "bin", "otmsoil")
