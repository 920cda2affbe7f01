"""Benchmark: study throughput, in simulated seconds per wall second, of
`kitesim study` (threads in one process) and of `python -m
oceankite.study` (a LocalCluster of worker processes, each run a
`kitesim run` process), on the same study.

    KITE_FMU_DIR=target/fmu KITESIM_BIN=target/x86_64-unknown-linux-gnu/release/kitesim \\
        .venv/bin/python tests/python/bench_study.py [RUNS] [STOP]

RUNS runs (default 16) of msr-125 over seeds 1..RUNS, each STOP
simulated seconds (default 300). Every configuration starts from an
empty output directory (under $TMPDIR, removed after). Wall times are of
the whole command (plan, runs, runs.csv and figures); the Dask lines also
give the cluster's start and the runs alone.
"""
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))
from oceankite import kitesim_path  # noqa: E402


def timed(cmd, env):
    t0 = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    wall = time.perf_counter() - t0
    if r.returncode != 0:
        raise SystemExit(f"{cmd} failed ({r.returncode}): {r.stderr[-2000:]}")
    return wall, r.stdout + r.stderr


def main():
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 16
    stop = float(sys.argv[2]) if len(sys.argv) > 2 else 300.0
    kitesim = kitesim_path()
    base = pathlib.Path(tempfile.mkdtemp(prefix="bench-study-"))
    env = {**os.environ, "DASK_TEMPORARY_DIRECTORY": str(base / "dask"),
           "PYTHONPATH": os.pathsep.join([str(ROOT / "python"), os.environ.get("PYTHONPATH", "")])}
    study = base / "study.toml"
    study.write_text(f'scenario = "msr-125"\nstop = {stop}\nseeds = {list(range(1, runs + 1))}\n')
    simulated = runs * stop
    print(f"{runs} runs of msr-125, {stop:g} s each ({simulated:g} simulated s), kitesim {kitesim}")
    try:
        for threads in (1, 2):
            wall, _ = timed([kitesim, "study", str(study), "--out", str(base / f"local{threads}"),
                             "--threads", str(threads)], env)
            print(f"kitesim study --threads {threads}: {wall:.2f} s, {simulated / wall:.0f} simulated s per wall s")
        for n in (1, 2):
            wall, text = timed([sys.executable, "-m", "oceankite.study", str(study), "--out",
                                str(base / f"dask{n}"), "--scheduler", f"local:{n}"], env)
            start = float(re.search(r"ready in ([0-9.]+) s", text).group(1))
            ran = float(re.search(r"ran on the cluster in ([0-9.]+) s", text).group(1))
            print(f"oceankite.study --scheduler local:{n}: {wall:.2f} s, {simulated / wall:.0f} simulated s per wall s "
                  f"(cluster start {start:.1f} s; the runs alone {ran:.2f} s, {simulated / ran:.0f} simulated s per wall s)")
        same = (base / "local2" / "runs.csv").read_text() == (base / "dask2" / "runs.csv").read_text()
        print(f"runs.csv of kitesim study and oceankite.study identical: {same}")
    finally:
        shutil.rmtree(base, ignore_errors=True)


if __name__ == "__main__":
    main()
