#!/usr/bin/env python3
"""Sensitivities of the power figures to the plant's modelling choices.

Usage: studies/sensitivities.py OUT   (after `cargo xtask fmu` and
`cargo build --release -p kitesim`; KITE_FMU_DIR and KITESIM as for kitesim)

Runs `defaults` and `const-msr-125` in the converged model (every FMU at its
defaults; const-msr-125's [paper.*] settings are set back to the FMU
defaults below) with one setting changed at a time, and writes
OUT/sensitivities.md (Cp and mean power against the base) and
OUT/sensitivities.csv. Until a study file format exists (issue 13), this
script is the one command behind the table in docs/SENSITIVITIES.md.
"""

import csv
import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
KITESIM = os.environ.get("KITESIM", str(ROOT / "target" / "release" / "kitesim"))
SCENARIOS = ["defaults", "const-msr-125"]

# const-msr-125's [paper.plant] / [paper.tuning.KiteController] settings at the FMU
# defaults: the converged model (kitesim table2 does the same by dropping them).
CONVERGED = [
    "plant.tether.links=5",
    "plant.tether.drag_model=crossflow",
    "plant.tether.damper=strain_rate",
    "plant.vehicle.dynamic_pressure=crossflow",
    "controller.vehicle.dynamic_pressure=crossflow",
    "plant.hydro.added_mass=true",
]

E = 50e9  # tether.youngs_modulus default, Pa
VARIANTS = [
    ("base", []),
    ("added mass off", ["plant.hydro.added_mass=false"]),
    ("E x 0.5", [f"plant.tether.youngs_modulus={0.5 * E}"]),
    ("E x 2", [f"plant.tether.youngs_modulus={2 * E}"]),
    ("E x 10", [f"plant.tether.youngs_modulus={10 * E}"]),
    ("1 link", ["plant.tether.links=1"]),
    ("2 links", ["plant.tether.links=2"]),
    ("10 links", ["plant.tether.links=10"]),
    ("tether Cd 0.3", ["plant.tether.cd_normal=0.3"]),
    ("tether Cd 0.8", ["plant.tether.cd_normal=0.8"]),
    ("tether Cd 1.2", ["plant.tether.cd_normal=1.2"]),
    ("tether drag reference", ["plant.tether.drag_model=reference"]),
    ("damper elongation rate", ["plant.tether.damper=elongation_rate"]),
    (
        "dynamic pressure total",
        ["plant.vehicle.dynamic_pressure=total", "controller.vehicle.dynamic_pressure=total"],
    ),
    ("winch tau 0.5 s", ["plant.winch.time_constant=0.5"]),
    ("winch tau 2 s", ["plant.winch.time_constant=2.0"]),
]


def run(out, scenario, label, sets):
    d = out / "runs" / scenario / label.replace(" ", "_")
    args = [KITESIM, "run", scenario, "--out", str(d), "--no-plots"]
    for s in CONVERGED + sets:
        args += ["--set", s]
    p = subprocess.run(args, capture_output=True, text=True)
    summary = d / "summary.json"
    if p.returncode != 0 or not summary.exists():
        return {"status": f"failed: {p.stderr.strip().splitlines()[-1:]}"}
    return json.loads(summary.read_text())


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = Path(sys.argv[1])
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for label, sets in VARIANTS:
        row = {"variant": label, "settings": " ".join(sets) or "-"}
        for s in SCENARIOS:
            r = run(out, s, label, sets)
            row[f"{s}.status"] = r.get("status")
            row[f"{s}.mean_power_kw"] = r.get("mean_power_kw")
            row[f"{s}.power_coefficient"] = r.get("power_coefficient")
        rows.append(row)
        print(label, {k: v for k, v in row.items() if "power" in k}, flush=True)
    with open(out / "sensitivities.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    (out / "sensitivities.md").write_text(table(rows))


def table(rows):
    base = rows[0]
    head = "| variant | " + " | ".join(f"{s} kW | {s} Cp | vs base" for s in SCENARIOS) + " |\n"
    head += "|---|" + "---:|---:|---:|" * len(SCENARIOS) + "\n"
    lines = []
    for r in rows:
        cells = []
        for s in SCENARIOS:
            p, cp, cp0 = r[f"{s}.mean_power_kw"], r[f"{s}.power_coefficient"], base[f"{s}.power_coefficient"]
            if r[f"{s}.status"] != "completed" or cp is None:
                cells += [str(r[f"{s}.status"]), "-", "-"]
            else:
                cells += [f"{p:.2f}", f"{cp:.3f}", f"{100 * (cp / cp0 - 1):+.1f} %"]
        lines.append(f"| {r['variant']} | " + " | ".join(cells) + " |")
    return head + "\n".join(lines) + "\n"


if __name__ == "__main__":
    main()
