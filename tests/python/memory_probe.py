"""Resident-memory probe for test_layer.py, run in a fresh Python process so
that heap slack left by earlier tests in the pytest process (freed memory the
allocator keeps) cannot hide or fake a leak.

    python memory_probe.py UNZIPDIR GUID MODEL_IDENTIFIER STEP

prints JSON {"growth": bytes over 300 cycles, "per_instance": bytes}.
"""
import json
import os
import sys

from fmpy.fmi2 import FMU2Slave


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def measure(unzipdir, guid, model_identifier, h):
    # One loaded library; each cycle is fmi2Instantiate ... fmi2FreeInstance
    # with a short run and an FMU state in between.
    s = FMU2Slave(guid=guid, unzipDirectory=unzipdir, modelIdentifier=model_identifier)

    def live_instance():
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        s.doStep(0.0, h)
        state = s.getFMUstate()
        s.serializeFMUstate(state)
        s.freeFMUstate(state)
        return s.component

    def cycle():
        s.fmi2FreeInstance(live_instance())

    for _ in range(50):  # warm up the allocators of Python and Rust
        cycle()
    before = rss_bytes()
    for _ in range(300):
        cycle()
    growth = rss_bytes() - before

    # What one live instance costs: hold 300 at once.
    held = [live_instance() for _ in range(300)]
    per_instance = (rss_bytes() - before - growth) / 300
    for c in held:
        s.fmi2FreeInstance(c)
    s.freeLibrary()
    return {"growth": growth, "per_instance": per_instance}


if __name__ == "__main__":
    unzipdir, guid, model_identifier, h = sys.argv[1:5]
    print(json.dumps(measure(unzipdir, guid, model_identifier, float(h))))
