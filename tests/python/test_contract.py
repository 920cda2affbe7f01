"""The contract of docs/INTERFACE.md against the committed modelDescription
files: every name it lists exists with the stated causality, type and unit,
the wiring rule holds (each input has exactly one same-named output), and no
two FMUs output the same name. The docs therefore cannot drift from the FMUs.
"""
import pathlib
import re
import xml.etree.ElementTree as ET

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
DOC = (ROOT / "docs" / "INTERFACE.md").read_text()
IDS = {"plant": "KitePlant", "flow": "OceanFlow", "controller": "KiteController"}


def variables(model_id):
    root = ET.parse(ROOT / "modelDescription" / f"{model_id}.xml").getroot()
    out = {}
    for sv in root.find("ModelVariables"):
        typ = next(iter(sv))
        out[sv.get("name")] = (sv.get("causality"), typ.tag, typ.get("unit"))
    return out


def n_query(md):
    return max(int(m.group(1)) for n in md if (m := re.match(r"query\[(\d+)\]\.x$", n)))


def expand(token, k):
    """`query[i].x/y/z` -> query[1].x ... query[k].z; `a.b/c` -> a.b, a.c."""
    names = [token]
    if "/" in token:
        head, _, tail = token.rpartition(".")
        names = [f"{head}.{t}" for t in tail.split("/")]
    if "[i]" in token:
        names = [n.replace("[i]", f"[{i}]") for n in names for i in range(1, k + 1)]
    return names


def section(title):
    start = DOC.index(title)
    end = DOC.find("\n## ", start + 1)
    return DOC[start:end if end > 0 else None]


def table_rows(text):
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if line.startswith("|") and len(cells) >= 3 and "`" in line and not set(cells[0]) <= set("-"):
            yield cells


UNITS = {"-": None, "": None}


def check(md, name, causality, unit, typ="Real"):
    assert name in md, f"contract variable `{name}` missing"
    c, t, u = md[name]
    assert c == causality, f"`{name}` is {c}, contract says {causality}"
    assert t == typ, f"`{name}` is {t}, contract says {typ}"
    if typ == "Real":
        assert u == unit, f"`{name}` has unit {u}, contract says {unit}"


@pytest.fixture(scope="module")
def md():
    return {role: variables(mid) for role, mid in IDS.items()}


def test_query_points_agree(md):
    k = n_query(md["plant"])
    assert k >= 16
    assert all(f"flow[{i}].u" in md["flow"] for i in range(1, k + 1))
    assert f"flow[{k + 1}].u" not in md["flow"], "flow FMU has more query points than the plant"


def test_plant_outputs(md):
    k = n_query(md["plant"])
    for cells in table_rows(section("## Plant `KitePlant`")):
        unit = cells[1]
        for tok in re.findall(r"`([^`]+)`", cells[0]):
            for name in expand(tok, k):
                check(md["plant"], name, "output", UNITS.get(unit, unit))


def test_inputs_and_outputs_named_in_the_text(md):
    k = n_query(md["plant"])
    for name in expand("flow[i].u/v/w", k):
        check(md["plant"], name, "input", "m/s")
        check(md["flow"], name, "output", "m/s")
    for name in expand("query[i].x/y/z", k):
        check(md["flow"], name, "input", "m")
    for name, unit in [("ctrl.aileron", "rad"), ("ctrl.elevator", "rad"), ("ctrl.rudder", "rad"), ("ctrl.winch_speed", "m/s")]:
        check(md["plant"], name, "input", unit)
        check(md["controller"], name, "output", unit)


def test_parameters(md):
    for cells in table_rows(section("## Parameters every standard scenario sets")):
        role, names, unit = cells[0], cells[1], cells[2]
        typ = "Real"
        for t in ("String", "Boolean", "Integer"):
            if f"({t})" in names:
                typ = t
        for tok in re.findall(r"`([^`]+)`", names):
            check(md[role], tok, "parameter", UNITS.get(unit, unit), typ)


def test_wiring_rule(md):
    outputs = {}
    for role, vars_ in md.items():
        for name, (c, t, u) in vars_.items():
            if c == "output":
                assert name not in outputs, f"`{name}` is output by both {outputs[name][0]} and {role}"
                outputs[name] = (role, t, u)
    for role, vars_ in md.items():
        for name, (c, t, u) in vars_.items():
            if c != "input":
                continue
            assert name in outputs, f"{role} input `{name}` has no same-named output"
            src, t2, u2 = outputs[name]
            assert src != role, f"{role} input `{name}` is fed by its own output"
            assert (t, u) == (t2, u2), f"`{name}`: {role} wants {t} [{u}], {src} gives {t2} [{u2}]"
    ctrl_outputs = [n for n, (c, _, _) in md["controller"].items() if c == "output"]
    assert all(n.startswith("ctrl.") or not n.startswith("ctrl") for n in ctrl_outputs)
