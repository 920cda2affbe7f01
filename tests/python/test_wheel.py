"""The wheel of `cargo xtask wheel`, installed in a fresh virtual
environment and used from another folder, with none of the checkout's
environment: `kitesim list`, `kitesim run defaults`, `oceankite.fmu_path`
with fmpy, `oceankite.System` and `python -m oceankite.study` all work,
and what they run is the wheel's (binary, FMUs, scenarios).

`cargo xtask test` builds the wheel and sets OCEANKITE_WHEEL; otherwise
the one in target/wheels is used (a missing wheel fails the test). pip
takes the [dask] extra's and fmpy's packages from its cache or PyPI, at
the versions pinned in requirements.txt.
"""
import json
import os
import pathlib
import subprocess
import sys
import textwrap

import pytest

from conftest import ROOT

REQUIREMENTS = ROOT / "tests" / "python" / "requirements.txt"


def wheel_path():
    env = os.environ.get("OCEANKITE_WHEEL")
    if env:
        return pathlib.Path(env)
    found = sorted((ROOT / "target" / "wheels").glob("oceankite-*-py3-none-manylinux2014_x86_64.whl"))
    if not found:
        raise FileNotFoundError("no wheel in target/wheels: run `cargo xtask wheel`")
    return found[-1]


def clean_env(venv):
    """This machine's environment without the checkout's variables, with
    the venv's bin first on PATH."""
    env = {k: v for k, v in os.environ.items()
           if k not in ("KITE_FMU_DIR", "KITESIM_BIN", "KITESIM_SCENARIOS", "PYTHONPATH",
                        "CARGO_TARGET_DIR", "VIRTUAL_ENV", "OCEANKITE_WHEEL")}
    env["PATH"] = f"{venv / 'bin'}{os.pathsep}{env.get('PATH', '')}"
    return env


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    whl = wheel_path()
    assert whl.is_file(), f"{whl} missing: run `cargo xtask wheel`"
    base = tmp_path_factory.mktemp("wheel")
    venv = base / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    env = clean_env(venv)
    r = subprocess.run([str(venv / "bin" / "python"), "-m", "pip", "install", "--quiet",
                        "--disable-pip-version-check", f"{whl}[dask]", "-c", str(REQUIREMENTS)],
                       capture_output=True, text=True, env=env, timeout=900)
    assert r.returncode == 0, r.stderr[-3000:]
    elsewhere = base / "elsewhere"
    elsewhere.mkdir()
    return venv, env, elsewhere


def run(args, venv, env, cwd, timeout=300):
    r = subprocess.run(args, capture_output=True, text=True, env=env, cwd=cwd, timeout=timeout)
    assert r.returncode == 0, (args, r.returncode, r.stdout[-2000:], r.stderr[-2000:])
    return r


def site_packages(venv):
    (sp,) = (venv / "lib").glob("python3*/site-packages")
    return sp


def test_kitesim_list_and_run_defaults_use_the_wheels_files(installed):
    venv, env, cwd = installed
    pkg = site_packages(venv) / "oceankite"
    r = run(["kitesim", "list"], venv, env, cwd)
    names = [line.split()[0] for line in r.stdout.splitlines()]
    assert names == sorted(p.stem for p in (ROOT / "scenarios").glob("*.toml"))
    assert "invalid" not in r.stdout
    r = run(["kitesim", "run", "defaults"], venv, env, cwd)
    summary = json.loads((cwd / "out" / "defaults" / "summary.json").read_text())
    assert summary["status"] == "completed" and summary["end_time"] == 600.0
    for role, model in (("plant", "KitePlant"), ("flow", "OceanFlow"), ("controller", "KiteController")):
        assert pathlib.Path(summary["fmus"][role]["path"]) == pkg / "fmu" / f"{model}.fmu"
    assert any((cwd / "out" / "defaults").glob("*.png")), "no figures"


def test_fmu_path_system_and_the_packaged_binary(installed):
    venv, env, cwd = installed
    pkg = site_packages(venv) / "oceankite"
    code = textwrap.dedent("""
        import json, oceankite
        from fmpy import read_model_description
        plant = oceankite.fmu_path("KitePlant")
        md = read_model_description(plant)
        res = oceankite.System("defaults", stop=10).run()
        print(json.dumps({"plant": plant, "model": md.coSimulation.modelIdentifier,
                          "kitesim": oceankite.kitesim_path(), "env": oceankite.kitesim_env(),
                          "status": res.status, "rows": len(res), "module": oceankite.__file__}))
    """)
    r = run([str(venv / "bin" / "python"), "-c", code], venv, env, cwd)
    out = json.loads(r.stdout.strip().splitlines()[-1])
    assert out["plant"] == str(pkg / "fmu" / "KitePlant.fmu") and out["model"] == "KitePlant"
    assert out["module"] == str(pkg / "__init__.py")
    assert out["kitesim"] == str(pkg / "bin" / "kitesim")
    assert out["env"]["KITE_FMU_DIR"] == str(pkg / "fmu")
    assert out["env"]["KITESIM_SCENARIOS"] == str(pkg / "scenarios")
    assert out["status"] == "completed" and out["rows"] == 101
    # The standard three (and any other packaged controller), not the
    # layer's test model.
    shipped = {p.name for p in (pkg / "fmu").iterdir()}
    assert {"KiteController.fmu", "KitePlant.fmu", "OceanFlow.fmu"} <= shipped
    assert "MassSpringDamper.fmu" not in shipped


def test_the_dask_study_runs_from_the_wheel(installed):
    venv, env, cwd = installed
    study = cwd / "tiny.toml"
    study.write_text('scenario = "defaults"\nstop = 20\nseeds = [1, 2]\n')
    dask_tmp = cwd / "dask"
    env = {**env, "DASK_TEMPORARY_DIRECTORY": str(dask_tmp)}
    r = run([str(venv / "bin" / "python"), "-m", "oceankite.study", str(study), "--out", "st",
             "--scheduler", "local:1"], venv, env, cwd, timeout=600)
    with open(cwd / "st" / "runs.csv") as f:
        rows = f.read().splitlines()
    assert len(rows) == 3, (rows, r.stdout[-2000:])
    # The wheel's kitesim study, locally: the same runs.csv.
    run(["kitesim", "study", str(study), "--out", "st-local"], venv, env, cwd)
    assert (cwd / "st-local" / "runs.csv").read_text() == (cwd / "st" / "runs.csv").read_text()
