"""OceanFlow.fmu through fmpy: the packaged FMU (binary, resources, model
description) behaves as the Rust tests say.

Statistics use tolerances of 4 standard errors derived from the number of
independent samples (grid nodes 50 m apart are independent: coherence
exp(-5 * 50 * 0.1 / 1.43) = 2e-8).
"""
import math

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from conftest import fmu_path

K = 32


def fmu():
    return fmu_path("OceanFlow")


def variables():
    return {v.name: v for v in read_model_description(fmu()).modelVariables}


def test_interface_matches_the_contract():
    v = variables()
    for i in range(1, K + 1):
        for c in "xyz":
            q = v[f"query[{i}].{c}"]
            assert q.causality == "input" and q.unit == "m"
        for c in "uvw":
            f = v[f"flow[{i}].{c}"]
            assert f.causality == "output" and f.unit == "m/s"
    params = {
        "profile": ("String", None), "profile.time_offset": ("Real", "s"),
        "profile.constant_speed": ("Real", "m/s"), "origin_depth": ("Real", "m"),
        "turbulence.enabled": ("Boolean", None), "turbulence.intensity": ("Real", "1"),
        "turbulence.f_min": ("Real", "Hz"), "turbulence.f_max": ("Real", "Hz"),
        "turbulence.n_frequencies": ("Integer", None), "turbulence.P": ("Real", "1"),
        "turbulence.Q": ("Real", "1"), "turbulence.coherence_decay": ("Real", "1"),
        "turbulence.y_min": ("Real", "m"), "turbulence.y_max": ("Real", "m"),
        "turbulence.z_min": ("Real", "m"), "turbulence.z_max": ("Real", "m"),
        "turbulence.ny": ("Integer", None), "turbulence.nz": ("Integer", None),
        "turbulence.seed": ("Integer", None),
    }
    for name, (kind, unit) in params.items():
        assert v[name].causality == "parameter", name
        assert v[name].type == kind, name
        if unit:
            assert v[name].unit == unit, name
    assert v["profile"].start == "constant"
    assert float(v["profile.constant_speed"].start) == 1.43
    assert v["turbulence.enabled"].start in ("false", False)
    assert int(v["turbulence.n_frequencies"].start) > 4
    md = read_model_description(fmu())
    assert md.defaultExperiment.stepSize == "0.01" or float(md.defaultExperiment.stepSize) == 0.01


def test_defaults_give_the_constant_flow():
    res = simulate_fmu(fmu(), stop_time=1.0, output=["flow[1].u", "flow[17].v", "flow[32].w"])
    assert np.all(res["flow[1].u"] == 1.43)
    assert np.all(res["flow[17].v"] == 0.0) and np.all(res["flow[32].w"] == 0.0)


def test_cnaps_profile_from_the_fmus_resources():
    # Depth 25 m (z = 175 m above the 200 m seabed) at t = 0: the first CNAPS
    # profile's (1.06993, 1.12713) m/s, whole speed along +x.
    res = simulate_fmu(
        fmu(), stop_time=0.1, output_interval=0.1,
        start_values={"profile": "cnaps", "query[1].z": 175.0},
        output=["flow[1].u", "flow[1].v"],
    )
    assert res["flow[1].u"][0] == pytest.approx(math.hypot(1.06993, 1.12713), abs=1e-12)
    assert res["flow[1].v"][0] == 0.0


def node_points():
    """32 points on nodes of the default grid (10 m spacing), 50 m apart."""
    ys = [-150.0, -100.0, -50.0, 0.0, 50.0, 100.0, 150.0]
    zs = [0.0, 50.0, 100.0]
    pts = [(y, z) for z in zs for y in ys][:21]
    start = {}
    for i, (y, z) in enumerate(pts, start=1):
        start[f"query[{i}].x"] = 30.0
        start[f"query[{i}].y"] = y
        start[f"query[{i}].z"] = z
    return len(pts), start


def test_turbulence_std_matches_eq_8_at_grid_nodes():
    n, start = node_points()
    start.update({"turbulence.enabled": True, "turbulence.seed": 11})
    # 48 lines, df = 0.01875 Hz: 160 s hold whole periods of every difference
    # and sum of line frequencies, so a node's sample variance is exactly the
    # sum of its lines' powers.
    res = simulate_fmu(
        fmu(), stop_time=160.0, step_size=0.1, output_interval=0.1, start_values=start,
        output=[f"flow[{i}].{c}" for i in range(1, n + 1) for c in "uvw"],
    )
    lines, df = 48, 0.9 / 48
    f = 0.1 + (np.arange(lines) + 0.5) * df
    g = f ** (-5 / 3) * df / (1.5 * (0.1 ** (-2 / 3) - 1.0))
    sigma_u = 0.1 * 1.43 / math.sqrt(1.02)
    for c, ratio in zip("uvw", (1.0, 0.1, 0.1)):
        # The first sample is t = 0; the window is t = 0 .. 160 s exclusive.
        var = [np.var(res[f"flow[{i}].{c}"][:-1]) for i in range(1, n + 1)]
        want = (ratio * sigma_u) ** 2 * g.sum()
        tol = 4 * (ratio * sigma_u) ** 2 * math.sqrt((g ** 2).sum()) / math.sqrt(n)
        assert abs(np.mean(var) - want) <= tol, (c, np.mean(var), want, tol)
    mean_u = np.mean([np.mean(res[f"flow[{i}].u"][:-1]) for i in range(1, n + 1)])
    # Mean of a sine over 160 s: spread a sqrt(2) / (2 pi f T) at most.
    spread = math.sqrt((2 * g * sigma_u ** 2 * 2 / (2 * math.pi * f * 160.0) ** 2).sum())
    assert abs(mean_u - 1.43) <= 4 * spread / math.sqrt(n), mean_u


def test_step_size_does_not_change_the_flow():
    _, start = node_points()
    start.update({"turbulence.enabled": True, "profile": "adcp", "query[5].y": 3.3, "query[5].z": 41.7})
    out = ["flow[5].u", "flow[5].v", "flow[5].w", "flow[1].u"]
    a = simulate_fmu(fmu(), stop_time=4.0, step_size=0.125, output_interval=0.125, start_values=start, output=out)
    b = simulate_fmu(fmu(), stop_time=4.0, step_size=0.03125, output_interval=0.125, start_values=start, output=out)
    assert len(a) == len(b) == 33
    for name in out:
        assert np.array_equal(a[name], b[name]), name
    assert np.std(a["flow[5].u"]) > 0.0


def test_a_bad_profile_file_fails_with_file_and_line(tmp_path):
    bad = tmp_path / "my_adcp.csv"
    bad.write_text("# test\ntime_s,depth_m,u_mps,v_mps\n0,10,1,1\n0,5,1,1\n")
    messages = []

    def logger(component, instance, status, category, message):
        messages.append(message.decode())

    with pytest.raises(Exception):
        simulate_fmu(fmu(), stop_time=1.0, start_values={"profile": str(bad)}, logger=logger)
    text = "\n".join(messages)
    assert "my_adcp.csv" in text and "line 4" in text and "depth" in text, text
