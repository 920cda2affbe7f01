"""Build PyTemplateController.fmu with pythonfmu and add to its
modelDescription.xml what pythonfmu 0.7 cannot declare:

- the unit of every Real (UNITS in the controller's module), with the
  UnitDefinitions they need;
- the dependencies of every output on the inputs (all of them: the law
  reads every input at the same instant), where pythonfmu writes none
  (which FMI 2.0 reads as "every input", but says nothing of the timing).

Usage: python build.py [--dest DIR]   (default: this folder's build/)
The GUID and the binary are pythonfmu's; only the XML is edited.
"""
import argparse
import importlib.util
import pathlib
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile

HERE = pathlib.Path(__file__).resolve().parent
SOURCE = HERE / "PyTemplateController.py"
# Base-unit exponents of the units used (FMI 2.0 BaseUnit attributes).
BASE = {"1": {}, "m": {"m": "1"}, "s": {"s": "1"}, "m/s": {"m": "1", "s": "-1"},
        "rad": {"rad": "1"}, "rad/s": {"s": "-1", "rad": "1"}}


def units_of_source():
    spec = importlib.util.spec_from_file_location("controller_source", SOURCE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.UNITS


def patch(xml_text, units):
    root = ET.fromstring(xml_text)
    variables = root.find("ModelVariables")
    scalars = list(variables)
    unknown = sorted(set(units.values()) - set(BASE))
    if unknown:
        raise SystemExit(f"build.py: no base units for {unknown}: add them to BASE")
    used = set()
    for sv in scalars:
        real = sv.find("Real")
        if real is not None and sv.get("name") in units:
            real.set("unit", units[sv.get("name")])
            used.add(units[sv.get("name")])
    defs = ET.Element("UnitDefinitions")
    for u in sorted(used):
        unit = ET.SubElement(defs, "Unit", name=u)
        ET.SubElement(unit, "BaseUnit", BASE[u])
    # UnitDefinitions comes right after CoSimulation (FMI 2.0 schema order).
    cosim = list(root).index(root.find("CoSimulation"))
    root.insert(cosim + 1, defs)
    inputs = [str(k + 1) for k, sv in enumerate(scalars) if sv.get("causality") == "input"]
    structure = root.find("ModelStructure")
    for section in ("Outputs", "InitialUnknowns"):
        node = structure.find(section)
        for u in [] if node is None else node:
            index = int(u.get("index"))
            if scalars[index - 1].get("causality") == "output" and u.get("dependencies") is None:
                u.set("dependencies", " ".join(inputs))
                u.set("dependenciesKind", " ".join(["dependent"] * len(inputs)))
    return ET.tostring(root, encoding="unicode", xml_declaration=True)


def build(dest):
    dest.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=dest) as tmp:
        subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f", str(SOURCE), "-d", tmp],
                       check=True, capture_output=True)
        built = pathlib.Path(tmp) / "PyTemplateController.fmu"
        fmu = dest / built.name
        with zipfile.ZipFile(built) as zin, zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as zout:
            for item in zin.infolist():
                data = zin.read(item.filename)
                if item.filename == "modelDescription.xml":
                    data = patch(data.decode(), units_of_source()).encode()
                zout.writestr(item, data)
    return fmu


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dest", type=pathlib.Path, default=HERE / "build")
    print(build(ap.parse_args().dest))
