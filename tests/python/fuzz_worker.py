"""The FMI 2.0 C API fuzzer's generator and executor (used by test_fuzz.py).

A *call* is a JSON list `[op, args...]`; a *sequence* is a list of calls.
`generate` draws a sequence from a `random.Random` and an FMU's
modelDescription; `Runner` executes one through ctypes on the FMU's shared
library, directly (no fmpy in between), so every argument the C API admits
reaches the FMU as it is: out-of-range value references, NaN, infinities,
denormals, non-UTF-8 strings, NULL arrays, bit-flipped, truncated and
re-checksummed serialized states.

Run as a script (by test_fuzz.py, in a subprocess with an address-space
limit) it reads one JSON job from stdin and writes one line per finished
sequence to stdout (`S <index> <calls>`), then `D`. A bug is reported as
`F <json>` and exit code 3: a call returned fmi2Fatal (the layer returns it
only for a caught panic) or a Real output was NaN/infinite after an OK step.
A hang, a signal (abort, segfault, out of memory) or "panicked at" on stderr
is seen by the parent.

`replay(fmu, calls)` runs a sequence in the current process (the snippet
test_fuzz.py prints on a failure calls it).
"""
import ctypes
import json
import math
import os
import random
import resource
import struct
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile
import zlib

OK, WARNING, DISCARD, ERROR, FATAL = 0, 1, 2, 3, 4
FMI2_FUNCTIONS = """GetTypesPlatform GetVersion SetDebugLogging Instantiate FreeInstance
    SetupExperiment EnterInitializationMode ExitInitializationMode Terminate Reset
    GetReal GetInteger GetBoolean GetString SetReal SetInteger SetBoolean SetString
    GetFMUstate SetFMUstate FreeFMUstate SerializedFMUstateSize SerializeFMUstate
    DeSerializeFMUstate GetDirectionalDerivative SetRealInputDerivatives
    GetRealOutputDerivatives DoStep CancelStep GetStatus GetRealStatus
    GetIntegerStatus GetBooleanStatus GetStringStatus""".split()

# Serialized state layout (fmi-export/src/state.rs):
# MAGIC(8) | guid length u32 | guid | payload length u64 | CRC-32 u32 | payload
STATE_MAGIC = b"KFMUST01"
# Where a worker's stderr goes, in the unpacked FMU's folder.
STDERR_FILE = "fuzz-worker-stderr.txt"

# ------------------------------------------------------------ the model


class Model:
    """What the generator needs from modelDescription.xml."""

    def __init__(self, unpacked):
        root = ET.parse(os.path.join(unpacked, "modelDescription.xml")).getroot()
        self.guid = root.get("guid")
        self.identifier = root.find("CoSimulation").get("modelIdentifier")
        de = root.find("DefaultExperiment")
        self.step = float(de.get("stepSize", "0.01")) if de is not None else 0.01
        self.stop = float(de.get("stopTime", "10")) if de is not None else 10.0
        self.categories = [c.get("name") for c in root.iter("Category")]
        self.vars = []
        # A test model's documented hooks that panic on purpose (to test the
        # layer's catch_unwind) are not fuzzed, and their panic (reached
        # through a changed state) is not a bug.
        self.panic_hooks = []
        for sv in root.find("ModelVariables"):
            desc = sv.get("description", "")
            if desc.startswith("test hook") and "panic" in desc:
                self.panic_hooks.append(sv.get("name"))
                continue
            t = sv[0]
            v = {
                "name": sv.get("name"),
                "vr": int(sv.get("valueReference")),
                "type": t.tag,
                "causality": sv.get("causality", "local"),
                "variability": sv.get("variability", "continuous"),
                "description": sv.get("description", ""),
                "start": t.get("start"),
                "min": t.get("min"),
                "max": t.get("max"),
            }
            self.vars.append(v)
        self.resources = sorted(os.listdir(os.path.join(unpacked, "resources"))) if os.path.isdir(
            os.path.join(unpacked, "resources")
        ) else []
        self.unpacked = unpacked

    def of(self, typ, causalities=None):
        return [v for v in self.vars if v["type"] == typ and (causalities is None or v["causality"] in causalities)]


# ------------------------------------------------------------ values

SPECIAL_REALS = [
    math.nan, math.inf, -math.inf, 1e308, -1e308, 1.7976931348623157e308, -1.7976931348623157e308,
    5e-324, -5e-324, 2.2250738585072014e-308, 1e-300, -1e-300, 0.0, -0.0, 1e300, -1e300, 1e30, -1e30,
]
SPECIAL_INTS = [0, 1, -1, 2, 2**31 - 1, -(2**31), 2**31 - 2, -(2**31) + 1, 255, 65535, 100000, 10**9]


def _f(x, default):
    return default if x is None else float(x)


def real_value(rng, v):
    """A Real for `v`: mostly at or inside its declared range (its bounds,
    next to them, log-uniform magnitudes), sometimes special or outside."""
    lo, hi = _f(v["min"], -math.inf), _f(v["max"], math.inf)
    start = _f(v["start"], 0.0)
    r = rng.random()
    if r < 0.12:
        return rng.choice(SPECIAL_REALS)
    if r < 0.22:
        return start
    if r < 0.32 and (math.isfinite(lo) or math.isfinite(hi)):
        b = rng.choice([x for x in (lo, hi) if math.isfinite(x)])
        return rng.choice([b, math.nextafter(b, 0.0), math.nextafter(b, math.inf), math.nextafter(b, -math.inf),
                           b + 1e-9 * (abs(b) or 1), b - 1e-9 * (abs(b) or 1)])
    if r < 0.45:
        return start * rng.choice([-1.0, 0.0, 0.5, 2.0, 10.0, 1e3, 1e6, 1e-3, 1e-6])
    # A log-uniform magnitude over the whole double range, clipped into the
    # declared range (so that huge and tiny values *inside* it are tried).
    mag = 10.0 ** rng.uniform(-320, 308)
    x = mag if (lo >= 0 or rng.random() < 0.5) else -mag
    if rng.random() < 0.8:
        x = min(max(x, lo), hi)
    return x


def int_value(rng, v):
    lo, hi = int(_f(v["min"], -(2**31))), int(_f(v["max"], 2**31 - 1))
    start = int(_f(v["start"], 0))
    r = rng.random()
    if r < 0.15:
        return rng.choice(SPECIAL_INTS + [-x for x in SPECIAL_INTS])
    if r < 0.3:
        return start
    if r < 0.5:
        return rng.choice([lo, hi, lo + 1, hi - 1, lo - 1, hi + 1])
    if r < 0.7:
        return rng.randint(lo, hi)
    # log-uniform inside the range
    span = max(hi - lo, 1)
    return lo + int(10 ** rng.uniform(0, math.log10(span)))


def clamp_int(x):
    return max(-(2**31), min(2**31 - 1, int(x)))


GARBAGE_STRINGS = [
    "", " ", "%s%s%s%n%n", "\\", "..", "../../../../etc/passwd", "/", "/nonexistent/dir/file.csv",
    "/dev/null", "/etc/passwd", "/proc/self/maps", "nul\x01ctrl", "A" * 10000, "é\u00ff\u4e2d",
    "file:///nonexistent", "C:\\Windows\\x.csv", "resources/", "*", "-1", "1e308", "nan",
]


def string_value(rng, v, model):
    r = rng.random()
    words = [w for w in "".join(c if c.isalnum() or c in "_." else " " for c in v["description"]).split()
             if len(w) > 2]
    if r < 0.2 and v["start"] is not None:
        return v["start"]
    if r < 0.35 and model.resources:
        return rng.choice(model.resources)
    if r < 0.45 and model.resources:
        return os.path.join(model.unpacked, "resources", rng.choice(model.resources))
    if r < 0.6 and words:
        return rng.choice(words)
    if r < 0.7:
        # Non-UTF-8 bytes, passed as latin-1 code points (see Runner.cstr).
        return "\x00bytes:" + bytes(rng.randrange(256) for _ in range(rng.randrange(1, 20))).hex()
    return rng.choice(GARBAGE_STRINGS)


def step_size(rng, model):
    h = model.step
    r = rng.random()
    if r < 0.8:
        return h * rng.choice([1.0, 1.0, 1.0, 0.5, 2.0, 0.1, 10.0, 1.0 / 3.0])
    return rng.choice([0.0, -h, math.nan, math.inf, -math.inf, 1e308, -1e308, 5e-324, 1e-300, 1e-12,
                       1e300, 1e30, 1e9, 100.0, h * 1e3])


# ------------------------------------------------------------ generator

SLOTS = 2  # instances per sequence


def pick_vrs(rng, model, typ, causalities):
    pool = model.of(typ, causalities) or model.of(typ) or []
    r = rng.random()
    if r < 0.04:
        return None, rng.randrange(1, 4)  # a NULL array with nvr > 0
    if r < 0.1 or not pool:
        n = len(model.vars)
        return [rng.choice([n, n + 1, 2**31, 2**32 - 1, rng.randrange(0, 2**32), -1 & 0xFFFFFFFF])
                for _ in range(rng.randrange(1, 3))], None
    if r < 0.13:
        return [v["vr"] for v in pool], None
    return [rng.choice(pool)["vr"] for _ in range(rng.randrange(1, 4))], None


def var_of(model, vr):
    for v in model.vars:
        if v["vr"] == vr:
            return v
    return {"min": None, "max": None, "start": None, "description": "", "type": "?"}


def set_call(rng, model, slot, typ=None, causalities=("parameter", "input"), single=False):
    typ = typ or rng.choice(["Real", "Real", "Real", "Integer", "Boolean", "String"])
    vrs, null_n = pick_vrs(rng, model, typ, causalities)
    if single and vrs:
        vrs = vrs[:1]
    op = {"Real": "setR", "Integer": "setI", "Boolean": "setB", "String": "setS"}[typ]
    if vrs is None:
        return [op, slot, None, null_n, None]
    if typ == "Real":
        vals = [real_value(rng, var_of(model, vr)) for vr in vrs]
    elif typ == "Integer":
        vals = [clamp_int(int_value(rng, var_of(model, vr))) for vr in vrs]
    elif typ == "Boolean":
        vals = [rng.choice([0, 1, 1, 0, 2, -1, 255]) for _ in vrs]
    else:
        vals = [string_value(rng, var_of(model, vr), model) for vr in vrs]
    if rng.random() < 0.03:
        return [op, slot, vrs, len(vrs), None]  # NULL value array
    return [op, slot, vrs, len(vrs), vals]


def get_call(rng, model, slot):
    typ = rng.choice(["Real", "Real", "Integer", "Boolean", "String"])
    vrs, null_n = pick_vrs(rng, model, typ, None)
    op = {"Real": "getR", "Integer": "getI", "Boolean": "getB", "String": "getS"}[typ]
    return [op, slot, vrs, null_n if vrs is None else len(vrs)]


def mutation(rng):
    r = rng.random()
    if r < 0.25:
        return ["none"]
    if r < 0.4:
        return ["flip", rng.random(), rng.randrange(8)]
    if r < 0.5:
        return ["trunc", rng.random()]
    if r < 0.55:
        return ["garbage", rng.randrange(0, 200), rng.randrange(2**32)]
    if r < 0.6:
        return ["header", rng.randrange(4), rng.randrange(2**32)]
    # A payload change with the CRC-32 recomputed: the layer's checksum no
    # longer protects; what is decoded must be validated.
    if r < 0.8:
        return ["payload", rng.random(), rng.randrange(256)]
    return ["payload_f64", rng.random(), rng.choice(SPECIAL_REALS + [1.0, -1.0, 1e6, 123456.789])]


def random_call(rng, model):
    slot = rng.randrange(SLOTS)
    op = rng.choice([
        "inst", "free", "setup", "enter", "exit", "term", "reset", "debug", "set", "set", "get", "get",
        "step", "step", "cancel", "status", "gstate", "sstate", "fstate", "ser", "deser", "dd", "sRID",
        "gROD", "tp", "ver", "null",
    ])
    if op == "inst":
        return inst_call(rng, model, slot)
    if op == "setup":
        return setup_call(rng, model, slot)
    if op == "debug":
        cats = rng.sample(model.categories + ["noSuchCategory", ""], rng.randrange(0, 3))
        return ["debug", slot, rng.choice([0, 1, 2]), None if rng.random() < 0.1 else cats]
    if op == "set":
        return set_call(rng, model, slot, causalities=None)
    if op == "get":
        return get_call(rng, model, slot)
    if op == "step":
        return step_call(rng, model, slot, current=rng.random() < 0.7)
    if op == "status":
        return ["status", slot, rng.randrange(5), rng.choice([0, 1, 2, 3, 4, 5, -1, 99])]
    if op in ("gstate", "sstate", "fstate"):
        return [op, slot, rng.randrange(3)]
    if op == "ser":
        return ["ser", slot, rng.randrange(3), rng.randrange(2), rng.random() < 0.1]
    if op == "deser":
        return ["deser", slot, rng.randrange(2), mutation(rng), rng.randrange(3)]
    if op == "null":
        # An FMI function called with a NULL instance.
        return ["null", rng.choice(FMI2_FUNCTIONS)]
    return [op, slot]


def inst_call(rng, model, slot, valid=False):
    if valid or rng.random() < 0.8:
        return ["inst", slot, 1, "ok", "ok", 0, rng.choice([0, 1])]
    return ["inst", slot, rng.choice([0, 1, 2, -1]), rng.choice(["ok", "", "{bad-guid}", None]),
            rng.choice(["ok", "", None, "file:///nonexistent", "not a uri", "file:///dev/null",
                        "http://example.com/x"]), rng.choice([0, 1]), rng.choice([0, 1])]


def setup_call(rng, model, slot):
    if rng.random() < 0.8:
        stop_def = rng.random() < 0.5
        return ["setup", slot, 0, 0.0, 0.0, int(stop_def), model.stop]
    return ["setup", slot, rng.choice([0, 1]), rng.choice(SPECIAL_REALS + [1e-6]),
            rng.choice(SPECIAL_REALS + [0.0, 1.0, -1.0]), rng.choice([0, 1]),
            rng.choice(SPECIAL_REALS + [model.stop, 1.0])]


def step_call(rng, model, slot, current=True):
    t = "cur" if current else rng.choice(["cur", 0.0, -1.0, math.nan, 1e308, 5e-324, 1.0])
    return ["step", slot, t, step_size(rng, model), rng.choice([0, 1])]


def lifecycle(rng, model):
    """An instance taken through the usual life, with values drawn as
    above, state operations on the way and random calls mixed in."""
    s = 0
    calls = [inst_call(rng, model, s, valid=rng.random() < 0.9)]
    if rng.random() < 0.3:
        calls.append(["debug", s, 1, rng.sample(model.categories, rng.randrange(1, 3))])
    if rng.random() < 0.9:
        calls.append(setup_call(rng, model, s))
    # Few parameters, one value each: one extreme value at a time, so that
    # the initialization it leads to is usually reached rather than another
    # bad value's error.
    for _ in range(rng.choice([0, 1, 1, 1, 2, 2, 3, 6])):
        calls.append(set_call(rng, model, s, causalities=("parameter",), single=True))
    calls.append(["enter", s])
    for _ in range(rng.randrange(0, 3)):
        calls.append(rng.choice([set_call(rng, model, s), get_call(rng, model, s)]))
    calls.append(["exit", s])
    for k in range(rng.randrange(0, 25)):
        if rng.random() < 0.4:
            calls.append(set_call(rng, model, s, causalities=("input",)))
        calls.append(step_call(rng, model, s, current=rng.random() < 0.95))
        if rng.random() < 0.3:
            calls.append(get_call(rng, model, s))
        if rng.random() < 0.12:
            st = rng.randrange(2)
            calls += [["gstate", s, st], ["ser", s, st, 0, False],
                      ["deser", s, 0, mutation(rng), 2], ["sstate", s, 2]]
        if rng.random() < 0.04:
            calls.append(["reset", s])
            calls.append(["enter", s])
            calls.append(["exit", s])
        if rng.random() < 0.08:
            calls.append(random_call(rng, model))
    calls.append(rng.choice([["term", s], ["reset", s], ["free", s], ["term", s]]))
    if rng.random() < 0.3:
        calls += [random_call(rng, model) for _ in range(rng.randrange(1, 6))]
    return calls


def state_attack(rng, model):
    """A few steps, then a state serialized, changed and restored, then steps."""
    s = 0
    calls = [inst_call(rng, model, s, valid=True), setup_call(rng, model, s), ["enter", s], ["exit", s]]
    calls += [step_call(rng, model, s) for _ in range(rng.randrange(0, 5))]
    calls += [["gstate", s, 0], ["ser", s, 0, 0, False]]
    calls += [step_call(rng, model, s) for _ in range(rng.randrange(0, 3))]
    for _ in range(rng.randrange(1, 4)):
        calls += [["deser", s, 0, mutation(rng), 1], ["sstate", s, 1]]
        calls += [step_call(rng, model, s) for _ in range(rng.randrange(1, 4))]
        calls.append(get_call(rng, model, s))
    calls.append(["free", s])
    return calls


def chaos(rng, model):
    return [random_call(rng, model) for _ in range(rng.randrange(5, 60))]


def generate(rng, model):
    r = rng.random()
    if r < 0.65:
        return lifecycle(rng, model)
    if r < 0.85:
        return state_attack(rng, model)
    return chaos(rng, model)


def sequence(seed, identifier, index, model):
    """The `index`-th sequence of run `seed` (a str seed: the same on every
    Python, independent of PYTHONHASHSEED)."""
    return generate(random.Random(f"{seed}:{identifier}:{index}"), model)


# ------------------------------------------------------------ executor

LOGGER = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p,
                          ctypes.c_char_p, ctypes.c_char_p)


class Callbacks(ctypes.Structure):
    _fields_ = [
        ("logger", LOGGER),
        ("allocateMemory", ctypes.c_void_p),
        ("freeMemory", ctypes.c_void_p),
        ("stepFinished", ctypes.c_void_p),
        ("componentEnvironment", ctypes.c_void_p),
    ]


class Bug(Exception):
    """A failure the worker itself sees (fmi2Fatal, a non-finite output)."""


def load(unpacked, identifier):
    lib = ctypes.CDLL(os.path.join(unpacked, "binaries", "linux64", identifier + ".so"))
    vp, ui, sz = ctypes.c_void_p, ctypes.c_uint, ctypes.c_size_t
    P = ctypes.POINTER
    sig = {
        "GetTypesPlatform": (ctypes.c_char_p, []),
        "GetVersion": (ctypes.c_char_p, []),
        "SetDebugLogging": (ctypes.c_int, [vp, ctypes.c_int, sz, P(ctypes.c_char_p)]),
        "Instantiate": (vp, [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p,
                             P(Callbacks), ctypes.c_int, ctypes.c_int]),
        "FreeInstance": (None, [vp]),
        "SetupExperiment": (ctypes.c_int, [vp, ctypes.c_int, ctypes.c_double, ctypes.c_double,
                                           ctypes.c_int, ctypes.c_double]),
        "EnterInitializationMode": (ctypes.c_int, [vp]),
        "ExitInitializationMode": (ctypes.c_int, [vp]),
        "Terminate": (ctypes.c_int, [vp]),
        "Reset": (ctypes.c_int, [vp]),
        "GetReal": (ctypes.c_int, [vp, P(ui), sz, P(ctypes.c_double)]),
        "GetInteger": (ctypes.c_int, [vp, P(ui), sz, P(ctypes.c_int)]),
        "GetBoolean": (ctypes.c_int, [vp, P(ui), sz, P(ctypes.c_int)]),
        "GetString": (ctypes.c_int, [vp, P(ui), sz, P(ctypes.c_char_p)]),
        "SetReal": (ctypes.c_int, [vp, P(ui), sz, P(ctypes.c_double)]),
        "SetInteger": (ctypes.c_int, [vp, P(ui), sz, P(ctypes.c_int)]),
        "SetBoolean": (ctypes.c_int, [vp, P(ui), sz, P(ctypes.c_int)]),
        "SetString": (ctypes.c_int, [vp, P(ui), sz, P(ctypes.c_char_p)]),
        "GetFMUstate": (ctypes.c_int, [vp, P(vp)]),
        "SetFMUstate": (ctypes.c_int, [vp, vp]),
        "FreeFMUstate": (ctypes.c_int, [vp, P(vp)]),
        "SerializedFMUstateSize": (ctypes.c_int, [vp, vp, P(sz)]),
        "SerializeFMUstate": (ctypes.c_int, [vp, vp, ctypes.c_char_p, sz]),
        "DeSerializeFMUstate": (ctypes.c_int, [vp, ctypes.c_char_p, sz, P(vp)]),
        "GetDirectionalDerivative": (ctypes.c_int, [vp, P(ui), sz, P(ui), sz, P(ctypes.c_double),
                                                    P(ctypes.c_double)]),
        "SetRealInputDerivatives": (ctypes.c_int, [vp, P(ui), sz, P(ctypes.c_int), P(ctypes.c_double)]),
        "GetRealOutputDerivatives": (ctypes.c_int, [vp, P(ui), sz, P(ctypes.c_int), P(ctypes.c_double)]),
        "DoStep": (ctypes.c_int, [vp, ctypes.c_double, ctypes.c_double, ctypes.c_int]),
        "CancelStep": (ctypes.c_int, [vp]),
        "GetStatus": (ctypes.c_int, [vp, ctypes.c_int, P(ctypes.c_int)]),
        "GetRealStatus": (ctypes.c_int, [vp, ctypes.c_int, P(ctypes.c_double)]),
        "GetIntegerStatus": (ctypes.c_int, [vp, ctypes.c_int, P(ctypes.c_int)]),
        "GetBooleanStatus": (ctypes.c_int, [vp, ctypes.c_int, P(ctypes.c_int)]),
        "GetStringStatus": (ctypes.c_int, [vp, ctypes.c_int, P(ctypes.c_char_p)]),
    }
    fns = {}
    for name, (res, args) in sig.items():
        f = getattr(lib, "fmi2" + name)
        f.restype, f.argtypes = res, args
        fns[name] = f
    return lib, fns


def cstr(s):
    if s is None:
        return None
    if s.startswith("\x00bytes:"):
        return bytes.fromhex(s[len("\x00bytes:"):]).replace(b"\x00", b"\x01")
    return s.replace("\x00", "").encode("utf-8", "surrogatepass")


def mutate(blob, m, guid):
    kind = m[0]
    if kind == "none" or not blob:
        return blob
    b = bytearray(blob)
    if kind == "flip":
        b[int(m[1] * len(b))] ^= 1 << m[2]
    elif kind == "trunc":
        b = b[: int(m[1] * len(b))]
    elif kind == "garbage":
        g = random.Random(m[2])
        b = bytearray(g.randrange(256) for _ in range(m[1]))
        if m[1] > 40:
            b[:8] = STATE_MAGIC
    elif kind == "header":
        # Overwrite the guid length, the payload length or the CRC field.
        glen = len(guid)
        at = [8, 12 + glen, 20 + glen][m[1] % 3]
        width = 8 if at == 12 + glen else 4
        b[at:at + width] = (m[2] % (2 ** (8 * width))).to_bytes(width, "little")
    else:
        head = 8 + 4 + len(guid) + 8 + 4
        payload = b[head:]
        if not payload:
            return bytes(b)
        if kind == "payload":
            payload[int(m[1] * len(payload))] = m[2]
        else:
            at = min(int(m[1] * len(payload)), max(len(payload) - 8, 0))
            payload[at:at + 8] = struct.pack("<d", m[2])[: len(payload) - at]
        b[head - 4:head] = struct.pack("<I", zlib.crc32(payload) & 0xFFFFFFFF)
        b[head:] = payload
    return bytes(b)


class Runner:
    """Executes calls on one FMU; `insts`, `states` and `blobs` are the
    sequence's instances, FMU states and serialized states by slot."""

    def __init__(self, model, fns, log=None):
        self.m, self.f = model, fns
        self.log = log if log is not None else []
        self.logger = LOGGER(self._log)
        self.callbacks = Callbacks(self.logger, None, None, None, None)
        self.outputs = [v["vr"] for v in model.of("Real", ("output",))]
        self.keep = []
        self.calls = 0

    def _log(self, env, name, status, category, fmt, arg):
        self.log.append((status, (arg or b"")[:300].decode("utf-8", "replace")))
        del self.log[:-200]

    def run(self, calls):
        self.insts, self.states, self.blobs, self.time = {}, {}, {}, {}
        self.keep = []
        try:
            for i, c in enumerate(calls):
                status = self.call(c)
                self.calls += 1
                if status == FATAL and not self.hook_panicked():
                    raise Bug("fmi2Fatal", f"call {i} ({c[0]}) returned fmi2Fatal")
        finally:
            for slot in list(self.insts):
                self.f["FreeInstance"](self.insts.pop(slot))

    def hook_panicked(self):
        last = self.log[-1][1] if self.log else ""
        return any(f"panic): {name} " in last for name in self.m.panic_hooks)

    def arr(self, typ, xs, n):
        if xs is None:
            return None
        return (typ * max(n, 1))(*xs)

    def call(self, c):
        op, f = c[0], self.f
        if op == "tp":
            f["GetTypesPlatform"]()
            return OK
        if op == "ver":
            f["GetVersion"]()
            return OK
        if op == "null":
            return self.null_call(c[1])
        slot = c[1]
        if op == "inst":
            if slot in self.insts:
                return OK
            _, _, kind, guid, res, visible, logging = c
            guid = self.m.guid if guid == "ok" else guid
            if res == "ok":
                res = "file://" + os.path.join(self.m.unpacked, "resources")
            p = f["Instantiate"](b"fuzz", kind, cstr(guid), cstr(res), ctypes.byref(self.callbacks),
                                 visible, logging)
            if p:
                self.insts[slot] = p
                self.time[slot] = 0.0
            return OK
        c_ = self.insts.get(slot)
        if c_ is None:
            return OK  # nothing to call on (a freed pointer is not a valid argument)
        if op == "free":
            f["FreeInstance"](self.insts.pop(slot))
            return OK
        if op == "setup":
            st = f["SetupExperiment"](c_, c[2], c[3], c[4], c[5], c[6])
            if st == OK:
                self.time[slot] = c[4]
            return st
        if op == "enter":
            return f["EnterInitializationMode"](c_)
        if op == "exit":
            return f["ExitInitializationMode"](c_)
        if op == "term":
            return f["Terminate"](c_)
        if op == "reset":
            st = f["Reset"](c_)
            self.time[slot] = 0.0
            return st
        if op == "debug":
            cats = c[3]
            if cats is None:
                return f["SetDebugLogging"](c_, c[2], 2, None)
            arr = (ctypes.c_char_p * max(len(cats), 1))(*[x.encode() for x in cats])
            return f["SetDebugLogging"](c_, c[2], len(cats), arr)
        if op in ("setR", "setI", "setB", "setS"):
            _, _, vrs, n, vals = c
            name, typ = {"setR": ("SetReal", ctypes.c_double), "setI": ("SetInteger", ctypes.c_int),
                         "setB": ("SetBoolean", ctypes.c_int), "setS": ("SetString", ctypes.c_char_p)}[op]
            if op == "setS" and vals is not None:
                vals = [cstr(s) for s in vals]
            return f[name](c_, self.arr(ctypes.c_uint, vrs, n), n, self.arr(typ, vals, n))
        if op in ("getR", "getI", "getB", "getS"):
            _, _, vrs, n = c
            name, typ = {"getR": ("GetReal", ctypes.c_double), "getI": ("GetInteger", ctypes.c_int),
                         "getB": ("GetBoolean", ctypes.c_int), "getS": ("GetString", ctypes.c_char_p)}[op]
            return f[name](c_, self.arr(ctypes.c_uint, vrs, n), n, (typ * max(n, 1))())
        if op == "step":
            _, _, t, h, noprior = c
            t = self.time[slot] if t == "cur" else t
            st = f["DoStep"](c_, t, h, noprior)
            if st in (OK, WARNING):
                self.time[slot] = t + h
                if st == OK:
                    self.check_outputs(c_)
            return st
        if op == "cancel":
            return f["CancelStep"](c_)
        if op == "status":
            _, _, which, kind = c
            name, typ = [("GetStatus", ctypes.c_int), ("GetRealStatus", ctypes.c_double),
                         ("GetIntegerStatus", ctypes.c_int), ("GetBooleanStatus", ctypes.c_int),
                         ("GetStringStatus", ctypes.c_char_p)][which]
            return f[name](c_, kind, ctypes.byref(typ()))
        if op == "gstate":
            p = ctypes.c_void_p(self.states.get(c[2]))
            st = f["GetFMUstate"](c_, ctypes.byref(p))
            if st == OK and p.value:
                self.states[c[2]] = p.value
            return st
        if op == "sstate":
            if c[2] not in self.states:
                return OK
            return f["SetFMUstate"](c_, self.states[c[2]])
        if op == "fstate":
            if c[2] not in self.states:
                return OK
            p = ctypes.c_void_p(self.states[c[2]])
            st = f["FreeFMUstate"](c_, ctypes.byref(p))
            if not p.value:
                del self.states[c[2]]
            return st
        if op == "ser":
            _, _, st_slot, b_slot, small = c
            if st_slot not in self.states:
                return OK
            size = ctypes.c_size_t()
            st = f["SerializedFMUstateSize"](c_, self.states[st_slot], ctypes.byref(size))
            if st != OK:
                return st
            n = max(size.value - 1, 0) if small else size.value
            buf = ctypes.create_string_buffer(max(n, 1))
            st = f["SerializeFMUstate"](c_, self.states[st_slot], buf, n)
            if st == OK:
                self.blobs[b_slot] = buf.raw[:n]
            return st
        if op == "deser":
            _, _, b_slot, m, st_slot = c
            if b_slot not in self.blobs:
                return OK
            data = mutate(self.blobs[b_slot], m, self.m.guid)
            p = ctypes.c_void_p()
            st = f["DeSerializeFMUstate"](c_, data, len(data), ctypes.byref(p))
            if st == OK and p.value:
                self.states[st_slot] = p.value  # the old one (if any) leaks: fine in a worker
            return st
        if op == "dd":
            one = (ctypes.c_uint * 1)(0)
            return f["GetDirectionalDerivative"](c_, one, 1, one, 1, (ctypes.c_double * 1)(1.0),
                                                 (ctypes.c_double * 1)())
        if op == "sRID":
            return f["SetRealInputDerivatives"](c_, (ctypes.c_uint * 1)(0), 1, (ctypes.c_int * 1)(1),
                                                (ctypes.c_double * 1)(1.0))
        if op == "gROD":
            return f["GetRealOutputDerivatives"](c_, (ctypes.c_uint * 1)(0), 1, (ctypes.c_int * 1)(1),
                                                 (ctypes.c_double * 1)())
        raise ValueError(f"unknown call {c!r}")

    def null_call(self, name):
        f = self.f[name]
        if name in ("GetTypesPlatform", "GetVersion", "Instantiate"):
            return OK
        if name == "FreeInstance":
            f(None)
            return OK
        scalar = (ctypes.c_int, ctypes.c_double, ctypes.c_size_t)
        return f(None, *[0 if t in scalar else None for t in f.argtypes[1:]])

    def check_outputs(self, c_):
        n = len(self.outputs)
        if not n:
            return
        vals = (ctypes.c_double * n)()
        status = self.f["GetReal"](c_, (ctypes.c_uint * n)(*self.outputs), n, vals)
        if status == FATAL and not self.hook_panicked():
            raise Bug("fmi2Fatal", "fmi2GetReal of the outputs after an OK step returned fmi2Fatal")
        if status != OK:
            return
        for vr, x in zip(self.outputs, vals):
            if not math.isfinite(x):
                name = var_of(self.m, vr)["name"]
                raise Bug("non-finite output", f"Real output {name} = {x} after an fmi2OK step")


# ------------------------------------------------------------ entry points


def limit_memory(gib):
    b = int(gib * 2**30)
    resource.setrlimit(resource.RLIMIT_AS, (b, b))


def worker(job):
    """One batch: sequences `first`, `first+1`, ... until `seconds` passed,
    or the one replayed sequence `calls`."""
    import time

    limit_memory(job.get("memory_gib", 3.0))
    model = Model(job["unpacked"])
    _, fns = load(job["unpacked"], model.identifier)
    runner = Runner(model, fns)
    # The FMU's stderr (a Rust panic message is written there even when the
    # panic is caught and returns no status, as in fmi2FreeInstance) goes to
    # a file read after every sequence, so a panic is put on its sequence.
    err = open(os.path.join(job["unpacked"], STDERR_FILE), "w+b")
    os.dup2(err.fileno(), 2)
    end = time.monotonic() + job.get("seconds", 0)
    i = job.get("first", 0)
    while True:
        calls = job["calls"] if "calls" in job else sequence(job["seed"], model.identifier, i, model)
        try:
            runner.run(calls)
            err.seek(0)
            text = err.read().decode("utf-8", "replace")
            err.seek(0)
            err.truncate()
            for panic in text.split("panicked at")[1:]:
                message = "\n".join(panic.splitlines()[:2])
                if not any(f"{name} = " in message for name in model.panic_hooks):
                    raise Bug("panic on stderr", ("panicked at" + panic)[:1500])
        except Bug as e:
            kind, why = e.args
            print("F " + json.dumps({"index": i, "kind": kind, "why": why, "log": runner.log[-5:]}), flush=True)
            sys.exit(3)
        print(f"S {i} {runner.calls}", flush=True)
        i += 1
        if "calls" in job or time.monotonic() > end:
            break
    print("D", flush=True)


def replay(fmu, calls):
    """Run `calls` on `fmu` (a .fmu file) in this process, printing each
    call's status and the FMU's log."""
    with tempfile.TemporaryDirectory() as d:
        with zipfile.ZipFile(fmu) as z:
            z.extractall(d)
        model = Model(d)
        _, fns = load(d, model.identifier)
        log = []
        runner = Runner(model, fns, log)
        runner.insts, runner.states, runner.blobs, runner.time = {}, {}, {}, {}
        for c in calls:
            n = len(log)
            print(c, "->", runner.call(c), log[n:] if len(log) > n else "")


if __name__ == "__main__":
    worker(json.loads(sys.stdin.read()))
