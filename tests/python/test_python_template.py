"""The Python template (templates/python-controller/): built with the
pinned pythonfmu, it passes `kitesim check` with no warning (its units and
dependencies added by build.py), and flies the defaults system for at
least 3 laps in kitesim and in the fmpy loop (`oceankite.System`,
kitesim's stepping in Python over fmpy), to the same numbers: the same
commands for the inputs of the same instant in both masters.
"""
import csv
import json
import os
import pathlib
import subprocess
import sys

import pytest

import oceankite
from conftest import FMU_DIR, ROOT

KITESIM = pathlib.Path(os.environ.get("KITESIM_BIN", FMU_DIR.parent / "release" / "kitesim"))
TEMPLATE = ROOT / "templates" / "python-controller"
# Three laps of the template in the defaults system end by t = 260 s (the
# first starts at t = 42 s, each takes about 80 s).
STOP = 300.0


def kitesim(*args):
    return subprocess.run([str(KITESIM), *map(str, args), "--python", sys.executable],
                          capture_output=True, text=True, stdin=subprocess.DEVNULL,
                          env={**os.environ, "KITE_FMU_DIR": str(FMU_DIR)})


@pytest.fixture(scope="module")
def controller(tmp_path_factory) -> pathlib.Path:
    dest = tmp_path_factory.mktemp("python-template")
    r = subprocess.run([sys.executable, str(TEMPLATE / "build.py"), "--dest", str(dest)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    fmu = pathlib.Path(r.stdout.strip())
    assert fmu == dest / "PyTemplateController.fmu" and fmu.exists()
    return fmu


@pytest.fixture(scope="module")
def kitesim_run(controller, tmp_path_factory):
    out = tmp_path_factory.mktemp("kitesim") / "defaults"
    r = kitesim("run", "defaults", "--fmu", f"controller={controller}", "--stop", STOP,
                "--no-plots", "--out", out)
    assert r.returncode == 0, r.stdout + r.stderr
    return out


def test_check_passes_with_no_warning(controller):
    r = kitesim("check", f"controller={controller}")
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.strip().endswith("can fill the role (0 warnings)"), r.stdout


def test_flies_three_laps_in_kitesim(kitesim_run):
    summary = json.loads((kitesim_run / "summary.json").read_text())
    assert summary["status"] == "completed" and summary["end_time"] == STOP
    assert summary["warnings"] == []
    assert len(summary["lap_details"]) >= 3, summary["lap_details"]
    assert summary["mean_power_kw"] > 5.0


def test_flies_three_laps_in_the_fmpy_loop_as_in_kitesim(controller, kitesim_run):
    res = oceankite.System("defaults", controller=str(controller), stop=STOP).run()
    assert res.status == "completed" and res.end_time == pytest.approx(STOP)
    names = ["path.lap", "power", "ctrl.aileron", "ctrl.winch_speed"]
    assert res["path.lap"][-1] >= 3
    # Both at kitesim's output interval (0.1 s): the same rows.
    with open(kitesim_run / "results.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == int(STOP / 0.1) + 1 == len(res.time)
    for name in names:
        col = res[name]
        for k, row in enumerate(rows):
            assert float(row[name]) == col[k], (row["time"], name)
