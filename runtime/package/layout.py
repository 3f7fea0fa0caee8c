"""The one reader of a generated package's layouts: state, fused kernel blocks, observables.

The engine writes them into ``manifest.json`` (docs/kernels.md, "Layouts"); the runtime
never slices a state or a kernel result by a literal index or parses an entry name:

* ``MANIFEST["state"]``: where q and eta sit in the state vector x = [q; eta];
* ``KERNELS[name]["blocks"]``: offset and shape of every block of a fused kernel (a
  path-following family's ``<family>_law`` and ``observables``);
* ``KERNELS[name]["entries"]``: the names of a vector kernel's entries;
* ``MANIFEST["families"][family]["speeds"]``: the speeds (entries of eta) a family maps.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import ModuleType
from typing import Any

import numpy as np

from runtime.config import ScenarioError

__all__ = ["Block", "Observables", "StateLayout", "blocks", "entry", "family_speeds",
           "state"]


@dataclass(frozen=True)
class Block:
    """A block of a fused kernel's flat result: ``offset`` and ``shape`` (row-major)."""

    offset: int
    shape: tuple[int, ...]

    @property
    def size(self) -> int:
        return math.prod(self.shape)

    @property
    def cols(self) -> slice:
        """Its columns in the flat result."""
        return slice(self.offset, self.offset + self.size)

    def take(self, T: np.ndarray) -> np.ndarray:
        """The block of ``T`` (shape (..., width)) with its own shape: (..., *shape)."""
        return T[..., self.cols].reshape(T.shape[:-1] + self.shape)


def _meta(K: ModuleType, kernel: str) -> dict[str, Any]:
    meta = getattr(K, "KERNELS", {}).get(kernel)
    if meta is None:
        man = getattr(K, "MANIFEST", {})
        model = man.get("model", "?")
        src = man.get("model_file")
        where = src or f"derive/models/{model}.py"
        cmd = (f"python -m derive --models {src.rsplit('/', 1)[0]} --model {model}" if src
               else "make derive")
        raise ScenarioError(f"model {model!r}: the generated package has no {kernel!r} kernel "
                            f"(declare it in {where} and re-derive: {cmd})")
    return meta


def blocks(K: ModuleType, kernel: str) -> dict[str, Block]:
    """Blocks of the fused kernel ``kernel``, by name, in their order in the result."""
    meta = _meta(K, kernel)
    if "blocks" not in meta:
        raise ScenarioError(f"kernel {kernel!r} has no block layout in its manifest "
                            "(run `make derive`)")
    return {k: Block(int(b["offset"]), tuple(int(s) for s in b["shape"]))
            for k, b in sorted(meta["blocks"].items(), key=lambda kb: kb[1]["offset"])}


def entry(K: ModuleType, kernel: str, name: str) -> int:
    """Index of the entry ``name`` of the vector kernel ``kernel``."""
    names = list(_meta(K, kernel).get("entries", ()))
    if name not in names:
        raise ScenarioError(f"kernel {kernel!r} has no entry {name!r} (it has: "
                            f"{', '.join(names) or 'none'})")
    return names.index(name)


@dataclass(frozen=True)
class StateLayout:
    """Where q and eta are in x = [q; eta], and their names."""

    q: slice
    eta: slice
    q_names: tuple[str, ...]
    eta_names: tuple[str, ...]

    def split(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(q, eta) of a state or a batch of states (last axis)."""
        return x[..., self.q], x[..., self.eta]

    @property
    def names(self) -> tuple[str, ...]:
        """Names of the state's entries, in order."""
        out = [""] * (len(self.q_names) + len(self.eta_names))
        for s, names in ((self.q, self.q_names), (self.eta, self.eta_names)):
            out[s] = names
        return tuple(out)


def state(K: ModuleType) -> StateLayout:
    """The state layout of the kernels ``K``."""
    st = getattr(K, "MANIFEST", {}).get("state")
    if st is None:
        raise ScenarioError("the generated package has no state layout (run `make derive`)")
    sl = {k: slice(int(st[k]["offset"]), int(st[k]["offset"]) + int(st[k]["shape"][0]))
          for k in ("q", "eta")}
    return StateLayout(sl["q"], sl["eta"], tuple(st["q"]["names"]), tuple(st["eta"]["names"]))


@dataclass(frozen=True)
class Family:
    """What the manifest says of an output family: outputs, constants (the kernel argument
    ``c``, in order), the speeds it maps (indices in eta; all when it maps none) and its det
    Phi factors (the ``singular_set`` entries, in the ``<family>_det_factors`` order)."""

    name: str
    outputs: tuple[str, ...]
    constants: tuple[str, ...]
    speeds: tuple[int, ...]
    factors: tuple[dict[str, Any], ...]


def families(K: ModuleType) -> tuple[str, ...]:
    """Names of the model's output families."""
    return tuple(getattr(K, "MANIFEST", {}).get("families", {}))


def family(K: ModuleType, name: str) -> Family:
    """The output family ``name`` of the kernels ``K``."""
    fam = getattr(K, "MANIFEST", {}).get("families", {}).get(name)
    if fam is None:
        model = getattr(K, "MANIFEST", {}).get("model", "?")
        raise ScenarioError(f"model {model!r}: has no output family {name!r} (it has: "
                            f"{', '.join(families(K)) or 'none'})")
    eta = state(K).eta_names
    speeds = fam.get("speeds") or eta
    return Family(name, tuple(fam.get("outputs", ())),
                  tuple(c["name"] for c in fam.get("constants", ())),
                  tuple(eta.index(n) for n in speeds), tuple(fam.get("singular_set") or ()))


def family_speeds(K: ModuleType, name: str) -> list[int]:
    """Indices in eta of the speeds the output family ``name`` maps."""
    return list(family(K, name).speeds)


def width(K: ModuleType, kernel: str) -> int:
    """Length of the flat result of the vector kernel ``kernel``."""
    return math.prod(int(s) for s in _meta(K, kernel)["shape"])


def args(K: ModuleType, kernel: str) -> tuple[str, ...]:
    """Argument names of ``kernel``, in order."""
    return tuple(_meta(K, kernel)["args"])


class Observables:
    """The model's declared observables (``observables(q, eta, p)``), read by name.

    ``Observables(K)(q, eta, p)`` returns a :class:`Values`; ``values["heading"]`` is a
    scalar observable, ``values.point("axle")`` an (x, y) pair, each over the batch.
    """

    def __init__(self, K: ModuleType):
        self.K = K
        self._fn = getattr(K, "observables", None)
        self.blocks = blocks(K, "observables")
        self.names = tuple(self.blocks)

    def require(self, *names: str) -> None:
        """Raise a :class:`ScenarioError` naming the observables the model does not declare."""
        missing = [n for n in names if n not in self.blocks]
        if missing:
            model = getattr(self.K, "MANIFEST", {}).get("model", "?")
            raise ScenarioError(f"plant.model = {model!r}: declares no observable "
                                f"{', '.join(map(repr, missing))} (it declares: "
                                f"{', '.join(self.names) or 'none'}); see "
                                "docs/adding-a-robot.md, 'What the runtime reads'")

    def __call__(self, q: np.ndarray, eta: np.ndarray, p: np.ndarray) -> Values:
        return Values(np.asarray(self._fn(q, eta, p)), self.blocks)


class Values:
    """Observables evaluated at a batch of states."""

    def __init__(self, T: np.ndarray, blocks_: dict[str, Block]):
        self.T = T
        self._b = blocks_

    def __getitem__(self, name: str) -> np.ndarray:
        return self.T[..., self._b[name].offset]

    def point(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        """(x, y) of the point ``name``."""
        o = self._b[name].offset
        return self.T[..., o], self.T[..., o + 1]
