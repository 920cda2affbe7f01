#!/usr/bin/env python3
"""The current's heading and the turbulent/constant power ratios (issue 15.5).

Usage: studies/heading.py OUT [SEEDS]   (after `cargo xtask fmu`; KITESIM as
for studies/sensitivities.py; SEEDS default 8)

The standard scenarios collapse the flow onto +x
(`flow.profile.keep_direction = false`, the authors' choice). Here the
records keep their heading (CNAPS starts about 47 deg from x, the synthetic
ADCP about 40 deg), and the figure-8 is centred
- `collapsed`: as in the standard scenarios (flow along x, path at 0);
- `centred`: on the record's mean heading at the kite's depth over the run
  (what an operator would do), read from the profile file;
- `offset 16 deg`: centred, then turned 16 deg off the heading (the
  misalignment with which an audit met the paper's ADCP ratio);
- `fixed`: at azimuth 0, the standard scenarios' path, so the path is
  misaligned with the flow by the whole heading.
For msr-125 and adcp-125 (the paper's model, as `kitesim run` flies them)
over SEEDS turbulence seeds, against their constant-flow partners, it
writes OUT/heading.md and OUT/heading.csv: mean power, the
turbulent/constant ratio with its 95 % interval over the seeds.
"""

import csv
import json
import math
import os
import statistics
import subprocess
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
KITESIM = os.environ.get("KITESIM", str(ROOT / "target" / "release" / "kitesim"))
CASES = [("msr-125", "const-msr-125"), ("adcp-125", "const-adcp-125")]
# Student t, 97.5 % quantile, by degrees of freedom.
T975 = {1: 12.71, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262,
        10: 2.228, 11: 2.201, 12: 2.179, 13: 2.160, 14: 2.145, 15: 2.131}


def run(out, scenario, label, sets):
    """The run's summary, or None when it did not complete (the kite lost:
    a fault of the plant, reported by kitesim)."""
    d = out / "runs" / scenario / label
    args = [KITESIM, "run", scenario, "--out", str(d), "--no-plots"]
    for s in sets:
        args += ["--set", s]
    p = subprocess.run(args, capture_output=True, text=True)
    summary = d / "summary.json"
    s = json.loads(summary.read_text()) if summary.exists() else None
    if s is None or s.get("status") != "completed":
        print(f"{scenario} {label}: did not complete: {p.stderr.strip()[-300:]}", file=sys.stderr)
        return None
    return s


PROFILES = {"cnaps": "cnaps_hatteras_2014.csv", "adcp": "adcp_synthetic_hatteras.csv"}


def record_heading(scenario):
    """Mean direction (rad from x) of the record's flow over the run, at the
    depths within 15 m of the kite's mean depth, from the profile file."""
    s = tomllib.loads((ROOT / "scenarios" / f"{scenario}.toml").read_text())
    flow, plant, ctrl = (s["parameters"][r] for r in ("flow", "plant", "controller"))
    t0 = flow.get("profile.time_offset", 0.0)
    t1 = t0 + s["stop_time"]
    z = plant["tether.initial_length"] * math.sin(ctrl["path.mean_elevation"])
    depth = flow.get("origin_depth", 200.0) - z
    su = sv = 0.0
    path = ROOT / "data" / "flow" / PROFILES[flow["profile"]]
    with open(path) as f:
        rows = csv.DictReader(line for line in f if not line.startswith("#"))
        for r in rows:
            if r["u_mps"] and t0 - 3600 <= float(r["time_s"]) <= t1 + 3600 \
                    and abs(float(r["depth_m"]) - depth) <= 15.0:
                su += float(r["u_mps"])
                sv += float(r["v_mps"])
    return math.atan2(sv, su)


def interval(xs):
    m = statistics.mean(xs)
    if len(xs) < 2:
        return m, float("nan")
    return m, T975.get(len(xs) - 1, 1.96) * statistics.stdev(xs) / math.sqrt(len(xs))


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    out = Path(sys.argv[1])
    seeds = range(1, 1 + (int(sys.argv[2]) if len(sys.argv) == 3 else 8))
    rows = []
    for scenario, constant in CASES:
        p_const = run(out, constant, "constant", [])["mean_power_kw"]
        heading = record_heading(scenario)

        def at(azimuth):
            return [
                "flow.profile.keep_direction=true",
                f"controller.path.mean_azimuth={azimuth}",
                f"plant.init.azimuth={azimuth}",
            ]

        layouts = {
            "collapsed": [],
            "centred": at(heading),
            "offset 16 deg": at(heading + math.radians(16.0)),
            "fixed": at(0.0),
        }
        for layout, sets in layouts.items():
            powers, failed = [], 0
            for seed in seeds:
                s = run(out, scenario, f"{layout}-{seed}".replace(" ", "_"),
                        sets + [f"flow.turbulence.seed={seed}"])
                if s is None:
                    failed += 1
                else:
                    powers.append(s["mean_power_kw"])
            if not powers:
                rows.append({"scenario": scenario, "layout": layout, "heading_deg": math.degrees(heading),
                             "seeds": 0, "failed": failed, "mean_power_kw": float("nan"),
                             "constant_kw": p_const, "ratio": float("nan"), "ratio_ci95": float("nan")})
                print(rows[-1], flush=True)
                continue
            m, ci = interval([p / p_const for p in powers])
            rows.append({
                "scenario": scenario, "layout": layout, "heading_deg": math.degrees(heading),
                "seeds": len(powers), "failed": failed, "mean_power_kw": statistics.mean(powers),
                "constant_kw": p_const, "ratio": m, "ratio_ci95": ci,
            })
            print(rows[-1], flush=True)
    with open(out / "heading.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    md = "| scenario | path | heading at the kite | seeds flown (lost) | mean power kW | constant kW | turbulent / constant |\n"
    md += "|---|---|---:|---:|---:|---:|---:|\n"
    for r in rows:
        md += (f"| {r['scenario']} | {r['layout']} | {r['heading_deg']:.1f} deg | {r['seeds']} ({r['failed']}) | "
               f"{r['mean_power_kw']:.2f} | {r['constant_kw']:.2f} | "
               f"{100 * r['ratio']:.1f} +- {100 * r['ratio_ci95']:.1f} % |\n")
    (out / "heading.md").write_text(md)


if __name__ == "__main__":
    main()
