"""The contract of docs/contract.json (generated from the kite-interface
crate, which docs/INTERFACE.md is checked against) against the committed
modelDescription files: every variable a role must have exists with the
stated causality, type and unit, the wiring rule holds (each input has
exactly one same-named output), and no two FMUs output the same name.
"""
import json
import pathlib
import re
import xml.etree.ElementTree as ET

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
CONTRACT = json.loads((ROOT / "docs" / "contract.json").read_text())
ROLES = {r["role"]: r for r in CONTRACT["roles"]}
IDS = {role: r["model_identifier"] for role, r in ROLES.items()}


def variables(model_id):
    root = ET.parse(ROOT / "modelDescription" / f"{model_id}.xml").getroot()
    out = {}
    for sv in root.find("ModelVariables"):
        typ = next(iter(sv))
        out[sv.get("name")] = (sv.get("causality"), typ.tag, typ.get("unit"))
    return out


def n_query(md):
    return max(int(m.group(1)) for n in md if (m := re.match(r"query\[(\d+)\]\.x$", n)))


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


def test_query_count_is_the_contract(md):
    assert n_query(md["plant"]) == CONTRACT["n_query"]


@pytest.mark.parametrize("role", sorted(ROLES))
def test_role_variables(md, role):
    for v in ROLES[role]["variables"]:
        if v["required"] or v["name"] in md[role]:
            check(md[role], v["name"], v["causality"], v["unit"], v["type"])


def test_inputs_are_fed_by_the_stated_role(md):
    for role, spec in ROLES.items():
        for v in spec["variables"]:
            if v["causality"] == "input" and v["name"] in md[role]:
                check(md[v["provided_by"]], v["name"], "output", v["unit"], v["type"])


def test_controls_are_the_contract(md):
    names = [f"ctrl.{c}" for c in CONTRACT["controls"]] + ["ctrl.winch_speed"]
    ctrl = [n for n, (c, _, _) in md["controller"].items() if c == "output" and n.startswith("ctrl.")]
    assert ctrl == names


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
