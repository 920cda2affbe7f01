"""The ``kitesim`` script of the wheel: runs the packaged binary with the
packaged FMUs and scenarios (unless $KITE_FMU_DIR / $KITESIM_SCENARIOS
choose others)."""

import os
import sys

from ._paths import PACKAGED_KITESIM, kitesim_env


def main():
    exe = str(PACKAGED_KITESIM)
    # Only the packaged binary: `kitesim` on PATH is this script.
    if not os.access(exe, os.X_OK):
        sys.exit(f"kitesim: {exe} is missing or not executable: reinstall the oceankite wheel")
    os.execve(exe, [exe, *sys.argv[1:]], kitesim_env())


if __name__ == "__main__":
    main()
