"""kitesim against other masters on the same FMUs.

- oceankite.System, fmpy's FMU2Slave with kitesim's stepping: bit for bit;
- fmpy simulate_ssp on kitesim's SSP export: a different stepping (Jacobi
  with a one-step delay on every connection and zero inputs in the first
  step), so agreement within the coupling error;
- libcosimpy (OSP libcosim) on the same SSP: likewise (kite system only:
  libcosim caches unpacked FMUs by GUID, and the pair's two copies of one
  binary must share its GUID).

Two systems: a pair of MassSpringDamper copies wired to each other by name
(always available), and the kite's default system (all three FMUs).
"""
import csv
import json
import os
import pathlib
import subprocess
import sys
import zipfile

import numpy as np
import pytest

from conftest import FMU_DIR, fmu_path
from oceankite import System

KITESIM = pathlib.Path(os.environ.get("KITESIM_BIN", FMU_DIR.parent / "release" / "kitesim"))


def kitesim(*args, check=True):
    if not KITESIM.exists():
        raise FileNotFoundError(f"{KITESIM} missing: cargo build --release -p kitesim")
    r = subprocess.run([str(KITESIM), *map(str, args)], capture_output=True, text=True,
                       env={**os.environ, "KITE_FMU_DIR": str(FMU_DIR)})
    if check and r.returncode != 0:
        raise AssertionError(f"kitesim {args} failed ({r.returncode}): {r.stderr}")
    return r


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def derive(src, dst, edits, identifier=None):
    """Copy an FMU, renaming variables/units in its modelDescription and,
    if given, its modelIdentifier (libcosim caches models by it)."""
    old_id = "MassSpringDamper"
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w") as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if identifier and item.filename.endswith(f"/{old_id}.so"):
                item.filename = item.filename.replace(f"/{old_id}.so", f"/{identifier}.so")
            if item.filename == "modelDescription.xml":
                text = data.decode()
                if identifier:
                    edits = edits + [(f'modelIdentifier="{old_id}"', f'modelIdentifier="{identifier}"')]
                for a, b in edits:
                    assert a in text, a
                    text = text.replace(a, b, 1)
                data = text.encode()
            zout.writestr(item, data)


@pytest.fixture(scope="module")
def pair(tmp_path_factory):
    """A's force input is B's position and vice versa (see kitesim/tests/common)."""
    d = tmp_path_factory.mktemp("pair")
    msd = fmu_path("MassSpringDamper")
    for me, other in (("A", "B"), ("B", "A")):
        edits = [('name="F"', f'name="x_{other}"'), ('<Real unit="N" start="0.0"/>', '<Real unit="m" start="0.0"/>')]
        edits += [(f'name="{n}"', f'name="{n}_{me}"') for n in ("x", "v", "a", "energy", "steps", "tag")]
        derive(msd, d / f"{me}.fmu", edits, identifier=f"MassSpringDamper{me}")
    scenario = d / "pair.toml"
    scenario.write_text(
        'description = "pair"\nstop_time = 5.0\nstep = 0.001\noutput_interval = 0.001\n'
        f'[fmus]\na = "{d / "A.fmu"}"\nb = "{d / "B.fmu"}"\n[parameters.b]\nx0 = -0.5\n')
    out = d / "out"
    kitesim("run", scenario, "--out", out, "--no-plots")
    return d, scenario, out


def same_rows(h, rows, res):
    """Every column of results.csv equal to the System's, value for value."""
    assert h == res.columns
    assert len(rows) == len(res)
    for j, name in enumerate(h):
        theirs = list(res[name])
        try:
            ours = [float(r[j]) for r in rows]
        except ValueError:
            ours = [r[j] for r in rows]
        assert ours == theirs, f"{name} differs from oceankite.System"


def test_pair_bit_for_bit_with_oceankite_system(pair):
    d, scenario, out = pair
    h, rows = read_csv(out / "results.csv")
    res = System(scenario).run()
    assert len(rows) == 5001
    assert {"x_A", "x_B", "a_A"} <= set(h)
    same_rows(h, rows, res)


def test_pair_simulate_ssp_agrees_within_the_coupling_error(pair):
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import ParameterSet, Parameter
    d, _, out = pair
    ssp = out / "system.ssp"
    params = ParameterSet(name="p")
    p = Parameter(name="b.x0")
    p.type, p.value = "Real", "-0.5"
    params.parameters.append(p)
    res = simulate_ssp(str(ssp), stop_time=5.0, step_size=0.001, parameter_set=params)
    h, rows = read_csv(out / "results.csv")
    ours = np.array([float(r[h.index("x_A")]) for r in rows])
    # simulate_ssp records after each step, at the step's start time.
    theirs = res["a.x_A"]
    n = min(len(theirs), len(ours) - 1)
    # Both are first-order in h = 1 ms with a 1 N/m coupling on |x| <= 1:
    # they differ by a one-step delay, an O(h) effect.
    assert np.max(np.abs(theirs[:n] - ours[1:n + 1])) < 5e-3


# --- the kite's default system (KitePlant, OceanFlow, KiteController) ---

# s: four laps of the default flight. Shorter means are dominated by the
# launch, whose net power is near zero, and a relative tolerance on a mean
# near zero says nothing.
STOP = 600.0


@pytest.fixture(scope="module")
def defaults(tmp_path_factory):
    for m in ("KitePlant", "OceanFlow", "KiteController"):
        fmu_path(m)
    out = tmp_path_factory.mktemp("defaults") / "out"
    kitesim("run", "defaults", "--stop", STOP, "--out", out, "--no-plots")
    summary = json.loads((out / "summary.json").read_text())
    h, rows = read_csv(out / "results.csv")
    every = round(0.1 / summary["step"])
    return out, summary, h, rows, every


def sampled_power(h, rows):
    col = h.index("power")
    return np.array([float(r[col]) for r in rows])


def test_defaults_bit_for_bit_with_oceankite_system(defaults):
    out, summary, h, rows, every = defaults
    assert {"power", "kite.x", "tether.tension"} <= set(h)
    res = System("defaults", stop=STOP).run()
    assert res.status == "completed"
    same_rows(h, rows, res)


def test_defaults_simulate_ssp_mean_power_within_half_a_percent(defaults):
    from fmpy.ssp.simulation import simulate_ssp
    out, summary, h, rows, every = defaults
    # Every connection is 0.0 in simulate_ssp's first step: KiteController
    # ignores that sample (tether.length = 0) with its safe command, and its
    # first real sample has the plant's echo of that zero flow, so u_spool
    # follows the current flow until a lap is measured. Measured: +0.17 %
    # (the one-step delay of the commands), 75 s of fmpy.
    res = simulate_ssp(str(out / "system.ssp"), stop_time=STOP, step_size=summary["step"])
    ours = sampled_power(h, rows).mean()
    # simulate_ssp's row at t holds the outputs after the step from t.
    theirs = np.concatenate([[np.nan], res["plant.power"]])[::every]
    theirs = np.nanmean(theirs[: len(rows)])
    print(f"simulate_ssp / kitesim mean power - 1 = {theirs / ours - 1:+.3%}")
    assert abs(theirs / ours - 1) < 0.005, (theirs, ours)


def test_defaults_libcosimpy_mean_power_within_half_a_percent(defaults):
    from fmpy import read_model_description
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    out, summary, h, rows, every = defaults
    # libcosim counts time in integer nanoseconds.
    ex = CosimExecution.from_ssp_file(str(out / "system.ssp"), step_size=round(summary["step"] * 1e9))
    index = {s.name.decode(): s.index for s in ex.slave_infos()}
    vr = {v.name: v.valueReference for v in read_model_description(summary["fmus"]["plant"]["path"]).modelVariables}
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    samples = [obs.last_real_values(index["plant"], [vr["power"]])[0]]
    for _ in range(len(rows) - 1):
        ex.step(every)
        samples.append(obs.last_real_values(index["plant"], [vr["power"]])[0])
    ours = sampled_power(h, rows).mean()
    print(f"libcosim / kitesim mean power - 1 = {np.mean(samples) / ours - 1:+.3%}")
    assert abs(np.mean(samples) / ours - 1) < 0.005, (np.mean(samples), ours)


def test_libcosimpy_takes_the_step_from_the_ssp_file(defaults):
    """kitesim's SSP names its step (the OSP FixedStepAlgorithm annotation
    of the DefaultExperiment): libcosim creates and runs the execution
    with no step size given. Without it libcosim has no algorithm and
    crashes (SIGSEGV), so this runs in a child process."""
    out, summary, h, rows, every = defaults
    code = (
        "from libcosimpy.CosimExecution import CosimExecution\n"
        f"ex = CosimExecution.from_ssp_file({str(out / 'system.ssp')!r})\n"
        "assert ex.step(100)\n"
        "print('current_time', ex.status().current_time)\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, (r.returncode, r.stderr[-2000:])
    # 100 steps of the run's step, in libcosim's integer nanoseconds.
    time = [line.split()[1] for line in r.stdout.splitlines() if line.startswith("current_time ")]
    assert time == [str(100 * round(summary["step"] * 1e9))], r.stdout[-2000:]


def test_table2_runs_the_paper_and_the_converged_model(tmp_path):
    """30 s of each of the 16 runs (8 cases x 2 models): both CSVs with
    every case, the paper's model with the scenario files' [paper.*]
    settings, the converged one at the FMU defaults for them."""
    out = tmp_path / "t2"
    kitesim("table2", "--out", out, "--stop", "30", "--threads", "2")
    cases = ["msr,50", "msr,125", "const-msr,125", "msr,200",
             "adcp,50", "adcp,125", "const-adcp,125", "adcp,200"]
    tables = {}
    for name in ("table2.csv", "table2_converged.csv"):
        header, rows = read_csv(out / name)
        assert header == ["case", "tether_m", "mean_flow_mps", "mean_power_kw"]
        assert [f"{r[0]},{r[1]}" for r in rows] == cases
        tables[name] = {f"{r[0]},{r[1]}": float(r[3]) for r in rows}
    # Different models, different results.
    assert tables["table2.csv"]["msr,125"] != tables["table2_converged.csv"]["msr,125"]
    md = (out / "table2.md").read_text()
    assert "### Paper's model" in md and "### Converged model" in md
    paper = json.loads((out / "msr-125" / "summary.json").read_text())["parameters"]
    conv = json.loads((out / "converged" / "msr-125" / "summary.json").read_text())["parameters"]
    assert paper["plant"]["tether.links"] == 1
    assert paper["flow"]["turbulence.n_frequencies"] == 4
    assert "tether.links" not in conv["plant"]
    assert "turbulence.n_frequencies" not in conv["flow"]
    # The rest of the scenario is the same in both.
    assert paper["plant"]["init.speed"] == conv["plant"]["init.speed"]
    # The constant twin flies at its partner's mean flow, in each model.
    for name in ("table2.csv", "table2_converged.csv"):
        _, rows = read_csv(out / name)
        flow = {f"{r[0]},{r[1]}": float(r[2]) for r in rows}
        assert abs(flow["const-msr,125"] - flow["msr,125"]) < 1e-9


def test_50m_cases_fly_to_the_end_in_the_papers_model(tmp_path):
    """msr-50 and adcp-50 (scenario files as written: the paper's model)
    fly the whole 1200 s; with the paper's settings they stopped in the
    launch lap (34.9 s at the surface, 36.4 s at the seabed), and with only
    one of the two 50 m settings msr-50 stops later (151 s) or still early
    (88 s; kitesim/README.md, "Table 2"). A full run each (about 5 s)
    rather than a short one, since a kite lost late ends the run too."""
    runs = {name: subprocess.Popen(
                [str(KITESIM), "run", name, "--out", str(tmp_path / name), "--no-plots",
                 "--interval", "1"],
                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                env={**os.environ, "KITE_FMU_DIR": str(FMU_DIR)})
            for name in ("msr-50", "adcp-50")}
    for name, p in runs.items():
        _, err = p.communicate()
        summary = json.loads((tmp_path / name / "summary.json").read_text())
        assert p.returncode == 0 and summary["status"] == "completed", (name, err)
        assert summary["end_time"] == summary["stop_time"] == 1200.0
        # Laps of 44-48 s: about 25 flown, none lost to the statistics.
        assert summary["laps"] >= 20, summary["laps"]
