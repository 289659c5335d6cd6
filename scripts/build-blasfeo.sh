#!/usr/bin/env bash
# BLASFEO, the linear algebra under fatrop, built for this machine's processor (planner/blasfeo.py
# says why and how the planner loads it): from third_party/blasfeo, in a temporary copy of it (the
# vendored tree is never written), installed as VENV/lib/drivefeel/libblasfeo.so.0 under the soname
# fatrop asks for. An optimisation, never a requirement: without AVX2 and FMA, without a C compiler,
# or if the build fails, it says so and exits 0, and fatrop keeps the generic BLASFEO CasADi ships.
set -euo pipefail
venv=${1:?usage: scripts/build-blasfeo.sh VENV}
root=$(cd "$(dirname "$0")/.." && pwd)
out="$venv/lib/drivefeel"
keep="fatrop keeps the generic BLASFEO that CasADi ships"
flags=" $(grep -m1 '^flags' /proc/cpuinfo 2>/dev/null | cut -d: -f2) "
if [[ "$flags" != *" avx2 "* || "$flags" != *" fma "* ]]; then
    echo "build-blasfeo: this processor has no AVX2 and FMA; $keep"
    exit 0
fi
cc=${CC:-gcc}
if ! command -v "$cc" >/dev/null; then
    echo "build-blasfeo: no C compiler ($cc); $keep"
    exit 0
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$root/third_party/blasfeo/." "$work"
mkdir -p "$work/lib"
# X64_INTEL_HASWELL: BLASFEO's AVX2 and FMA kernels, which AMD's Zen cores run too
if ! make -C "$work" shared_library -j"$(nproc)" CC="$cc" TARGET=X64_INTEL_HASWELL BLASFEO_HP_API=1 \
        LIBS_EXTERNAL_BLAS="-Wl,-soname,libblasfeo.so.0" >"$work/build.log" 2>&1; then
    tail -n 20 "$work/build.log"
    echo "build-blasfeo: the build failed; $keep"
    exit 0
fi
mkdir -p "$out"
cp "$work/lib/libblasfeo.so" "$out/.libblasfeo.so.0.tmp"
mv "$out/.libblasfeo.so.0.tmp" "$out/libblasfeo.so.0"
echo "build-blasfeo: $out/libblasfeo.so.0 (X64_INTEL_HASWELL)"
