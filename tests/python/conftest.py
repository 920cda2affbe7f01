"""Shared fixtures: the packaged FMUs of `cargo xtask fmu`.

KITE_FMU_DIR (set by `cargo xtask test`) points at target/fmu; a missing
FMU is a test failure, never a skip.
"""
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = pathlib.Path(os.environ.get("KITE_FMU_DIR", ROOT / "target" / "fmu"))


def fmu_path(model_identifier: str) -> str:
    path = FMU_DIR / f"{model_identifier}.fmu"
    if not path.exists():
        raise FileNotFoundError(f"{path} missing: run `cargo xtask fmu`")
    return str(path)


@pytest.fixture(scope="session")
def fmu_dir() -> pathlib.Path:
    return FMU_DIR
