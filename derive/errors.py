"""The one error a bad model raises: it names the model and the quantity at fault.

A file with several problems raises them all at once (:class:`Problems` collects them), one
line each, so that a user fixes a file in one round instead of one run per mistake.
"""

from __future__ import annotations

import sys


class ModelError(ValueError):
    """A model file declares something the engine cannot derive from.

    ``others`` are further problems of the same model found in the same run; ``lines`` gives
    every problem as its own line (the first is ``str`` of a single error). Picklable
    (``__reduce__``), so it crosses the worker processes of ``python -m derive`` with its own
    message.
    """

    def __init__(self, model: str, quantity: str, problem: str,
                 others: tuple[ModelError, ...] = ()):
        self.model = model
        self.quantity = quantity
        self.problem = problem
        self.others = tuple(others)
        super().__init__("\n".join(self.lines))

    @property
    def lines(self) -> list[str]:
        """One line per problem: ``model 'm': quantity: problem``."""
        first = f"model '{self.model}': {self.quantity}: {self.problem}"
        return [first, *(line for e in self.others for line in e.lines)]

    def __reduce__(self):
        return type(self), (self.model, self.quantity, self.problem, self.others)


class Problems:
    """The problems of one model found so far: :meth:`add` each, :meth:`check` raises them
    all as one ModelError (in the order found) where going on would be meaningless, and at
    the end. :meth:`warn` prints a line to stderr (``warning: model 'm': ...``) and keeps it
    in :attr:`warnings` (``quiet``: only keeps it, for a file read twice)."""

    def __init__(self, model: str, quiet: bool = False):
        self.model = model
        self.quiet = quiet
        self.errors: list[ModelError] = []
        self.warnings: list[str] = []

    def add(self, quantity: str, problem: str) -> None:
        self.errors.append(ModelError(self.model, quantity, problem))

    def warn(self, quantity: str, problem: str) -> None:
        line = f"model '{self.model}': {quantity}: {problem}"
        self.warnings.append(line)
        if not self.quiet:
            print(f"warning: {line}", file=sys.stderr, flush=True)

    def check(self) -> None:
        if self.errors:
            first, *rest = self.errors
            raise ModelError(first.model, first.quantity, first.problem, tuple(rest))
