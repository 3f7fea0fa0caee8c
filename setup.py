"""Install hook: build the generated C kernels (runtime/package/cbuild.py) when a compiler is
present.

Everything else about the package is in pyproject.toml. The C build is optional: without a
compiler (or when it fails) the install still succeeds, says so, and the runtime uses the
NumPy kernels (runtime/package/cbackend.py explains why, once, when it falls back).

* ``pip install -e .`` (editable): the extensions go next to the sources,
  ``generated/<model>/_ckernels.<EXT_SUFFIX>``, exactly where ``make derive`` puts them.
* ``pip install .`` / a wheel: they go into the build tree and ship in the (platform) wheel.
"""

from __future__ import annotations

import sys
from pathlib import Path

from setuptools import Command, setup
from setuptools.command.build import build
from setuptools.dist import Distribution

HERE = Path(__file__).resolve().parent


class build_ckernels(Command):  # noqa: N801 - setuptools command naming
    """Compile generated/*/kernels.c into cffi extensions (never fails the install)."""

    description = "build the generated C kernels (optional)"
    user_options: list[tuple[str, str | None, str]] = []
    editable_mode = False

    def initialize_options(self) -> None:
        self.build_lib: str | None = None
        self.inplace = False
        self.outputs: list[str] = []

    def finalize_options(self) -> None:
        self.set_undefined_options("build", ("build_lib", "build_lib"))

    def run(self) -> None:
        # on the path for the whole build: cbuild's spawned processes import runtime.package.cbuild
        # with this process's sys.path
        sys.path.insert(0, str(HERE))
        try:
            from runtime.package import cbuild

            inplace = self.editable_mode or self.inplace
            target = None if inplace else Path(self.build_lib or "build/lib")
            built = cbuild.build_all(HERE / "generated", target_root=(
                None if target is None else target / "generated"),
                log=lambda msg: print(f"nhgen: {msg}"))
        finally:
            sys.path.remove(str(HERE))
        self.outputs = [str(p) for p in built.values() if p is not None]

    def get_outputs(self) -> list[str]:
        return self.outputs if not (self.editable_mode or self.inplace) else []

    def get_output_mapping(self) -> dict[str, str]:
        return {}


class BinaryDistribution(Distribution):
    """The wheel carries compiled extensions, so it is platform-specific."""

    def has_ext_modules(self) -> bool:
        return True


class build_with_ckernels(build):  # noqa: N801
    sub_commands = [*build.sub_commands, ("build_ckernels", None)]


if __name__ == "__main__":  # as setuptools runs it; not when a spawned process re-imports it
    setup(
        distclass=BinaryDistribution,
        cmdclass={"build": build_with_ckernels, "build_ckernels": build_ckernels},
    )
