"""Time OceanFlow's turbulence generator against pyconturb in one run.

Case (issue 3): a 10 x 10 grid (10 m spacing, y -45..45 m, z 10..100 m),
u, v, w, 600 s at 10 Hz, pyconturb's 3001 frequencies (rfft bins 0..5 Hz;
ours: the same bins, whose DC bin carries only the mean, i.e. 3000 lines),
pyconturb's exact default setting nf_chunk=1.

pyconturb is a benchmark-only dependency, never a test dependency; install
it into a separate venv (pinned in requirements.txt beside this file):

    python3 -m venv $CARGO_TARGET_DIR/pyconturb-venv
    $CARGO_TARGET_DIR/pyconturb-venv/bin/pip install -r fmu-flow/bench/requirements.txt
    cargo build --release -p fmu-flow --example grid_series
    $CARGO_TARGET_DIR/pyconturb-venv/bin/python fmu-flow/bench/pyconturb_compare.py

The Rust time includes starting the process; pyconturb's excludes importing
it. Both generate the whole box in memory.
"""
import json
import os
import pathlib
import subprocess
import sys
import time

import numpy as np
from pyconturb import gen_spat_grid, gen_turb

ROOT = pathlib.Path(__file__).resolve().parents[2]
TARGET = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
U = 1.43


def run_rust():
    exe = TARGET / "release" / "examples" / "grid_series"
    if not exe.exists():
        sys.exit(f"{exe} missing: cargo build --release -p fmu-flow --example grid_series")
    t0 = time.perf_counter()
    out = subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout
    wall = time.perf_counter() - t0
    result = json.loads(out)
    result["wall_s"] = wall
    return result


def run_pyconturb():
    y = np.linspace(-45.0, 45.0, 10)
    z = np.linspace(10.0, 100.0, 10)
    spat_df = gen_spat_grid(y, z)
    t0 = time.perf_counter()
    box = gen_turb(spat_df, T=600.0, nt=6000, u_ref=U, z_ref=55.0, seed=1, nf_chunk=1)
    wall = time.perf_counter() - t0
    u = box[[c for c in box.columns if c.startswith("u_")]].values
    return {"wall_s": wall, "shape": list(box.shape), "frequencies": 6000 // 2 + 1,
            "u_std_mean": float(u.std(axis=0).mean())}


def main():
    rust = run_rust()
    print("OceanFlow:", json.dumps(rust), flush=True)
    py = run_pyconturb()
    print("pyconturb:", json.dumps(py), flush=True)
    print(f"speed-up (pyconturb wall / OceanFlow wall incl. process start): "
          f"{py['wall_s'] / rust['wall_s']:.0f}x; "
          f"(pyconturb / OceanFlow generation only): {py['wall_s'] / rust['total_s']:.0f}x")


if __name__ == "__main__":
    main()
