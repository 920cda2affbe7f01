"""A pythonfmu controller in kitesim, with no environment tricks.

pythonfmu's binary leaves the Python C API undefined and expects its host
to have libpython loaded; kitesim (fmi-master/src/python.rs) finds the
Python given with --python (else python3 / python on PATH), loads its
shared libpython with RTLD_GLOBAL and points the embedded interpreter at
that Python's packages. The FMU is built here, at test time, from
pythonfmu_models/PyController.py with the pinned pythonfmu of this virtual
environment.
"""
import csv
import json
import math
import os
import pathlib
import subprocess
import sys
import zipfile

import pytest

from conftest import FMU_DIR

HERE = pathlib.Path(__file__).resolve().parent
KITESIM = pathlib.Path(os.environ.get("KITESIM_BIN", FMU_DIR.parent / "release" / "kitesim"))
NAN_LINE = ("FAILED at t = 1.44 s in controller: controller: output `ctrl.aileron` is NaN; "
            "not set into input `ctrl.aileron` of plant")


def kitesim(*args, env=None):
    if not KITESIM.exists():
        raise FileNotFoundError(f"{KITESIM} missing: cargo build --release -p kitesim")
    return subprocess.run([str(KITESIM), *map(str, args)], capture_output=True, text=True,
                          env={**os.environ, "KITE_FMU_DIR": str(FMU_DIR), **(env or {})})


@pytest.fixture(scope="module")
def controller(tmp_path_factory) -> pathlib.Path:
    dest = tmp_path_factory.mktemp("pythonfmu")
    subprocess.run([sys.executable, "-m", "pythonfmu", "build",
                    "-f", str(HERE / "pythonfmu_models" / "PyController.py"), "-d", str(dest)],
                   check=True, capture_output=True)
    fmu = dest / "PyController.fmu"
    assert fmu.exists()
    return fmu


def run(controller, out, *extra, env=None):
    return kitesim("run", "defaults", "--fmu", f"controller={controller}", "--stop", 5,
                   "--no-plots", "--out", out, *extra, env=env)


def test_flies_with_commands_of_the_same_instant(controller, tmp_path):
    r = run(controller, tmp_path / "out", "--python", sys.executable)
    assert r.returncode == 0, r.stdout + r.stderr
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["status"] == "completed"
    assert summary["end_time"] == pytest.approx(5.0)
    # pythonfmu declares no units: accepted, one line per pair of FMUs.
    # (The test model has no path parameters: kitesim also warns that it
    # counts no laps, a warning of its own, not of the wiring.)
    warnings = [l for l in r.stderr.splitlines()
                if l.startswith("kitesim: warning:") and "unit on one side only" in l]
    assert len(warnings) == 2, r.stderr
    assert summary["warnings"] == [w.removeprefix("kitesim: warning: ") for w in warnings]
    assert "4 connections from controller to plant with a unit on one side only" in warnings[1]
    log = (tmp_path / "out" / "log.txt").read_text().splitlines()
    assert log[:2] == [f"master [warning] {w}" for w in summary["warnings"]]
    rows = list(csv.DictReader(open(tmp_path / "out" / "results.csv")))
    assert len(rows) == 51
    # aileron = -gain * kite.p of the same row: the commands are computed
    # from this instant's inputs, bit for bit.
    for row in rows:
        assert float(row["ctrl.aileron"]) == -0.05 * float(row["kite.p"])
    assert any(float(row["kite.p"]) != 0.0 for row in rows)


def test_a_nan_command_is_blamed_on_the_controller(controller, tmp_path):
    # NaN from the step that reaches 1.435 s: the first point after is 1.44 s.
    r = run(controller, tmp_path / "out", "--python", sys.executable,
            "--set", "controller.test.nan_at=1.435")
    assert r.returncode == 1, r.stdout + r.stderr
    assert NAN_LINE in r.stdout, r.stdout
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert (summary["status"], summary["stopped_by"]) == ("error", "controller")
    assert math.isclose(summary["stopped_at"], 1.44)


def one_line_error(r, needle):
    assert r.returncode == 2, r.stdout + r.stderr
    lines = r.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("kitesim: ") and needle in lines[0], r.stderr


def test_without_a_usable_python_the_error_is_clear(controller, tmp_path):
    one_line_error(run(controller, tmp_path / "a", "--python", tmp_path / "no" / "python3"),
                   f"--python {tmp_path / 'no' / 'python3'}: no such file")
    empty = tmp_path / "empty"
    empty.mkdir()
    one_line_error(run(controller, tmp_path / "b", env={"PATH": str(empty)}),
                   "the binary embeds Python (pythonfmu): no python3 or python on PATH "
                   "(install a Python 3 with pythonfmu, or give --python PATH)")
    # A Python without pythonfmu (a fresh virtual environment) is enough:
    # `pythonfmu build` copies the package into the FMU's resources/ ...
    bare = tmp_path / "bare"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(bare)], check=True)
    r = run(controller, tmp_path / "c", "--python", bare / "bin" / "python")
    assert r.returncode == 0, r.stdout + r.stderr
    # ... and without that copy it is not.
    stripped = tmp_path / "Stripped.fmu"
    with zipfile.ZipFile(controller) as zin, zipfile.ZipFile(stripped, "w") as zout:
        for item in zin.infolist():
            if not item.filename.startswith("resources/pythonfmu/"):
                zout.writestr(item, zin.read(item.filename))
    one_line_error(run(stripped, tmp_path / "d", "--python", bare / "bin" / "python"),
                   "has no pythonfmu package, and the FMU brings none (no resources/pythonfmu/)")


def test_compare_and_study_run_it_with_the_python_given(controller, tmp_path):
    """`kitesim compare` and `kitesim study` load the libpython of
    --python, as `kitesim run` does: a missing one is the same error, and
    the PATH's Python is not used in its place."""
    missing = tmp_path / "no" / "python3"
    compare = ("compare", "defaults", "--controller", f"py={controller}", "--no-stock", "--stop", 5)
    one_line_error(kitesim(*compare, "--out", tmp_path / "c1", "--python", missing),
                   f"--python {missing}: no such file")
    r = kitesim(*compare, "--out", tmp_path / "c2", "--python", sys.executable)
    assert r.returncode == 0, r.stdout + r.stderr
    study = tmp_path / "study.toml"
    study.write_text(f'scenario = "defaults"\nstop = 5\ncontrollers = {{ py = "{controller}" }}\n')
    one_line_error(kitesim("study", study, "--out", tmp_path / "s1", "--python", missing),
                   f"--python {missing}: no such file")
    r = kitesim("study", study, "--out", tmp_path / "s2", "--python", sys.executable)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "completed" in (tmp_path / "s2" / "runs.csv").read_text()


def test_check_sees_the_python_and_the_delay_risk(controller):
    r = kitesim("check", f"controller={controller}", "--python", sys.executable)
    lines = r.stdout.splitlines()
    # The minimal controller lacks the contract's path and spool parameters.
    assert r.returncode == 2, r.stdout + r.stderr
    assert any(l.endswith("`path.a` missing: the contract's controller declares it as parameter "
                          "Real [1] (Lemniscate of Booth parameters)") for l in lines), r.stdout
    assert any("made with PythonFMU, which declares every output dependent on every input" in l
               and l.startswith("warning:") for l in lines), r.stdout
    assert not any("embeds Python" in l for l in lines), r.stdout
    r = kitesim("check", f"controller={controller}", "--python", "/nonexistent/python3")
    assert any(l.startswith(f"error: controller {controller}: the binary embeds Python (pythonfmu): "
                            "--python /nonexistent/python3: no such file") for l in r.stdout.splitlines()), r.stdout
