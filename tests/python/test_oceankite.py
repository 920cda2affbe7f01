"""oceankite.System and the package's paths, against `kitesim run`.

System reads a scenario file as kitesim does and steps the FMUs in fmpy
as kitesim does: every column of results.csv, value for value, for a
scenario with the paper's layer and turbulence, with a replaced FMU and
with set parameters; and the errors kitesim gives before a run.
"""
import os
import shutil
import threading
import time

import pytest

import oceankite
from conftest import FMU_DIR, ROOT
from oceankite.system import ScenarioError
from test_kitesim import KITESIM, kitesim, read_csv, same_rows


def test_fmu_path_is_the_fmu_kitesim_runs():
    for m in ("KitePlant", "OceanFlow", "KiteController"):
        assert oceankite.fmu_path(m) == str(FMU_DIR / f"{m}.fmu")
    with pytest.raises(FileNotFoundError, match="KitePlant"):
        oceankite.fmu_path("NoSuchModel")


def test_kitesim_path_and_scenarios_of_a_checkout():
    # Not from a wheel: $KITESIM_BIN, and the checkout's scenarios.
    assert oceankite.kitesim_path() == str(KITESIM)
    assert oceankite.scenario_path("msr-125") == ROOT / "scenarios" / "msr-125.toml"
    with pytest.raises(FileNotFoundError, match="kitesim list"):
        oceankite.scenario_path("no-such-scenario")


def test_msr_125_with_the_papers_layer_bit_for_bit(tmp_path):
    """msr-125: CNAPS flow, turbulence, the [paper.*] tables, 40 s."""
    out = tmp_path / "out"
    kitesim("run", "msr-125", "--stop", 40, "--out", out, "--no-plots")
    h, rows = read_csv(out / "results.csv")
    system = System("msr-125", stop=40)
    plant = next(m for m in system.members if m.role == "plant")
    assert ("tether.links", 1) in [(v.name, x) for v, _, x in plant.parameters]
    res = system.run()
    assert res.status == "completed" and res.end_time == 40.0
    same_rows(h, rows, res)


def test_a_replaced_fmu_and_set_parameters_bit_for_bit(tmp_path):
    """--fmu controller=COPY and --set, against controller= and set=."""
    copy = tmp_path / "Copy.fmu"
    shutil.copy(FMU_DIR / "KiteController.fmu", copy)
    out = tmp_path / "out"
    kitesim("run", "defaults", "--stop", 30, "--out", out, "--no-plots", "--fmu", f"controller={copy}",
            "--set", "controller.path.mean_elevation=0.25", "--set", "flow.profile.constant_speed=1.6",
            "--interval", 0.5)
    h, rows = read_csv(out / "results.csv")
    res = System("defaults", controller=copy, stop=30, interval=0.5,
                 set={"controller.path.mean_elevation": "0.25", "flow.profile.constant_speed": 1.6}).run()
    same_rows(h, rows, res)
    # The settings did something: not the defaults' rows.
    base = System("defaults", stop=30, interval=0.5).run()
    assert list(base["kite.x"]) != list(res["kite.x"])


def test_systems_built_in_threads_at_once_match_a_lone_run(monkeypatch):
    """A Dask worker with several threads builds Systems at the same time:
    fmpy's loads change the process's working directory, and must not leave
    it in a removed binaries/ folder (the conftest fixture checks), nor
    change a run."""
    lone = System("defaults", stop=4, interval=0.5).run()
    # Each directory change takes 20 ms, so that unserialised loads overlap
    # on every round rather than once in a hundred.
    chdir = os.chdir
    monkeypatch.setattr(os, "chdir", lambda d: (chdir(d), time.sleep(0.02)))
    rounds, n = 3, 4
    got = [None] * (rounds * n)

    def work(i, barrier):
        barrier.wait()
        got[i] = System("defaults", stop=4, interval=0.5).run()

    for r in range(rounds):
        barrier = threading.Barrier(n)
        threads = [threading.Thread(target=work, args=(r * n + k, barrier)) for k in range(n)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    for res in got:
        assert res is not None and res.columns == lone.columns
        for c in lone.columns:
            assert list(res[c]) == list(lone[c]), c


def test_errors_name_the_file_line_or_the_variable(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('description = "x"\nstop_time = 10.0\n[parameters.controller]\n"path.nonexistent" = 1.0\n')
    with pytest.raises(ScenarioError, match=r"bad.toml:4: controller.path.nonexistent: KiteController has no variable"):
        System(bad)
    bad.write_text('description = "x"\nstop_time = 10.0\n[parameters.flow]\nprofile = 3\n')
    with pytest.raises(ScenarioError, match=r"bad.toml:4: flow.profile: expected a String value, found int"):
        System(bad)
    bad.write_text('description = "x"\nstop_time = 10.0\nstop_tme = 3\n')
    with pytest.raises(ScenarioError, match=r"bad.toml:3: unknown field `stop_tme`"):
        System(bad)
    with pytest.raises(ScenarioError, match="no FMU has the role 'nobody'"):
        System("defaults", set={"nobody.x": 1})
    with pytest.raises(ScenarioError, match=r"--set: plant.tether.links: .*'many' is not an Integer"):
        System("defaults", set={"plant.tether.links": "many"})
    with pytest.raises(ScenarioError, match="not a multiple of the step"):
        System("defaults", interval=0.015)
    # kitesim refuses the same.
    r = kitesim("run", bad, "--out", tmp_path / "o", "--no-plots", check=False)
    assert r.returncode == 2 and "bad.toml:3" in r.stderr


System = oceankite.System


def test_tunings_apply_to_the_roles_of_their_model_only(tmp_path):
    """[tuning.MODEL] and [LAYER.tuning.MODEL] set a parameter of the role
    whose FMU is MODEL and of no other: the same rows as `kitesim run`
    with those names given by --set (a tuning is applied after the
    tables, as a --set is)."""
    text = (ROOT / "scenarios" / "defaults.toml").read_text()
    tuned = tmp_path / "tuned.toml"
    tuned.write_text(text + '\n[tuning.KiteController]\n"path.mean_elevation" = 0.25\n'
                     '[tuning.SomeOtherController]\n"no.such.parameter" = 1.0\n'
                     '[paper.tuning.KiteController]\n"path.mean_azimuth" = 0.05\n')
    out = tmp_path / "out"
    kitesim("run", "defaults", "--stop", 20, "--out", out, "--no-plots",
            "--set", "controller.path.mean_elevation=0.25", "--set", "controller.path.mean_azimuth=0.05")
    h, rows = read_csv(out / "results.csv")
    same_rows(h, rows, System(tuned, stop=20).run())
    # A --set of a tuned name wins over the tuning.
    system = System(tuned, stop=20, set={"controller.path.mean_elevation": 0.2})
    ctrl = next(m for m in system.members if m.role == "controller")
    assert ("path.mean_elevation", 0.2) in [(v.name, x) for v, _, x in ctrl.parameters]
    # A tuning of a name a table of the role sets is an error naming both.
    clash = tmp_path / "clash.toml"
    clash.write_text(text + '\n[parameters.controller]\n"path.mean_elevation" = 0.3\n'
                     '[tuning.KiteController]\n"path.mean_elevation" = 0.25\n')
    with pytest.raises(ScenarioError, match=r"clash.toml:\d+: controller.path.mean_elevation is set in both .*clash.toml:\d+"):
        System(clash)
