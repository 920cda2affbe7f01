"""`cargo xtask new-controller NAME` end to end, as a user runs it: in a
copy of the workspace (so that no crate is left in this one), create the
crate, package it with `cargo xtask fmu` (no other edit), pass `kitesim
check` and fly the `defaults` scenario to the end, making laps.

The copy lives under target/new-controller/ (a fixed place, so that its
cargo target directory there keeps the compiled dependencies from one run
to the next) and is removed after the test, its FMU too.
"""
import json
import os
import pathlib
import shutil
import subprocess
import time

from conftest import FMU_DIR, ROOT

KITESIM = pathlib.Path(os.environ.get("KITESIM_BIN", FMU_DIR.parent / "release" / "kitesim"))
NAME = "CopyTestController"
CRATE = "copy-test-controller"
# Not copied: build output, environments, results, version control.
SKIP = {"target", "out", ".git", ".venv", ".venv-build", "__pycache__"}


def copy_workspace(dest):
    def ignore(_dir, names):
        return [n for n in names if n in SKIP]

    shutil.copytree(ROOT, dest, ignore=ignore, symlinks=True)
    # cargo-zigbuild and zig, pinned and installed once (xtask/src/zig.rs).
    (dest / ".venv-build").symlink_to(ROOT / ".venv-build")


def run(cmd, cwd, env, timings, label):
    t0 = time.monotonic()
    r = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True,
                       stdin=subprocess.DEVNULL)
    timings[label] = time.monotonic() - t0
    assert r.returncode == 0, f"{label}: {cmd} failed ({r.returncode}):\n{r.stdout}\n{r.stderr}"
    return r


def test_new_controller_builds_packages_checks_and_flies(tmp_path):
    base = ROOT / "target" / "new-controller"
    ws = base / "ws"
    shutil.rmtree(ws, ignore_errors=True)
    copy_workspace(ws)
    env = {**os.environ, "CARGO_TARGET_DIR": str(base / "target"),
           "KITE_FMU_DIR": str(FMU_DIR)}
    fmu = base / "target" / "fmu" / f"{NAME}.fmu"
    timings = {}
    try:
        run(["cargo", "xtask", "new-controller", NAME], ws, env, timings, "new-controller")
        assert (ws / CRATE / "src" / "law.rs").exists()
        md = (ws / "modelDescription" / f"{NAME}.xml").read_text()
        assert f'modelIdentifier="{NAME}"' in md and "TemplateController" not in md
        template_md = (ROOT / "modelDescription" / "TemplateController.xml").read_text()
        guid = lambda text: text.split('guid="', 1)[1].split('"', 1)[0]
        assert guid(md) != guid(template_md)

        run(["cargo", "xtask", "fmu", CRATE], ws, env, timings, "fmu")
        assert fmu.exists()
        r = run([str(KITESIM), "check", f"controller={fmu}"], ws, env, timings, "check")
        assert "can fill the role" in r.stdout, r.stdout

        out = tmp_path / "defaults"
        run([str(KITESIM), "run", "defaults", "--fmu", f"controller={fmu}", "--out", str(out),
             "--no-plots"], ws, env, timings, "run defaults")
        summary = json.loads((out / "summary.json").read_text())
        assert summary["end_time"] == 600.0, summary
        assert summary["fmus"]["controller"]["model_identifier"] == NAME
        assert len(summary["lap_details"]) >= 5, summary["lap_details"]
    finally:
        print("new-controller timings: " + ", ".join(f"{k} {v:.1f} s" for k, v in timings.items()))
        shutil.rmtree(ws, ignore_errors=True)
        fmu.unlink(missing_ok=True)
    assert not (ROOT / CRATE).exists()
