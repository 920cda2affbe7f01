"""`python -m oceankite.study` (the Dask path) against `kitesim study` (the
local path) on the same study file: the same DIR, runs.csv and ratios.csv
value for value; resume; and a worker SIGKILLed mid-study (a LocalCluster
of 2 worker processes): its runs are run by another worker, every run is
in runs.csv once and written once.

Dask's scratch space goes under each test's tmp dir
(DASK_TEMPORARY_DIRECTORY, local_directory): nothing is left in /tmp.
"""
import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import pytest

from conftest import ROOT
from test_kitesim import KITESIM, kitesim

# Turbulent MSR runs and their constant-flow partners (a constant-flow run
# flies at its partner's mean flow: the dependency between tasks), over
# two seeds and two path elevations: 8 runs of 30 s.
STUDY = """\
scenarios = ["msr-125", "const-msr-125"]
stop = 30
seeds = [1, 2]
[grid]
"controller.path.mean_elevation" = [-0.3, -0.25]
"""


def dask_env(tmp_path):
    return {**os.environ, "DASK_TEMPORARY_DIRECTORY": str(tmp_path / "dask")}


def dask_study(study, out, tmp_path, scheduler="local:2", check=True):
    r = subprocess.run([sys.executable, "-m", "oceankite.study", str(study), "--out", str(out),
                        "--scheduler", scheduler], capture_output=True, text=True,
                       env=dask_env(tmp_path), timeout=600)
    if check:
        assert r.returncode == 0, (r.returncode, r.stdout[-3000:], r.stderr[-3000:])
    return r


def plan_ids(out):
    return [r["run_id"] for r in json.loads((out / "study.json").read_text())["runs"]]


def without_timing(path):
    s = json.loads(path.read_text())
    s.pop("timing", None)
    # The FMUs' paths: the checkout's locally, the worker's copies on Dask.
    s.pop("fmus", None)
    return s


@pytest.fixture(scope="module")
def both(tmp_path_factory):
    d = tmp_path_factory.mktemp("study")
    study = d / "study.toml"
    study.write_text(STUDY)
    kitesim("study", study, "--out", d / "local", "--threads", 2)
    r = dask_study(study, d / "dask", d)
    return d, study, r


def test_dask_path_writes_what_the_local_path_writes(both):
    d, study, r = both
    local, dask = d / "local", d / "dask"
    ids = plan_ids(dask)
    assert len(ids) == 8 and plan_ids(local) == ids
    assert "8 runs: 0 done before, 8 to run on local:2" in r.stdout
    for name in ("runs.csv", "ratios.csv", "ratios_summary.csv"):
        assert (dask / name).read_text() == (local / name).read_text(), name
    with open(dask / "runs.csv") as f:
        rows = list(csv.DictReader(f))
    assert [row["run_id"] for row in rows] == ids
    assert {row["status"] for row in rows} == {"completed"}
    assert len({row["mean_power_kw"] for row in rows}) == 8
    for rid in ids:
        assert sorted(p.name for p in (dask / "runs" / rid).iterdir()) == \
            sorted(p.name for p in (local / "runs" / rid).iterdir()) == ["log.txt", "summary.json"]
        assert without_timing(dask / "runs" / rid / "summary.json") == \
            without_timing(local / "runs" / rid / "summary.json"), rid
    assert sorted(p.name for p in (dask / "figures").iterdir()) == \
        sorted(p.name for p in (local / "figures").iterdir())


def test_resume_runs_only_what_is_missing(both, tmp_path):
    d, study, _ = both
    out = tmp_path / "resume"
    shutil.copytree(d / "dask", out)
    plan = {r["run_id"]: r for r in json.loads((out / "study.json").read_text())["runs"]}
    partners = [rid for rid, r in plan.items() if r["needs"]]
    const, turb = partners[0], plan[partners[0]]["needs"]["run_id"]
    other_const = partners[1]
    runs = out / "runs"
    # Missing: a turbulent partner whose constant-flow run is done, and a
    # constant-flow run whose partner is done; an interrupted run; an
    # unreadable summary.json.
    (runs / turb / "summary.json").unlink()
    (runs / other_const / "summary.json").unlink()
    third = next(rid for rid in plan if rid not in (const, turb, other_const) and not plan[rid]["needs"])
    s = json.loads((runs / third / "summary.json").read_text())
    s["status"] = "interrupted"
    (runs / third / "summary.json").write_text(json.dumps(s))
    fourth = next(rid for rid in plan if rid not in (const, turb, other_const, third))
    (runs / fourth / "summary.json").write_text('{"status": ')
    redo = {turb, other_const, third, fourth}
    before = {rid: (runs / rid / "summary.json").stat().st_mtime_ns for rid in plan if rid not in redo}
    (out / "runs.csv").unlink()
    r = dask_study(study, out, tmp_path, scheduler="local:1")
    assert "8 runs: 4 done before, 4 to run on local:1" in r.stdout, r.stdout
    assert "4 runs ran on the cluster" in r.stdout, r.stdout
    after = {rid: (runs / rid / "summary.json").stat().st_mtime_ns for rid in before}
    assert after == before, "a done run ran again"
    assert (out / "runs.csv").read_text() == (d / "local" / "runs.csv").read_text()
    # Nothing left to do: nothing is submitted, runs.csv is written again.
    r = dask_study(study, out, tmp_path, scheduler="local:1")
    assert "8 runs: 8 done before, 0 to run" in r.stdout, r.stdout


def test_a_second_study_on_the_same_directory_stops_with_an_error(tmp_path):
    import fcntl
    study = tmp_path / "study.toml"
    study.write_text('scenario = "defaults"\nstop = 20\n')
    out = tmp_path / "out"
    out.mkdir()
    with open(out / "study.lock", "w") as held:
        fcntl.flock(held, fcntl.LOCK_EX)
        r = dask_study(study, out, tmp_path, scheduler="local:1", check=False)
    assert r.returncode == 2, (r.stdout, r.stderr)
    assert "study.lock: another study is running in" in r.stderr, r.stderr
    assert not (out / "study.json").exists()


def surface_table(path, cl_scale):
    """The FMUs' surface table with every lift coefficient times cl_scale."""
    src = ROOT / "data" / "kite" / "surfaces_avl.csv"
    with open(src) as f:
        rows = list(csv.reader(f))
    cl = [c.endswith("_CL") for c in rows[0]]
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(rows[0])
        for row in rows[1:]:
            w.writerow([f"{float(x) * cl_scale:.6f}" if c else x for x, c in zip(row, cl)])


def test_a_file_a_parameter_names_reaches_workers_that_share_no_folder(tmp_path):
    """A surface table named relative to the study file: each worker runs
    in a directory of its own, so the table arrives with the run, and
    runs.csv is the local path's."""
    d = tmp_path / "study"
    surface_table(d / "tables" / "a" / "s.csv", 1.0)
    surface_table(d / "tables" / "b" / "s.csv", 0.8)
    study = d / "study.toml"
    study.write_text('scenario = "defaults"\nstop = 20\n[bind]\n'
                     '"surfaces" = ["plant.vehicle.surface_file", "controller.vehicle.surface_file"]\n'
                     '[grid]\n"surfaces" = ["tables/a/s.csv", "tables/b/s.csv"]\n')
    kitesim("study", study, "--out", tmp_path / "local")
    dask_study(study, tmp_path / "dask", tmp_path, scheduler="local:2")
    local = (tmp_path / "local" / "runs.csv").read_text()
    assert (tmp_path / "dask" / "runs.csv").read_text() == local
    with open(tmp_path / "dask" / "runs.csv") as f:
        rows = list(csv.DictReader(f))
    assert sorted(r["surfaces"] for r in rows) == ["tables/a/s.csv", "tables/b/s.csv"]
    assert {r["status"] for r in rows} == {"completed"}
    assert len({r["mean_power_kw"] for r in rows}) == 2


def test_a_worker_killed_mid_study_loses_and_duplicates_nothing(tmp_path):
    import dask
    from distributed import Client, LocalCluster
    study = tmp_path / "kill.toml"
    # Runs of about a second each, so that a worker is killed in one.
    study.write_text('scenario = "msr-125"\nstop = 600\nseeds = [1, 2, 3, 4, 5, 6, 7, 8]\n')
    out = tmp_path / "out"
    with dask.config.set({"temporary-directory": str(tmp_path / "dask-kill")}), \
            LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0",
                         local_directory=str(tmp_path / "dask-kill")) as cluster, Client(cluster) as client:
        p = subprocess.Popen([sys.executable, "-m", "oceankite.study", str(study), "--out", str(out),
                              "--scheduler", cluster.scheduler_address],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                             env=dask_env(tmp_path))
        try:
            victim = None
            deadline = time.time() + 300
            while victim is None and time.time() < deadline and p.poll() is None:
                done = list((out / "runs").glob("*/summary.json")) if (out / "runs").is_dir() else []
                busy = {w: ks for w, ks in client.processing().items()
                        if any(str(k).startswith("oceankite-run-") for k in ks)}
                if done and busy:
                    victim = next(iter(busy))
                    killed = [str(k)[len("oceankite-run-"):] for k in busy[victim]]
                    pids = client.run(os.getpid, workers=[victim])
                    os.kill(pids[victim], signal.SIGKILL)
                time.sleep(0.05)
            stdout, stderr = p.communicate(timeout=600)
        finally:
            if p.poll() is None:
                p.kill()
                p.communicate()
        assert victim is not None, f"the study ended before a worker could be killed: {stderr[-2000:]}"
        assert p.returncode == 0, (p.returncode, stdout[-2000:], stderr[-3000:])
    ids = plan_ids(out)
    assert len(ids) == 8
    with open(out / "runs.csv") as f:
        rows = list(csv.DictReader(f))
    assert [row["run_id"] for row in rows] == ids
    assert {row["status"] for row in rows} == {"completed"}
    assert set(killed) <= set(ids)
    # Each run written once by the client: one "end" line each.
    ends = [line.split()[1] for line in (out / "study.log").read_text().splitlines() if line.startswith("end ")]
    assert sorted(ends) == sorted(ids)
    assert "8 runs ran on the cluster" in stdout
    # And what was run is what the local path runs.
    local = tmp_path / "local"
    kitesim("study", study, "--out", local, "--threads", 2)
    assert (out / "runs.csv").read_text() == (local / "runs.csv").read_text()


def test_plan_errors_pass_through(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('scenario = "msr-125"\nstop = 10\n[set]\n"controller.path.nonexistent" = 1.0\n')
    r = dask_study(bad, tmp_path / "o", tmp_path, check=False)
    assert r.returncode == 2 and "bad.toml" in r.stderr, r.stderr
    assert not (tmp_path / "dask").exists(), "a cluster was started for a study that has errors"
    assert KITESIM.exists()
    for bad_scheduler in ("local:0", "local:x", "somehost:8786"):
        r = dask_study(bad, tmp_path / "o2", tmp_path, scheduler=bad_scheduler, check=False)
        assert r.returncode == 2 and "expected local:N" in r.stderr, r.stderr
    assert not (tmp_path / "o2").exists()
