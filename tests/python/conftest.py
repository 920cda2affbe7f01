"""Shared fixtures: the packaged FMUs of `cargo xtask fmu`.

KITE_FMU_DIR (set by `cargo xtask test`) points at target/fmu; a missing
FMU is a test failure, never a skip. The Python package `oceankite` is
imported from python/ of the checkout (also by the processes the tests
start, such as Dask's workers: PYTHONPATH).
"""
import os
import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = pathlib.Path(os.environ.get("KITE_FMU_DIR", ROOT / "target" / "fmu"))
PYTHON = ROOT / "python"
sys.path.insert(0, str(PYTHON))
os.environ["PYTHONPATH"] = os.pathsep.join(
    [str(PYTHON)] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p])


def fmu_path(model_identifier: str) -> str:
    path = FMU_DIR / f"{model_identifier}.fmu"
    if not path.exists():
        raise FileNotFoundError(f"{path} missing: run `cargo xtask fmu`")
    return str(path)


@pytest.fixture(scope="session")
def fmu_dir() -> pathlib.Path:
    return FMU_DIR


# fmpy's native logger proxy (fmpy/logging) remembers the last Python logger
# it wrapped in a process-wide variable. A test that passes its own `logger`
# to simulate_fmu leaves that variable pointing at a callback Python frees
# after the test, and the next FMU2Slave using fmpy's default callbacks then
# logs through freed memory (a crash inside fmpy, seen as SIGSEGV/SIGILL).
# After every test, re-install fmpy's default logger behind the proxy.
_KEEP_ALIVE = []


@pytest.fixture(autouse=True)
def _restore_fmpy_default_logger():
    yield
    import ctypes

    from fmpy import fmi2
    from fmpy.logging import addLoggerProxy

    cb = fmi2.fmi2CallbackLoggerTYPE(fmi2.printLogMessage)
    _KEEP_ALIVE.append(cb)
    fmi2.defaultCallbacks.logger = cb
    addLoggerProxy(ctypes.byref(fmi2.defaultCallbacks))


@pytest.fixture(autouse=True)
def _working_directory_unchanged(request):
    """fmpy changes the working directory while it loads an FMU's binary
    and does not change it back when the load fails (nor, when two threads
    load at once, to the right folder); the folder is then
    removed with the unpacked FMU, and every later test that asks for the
    working directory fails far from the cause. A test that leaves it
    changed is an error of that test, and the next one starts where the
    session started."""
    before = os.getcwd()
    yield
    try:
        now = os.getcwd()
    except FileNotFoundError:
        now = "(a removed folder)"
    if now != before:
        os.chdir(before)
        pytest.fail(f"the test left the working directory at {now}, not {before}")
