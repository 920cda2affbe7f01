"""Where the FMUs, the scenarios and the kitesim binary are.

The wheel holds them inside this package (``fmu/``, ``scenarios/``,
``bin/kitesim``); a checkout has them where ``cargo xtask`` puts them.
"""

import os
import pathlib
import shutil

__version__ = "0.1.0"

PACKAGE = pathlib.Path(__file__).resolve().parent
PACKAGED_FMUS = PACKAGE / "fmu"
PACKAGED_SCENARIOS = PACKAGE / "scenarios"
PACKAGED_KITESIM = PACKAGE / "bin" / "kitesim"


def _checkout():
    """The repository root when this package is run from python/ of a
    checkout, else None."""
    root = PACKAGE.parents[1]
    if (root / "Cargo.toml").is_file() and (root / "scenarios").is_dir():
        return root
    return None


def fmu_dir() -> pathlib.Path:
    """The FMU directory, as the kitesim this package runs sees it:
    ``$KITE_FMU_DIR``, else the packaged FMUs, else the checkout's
    ``target/fmu``."""
    env = os.environ.get("KITE_FMU_DIR")
    if env:
        return pathlib.Path(env)
    if PACKAGED_FMUS.is_dir():
        return PACKAGED_FMUS
    root = _checkout()
    if root is not None:
        target = os.environ.get("CARGO_TARGET_DIR")
        return pathlib.Path(target) / "fmu" if target else root / "target" / "fmu"
    raise FileNotFoundError("no FMU directory: set KITE_FMU_DIR or install the oceankite wheel")


def fmu_path(model_identifier: str) -> str:
    """The packaged ``<model_identifier>.fmu`` (e.g. "KitePlant"), for
    fmpy or any FMI tool."""
    d = fmu_dir()
    path = d / f"{model_identifier}.fmu"
    if not path.is_file():
        have = sorted(p.stem for p in d.glob("*.fmu")) if d.is_dir() else []
        raise FileNotFoundError(
            f"{path} does not exist (FMUs in {d}: {', '.join(have) or 'none'})")
    return str(path)


def scenario_dir() -> pathlib.Path:
    """The scenario directory: ``$KITESIM_SCENARIOS``, else the packaged
    standard scenarios, else the checkout's ``scenarios/``."""
    env = os.environ.get("KITESIM_SCENARIOS")
    if env:
        return pathlib.Path(env)
    if PACKAGED_SCENARIOS.is_dir():
        return PACKAGED_SCENARIOS
    root = _checkout()
    if root is not None:
        return root / "scenarios"
    raise FileNotFoundError("no scenario directory: set KITESIM_SCENARIOS or install the oceankite wheel")


def scenario_path(scenario) -> pathlib.Path:
    """SCENARIO as kitesim resolves it: an existing file, else a name in
    :func:`scenario_dir` (``kitesim list``)."""
    p = pathlib.Path(scenario)
    if p.is_file():
        return p
    named = scenario_dir() / f"{scenario}.toml"
    if named.is_file():
        return named
    raise FileNotFoundError(f"scenario {str(scenario)!r}: no such file, and no {named} (see `kitesim list`)")


def kitesim_path() -> str:
    """The kitesim binary: the wheel's, else ``$KITESIM_BIN``, else
    ``kitesim`` on PATH."""
    if PACKAGED_KITESIM.is_file():
        return str(PACKAGED_KITESIM)
    env = os.environ.get("KITESIM_BIN")
    if env:
        if not os.access(env, os.X_OK):
            raise FileNotFoundError(f"KITESIM_BIN={env}: no such executable")
        return env
    found = shutil.which("kitesim")
    if found:
        return found
    raise FileNotFoundError(
        "no kitesim: install the oceankite wheel, set KITESIM_BIN, or put kitesim on PATH")


def kitesim_env(env=None) -> dict:
    """The environment to run kitesim in: ``env`` (default: this
    process's) with the packaged FMU and scenario directories where the
    caller has not chosen others."""
    env = dict(os.environ if env is None else env)
    if PACKAGED_FMUS.is_dir():
        env.setdefault("KITE_FMU_DIR", str(PACKAGED_FMUS))
    if PACKAGED_SCENARIOS.is_dir():
        env.setdefault("KITESIM_SCENARIOS", str(PACKAGED_SCENARIOS))
    return env
