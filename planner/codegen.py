"""C code generation for CasADi functions, compiled once and cached as shared libraries.

CasADi's virtual machine interprets an expression graph node by node; the same graph compiled to
C runs several times faster (the planner's solve, from 4-7 ms to about 2 ms). Compiling costs a
few seconds of the C compiler, so the library is cached: under :func:`cache_dir`, named by a hash
of what determines the source (the source itself, or the caller's key for it), the compiler and
its flags. The source bakes in every constant of the problem (for the planner: the obstacles, the
road, the weights), so a different problem hashes to a different library and an identical one
reuses the library without compiling. Generating the source costs time of its own (for the
planner with a confidence model, 0.9 s of CasADi's code generator per planner, against 0.2 s to
serialize the functions it is generated from), so a caller that can name it by a cheaper key
generates it only where the cache has no library for that key.

Compilation is an optimisation, never a requirement: :func:`shared_library` returns ``None`` with
a reason when no compiler is found or the compiler fails, and the caller falls back to the
interpreted functions.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

#: Overrides the cache directory.
CACHE_DIR_ENV = "DRIVEFEEL_CACHE_DIR"
#: Overrides the C compiler (a name on PATH or a path).
COMPILER_ENV = "DRIVEFEEL_CC"
#: Tried in order when neither the caller nor :data:`COMPILER_ENV` names a compiler.
DEFAULT_COMPILERS = ("gcc", "cc", "clang")
#: A compile that takes longer than this is abandoned (the fallback is used).
COMPILE_TIMEOUT_S = 600.0


@dataclass(frozen=True)
class Library:
    """A compiled shared library and how it was obtained.

    Attributes
    ----------
    path : Path
        The shared library in the cache.
    compiled : bool
        True if this call ran the compiler, False if the cache already held the library.
    compile_time_s : float
        Wall time of the compiler (0 on a cache hit).
    """

    path: Path
    compiled: bool
    compile_time_s: float


def cache_dir() -> Path:
    """``$DRIVEFEEL_CACHE_DIR``, else ``$XDG_CACHE_HOME/drivefeel/casadi``, else ``~/.cache/drivefeel/casadi``."""
    override = os.environ.get(CACHE_DIR_ENV)
    if override:
        return Path(override)
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "drivefeel" / "casadi"


def find_compiler(compiler: str = "") -> str | None:
    """The C compiler's full path: ``compiler`` if given, else ``$DRIVEFEEL_CC``, else the first of
    :data:`DEFAULT_COMPILERS` on PATH; ``None`` if the one asked for (or every default) is missing."""
    asked = compiler or os.environ.get(COMPILER_ENV, "")
    if asked:
        return shutil.which(asked)
    return next((found for found in map(shutil.which, DEFAULT_COMPILERS) if found), None)


def shared_library(source: str | Callable[[], str], name: str, compiler: str, flags: tuple[str, ...], directory: Path | None = None, key: str | None = None) -> Library:
    """Compile the C ``source`` into a shared library in the cache, or reuse the cached one.

    The library's name hashes ``key`` (default: the source), the compiler's path and the flags,
    so a changed problem, compiler or flag never loads a stale library; a ``key`` must therefore
    determine the source, and ``source`` may then be a function that generates it, called only
    where the cache has no library for the key. The compiler writes into a temporary file in the
    cache directory that is then renamed, so a concurrent process never loads a half-written library.

    Raises
    ------
    OSError, subprocess.SubprocessError
        When the directory cannot be written or the compiler fails; the caller falls back.
    """
    if key is None and callable(source):
        raise ValueError("a generated source needs a key that determines it")
    directory = cache_dir() if directory is None else directory
    digest = hashlib.sha256("\0".join([source if key is None else key, compiler, *flags]).encode()).hexdigest()[:24]
    library = directory / f"{name}_{digest}.so"
    if library.exists():
        return Library(library, False, 0.0)
    directory.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=directory, prefix=f".{name}_") as work:
        c_file = Path(work) / f"{name}.c"
        c_file.write_text(source() if callable(source) else source)
        partial = Path(work) / f"{name}.so"
        start = time.perf_counter()
        subprocess.run(
            [compiler, *flags, "-fPIC", "-shared", str(c_file), "-o", str(partial), "-lm"],
            check=True,
            capture_output=True,
            timeout=COMPILE_TIMEOUT_S,
        )
        elapsed = time.perf_counter() - start
        os.replace(partial, library)
    return Library(library, True, elapsed)
