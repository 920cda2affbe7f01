"""KitePlant alone through fmpy on the packaged FMU: the model description
validates, and in uniform flow with fixed deflections and winch speed the
plant flies 10 minutes without NaN, inside the water, with power equal to
tension times spool speed and the tether length integrating the spool speed.
"""
import math

import numpy as np
from fmpy import read_model_description, simulate_fmu

from conftest import fmu_path

K = 32
WINCH = 0.1  # m/s, spool out
TAU = 1.0  # winch.time_constant default


def test_model_description_validates():
    md = read_model_description(fmu_path("KitePlant"), validate=True)
    names = {v.name: v for v in md.modelVariables}
    assert md.coSimulation.modelIdentifier == "KitePlant"
    for i in range(1, K + 1):
        assert names[f"query[{i}].x"].causality == "output"
        assert names[f"flow[{i}].u"].causality == "input"
    assert names["power"].unit == "W"
    assert md.defaultExperiment.stepSize == 0.01


def test_ten_minutes_in_uniform_flow():
    start = {f"flow[{i}].u": 1.43 for i in range(1, K + 1)}
    start.update({"ctrl.aileron": 0.02, "ctrl.winch_speed": WINCH})
    # Without a controller the neutrally buoyant kite's loops drift towards
    # elevation 0 (straight downstream, where a weightless kite rests): put
    # the winch mid-water (100 m deep in 200 m of water) so the loops stay
    # in the water for the whole 10 minutes.
    start.update({"site.origin_depth": 100.0, "site.water_depth": 200.0})
    out = ["kite.x", "kite.y", "kite.z", "kite.speed", "tether.length", "tether.tension",
           "winch.speed", "power", "kite.status", "kite.alpha", "query[20].z"]
    res = simulate_fmu(fmu_path("KitePlant"), start_time=0.0, stop_time=600.0, step_size=0.01,
                       output_interval=1.0, start_values=start, output=out)
    assert res["time"][-1] >= 600.0 - 1e-9
    for name in out:
        assert np.all(np.isfinite(res[name])), name
    assert np.all(res["kite.status"] == 0)
    assert np.all(np.abs(res["kite.z"]) < 100.0), "inside the water column"
    # The kite keeps flying: fast loops, not a stalled drift.
    assert np.mean(res["kite.speed"][60:]) > 3.0
    np.testing.assert_allclose(res["power"], res["tether.tension"] * res["winch.speed"], rtol=1e-12)
    # L(t) = L0 + u (t - tau (1 - exp(-t/tau))) for a step command u.
    t = res["time"]
    expect = 125.0 + WINCH * (t - TAU * (1.0 - np.exp(-t / TAU)))
    np.testing.assert_allclose(res["tether.length"], expect, rtol=0, atol=1e-6)
    assert np.mean(res["power"][60:]) > 1e3
