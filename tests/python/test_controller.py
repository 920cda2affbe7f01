"""KiteController seen from fmpy: validated, simulated at its defaults, and
driven through FMU2Slave with a kite held on the path (commands follow the
spooling mode at once) and with bad input (an error status for NaN, the
documented safe command for a zero tether or a kite behind the winch; never
NaN commands)."""
import math
import shutil

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from conftest import fmu_path

COMMANDS = ["ctrl.aileron", "ctrl.elevator", "ctrl.rudder", "ctrl.winch_speed"]


@pytest.fixture(scope="module")
def fmu():
    return fmu_path("KiteController")


def test_validates_and_declares_the_contract(fmu):
    assert validate_fmu(fmu) == []
    md = read_model_description(fmu)
    v = {s.name: s for s in md.modelVariables}
    for n in COMMANDS:
        assert v[n].causality == "output"
    for n in ["path.a", "path.b", "path.mean_elevation", "path.mean_azimuth", "spool.mean_length"]:
        assert v[n].causality == "parameter"
    assert float(v["spool.mean_length"].start) == 125.0
    assert md.defaultExperiment.stepSize == pytest.approx(0.01)
    assert not any(n.startswith("ctrl.") for n, s in v.items() if s.causality == "input")


def test_simulates_at_its_defaults(fmu):
    r = simulate_fmu(fmu, stop_time=1.0, output=COMMANDS + ["path.s", "spool.mode"])
    for n in COMMANDS:
        assert np.all(np.isfinite(r[n]))


class Slave:
    def __init__(self, fmu):
        md = read_model_description(fmu)
        self.vr = {s.name: s.valueReference for s in md.modelVariables}
        self.dir = extract(fmu)
        self.s = FMU2Slave(guid=md.guid, unzipDirectory=self.dir,
                           modelIdentifier=md.coSimulation.modelIdentifier, instanceName="c")
        self.s.instantiate()
        self.s.setupExperiment(startTime=0.0)
        self.s.enterInitializationMode()
        self.s.exitInitializationMode()

    def set(self, **kv):
        names = [k.replace("__", ".") for k in kv]
        self.s.setReal([self.vr[n] for n in names], list(kv.values()))

    def get(self, *names):
        return self.s.getReal([self.vr[n] for n in names])

    def close(self):
        try:
            self.s.terminate()
            self.s.freeInstance()
        finally:
            shutil.rmtree(self.dir, ignore_errors=True)


def on_path(s):
    """Kite at path variable s of the default figure-8 (seabed, st = 2 pi (1 - s)),
    radius 125 m, moving along the path at 8 m/s."""
    a, b, phi0 = 0.8, 1.6, 0.3
    k = (a / b) ** 2

    def pos(s):
        st = 2 * math.pi * (1 - s)
        d = 1 + k * math.cos(st) ** 2
        lam = a * math.sin(st) / d
        phi = phi0 + k * math.sin(st) * math.cos(st) / d
        return 125 * np.array([math.cos(lam) * math.cos(phi), math.sin(lam) * math.cos(phi), math.sin(phi)])

    x = pos(s)
    t = (pos(s + 1e-6) - pos(s - 1e-6))
    t /= np.linalg.norm(t)
    v = 8 * t
    z = x / np.linalg.norm(x)
    xa = -t
    y = np.cross(z, xa)
    return dict(kite__x=x[0], kite__y=x[1], kite__z=x[2], kite__vx=v[0], kite__vy=v[1], kite__vz=v[2],
                kite__roll=math.atan2(y[2], z[2]), kite__pitch=math.asin(-xa[2]),
                kite__yaw=math.atan2(xa[1], xa[0]), kite__flow_u=1.43, tether__length=125.0)


def test_commands_follow_the_spooling_mode_without_delay(fmu):
    c = Slave(fmu)
    try:
        c.set(**on_path(0.1))
        s, err = c.get("path.s", "path.angle_error")
        assert s == pytest.approx(0.1, abs=1e-4) and err < 1e-5
        _, elev, _, winch = c.get(*COMMANDS)
        assert elev == 0.0 and winch > 0.0
        c.s.doStep(0.0, 0.01)
        c.set(**on_path(0.25))
        _, elev, _, winch = c.get(*COMMANDS)
        assert elev == pytest.approx(math.radians(23)) and winch < 0.0
    finally:
        c.close()


def test_zero_inputs_get_the_safe_command_then_it_flies(fmu):
    """fmpy's simulate_ssp feeds 0.0 on every connection in the first step."""
    c = Slave(fmu)
    try:
        c.set(**{k: 0.0 for k in on_path(0.1)})
        c.set(tether__length=0.0)
        c.s.doStep(0.0, 0.01)
        assert list(c.get(*COMMANDS)) == [0.0, 0.0, 0.0, 0.0]
        assert c.s.getBoolean([c.vr["status.safe_mode"]]) == [True]
        c.set(**on_path(0.1))
        c.s.doStep(0.01, 0.01)
        assert c.s.getBoolean([c.vr["status.safe_mode"]]) == [False]
        assert c.get("path.s")[0] == pytest.approx(0.1, abs=1e-4)
        assert all(math.isfinite(x) for x in c.get(*COMMANDS))
    finally:
        c.close()


def test_nan_input_is_an_error_not_nan(fmu):
    c = Slave(fmu)
    try:
        c.set(**on_path(0.1))
        with pytest.raises(FMICallException):
            c.set(kite__vx=float("nan"))
    finally:
        c.s.freeInstance()
        shutil.rmtree(c.dir, ignore_errors=True)


def test_kite_behind_the_winch_gets_the_safe_command(fmu):
    c = Slave(fmu)
    try:
        c.set(**on_path(0.1))
        c.set(kite__x=-60.0)
        c.s.doStep(0.0, 0.01)
        assert list(c.get(*COMMANDS)) == [0.0, 0.0, 0.0, 0.0]
        assert c.s.getBoolean([c.vr["status.safe_mode"]]) == [True]
    finally:
        c.close()
