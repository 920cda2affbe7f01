"""The kite system of a scenario in fmpy, stepped as ``kitesim run`` steps it.

::

    from oceankite import System
    res = System("defaults", stop=120).run()
    assert res["power"][-600:].mean() > 10e3
    res = System("msr-125", controller="MyController.fmu",
                 set={"controller.path.b": 1.5}).run()

The stepping is kitesim's (fmi-master/src/master.rs): every input is fed
by the output of the same name; at each communication point t_k = k*h the
outputs are resolved in feedthrough order (state-only outputs first, then
those that depend on inputs just set), then every FMU steps from t_k with
its inputs held. The scenario file is read as kitesim reads it: the
parameters, the ``[paper.ROLE]`` layer, the ``[tuning.MODELID]`` tables of
the FMU a role runs, the stop time, the step (else the FMUs' smallest
default step) and the output interval. Same FMUs, same parameters, same
stepping: the rows are those of kitesim's results.csv to the last bit.
"""

import ctypes
import math
import os
import pathlib
import re
import shutil
import threading
import tomllib

from ._paths import fmu_dir, scenario_path

#: The standard system of a scenario file without ``[fmus]``.
STANDARD_ROLES = (("plant", "KitePlant.fmu"), ("flow", "OceanFlow.fmu"),
                  ("controller", "KiteController.fmu"))
#: Parameter tables besides ``[parameters]``, applied after it in this
#: order (kitesim/src/scenario.rs); ``tuning`` is keyed by the FMU's
#: modelIdentifier rather than the role.
LAYERS = ("paper",)
TUNING = "tuning"
_KEYS = ("description", "stop_time", "step", "output_interval",
         "skip_laps", "constant_flow_of", "fmus", "parameters", *LAYERS, TUNING)
_DEFAULT_INTERVAL = 0.1


class ScenarioError(ValueError):
    """A scenario, FMU or parameter that kitesim would refuse."""


def _line(text, pattern):
    """The first line of ``text`` matching ``pattern`` (1-based), or None."""
    for i, line in enumerate(text.splitlines(), 1):
        if re.match(pattern, line.strip()):
            return i
    return None


class _Setting:
    __slots__ = ("role", "name", "value", "origin", "text")

    def __init__(self, role, name, value, origin, text=False):
        self.role, self.name, self.value, self.origin = role, name, value, origin
        # A value given as text (like `kitesim run --set`), typed by the
        # variable's type.
        self.text = text


class Scenario:
    """A scenario file as kitesim reads it (fmi-master/src/scenario.rs)."""

    def __init__(self, scenario):
        self.path = scenario_path(scenario)
        text = self.path.read_text(encoding="utf-8-sig")
        where = str(self.path)
        try:
            doc = tomllib.loads(text)
        except tomllib.TOMLDecodeError as e:
            raise ScenarioError(f"{where}: {e}") from None
        for key in doc:
            if key not in _KEYS:
                at = _line(text, rf'"?{re.escape(key)}"?\s*=|\[{re.escape(key)}[.\]]')
                raise ScenarioError(f"{where}{f':{at}' if at else ''}: unknown field `{key}`, "
                                    f"expected one of {', '.join(f'`{k}`' for k in _KEYS)}")
        for key in ("description", "stop_time"):
            if key not in doc:
                raise ScenarioError(f"{where}: missing field `{key}`")
        self.name = self.path.stem
        self.description = doc["description"]
        self.stop_time = float(doc["stop_time"])
        self.step = float(doc["step"]) if "step" in doc else None
        self.output_interval = float(doc.get("output_interval", _DEFAULT_INTERVAL))
        for key, x in (("stop_time", self.stop_time), ("output_interval", self.output_interval),
                       ("step", self.step)):
            if x is not None and not (x > 0 and math.isfinite(x)):
                raise ScenarioError(f"{where}: {key} must be a positive number")
        base = self.path.parent
        if doc.get("fmus"):
            # kitesim keeps [fmus] in a sorted map: the members (and the
            # columns of results.csv) come in role order.
            self.fmus = {role: _resolve(file, base) for role, file in sorted(doc["fmus"].items())}
        else:
            self.fmus = {role: fmu_dir() / file for role, file in STANDARD_ROLES}
        self._text = text
        self._doc = doc
        # The settings in the order kitesim applies them: [parameters],
        # then each layer, by role and name; the tunings apart, until the
        # members' models are known.
        self.settings = []
        self.tunings = []
        sections = [(TUNING, doc.get(TUNING, {}))]
        for section in ("parameters", *LAYERS):
            tables = dict(doc.get(section, {}))
            layer_tunings = tables.pop(TUNING, None)
            if layer_tunings is not None:
                if section == "parameters":
                    raise ScenarioError(f"{where}: [parameters.{TUNING}]: the tunings of a model go in [{TUNING}.MODEL]")
                sections.append((f"{section}.{TUNING}", layer_tunings))
            for role, table in sorted(tables.items()):
                if role not in self.fmus:
                    raise ScenarioError(f"{where}: [{section}.{role}]: no FMU has the role {role!r}")
                for name, value in sorted(table.items()):
                    self._add(section, role, name, value)
        for section, tables in sections:
            for model, table in sorted(tables.items()):
                for name, value in sorted(table.items()):
                    origin = self._origin(section, model, name)
                    for o in self.tunings:
                        if o[0] == model and o[1] == name:
                            raise ScenarioError(f"{origin}: {model}.{name} is set in both {o[3]} "
                                                f"and [{section}.{model}]")
                    self.tunings.append((model, name, value, origin))

    def _origin(self, section, head, name):
        """file:line of NAME in the table [SECTION.HEAD]."""
        lines = self._text.splitlines()
        head_re = re.compile(rf'\[\s*{re.escape(section)}\s*\.\s*"?{re.escape(head)}"?\s*\]')
        key_re = re.compile(rf'("{re.escape(name)}"|{re.escape(name)})\s*=')
        inside = False
        for i, line in enumerate(lines, 1):
            s = line.strip()
            if s.startswith("["):
                inside = bool(head_re.fullmatch(s.split("#")[0].strip()))
            elif inside and key_re.match(s):
                return f"{self.path}:{i}"
        return str(self.path)

    def _add(self, section, role, name, value):
        for o in self.settings:
            if o.role == role and o.name == name:
                raise ScenarioError(f"{self._origin(section, role, name)}: {role}.{name} is set in both "
                                    f"{o.origin} and [{section}.{role}]")
        self.settings.append(_Setting(role, name, value, self._origin(section, role, name)))

    def apply_tunings(self, model_identifiers):
        """Add the ``[tuning.MODEL]`` (and ``[LAYER.tuning.MODEL]``)
        settings to the roles whose FMU is that model
        (``{role: modelIdentifier}``, in member order), as kitesim does
        once it has loaded the FMUs: a ``--set`` of the name wins, a table
        of the role setting it too is an error."""
        for model, name, value, origin in self.tunings:
            for role, mid in model_identifiers.items():
                if mid != model:
                    continue
                o = next((x for x in self.settings if x.role == role and x.name == name), None)
                if o is not None and o.origin == "--set":
                    continue
                if o is not None:
                    raise ScenarioError(f"{origin}: {role}.{name} is set in both {o.origin} and "
                                        f"[{TUNING}.{model}] ({role} is {model})")
                self.settings.append(_Setting(role, name, value, origin))
        self.tunings = []

    def replace_fmu(self, role, path):
        """``kitesim run --fmu ROLE=PATH``."""
        if role not in self.fmus:
            raise ScenarioError(f"--fmu {role}={path}: no role {role!r} (roles: {', '.join(self.fmus)})")
        self.fmus[role] = pathlib.Path(path)

    def add_set(self, key, value):
        """``kitesim run --set ROLE.NAME=VALUE``: a later setting of a name
        replaces the earlier one."""
        role, sep, name = key.partition(".")
        if not sep or not name:
            raise ScenarioError(f"--set {key}: expected FMU.NAME")
        if role not in self.fmus:
            raise ScenarioError(f"--set {key}={value}: no FMU has the role {role!r}")
        self.settings = [s for s in self.settings if not (s.role == role and s.name == name)]
        self.settings.append(_Setting(role, name, value, "--set", text=isinstance(value, str)))


def _resolve(file, base):
    p = pathlib.Path(file)
    if p.is_absolute():
        return p
    if len(p.parts) == 1:
        return fmu_dir() / p
    return base / p


def _typed(s, var, model):
    """The value of setting ``s`` for variable ``var`` as kitesim types it
    (fmi_master::scenario::typed): (kind, value)."""
    def err(m):
        return ScenarioError(f"{s.origin}: {s.role}.{s.name}: {m}")
    if var.causality != "parameter":
        raise err(f"is not a parameter of {model} (causality {var.causality})")
    kind = "Integer" if var.type == "Enumeration" else var.type
    v = s.value
    article = {"Real": "a Real", "Integer": "an Integer", "Boolean": "a Boolean", "String": "a String"}[kind]
    if s.text and kind != "String":
        t = v.strip()
        try:
            if kind == "Real":
                v = float(t)
            elif kind == "Integer":
                v = int(t)
            elif t in ("true", "1"):
                v = True
            elif t in ("false", "0"):
                v = False
            else:
                raise ValueError
        except ValueError:
            raise err(f"{s.value!r} is not {article}") from None
    elif kind == "Real" and not isinstance(v, bool) and isinstance(v, (int, float)):
        v = float(v)
    elif kind == "Integer" and not isinstance(v, bool) and isinstance(v, int):
        if not -2**31 <= v < 2**31:
            raise err(f"{v} does not fit an fmi2Integer")
    elif kind == "Boolean" and isinstance(v, bool):
        pass
    elif kind == "String" and isinstance(v, str):
        pass
    else:
        raise err(f"expected {article} value, found {type(v).__name__}")
    if kind == "Real" and not math.isfinite(v):
        raise err(f"{v} is not a finite number")
    return kind, v


_WARNING = 1
_STATUS = ("fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending")


class _CallError(Exception):
    def __init__(self, role, fname, status, names=()):
        label = _STATUS[status] if 0 <= status < len(_STATUS) else f"status {status}"
        what = f" ({', '.join(names)})" if names else ""
        super().__init__(f"{role}: {fname}{what} returned {label}")
        self.status = status


_CTYPE = {"Real": ctypes.c_double, "Integer": ctypes.c_int, "Boolean": ctypes.c_int,
          "String": ctypes.c_char_p}


class _Batch:
    """One fmi2Get*/fmi2Set* call of a member: value references and
    their values in preallocated arrays."""

    def __init__(self, member, kind, names, get):
        self.member, self.kind, self.names, self.get = member, kind, names, get
        n = len(names)
        self.n = n
        self.vr = (ctypes.c_uint * n)(*(member.vars[x].valueReference for x in names))
        self.buf = (_CTYPE[kind] * n)()
        # fmpy's ctypes function itself (argument types set by fmpy),
        # without its Python wrapper: this is called at every point.
        self.fname = f"fmi2{'Get' if get else 'Set'}{kind}"
        self.call = getattr(member.fmu.dll, self.fname)

    def _check(self, status):
        if status > _WARNING:
            raise _CallError(self.member.role, self.fname, status, self.names)

    def run(self, values):
        c = self.member.fmu.component
        if self.get:
            self._check(self.call(c, self.vr, self.n, self.buf))
            if self.kind == "String":
                values.update(zip(self.names, (b.decode("utf-8") if b is not None else "" for b in self.buf)))
            else:
                values.update(zip(self.names, self.buf))
        else:
            if self.kind == "String":
                self.buf[:] = [values[x].encode("utf-8") for x in self.names]
            else:
                self.buf[:] = [values[x] for x in self.names]
            self._check(self.call(c, self.vr, self.n, self.buf))


# One fmpy library load at a time in this process (see _Member).
_FMPY_LOAD = threading.Lock()


def _kind(var):
    return "Integer" if var.type == "Enumeration" else var.type


class _Member:
    def __init__(self, role, path, tmp):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave
        if not pathlib.Path(path).is_file():
            raise ScenarioError(f"{role}: {path} does not exist")
        self.role, self.path = role, str(path)
        self.md = read_model_description(self.path, validate=False)
        if self.md.coSimulation is None:
            raise ScenarioError(f"{role}: {path} is not a Co-Simulation FMU")
        self.model = self.md.coSimulation.modelIdentifier
        self.dir = extract(self.path, unzipdir=str(pathlib.Path(tmp) / role))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.inputs = [v for v in self.md.modelVariables if v.causality == "input"]
        self.outputs = [v for v in self.md.modelVariables if v.causality == "output"]
        # None = not declared = depends on every input (FMI 2.0).
        self.deps = {u.variable.name: None if u.dependencies is None else {d.name for d in u.dependencies}
                     for u in self.md.outputs}
        # fmpy changes the process's working directory to the binary's
        # folder while it loads it, and leaves it there when the load fails;
        # that folder is removed with the unpacked FMU. Two threads loading
        # at once (a Dask worker with several threads) would restore each
        # other's folder, so loads take turns.
        with _FMPY_LOAD:
            cwd = os.getcwd()
            try:
                self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                                     modelIdentifier=self.model, instanceName=role)
            finally:
                os.chdir(cwd)
        self.parameters = []

    def depends(self, out, inp):
        d = self.deps.get(out)
        return d is None or inp in d

    def default_step(self):
        de = self.md.defaultExperiment
        h = getattr(de, "stepSize", None) if de is not None else None
        return float(h) if h not in (None, "") else None


class Results:
    """The rows of a run at the output interval: ``res["power"]`` (a
    numpy array; ``res.time`` the times), the columns of results.csv in
    its order (``res.columns``), and how the run ended."""

    def __init__(self, columns, data, status, message, end_time):
        self.columns = columns
        self._data = data
        #: "completed", "discarded" or "error" (as summary.json says).
        self.status = status
        self.message = message
        self.end_time = end_time

    @property
    def time(self):
        return self["time"]

    def __getitem__(self, name):
        import numpy as np
        if name not in self._data:
            raise KeyError(f"{name!r} is not a column (columns: time and the system's outputs)")
        col = self._data[name]
        return np.array(col, dtype=object) if col and isinstance(col[0], str) else np.array(col)

    def __contains__(self, name):
        return name in self._data

    def __len__(self):
        return len(self._data["time"])


class System:
    """The system of a scenario (a name of ``kitesim list`` or a file) in
    fmpy, stepped as ``kitesim run`` steps it.

    ``plant=``, ``flow=``, ``controller=`` (or ``fmus={role: path}``)
    replace a role's FMU like ``--fmu ROLE=PATH``; ``set={"ROLE.NAME":
    value}`` sets parameters like ``--set`` (a str is typed by the
    variable, as on the command line); ``stop`` and ``step`` like
    ``--stop`` and ``--step``; ``interval`` the seconds between rows.
    Every check kitesim makes before a run (FMUs, parameter names and
    types, wiring, step against stop) is made here, raising
    :class:`ScenarioError`.
    """

    def __init__(self, scenario="defaults", *, plant=None, flow=None, controller=None,
                 fmus=None, set=None, stop=None, step=None, interval=None):
        self.scenario = Scenario(scenario)
        for role, path in {**(fmus or {}), **{r: p for r, p in
                           (("plant", plant), ("flow", flow), ("controller", controller)) if p}}.items():
            self.scenario.replace_fmu(role, path)
        self._set = dict(set or {})
        self._stop, self._step, self._interval = stop, step, interval
        self._load()

    def _load(self):
        import tempfile
        import weakref
        s = self.scenario
        self._tmp = tempfile.mkdtemp(prefix="oceankite-")
        # The unpacked FMUs go with the System, or at the latest when
        # the interpreter exits.
        self._cleanup = weakref.finalize(self, shutil.rmtree, self._tmp, ignore_errors=True)
        try:
            self.members = [_Member(role, path, self._tmp) for role, path in s.fmus.items()]
            for key, value in self._set.items():
                s.add_set(key, value)
            s.apply_tunings({m.role: m.model for m in self.members})
            by_role = {m.role: m for m in self.members}
            for st in s.settings:
                m = by_role[st.role]
                var = m.vars.get(st.name)
                if var is None:
                    raise ScenarioError(f"{st.origin}: {st.role}.{st.name}: {m.model} has no variable of that name")
                kind, v = _typed(st, var, m.model)
                m.parameters = [p for p in m.parameters if p[0] is not var] + [(var, kind, v)]
            self._wire()
            self.stop = float(self._stop if self._stop is not None else s.stop_time)
            if not (self.stop > 0 and math.isfinite(self.stop)):
                raise ScenarioError(f"--stop {self.stop}: must be a positive number of seconds")
            h = self._step if self._step is not None else s.step
            if h is None:
                steps = [x for x in (m.default_step() for m in self.members) if x is not None and x > 0]
                if not steps:
                    raise ScenarioError("no FMU declares a DefaultExperiment stepSize: give step=")
                h = min(steps)
            self.step = float(h)
            if self.step > self.stop:
                raise ScenarioError(f"step {self.step} s is longer than the run (stop time {self.stop} s)")
            self.interval = float(self._interval if self._interval is not None else s.output_interval)
            ratio = self.interval / self.step
            self.every = round(ratio)
            if self.every < 1 or abs(ratio - self.every) > 1e-9 * self.every:
                raise ScenarioError(f"output interval {self.interval} s is not a multiple of the step {self.step} s")
        except BaseException:
            self._cleanup()
            raise

    def _wire(self):
        """Connections by name and the feedthrough order of the exchange
        (fmi-master/src/system.rs)."""
        source = {}
        for i, m in enumerate(self.members):
            for v in m.outputs:
                if v.name in source:
                    raise ScenarioError(f"output {v.name} is offered by both {self.members[source[v.name]].role} and {m.role}")
                source[v.name] = i
        self.source = {}
        for i, m in enumerate(self.members):
            for v in m.inputs:
                j = source.get(v.name)
                if j is None or j == i:
                    raise ScenarioError(f"input {v.name} of {m.role} ({m.model}): no other FMU outputs that name")
                self.source[(i, v.name)] = j
        level = {}

        def out_level(i, name, seen=()):
            key = ("out", i, name)
            if key in seen:
                raise ScenarioError(f"algebraic loop through {name} of {self.members[i].role}")
            if key not in level:
                m = self.members[i]
                level[key] = max([in_level(i, v.name, (*seen, key)) for v in m.inputs
                                  if m.depends(name, v.name)] or [0])
            return level[key]

        def in_level(i, name, seen=()):
            key = ("in", i, name)
            if key not in level:
                level[key] = out_level(self.source[(i, name)], name, seen) + 1
            return level[key]

        connected = {v for v in source if any(n == v for (_, n) in self.source)}
        outs = [(out_level(i, v.name), i, v) for i, m in enumerate(self.members) for v in m.outputs]
        ins = [(in_level(i, v.name), i, v) for i, m in enumerate(self.members) for v in m.inputs]
        top = max([o[0] for o in outs] or [0])
        # Every point: the outputs some input needs, then those inputs,
        # level by level. Rows: the other outputs, after the pass (as
        # kitesim reads outputs no connection needs only at its rows).
        self.exchange, self.extra = [], []
        for lv in range(top + 1):
            for i, m in enumerate(self.members):
                for kind in ("Real", "Integer", "Boolean", "String"):
                    sel = [v.name for l, j, v in outs if l == lv and j == i and _kind(v) == kind]
                    need = [x for x in sel if x in connected]
                    rest = [x for x in sel if x not in connected]
                    if need:
                        self.exchange.append(_Batch(m, kind, need, True))
                    if rest:
                        self.extra.append(_Batch(m, kind, rest, True))
            for i, m in enumerate(self.members):
                for kind in ("Real", "Integer", "Boolean", "String"):
                    sel = [v.name for l, j, v in ins if l == lv + 1 and j == i and _kind(v) == kind]
                    if sel:
                        self.exchange.append(_Batch(m, kind, sel, False))
        self.columns = ["time"] + [v.name for m in self.members for v in m.outputs]

    def run(self):
        """Fly the scenario: the :class:`Results` at the output interval.
        A step that an FMU discards or fails ends the run with the rows so
        far and ``status`` saying so; an error before the first step
        (instantiation, parameters, initialisation) raises."""
        start, stop, step = 0.0, self.stop, self.step
        started = []
        data = {c: [] for c in self.columns}
        status, message, end_time = "completed", "", start
        try:
            for m in self.members:
                m.fmu.instantiate(loggingOn=True)
                started.append(m)
            for m in self.members:
                try:
                    m.fmu.setupExperiment(startTime=start, stopTime=stop)
                    for var, kind, v in m.parameters:
                        _Batch(m, kind, [var.name], False).run({var.name: v})
                    m.fmu.enterInitializationMode()
                except Exception as e:
                    raise ScenarioError(f"initialisation of {m.role} ({m.path}): {e}") from None
            for m in self.members:
                try:
                    m.fmu.exitInitializationMode()
                except Exception as e:
                    raise ScenarioError(f"initialisation of {m.role} ({m.path}): {e}") from None
            n = max(0, math.ceil((stop - start) / step - 1e-9))
            values = {}
            exchange, extra, every = self.exchange, self.extra, self.every
            names = self.columns[1:]
            steps = [(m, m.fmu.dll.fmi2DoStep) for m in self.members]
            k = 0
            while True:
                t = start + k * step
                try:
                    for b in exchange:
                        b.run(values)
                    if k % every == 0:
                        for b in extra:
                            b.run(values)
                except Exception as e:
                    status, message = "error", f"{e}"
                    break
                if k % every == 0:
                    data["time"].append(t)
                    for x in names:
                        data[x].append(values[x])
                end_time = t
                if k == n:
                    break
                h = min(start + (k + 1) * step, stop) - t
                failed = None
                for m, do_step in steps:
                    st = do_step(m.fmu.component, t, h, 1)
                    if st > _WARNING:
                        failed = _CallError(m.role, "fmi2DoStep", st)
                        break
                if failed:
                    status = "discarded" if failed.status == 2 else "error"
                    message = str(failed)
                    break
                k += 1
            if status == "completed":
                for m in self.members:
                    try:
                        m.fmu.terminate()
                    except Exception:
                        pass
        finally:
            for m in started:
                try:
                    m.fmu.freeInstance()
                except Exception:
                    pass
        return Results(self.columns, data, status, message, end_time)

    def close(self):
        """Remove the unpacked FMUs (also done when the System is
        garbage-collected)."""
        # The FMUs' libraries stay loaded (unloading a library that has
        # registered thread-local destructors crashes at thread exit);
        # their unpacked files can go.
        self._cleanup()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
