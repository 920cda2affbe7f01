"""Scenarios hold only the contract for a role; a model's tunings apply to
it alone. Every standard scenario, `kitesim table2` included, runs with a
controller that has only the contract's parameters (TemplateController,
packaged by `cargo xtask fmu`), and the stock controller still gets its
`[tuning.KiteController]` settings.
"""
import csv
import json
import os
import pathlib
import subprocess

from conftest import FMU_DIR, fmu_path

KITESIM = pathlib.Path(os.environ.get("KITESIM_BIN", FMU_DIR.parent / "release" / "kitesim"))
CONTRACT = {"path.a", "path.b", "path.mean_elevation", "path.mean_azimuth", "spool.mean_length"}


def kitesim(*args):
    r = subprocess.run([str(KITESIM), *map(str, args)], capture_output=True, text=True,
                       env={**os.environ, "KITE_FMU_DIR": str(FMU_DIR)}, stdin=subprocess.DEVNULL)
    assert r.returncode == 0, f"kitesim {args} failed ({r.returncode}): {r.stderr}"
    return r


def controller_parameters(out):
    return json.loads((out / "summary.json").read_text())["parameters"]["controller"]


def test_table2_runs_with_another_controller(tmp_path):
    template = fmu_path("TemplateController")
    # 30 s of each case: whether every case is accepted and flies, not
    # its lap statistics.
    kitesim("table2", "--fmu", f"controller={template}", "--stop", 30, "--out", tmp_path)
    with open(tmp_path / "table2.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 8, rows
    for name in ["msr-50", "adcp-50", "msr-125", "converged/msr-50"]:
        out = tmp_path / name
        summary = json.loads((out / "summary.json").read_text())
        assert summary["fmus"]["controller"]["model_identifier"] == "TemplateController"
        assert set(controller_parameters(out)) <= CONTRACT, name


def test_the_stock_controller_keeps_its_tunings(tmp_path):
    kitesim("run", "msr-50", "--stop", 1, "--no-plots", "--out", tmp_path / "paper")
    p = controller_parameters(tmp_path / "paper")
    assert p["path.alpha0"] == 0.2617993877991494  # [tuning.KiteController]
    assert p["vehicle.dynamic_pressure"] == "total"  # [paper.tuning.KiteController]
    # A --set wins over a tuning.
    kitesim("run", "msr-50", "--stop", 1, "--no-plots", "--out", tmp_path / "set",
            "--set", "controller.path.alpha0=0.2")
    assert controller_parameters(tmp_path / "set")["path.alpha0"] == 0.2
