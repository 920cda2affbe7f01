"""oceankite: the ocean-kite FMUs, `kitesim` and its studies from Python.

- :func:`fmu_path` ("KitePlant", "OceanFlow", "KiteController", ...): the
  packaged .fmu, for fmpy or any FMI tool;
- :class:`System` (needs fmpy): the standard three-FMU system of a
  scenario, stepped in fmpy exactly as ``kitesim run`` steps it;
- ``python -m oceankite.study FILE --out DIR --scheduler local:N``: a
  study file's runs on a dask.distributed cluster (the ``dask`` extra);
- ``kitesim``: the packaged command line (installed as a script).

In the wheel the FMUs, the standard scenarios and the ``kitesim`` binary
live inside this package; in a checkout (``python/`` on ``sys.path``)
they are found as ``kitesim`` finds them (``$KITE_FMU_DIR``,
``target/fmu``, ``scenarios/``).
"""

from ._paths import (
    __version__,
    fmu_dir,
    fmu_path,
    kitesim_env,
    kitesim_path,
    scenario_dir,
    scenario_path,
)

__all__ = [
    "__version__",
    "System",
    "Results",
    "fmu_dir",
    "fmu_path",
    "kitesim_env",
    "kitesim_path",
    "scenario_dir",
    "scenario_path",
]


def __getattr__(name):
    # fmpy is imported only by those who use the System: the kitesim
    # wrapper and the Dask workers do not need it.
    if name in ("System", "Results"):
        from . import system

        return getattr(system, name)
    raise AttributeError(f"module 'oceankite' has no attribute {name!r}")
