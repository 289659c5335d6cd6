"""The linear algebra under fatrop: BLASFEO built for this machine's processor, where there is one.

CasADi's wheels ship fatrop with BLASFEO built for its generic target (plain C, 4x4 kernels), so
that they run on any x86-64. `make venv` builds the same BLASFEO version for AVX2 and FMA
(``scripts/build-blasfeo.sh``, from ``third_party/blasfeo``) into :func:`native_path`, under the
soname fatrop asks for. :func:`load` loads it into the process before CasADi loads its fatrop
plugin, so the dynamic linker hands fatrop this library in place of the bundled one: the same
functions, the same data layout, faster kernels.

Measured on this machine by ``bench/blasfeo.py`` (planners A and B on four scenarios, against the
bundled library in the same run): a fatrop iteration in 0.65-0.93 of the time, the same
iterations, the paths within 1e-12 m (1e-5 and 8e-4 m on two of B's, `docs/planner.md`).

An optimisation, never a requirement: where the library is missing, the processor lacks AVX2 or
FMA, CasADi bundles another BLASFEO version, or fatrop was loaded first, fatrop keeps the bundled
library and :func:`load` says why.
"""

from __future__ import annotations

import ctypes
import os
import sys
from pathlib import Path

import casadi

#: A path to another native build, or "bundled" to keep CasADi's BLASFEO.
NATIVE_ENV = "DRIVEFEEL_BLASFEO"
#: The version of ``third_party/blasfeo``; the native build replaces only this version.
VENDORED_VERSION = "0.1.4.2"
SONAME = "libblasfeo.so.0"
#: What the native build's kernels need of the processor (BLASFEO's X64_INTEL_HASWELL target).
CPU_FLAGS = ("avx2", "fma")

_loaded: str | None = None


def native_path() -> Path:
    """``$DRIVEFEEL_BLASFEO`` if it is a path, else where `make venv` installs the build: the
    environment's ``lib/drivefeel/libblasfeo.so.0``."""
    override = os.environ.get(NATIVE_ENV, "")
    return Path(override) if override and override != "bundled" else Path(sys.prefix) / "lib" / "drivefeel" / SONAME


def bundled_path() -> Path:
    """The BLASFEO CasADi ships beside its fatrop."""
    return Path(casadi.__file__).parent / SONAME


def bundles_vendored_version() -> bool:
    """Whether CasADi's BLASFEO is the vendored version (its wheels ship it under its full version too)."""
    return (Path(casadi.__file__).parent / f"libblasfeo.so.{VENDORED_VERSION}").is_file()


def _mapped_blasfeo() -> list[str]:
    try:
        with open("/proc/self/maps") as maps:
            return sorted({line.split()[-1] for line in maps if "libblasfeo" in line})
    except OSError:
        return []


def _cpu_flags() -> set[str]:
    try:
        with open("/proc/cpuinfo") as info:
            return next((set(line.split(":", 1)[1].split()) for line in info if line.startswith("flags")), set())
    except OSError:
        return set()


def _why_not(path: Path) -> str:
    """Why the native library cannot replace the bundled one here, or ``""``."""
    if os.environ.get(NATIVE_ENV) == "bundled":
        return f"${NATIVE_ENV}=bundled"
    if not path.is_file():
        return f"no native build at {path} (make venv builds it)"
    missing = [flag for flag in CPU_FLAGS if flag not in _cpu_flags()]
    if missing:
        return f"the processor lacks {', '.join(missing)}"
    if not bundles_vendored_version():
        return f"CasADi does not bundle BLASFEO {VENDORED_VERSION}, the vendored version"
    mapped = [name for name in _mapped_blasfeo() if Path(name) != path.resolve()]
    if mapped:
        return f"fatrop loaded {mapped[0]} first"
    return ""


def load() -> str:
    """Have fatrop use the native BLASFEO if it can, once per process; say which library it uses.

    Call before the process's first fatrop solver is created: the linker resolves fatrop's
    ``libblasfeo.so.0`` to the library already loaded under that soname.
    """
    global _loaded
    if _loaded is None:
        path = native_path()
        reason = _why_not(path)
        if not reason:
            try:
                ctypes.CDLL(str(path), mode=os.RTLD_NOW | os.RTLD_GLOBAL)
                _loaded = f"native ({path})"
            except OSError as error:
                reason = f"{path} does not load ({error})"
        if reason:
            _loaded = f"bundled ({reason})"
    return _loaded
