"""Fuzz test of the FMI 2.0 C API of every packaged FMU (fuzz_worker.py).

Random call sequences (random orders, value references, NaN/inf/huge/
denormal values, parameters at and inside their declared ranges, odd step
sizes, strings, changed serialized states, reset/free/instantiate cycles)
run in batches, each in a subprocess with an address-space limit, so that
an abort, a segfault or an over-allocation is a detected failure instead of
the end of pytest (or of the machine). A failure is a signal, a hang (no
sequence finished for FUZZ_HANG seconds), fmi2Fatal, "panicked at" on
stderr, or a NaN/inf Real output after an OK step; the test then shrinks
the sequence (drops calls while it still fails the same way) and prints
the seed and a ready-to-paste reproduction.

FUZZ_SEED (default 1) makes a run reproducible; FUZZ_SECONDS (default 100)
is the budget over the six FMUs (FUZZ_SECONDS=3600 for a long run);
FUZZ_KEEP_GOING=1 goes on after a failure and reports every one at the end
(the first few shrunk).
"""
import json
import os
import pathlib
import select
import subprocess
import sys
import tempfile
import time
import zipfile

import pytest

from conftest import fmu_path

HERE = pathlib.Path(__file__).resolve().parent
MODELS = ["KitePlant", "OceanFlow", "KiteController", "CourseController", "TemplateController",
          "MassSpringDamper"]
SEED = os.environ.get("FUZZ_SEED", "1")
SECONDS = float(os.environ.get("FUZZ_SECONDS", "100"))
# A sequence is a few dozen calls. The slowest legitimate calls are bounded
# by the FMUs' budgets: a turbulence set-up at OceanFlow's work limit (5e10
# operations, ~20 s on one idle core) and a step at KitePlant's 1e6
# sub-steps (a few seconds); anything slower is a hang.
HANG = float(os.environ.get("FUZZ_HANG", "30"))
BATCH = 10.0  # seconds of sequences per subprocess
MEMORY_GIB = 3.0
SHRINK_SECONDS = 120.0
KEEP_GOING = os.environ.get("FUZZ_KEEP_GOING", "") not in ("", "0")
SHRUNK = 3  # failures shrunk per FMU


def run_job(job, timeout):
    """Run one worker job; returns (failure or None, finished sequences,
    calls). A failure is a dict with `kind`, `index` and `detail`."""
    proc = subprocess.Popen(
        [sys.executable, str(HERE / "fuzz_worker.py")],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        cwd=job["unpacked"],
    )
    proc.stdin.write(json.dumps(job).encode())
    proc.stdin.close()
    done, calls, current, fail = 0, 0, job.get("first", 0), None
    buf = b""
    while True:
        ready, _, _ = select.select([proc.stdout], [], [], timeout)
        if not ready:
            proc.kill()
            fail = {"kind": "hang", "detail": f"no sequence finished within {timeout:.0f} s"}
            break
        chunk = os.read(proc.stdout.fileno(), 65536)
        if not chunk:
            break
        buf += chunk
        *lines, buf = buf.split(b"\n")
        for line in lines:
            if line.startswith(b"S "):
                _, i, calls = line.split()
                done, current, calls = done + 1, int(i) + 1, int(calls)
            elif line.startswith(b"F "):
                info = json.loads(line[2:])
                fail = {"kind": info["kind"], "detail": info}
    proc.wait()
    err = proc.stderr.read().decode("utf-8", "replace")
    err_file = pathlib.Path(job["unpacked"]) / "fuzz-worker-stderr.txt"
    if err_file.exists():
        err += err_file.read_text("utf-8", "replace")
        err_file.unlink()
    proc.stdout.close()
    proc.stderr.close()
    if fail is None:
        if "panicked at" in err:
            fail = {"kind": "panic on stderr", "detail": err[err.index("panicked at"):][:2000]}
        elif proc.returncode < 0:
            fail = {"kind": f"signal {-proc.returncode}", "detail": err[:2000]}
        elif proc.returncode != 0:
            fail = {"kind": f"exit {proc.returncode}", "detail": err[-2000:]}
    elif fail["kind"] == "hang":
        fail["detail"] += "; stderr: " + err[-500:]
    if fail is not None:
        fail["index"] = fail["detail"]["index"] if isinstance(fail["detail"], dict) else current
    return fail, done, calls


def fails_alike(unpacked, calls, kind):
    job = {"unpacked": unpacked, "calls": calls, "memory_gib": MEMORY_GIB}
    fail, _, _ = run_job(job, min(HANG, 10.0))
    return fail is not None and fail["kind"] == kind


def shrink(unpacked, calls, kind):
    """Drop chunks, then single calls, while the sequence fails alike."""
    end = time.monotonic() + SHRINK_SECONDS
    chunk = max(len(calls) // 2, 1)
    while chunk >= 1 and time.monotonic() < end:
        i, changed = 0, False
        while i < len(calls) and time.monotonic() < end:
            trial = calls[:i] + calls[i + chunk:]
            if trial and fails_alike(unpacked, trial, kind):
                calls, changed = trial, True
            else:
                i += chunk
        if not changed:
            chunk //= 2
    return calls


def snippet(model, calls):
    lines = ",\n    ".join(json.dumps(c).replace("NaN", "nan").replace("Infinity", "inf") for c in calls)
    return (
        "import sys; sys.path.insert(0, 'tests/python')\n"
        "from math import inf, nan\n"
        "from fuzz_worker import replay\n"
        f"replay('target/fmu/{model}.fmu', [\n    {lines},\n])\n"
    )


@pytest.mark.parametrize("model", MODELS)
def test_fuzz_c_api(model):
    # Unpacked into a folder removed at the end, also on failure.
    with tempfile.TemporaryDirectory(prefix="fuzz-") as unpacked:
        with zipfile.ZipFile(fmu_path(model)) as z:
            z.extractall(unpacked)
        fuzz(model, unpacked)


def fuzz(model, unpacked):
    budget = SECONDS / len(MODELS)
    start = time.monotonic()
    first = sequences = calls = 0
    failures = []
    while time.monotonic() - start < budget and (KEEP_GOING or not failures):
        seconds = min(BATCH, budget - (time.monotonic() - start))
        job = {"unpacked": unpacked, "seed": SEED, "first": first, "seconds": seconds, "memory_gib": MEMORY_GIB}
        fail, done, n = run_job(job, HANG)
        sequences, calls = sequences + done, calls + n
        first += done
        if fail is not None:
            fail["after"] = time.monotonic() - start
            failures.append(fail)
            first = fail["index"] + 1
    elapsed = time.monotonic() - start
    print(f"{model}: seed {SEED}, {sequences} sequences, {calls} calls in {elapsed:.1f} s "
          f"({calls / max(elapsed, 1e-9):.0f} calls/s), {len(failures)} failures")
    if not failures:
        return
    sys.path.insert(0, str(HERE))
    from fuzz_worker import Model, sequence

    reports = []
    for fail in failures[:SHRUNK]:
        bad = sequence(SEED, model, fail["index"], Model(unpacked))
        small = shrink(unpacked, bad, fail["kind"])
        reports.append(
            f"{model}: {fail['kind']} in sequence {fail['index']} of FUZZ_SEED={SEED} "
            f"after {fail['after']:.1f} s\n{json.dumps(fail['detail'])[:3000]}\n"
            f"shrunk from {len(bad)} to {len(small)} calls; reproduce with:\n\n{snippet(model, small)}"
        )
    more = [f"{f['kind']} in sequence {f['index']}" for f in failures[SHRUNK:]]
    pytest.fail("\n\n".join(reports) + (f"\n\nand: {', '.join(more)}" if more else ""), pytrace=False)
