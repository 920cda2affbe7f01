"""Every binary that ships (each FMU's library, kitesim) loads on glibc 2.17.

A binary needs the newest glibc among the symbol versions it references
(its .gnu.version_r entries, what the dynamic loader checks): a build
linked against the host's glibc takes each symbol's newest version
(`hypot@GLIBC_2.35`) and then fails to load on an older system (RHEL 8,
Ubuntu 20.04). `cargo xtask` links them against glibc 2.17's versions.
"""
import io
import re
import zipfile

import pytest
from elftools.elf.elffile import ELFFile
from elftools.elf.gnuversions import GNUVerNeedSection

from conftest import fmu_path
from test_kitesim import KITESIM

OLDEST = (2, 17)
FMUS = ["KitePlant", "OceanFlow", "KiteController", "MassSpringDamper"]


def glibc_versions(elf_bytes):
    """The GLIBC_* versions the binary needs, as (major, minor) tuples;
    one that is not a number (GLIBC_PRIVATE) is an error."""
    elf = ELFFile(io.BytesIO(elf_bytes))
    needed = set()
    for section in elf.iter_sections():
        if isinstance(section, GNUVerNeedSection):
            for _, auxes in section.iter_versions():
                needed |= {aux.name for aux in auxes if aux.name.startswith("GLIBC_")}
    versions = set()
    for name in needed:
        m = re.fullmatch(r"GLIBC_(\d+)\.(\d+)(?:\.\d+)?", name)
        assert m, f"needs {name}, no numbered glibc version"
        versions.add((int(m[1]), int(m[2])))
    return versions


def assert_loads_on_glibc_2_17(name, elf_bytes):
    versions = glibc_versions(elf_bytes)
    assert versions, f"{name} needs no versioned glibc symbol: not a glibc binary?"
    major, minor = max(versions)
    assert (major, minor) <= OLDEST, f"{name} needs GLIBC_{major}.{minor}"


@pytest.mark.parametrize("model", FMUS)
def test_fmu_binary_loads_on_glibc_2_17(model):
    with zipfile.ZipFile(fmu_path(model)) as z:
        so = z.read(f"binaries/linux64/{model}.so")
    assert_loads_on_glibc_2_17(f"{model}.fmu", so)


def test_kitesim_loads_on_glibc_2_17():
    assert KITESIM.exists(), f"{KITESIM} missing: cargo xtask test sets KITESIM_BIN"
    assert_loads_on_glibc_2_17(str(KITESIM), KITESIM.read_bytes())
