"""The FMI layer seen from a real master (fmpy) on the packaged .fmu files.

Generic checks run on every FMU in KITE_FMU_DIR: fmpy's validator finds no
problem, `simulate_fmu` runs it, and the binary exports exactly the 34
fmi2* functions and the packaging function of fmi-export. The rest drives MassSpringDamper (the layer's test model)
through fmpy's low-level FMU2Slave: refused calls give an error status and
the process lives on, FMU states and reset continue bit-identically,
interleaved and threaded instances match a lone run, and instantiate/free
cycles do not grow the resident memory.
"""
import ctypes
import json
import math
import os
import shutil
import subprocess
import sys
import threading
import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2Discard,
    fmi2Error,
    fmi2Fatal,
    fmi2LastSuccessfulTime,
    fmi2Terminated,
)
from fmpy.logging import addLoggerProxy
from fmpy.validation import validate_fmu

from conftest import FMU_DIR, fmu_path

FMI2_FUNCTIONS = sorted(
    "fmi2" + n
    for n in """GetTypesPlatform GetVersion SetDebugLogging Instantiate FreeInstance
    SetupExperiment EnterInitializationMode ExitInitializationMode Terminate Reset
    GetReal GetInteger GetBoolean GetString SetReal SetInteger SetBoolean SetString
    GetFMUstate SetFMUstate FreeFMUstate SerializedFMUstateSize SerializeFMUstate
    DeSerializeFMUstate GetDirectionalDerivative SetRealInputDerivatives
    GetRealOutputDerivatives DoStep CancelStep GetStatus GetRealStatus
    GetIntegerStatus GetBooleanStatus GetStringStatus""".split()
)
assert len(FMI2_FUNCTIONS) == 34
# Not FMI: what `cargo xtask fmu` asks the built library (fmi_export::package).
PACKAGE_INFO = "fmi_export_package_info"

ALL_FMUS = sorted(str(p) for p in FMU_DIR.glob("*.fmu"))
H = 0.01


def test_the_test_model_is_packaged():
    assert fmu_path("MassSpringDamper") in ALL_FMUS


# ---------------------------------------------------------------- every FMU


@pytest.mark.parametrize("path", ALL_FMUS, ids=os.path.basename)
def test_fmpy_validate_finds_no_problem(path):
    assert validate_fmu(path) == []


@pytest.mark.parametrize("path", ALL_FMUS, ids=os.path.basename)
def test_simulate_fmu_runs(path):
    md = read_model_description(path)
    de = md.defaultExperiment
    start, step = float(de.startTime or 0.0), float(de.stepSize)
    # 50 communication steps of the default experiment: enough to run every
    # code path of a step, short enough for every FMU in a test suite.
    stop = min(float(de.stopTime), start + 50 * step)
    result = simulate_fmu(path, start_time=start, stop_time=stop, step_size=step, output_interval=step)
    assert len(result) == round((stop - start) / step) + 1
    assert result["time"][-1] == pytest.approx(stop)
    outputs = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    for name in outputs:
        assert np.all(np.isfinite(result[name])), name


@pytest.mark.parametrize("path", ALL_FMUS, ids=os.path.basename)
def test_the_binary_exports_the_34_functions_and_the_package_info(path, tmp_path):
    md = read_model_description(path)
    so = f"binaries/linux64/{md.coSimulation.modelIdentifier}.so"
    with zipfile.ZipFile(path) as z:
        z.extract(so, tmp_path)
    out = subprocess.run(
        ["nm", "-D", "--defined-only", str(tmp_path / so)], check=True, capture_output=True, text=True
    ).stdout
    symbols = sorted(line.split()[-1] for line in out.splitlines() if line.strip())
    assert symbols == sorted(FMI2_FUNCTIONS + [PACKAGE_INFO])


# ------------------------------------------------------- MassSpringDamper


@pytest.fixture(scope="module")
def msd():
    """The extracted test model and its value references by name."""
    path = fmu_path("MassSpringDamper")
    unzipdir = extract(path)
    md = read_model_description(path)
    yield unzipdir, md, {v.name: v.valueReference for v in md.modelVariables}
    shutil.rmtree(unzipdir, ignore_errors=True)


class Log:
    """fmi2CallbackFunctions whose logger keeps the formatted messages (fmpy's
    native proxy does the printf formatting)."""

    def __init__(self):
        self.messages = []
        self.callbacks = fmi2CallbackFunctions()
        self._logger = fmi2CallbackLoggerTYPE(self._log)
        self.callbacks.logger = self._logger
        # No memory callbacks: the FMUs declare canNotUseMemoryManagementFunctions.
        addLoggerProxy(ctypes.byref(self.callbacks))

    def _log(self, env, instance, status, category, message):
        self.messages.append((instance.decode(), status, category.decode(), message.decode()))

    def errors(self):
        return [m for (_, s, _, m) in self.messages if s >= fmi2Error]


# fmpy's FMU2Slave changes the process's working directory to the binary's
# folder while it loads the library and then changes it back. Two threads
# loading at once restore each other's folder, and the process is left in a
# binaries/ folder that is later removed: loads take turns.
_FMPY_LOAD = threading.Lock()


def slave(msd, name="msd", log=None):
    unzipdir, md, _ = msd
    with _FMPY_LOAD:
        s = FMU2Slave(
            guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name
        )
    s.instantiate(callbacks=log.callbacks if log else None, loggingOn=log is not None)
    return s


def initialized(msd, m=1.0, name="msd", log=None):
    vr = msd[2]
    s = slave(msd, name, log)
    s.setReal([vr["m"]], [m])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    return s


def run(s, vr, first, n):
    """Steps first..first+n (step k starts at k*H, F = sin(3 t) held over it);
    (x, v, a, energy) after each, as exact floats."""
    out = []
    refs = [vr["x"], vr["v"], vr["a"], vr["energy"]]
    for k in range(first, first + n):
        t = k * H
        s.setReal([vr["F"]], [math.sin(3.0 * t)])
        s.doStep(t, H)
        out.append(tuple(s.getReal(refs)))
    return out


def lone_run(msd, m, n):
    s = initialized(msd, m)
    try:
        return run(s, msd[2], 0, n)
    finally:
        s.terminate()
        s.freeInstance()


def refused(call):
    with pytest.raises(FMICallException) as e:
        call()
    assert e.value.status == fmi2Error
    return e.value


def test_a_wrong_order_call_is_an_error_and_the_process_lives_on(msd):
    log = Log()
    s = slave(msd, "order", log)
    refused(lambda: s.doStep(0.0, H))
    assert log.errors()[-1] == "fmi2DoStep: may not be called in state instantiated"
    refused(lambda: s.exitInitializationMode())
    refused(lambda: s.terminate())
    s.freeInstance()
    assert lone_run(msd, 1.0, 10) == lone_run(msd, 1.0, 10)


def test_an_unknown_value_reference_is_an_error(msd):
    log = Log()
    s = initialized(msd, log=log)
    refused(lambda: s.getReal([9999]))
    assert log.errors()[-1] == "fmi2GetReal: value reference 9999 does not exist"
    s.freeInstance()


def test_a_nan_input_is_an_error_and_changes_nothing(msd):
    vr = msd[2]
    for bad in (float("nan"), float("inf"), -float("inf")):
        log = Log()
        s = initialized(msd, log=log)
        s.setReal([vr["F"]], [2.5])
        refused(lambda: s.setReal([vr["F"]], [bad]))
        assert log.errors()[-1] == f"fmi2SetReal: `F` (value reference {vr['F']}) cannot be set to {bad}".replace(
            "nan", "NaN"
        )
        assert s.getReal([vr["F"]]) == [2.5]
        s.freeInstance()


def test_a_garbage_serialized_state_is_an_error(msd):
    log = Log()
    s = initialized(msd, log=log)
    state = s.getFMUstate()
    good = s.serializeFMUstate(state)
    s.freeFMUstate(state)
    refused(lambda: s.deSerializeFMUstate(b"this is not an FMU state"))
    assert "bad magic bytes" in log.errors()[-1]
    for pos in (0, len(good) // 2, len(good) - 1):
        bad = bytearray(good)
        bad[pos] ^= 0x40
        refused(lambda: s.deSerializeFMUstate(bytes(bad)))
    refused(lambda: s.deSerializeFMUstate(good[:-1]))
    # The good bytes still work, even from the error state.
    state = s.deSerializeFMUstate(good)
    s.setFMUstate(state)
    s.freeFMUstate(state)
    s.doStep(0.0, H)
    s.freeInstance()


def test_get_and_set_fmu_state_continue_bit_identically(msd):
    vr = msd[2]
    s = initialized(msd, m=1.7)
    run(s, vr, 0, 40)
    state = s.getFMUstate()
    first = run(s, vr, 40, 60)
    s.setFMUstate(state)
    assert run(s, vr, 40, 60) == first
    s.freeFMUstate(state)
    s.freeInstance()


def test_serialize_and_deserialize_continue_bit_identically_in_another_instance(msd):
    vr = msd[2]
    a = initialized(msd, m=1.7, name="a")
    run(a, vr, 0, 40)
    state = a.getFMUstate()
    data = a.serializeFMUstate(state)
    a.freeFMUstate(state)
    expect = run(a, vr, 40, 60)
    b = slave(msd, "b")
    state = b.deSerializeFMUstate(data)
    b.setFMUstate(state)
    b.freeFMUstate(state)
    assert run(b, vr, 40, 60) == expect
    a.freeInstance()
    b.freeInstance()


def test_reset_then_a_rerun_gives_the_same_result(msd):
    vr = msd[2]
    s = initialized(msd, m=2.0)
    first = run(s, vr, 0, 100)
    s.reset()
    # Reset restores the defaults: set the same mass again.
    s.setReal([vr["m"]], [2.0])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    assert run(s, vr, 0, 100) == first
    s.freeInstance()


def test_discard_and_the_status_queries(msd):
    vr = msd[2]
    s = slave(msd)
    s.setReal([vr["test.discard_at"]], [0.025])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.doStep(0.0, H)
    s.doStep(H, H)
    with pytest.raises(FMICallException) as e:
        s.doStep(2 * H, H)
    assert e.value.status == fmi2Discard
    assert s.getBooleanStatus(fmi2Terminated) is True
    assert s.getRealStatus(fmi2LastSuccessfulTime) == 2 * H
    s.terminate()
    s.freeInstance()


def test_a_panic_is_fatal_and_the_process_lives_on(msd):
    vr = msd[2]
    log = Log()
    s = slave(msd, "p", log)
    s.setReal([vr["test.panic_at"]], [0.005])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    with pytest.raises(FMICallException) as e:
        s.doStep(0.0, H)
    assert e.value.status == fmi2Fatal
    assert log.messages[-1][1:] == (
        fmi2Fatal,
        "logStatusFatal",
        "fmi2DoStep: internal error (panic): test.panic_at = 0.005 reached",
    )
    s.freeInstance()
    assert lone_run(msd, 1.0, 5) == lone_run(msd, 1.0, 5)


def test_two_interleaved_instances_match_a_lone_run(msd):
    vr = msd[2]
    expect_a, expect_b = lone_run(msd, 1.0, 150), lone_run(msd, 3.0, 150)
    a, b = initialized(msd, 1.0, "a"), initialized(msd, 3.0, "b")
    got_a, got_b = [], []
    for k in range(150):
        got_a += run(a, vr, k, 1)
        got_b += run(b, vr, k, 1)
    assert (got_a, got_b) == (expect_a, expect_b)
    a.freeInstance()
    b.freeInstance()


def test_four_threads_each_with_its_own_instance_match_a_lone_run(msd):
    vr = msd[2]
    masses = [0.5, 1.0, 2.0, 4.0]
    expect = [lone_run(msd, m, 300) for m in masses]
    got = [None] * 4
    # Every thread starts its run at the same moment so they truly overlap
    # (ctypes releases the GIL during each FMI call).
    barrier = threading.Barrier(4)

    def work(i):
        s = initialized(msd, masses[i], f"t{i}")
        barrier.wait()
        got[i] = run(s, vr, 0, 300)
        s.freeInstance()

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert got == expect


def test_instantiate_free_cycles_do_not_grow_memory(msd):
    unzipdir, md, vr = msd
    probe = os.path.join(os.path.dirname(__file__), "memory_probe.py")
    out = subprocess.run(
        [sys.executable, probe, unzipdir, md.guid, md.coSimulation.modelIdentifier, str(H)],
        capture_output=True, text=True, check=True,
    )
    m = json.loads(out.stdout)
    growth, per_instance = m["growth"], m["per_instance"]

    # glibc keeps up to M_TRIM_THRESHOLD (128 KiB) of freed heap resident,
    # so growth below that is not a leak. Above it, a leak of a quarter of an
    # instance per cycle would already show; the test must be able to see it.
    trim = 128 * 1024
    assert 300 * per_instance / 4 > trim, f"an instance costs only {per_instance:.0f} B: test too weak"
    assert growth <= max(300 * per_instance / 4, trim), (
        f"300 cycles grew RSS by {growth} B; one instance costs {per_instance:.0f} B"
    )
