"""Compile ``sim/native/forces.c`` into this interpreter's site-packages as
``dart_s_forces`` (docs/platform.md, compiled force kernel).

    python -m sim.native.build [--output-dir DIR]

The C compiler and flags are CPython's own (``sysconfig``: ``CC``, the include directory,
the extension suffix), with ``-O2 -ffp-contract=off``: no fused multiply-add, so every
operation rounds as the Python form of the laws does (bit-identical runs).  The source's
SHA-256 is compiled in (``SOURCE_SHA256``) and checked by ``sim.native.load``.
"""

from __future__ import annotations

import argparse
import os
import shlex
import subprocess
import sys
import sysconfig
import tempfile
from pathlib import Path

from sim.native import MODULE, SOURCE, source_sha256

FLAGS = ("-O2", "-fPIC", "-shared", "-std=c11", "-ffp-contract=off", "-fno-fast-math",
         "-Wall", "-Wextra", "-Wno-unused-parameter", "-Wno-missing-field-initializers",
         "-Wno-cast-function-type")


def build(output_dir: Path) -> Path:
    """Compile the kernel into ``output_dir``; returns the module's path."""
    target = output_dir / f"{MODULE}{sysconfig.get_config_var('EXT_SUFFIX')}"
    compiler = shlex.split(sysconfig.get_config_var("CC") or "cc")
    include = sysconfig.get_paths()["include"]
    output_dir.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=output_dir, suffix=".so.tmp")
    os.close(fd)
    cmd = [*compiler, *FLAGS, f'-DSOURCE_SHA256="{source_sha256()}"', f"-I{include}",
           str(SOURCE), "-o", tmp, "-lm"]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        Path(tmp).unlink(missing_ok=True)
        sys.exit(f"error: compiling {SOURCE} failed ({shlex.join(cmd)}):\n{done.stderr}")
    if done.stderr:
        print(done.stderr, file=sys.stderr, end="")
    os.replace(tmp, target)
    return target


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--output-dir", type=Path, default=Path(sysconfig.get_paths()["platlib"]))
    args = ap.parse_args(argv)
    print(f"built {build(args.output_dir)}")


if __name__ == "__main__":
    main()
