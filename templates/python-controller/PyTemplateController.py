"""PyTemplateController: the template controller of the ocean kite in
Python (pythonfmu 0.7), the same law as the Rust template
(controller-template/src/law.rs): path following on the contract's
figure-8, a tangent-roll set-point from the course error, aileron by a PD
law on the tangent roll, rudder against the side-slip (gains scaled by
(ref_speed / speed)^2), and a winch that reels out at a fraction of the
flow speed through the middle of the figure-8 and in around the lobe ends.

Timing: the master sets this instant's inputs, then reads the commands.
The commands are therefore computed in the getters, from the current
inputs (once per set of inputs, `_sample`), and do_step only keeps the
memory of that sample. Computing them in do_step, the usual pythonfmu
pattern, hands the plant the previous instant's commands: one
communication step of delay.

Edit `law` (and `TUNING` for your own parameters); `build.py` builds the
FMU and adds the units and dependencies pythonfmu cannot declare.
"""
import math

from pythonfmu import (DefaultExperiment, Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer,
                       Real)

# The contract's parameters (kite_interface::controller::ContractParams).
CONTRACT = {
    "path.a": (0.8, "1", "Lemniscate of Booth: a_booth (half-width in azimuth, rad)"),
    "path.b": (1.6, "1", "Lemniscate of Booth: b_booth ((a/b)^2 sets the height)"),
    "path.mean_elevation": (0.3, "rad", "elevation of the figure-8's centre (< 0 below a surface platform)"),
    "path.mean_azimuth": (0.0, "rad", "azimuth of the figure-8's centre"),
    "spool.mean_length": (125.0, "m", "mean tether length set-point"),
}

# This controller's own tuning (a scenario sets it under
# [tuning.PyTemplateController]); the Rust template's values and reasons.
TUNING = {
    "track.distance": (13.1, "m", "distance from the path beyond which the desired direction points at it"),
    "roll.k_course": (0.4, "1", "tangent-roll set-point per rad of course error"),
    "roll.xi_max": (math.radians(20.0), "rad", "largest tangent-roll set-point"),
    "roll.kp": (3.0, "1", "aileron per rad of tangent-roll error at roll.ref_speed"),
    "roll.kd": (1.5, "s", "aileron per rad/s of tangent-roll rate at roll.ref_speed"),
    "yaw.k_beta": (0.58, "1", "rudder per rad of side-slip at roll.ref_speed"),
    "roll.ref_speed": (7.0, "m/s", "kite speed at which the surface gains hold as given"),
    "surface_limit": (math.radians(30.0), "rad", "largest deflection commanded"),
    "spool.speed_fraction": (1.0 / 3.0, "1", "winch speed / flow speed at the kite"),
    "spool.window": (0.125, "1", "half-width in s of the first lap's reel-in windows"),
    "spool.window_gain": (0.002, None, "window change per metre of tether left long at a lap end, 1/m"),
    "spool.length_gain": (0.02, None, "winch speed per metre of tether length error, 1/s"),
    "spool.elevator_out": (0.0, "rad", "elevator while reeling out"),
    "spool.elevator_in": (math.radians(23.0), "rad", "elevator while reeling in"),
}

# Plant outputs read, by the plant's names (the contract's controller inputs
# and kite.flow_speed).
INPUTS = {
    "kite.x": (125.0 * math.cos(0.3), "m"), "kite.y": (0.0, "m"), "kite.z": (125.0 * math.sin(0.3), "m"),
    "kite.vx": (0.0, "m/s"), "kite.vy": (0.0, "m/s"), "kite.vz": (0.0, "m/s"),
    "kite.roll": (0.0, "rad"), "kite.pitch": (0.0, "rad"), "kite.yaw": (0.0, "rad"),
    "kite.p": (0.0, "rad/s"), "kite.q": (0.0, "rad/s"), "kite.r": (0.0, "rad/s"),
    "kite.beta": (0.0, "rad"), "tether.length": (125.0, "m"), "kite.flow_speed": (1.43, "m/s"),
}

# Outputs: the commands, then diagnostics (kitesim counts laps by path.s
# and path.lap).
OUTPUTS = {
    "ctrl.aileron": "rad", "ctrl.elevator": "rad", "ctrl.rudder": "rad", "ctrl.winch_speed": "m/s",
    "path.s": "1", "path.angle_error": "rad", "roll.xi": "rad", "roll.xi_des": "rad",
}
INT_OUTPUTS = ["path.lap", "spool.mode"]

# Every Real's unit, for build.py.
UNITS = {**{k: v[1] for k, v in {**CONTRACT, **TUNING}.items() if v[1]},
         **{k: v[1] for k, v in INPUTS.items()}, **OUTPUTS}

GLOBAL_SAMPLES = 400
LOCAL_WINDOW = 0.02
LOCAL_SAMPLES = 41
RELOCATE_ANGLE = 0.17


# ---- vectors (3-tuples) ----
def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def add(a, b, k=1.0):
    return (a[0] + k * b[0], a[1] + k * b[1], a[2] + k * b[2])


def scale(a, k):
    return (a[0] * k, a[1] * k, a[2] * k)


def norm(a):
    return math.sqrt(dot(a, a))


def body_to_ground(roll, pitch, yaw):
    """R = Rz(yaw) Ry(pitch) Rx(roll), as rows."""
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return ((cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr),
            (sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr),
            (-sp, cp * sr, cp * cr))


def mul(r, v):
    return (dot(r[0], v), dot(r[1], v), dot(r[2], v))


# ---- the path (controller-template/src/path.rs) ----
def direction(p, s):
    """Unit vector from the winch to the path point at s."""
    st = 2 * math.pi * s if p["path.mean_elevation"] < 0 else 2 * math.pi * (1 - s)
    k = (p["path.a"] / p["path.b"]) ** 2
    sn, cs = math.sin(st), math.cos(st)
    d = 1 + k * cs * cs
    lam = p["path.mean_azimuth"] + p["path.a"] * sn / d
    phi = p["path.mean_elevation"] + k * sn * cs / d
    return (math.cos(lam) * math.cos(phi), math.sin(lam) * math.cos(phi), math.sin(phi))


def tangent(p, s):
    t = add(direction(p, s + 1e-6), direction(p, s - 1e-6), -1.0)
    return scale(t, 1 / norm(t))


def angle_to(p, u, s):
    g = direction(p, s)
    return math.atan2(norm(cross(u, g)), dot(u, g))


def search(p, u, lo, width, samples):
    step = width / (samples - 1)
    i = min(range(samples), key=lambda j: angle_to(p, u, lo + j * step))
    a, b = lo + (i - 1) * step, lo + (i + 1) * step
    g = (math.sqrt(5) - 1) / 2
    while b - a > 1e-9:
        c, d = b - g * (b - a), a + g * (b - a)
        if angle_to(p, u, c) < angle_to(p, u, d):
            b = d
        else:
            a = c
    s = 0.5 * (a + b)
    return s % 1.0, angle_to(p, u, s)


def closest(p, u, v, last):
    if last is not None:
        found = search(p, u, last - LOCAL_WINDOW, 2 * LOCAL_WINDOW, LOCAL_SAMPLES)
        if found[1] <= RELOCATE_ANGLE:
            return found
    n = GLOBAL_SAMPLES
    angles = [angle_to(p, u, i / n) for i in range(n)]
    best = min(angles)
    speed = norm(v)
    heading = scale(v, 1 / speed) if speed > 1e-9 else (0.0, 0.0, 0.0)
    minima = [search(p, u, (i - 1) / n, 2 / n, 11) for i in range(n)
              if angles[i] <= angles[i - 1] and angles[i] <= angles[(i + 1) % n]
              and angles[i] <= best + 0.05]
    return max(minima, key=lambda m: dot(tangent(p, m[0]), heading), default=(0.0, math.pi))


# ---- the law (controller-template/src/law.rs) ----
def law(p, i, memory):
    """Commands and diagnostics for inputs i; returns (outputs, memory
    after this sample). THE FUNCTION TO EDIT."""
    mem = dict(memory)
    x = (i["kite.x"], i["kite.y"], i["kite.z"])
    v = (i["kite.vx"], i["kite.vy"], i["kite.vz"])
    r = norm(x)
    if not (i["tether.length"] > 0 and r > 1e-3 and dot(x, direction(p, 0.0)) > 0):
        # No path to follow: neutral surfaces, winch held.
        out = {k: 0.0 for k in OUTPUTS}
        out.update({"ctrl.elevator": p["spool.elevator_out"], "path.s": mem["s"] or 0.0,
                    "path.lap": mem["laps"], "spool.mode": 0})
        return out, memory
    u_r = scale(x, 1 / r)
    az, el = math.atan2(x[1], x[0]), math.asin(x[2] / r)
    east = (-math.sin(az), math.cos(az), 0.0)
    north = (-math.cos(az) * math.sin(el), -math.sin(az) * math.sin(el), math.cos(el))

    # 1. Path following, laps and the reel-in window of this lap.
    s, angle = closest(p, u_r, v, mem["s"])
    window = p["spool.window"] if mem["window"] is None else mem["window"]
    mem["halfway"] = mem["halfway"] or 0.4 <= s < 0.6
    if mem["s"] is not None and mem["s"] > 0.75 and s < 0.25 and mem["halfway"]:
        mem["laps"] += 1
        mem["halfway"] = False
        long = i["tether.length"] - p["spool.mean_length"]
        window = min(max(window + p["spool.window_gain"] * long, 0.0), 0.25)
    mem["s"], mem["window"] = s, window
    along = tangent(p, s)
    towards = add(scale(direction(p, s), r), x, -1.0)
    towards = add(towards, u_r, -dot(towards, u_r))
    w = min(angle * r / p["track.distance"], 1.0)
    n_towards = norm(towards)
    desired = add(scale(along, 1 - w), towards, w / n_towards) if n_towards > 1e-9 else along

    # 2. Course error to tangent-roll set-point.
    def course(d):
        return math.atan2(dot(d, north), dot(d, east))
    error = (course(desired) - course(v) + math.pi) % (2 * math.pi) - math.pi
    xi_des = min(max(p["roll.k_course"] * error, -p["roll.xi_max"]), p["roll.xi_max"])

    # 3. Surfaces.
    rot = body_to_ground(i["kite.roll"], i["kite.pitch"], i["kite.yaw"])
    y_k = (rot[0][1], rot[1][1], rot[2][1])
    omega = mul(rot, (i["kite.p"], i["kite.q"], i["kite.r"]))
    sin_xi = min(max(dot(y_k, u_r), -1.0), 1.0)
    xi = math.asin(sin_xi)
    du_r = scale(add(v, u_r, -dot(v, u_r)), 1 / r)
    xi_rate = (dot(cross(omega, y_k), u_r) + dot(y_k, du_r)) / max(math.sqrt(1 - sin_xi ** 2), 1e-6)
    speed = max(norm(v), 0.5 * p["roll.ref_speed"])
    k = (p["roll.ref_speed"] / speed) ** 2
    lim = p["surface_limit"]

    def limit(d):
        return min(max(d, -lim), lim)
    aileron = limit(k * (-p["roll.kp"] * (xi - xi_des) - p["roll.kd"] * xi_rate))
    rudder = limit(k * p["yaw.k_beta"] * i["kite.beta"])

    # 4. Winch: reel in around the lobe ends.
    lobe_end = abs(s - 0.25) < window or abs(s - 0.75) < window
    sign, elevator = (-1.0, p["spool.elevator_in"]) if lobe_end else (1.0, p["spool.elevator_out"])
    pull = p["spool.length_gain"] * (p["spool.mean_length"] - i["tether.length"])
    winch = sign * p["spool.speed_fraction"] * max(i["kite.flow_speed"], 0.0) + pull
    winch = max(winch, 0.0) if sign > 0 else min(winch, 0.0)
    return ({"ctrl.aileron": aileron, "ctrl.elevator": limit(elevator), "ctrl.rudder": rudder,
             "ctrl.winch_speed": winch, "path.s": s, "path.lap": mem["laps"],
             "path.angle_error": angle, "roll.xi": xi, "roll.xi_des": xi_des,
             "spool.mode": int(sign)}, mem)


class PyTemplateController(Fmi2Slave):
    author = "ocean-kite FMU developers"
    description = ("Template controller of the ocean kite in Python: path following, tangent-roll "
                   "and side-slip control, switched reel-out / reel-in spooling")
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=600.0, step_size=0.01)

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.p = {k: v[0] for k, v in {**CONTRACT, **TUNING}.items()}
        self.i = {k: v[0] for k, v in INPUTS.items()}
        self.memory = {"s": None, "laps": 0, "halfway": False, "window": None}
        # The sample of the current inputs and parameters (None: not yet
        # computed since the last set): (outputs, memory after it).
        self.pending = None
        for name, (_, _, text) in {**CONTRACT, **TUNING}.items():
            self.register_variable(Real(
                name, causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable,
                description=text, getter=self._getter(self.p, name),
                setter=self._setter(self.p, name)))
        for name in INPUTS:
            self.register_variable(Real(name, causality=Fmi2Causality.input,
                                        getter=self._getter(self.i, name),
                                        setter=self._setter(self.i, name)))
        for name in OUTPUTS:
            self.register_variable(Real(name, causality=Fmi2Causality.output,
                                        getter=self._output(name)))
        for name in INT_OUTPUTS:
            self.register_variable(Integer(name, causality=Fmi2Causality.output,
                                           getter=self._output(name)))

    @staticmethod
    def _getter(table, name):
        return lambda: table[name]

    def _setter(self, table, name):
        def set_value(value):
            table[name] = value
            self.pending = None
        return set_value

    def _output(self, name):
        return lambda: self._sample()[0][name]

    def _sample(self):
        if self.pending is None:
            self.pending = law(self.p, self.i, self.memory)
        return self.pending

    def exit_initialization_mode(self):
        self.memory = {"s": None, "laps": 0, "halfway": False, "window": None}
        self.pending = None

    def do_step(self, current_time, step_size):
        # Keep the memory of the sample these inputs gave the master.
        self.memory = self._sample()[1]
        self.pending = None
        return True
