"""Benchmark: kitesim against the fmpy FMU2Slave loop on the same FMUs.

    KITE_FMU_DIR=target/fmu .venv/bin/python tests/python/bench_masters.py [SCENARIO] [STOP] [FMPY_STOP]

Runs `kitesim run SCENARIO --stop STOP` (default msr-125 for 1000 s) and
oceankite.System (fmpy, same stepping, same parameters) for FMPY_STOP
simulated seconds (default 100 s; a Python loop is slow), and prints the
real-time factor and time per communication step of both.
"""
import json
import pathlib
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, str(pathlib.Path(__file__).parent))
from test_kitesim import KITESIM, kitesim  # noqa: E402  (puts python/ on sys.path)
from oceankite import System  # noqa: E402


def main():
    scenario = sys.argv[1] if len(sys.argv) > 1 else "msr-125"
    stop = float(sys.argv[2]) if len(sys.argv) > 2 else 1000.0
    fmpy_stop = float(sys.argv[3]) if len(sys.argv) > 3 else 100.0
    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp) / "bench"
        kitesim("run", scenario, "--stop", stop, "--out", out, "--no-plots", "--interval", 1.0)
        s = json.loads((out / "summary.json").read_text())
    t = s["timing"]
    print(f"kitesim {scenario}: {t['steps']} steps of {s['step']} s, wall {t['wall_s']:.3f} s, "
          f"{t['real_time_factor']:.0f}x real time, {t['us_per_step']:.2f} us/step, "
          f"master share {100 * t['master_share']:.2f} % (recording {100 * t.get('recording_share', 0):.2f} %), in FMUs {t['fmu_s']}")
    system = System(scenario, stop=fmpy_stop, interval=1.0)
    t0 = time.perf_counter()
    res = system.run()
    wall = time.perf_counter() - t0
    steps = round(res.end_time / s["step"])
    print(f"oceankite.System (fmpy) {scenario}: {steps} steps, wall {wall:.3f} s, {fmpy_stop / wall:.1f}x real time, "
          f"{wall * 1e6 / steps:.1f} us/step")
    print(f"kitesim is {(wall / steps) / (t['wall_s'] / t['steps']):.0f}x faster per step")


if __name__ == "__main__":
    main()
