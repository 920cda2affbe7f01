"""An independent co-simulation master in Python over fmpy's FMU2Slave.

It re-implements kitesim's documented stepping (fmi-master/src/master.rs):
wire inputs to the same-named outputs, resolve the outputs at every
communication point in feedthrough order (state-only outputs first, then
those that depend on inputs just set), then step every FMU from t_k = k*h
with inputs held. Same FMUs, same parameters, same stepping: the results
must be identical to the last bit.
"""
import shutil
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave


class Member:
    def __init__(self, role, path):
        self.role = role
        self.md = read_model_description(path, validate=False)
        self.dir = extract(path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.inputs = [v for v in self.md.modelVariables if v.causality == "input"]
        self.outputs = [v for v in self.md.modelVariables if v.causality == "output"]
        deps = {}
        for u in self.md.outputs:
            # None = not declared = depends on every input (FMI 2.0).
            deps[u.variable.name] = None if u.dependencies is None else [d.name for d in u.dependencies]
        self.deps = deps
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=role)

    def depends(self, out, inp):
        d = self.deps.get(out)
        return d is None or inp in d


def _get(m, vs):
    out = {}
    for kind in ("Real", "Integer", "Boolean", "String"):
        sel = [v for v in vs if v.type == kind or (kind == "Integer" and v.type == "Enumeration")]
        if not sel:
            continue
        vr = [v.valueReference for v in sel]
        vals = {"Real": m.fmu.getReal, "Integer": m.fmu.getInteger,
                "Boolean": m.fmu.getBoolean, "String": m.fmu.getString}[kind](vr)
        out.update(zip((v.name for v in sel), vals))
    return out


def _set(m, pairs):
    for kind in ("Real", "Integer", "Boolean", "String"):
        sel = [(v, x) for v, x in pairs if v.type == kind or (kind == "Integer" and v.type == "Enumeration")]
        if not sel:
            continue
        vr = [v.valueReference for v, _ in sel]
        vals = [x for _, x in sel]
        {"Real": m.fmu.setReal, "Integer": m.fmu.setInteger,
         "Boolean": m.fmu.setBoolean, "String": m.fmu.setString}[kind](vr, vals)


class System:
    def __init__(self, fmus, parameters=None):
        """fmus: list of (role, path); parameters: {role: {name: value}}."""
        self.members = [Member(r, p) for r, p in fmus]
        self.parameters = parameters or {}
        src = {}
        for i, m in enumerate(self.members):
            for v in m.outputs:
                assert v.name not in src, f"output {v.name} offered twice"
                src[v.name] = i
        self.source = {}
        for i, m in enumerate(self.members):
            for v in m.inputs:
                j = src.get(v.name)
                assert j is not None and j != i, f"input {v.name} of {m.role} not connected"
                self.source[(i, v.name)] = j
        self._levels()

    def _levels(self):
        level = {}

        def out_level(i, name):
            key = ("out", i, name)
            if key not in level:
                m = self.members[i]
                level[key] = max([in_level(i, v.name) for v in m.inputs if m.depends(name, v.name)] or [0])
            return level[key]

        def in_level(i, name):
            key = ("in", i, name)
            if key not in level:
                level[key] = out_level(self.source[(i, name)], name) + 1
            return level[key]

        stages = []
        outs = [(out_level(i, v.name), i, v) for i, m in enumerate(self.members) for v in m.outputs]
        ins = [(in_level(i, v.name), i, v) for i, m in enumerate(self.members) for v in m.inputs]
        top = max([o[0] for o in outs] or [0])
        for lv in range(top + 1):
            for i in range(len(self.members)):
                sel = [v for l, j, v in outs if l == lv and j == i]
                if sel:
                    stages.append(("get", i, sel))
            for i in range(len(self.members)):
                sel = [v for l, j, v in ins if l == lv + 1 and j == i]
                if sel:
                    stages.append(("set", i, sel))
        self.stages = stages

    def exchange(self, values):
        for kind, i, vs in self.stages:
            m = self.members[i]
            if kind == "get":
                values.update(_get(m, vs))
            else:
                _set(m, [(v, values[v.name]) for v in vs])

    def run(self, stop, step, record, start=0.0):
        """Returns (times, {name: [value at every communication point]})
        and the seconds spent."""
        for m in self.members:
            m.fmu.instantiate(loggingOn=True)
            m.fmu.setupExperiment(startTime=start, stopTime=stop)
            for name, value in self.parameters.get(m.role, {}).items():
                _set(m, [(m.vars[name], value)])
            m.fmu.enterInitializationMode()
        for m in self.members:
            m.fmu.exitInitializationMode()
        t0 = time.perf_counter()
        n = int(-(-((stop - start) / step - 1e-9) // 1))
        values, times, rec = {}, [], {r: [] for r in record}
        for k in range(n + 1):
            t = start + k * step
            self.exchange(values)
            times.append(t)
            for r in record:
                rec[r].append(values[r])
            if k == n:
                break
            h = min(start + (k + 1) * step, stop) - t
            for m in self.members:
                m.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        wall = time.perf_counter() - t0
        for m in self.members:
            m.fmu.terminate()
            m.fmu.freeInstance()
            shutil.rmtree(m.dir, ignore_errors=True)
        return times, rec, wall
