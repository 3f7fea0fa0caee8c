"""The one error a bad model raises: it names the model and the quantity at fault."""


class ModelError(ValueError):
    """A model file declares something the engine cannot derive from.

    Picklable (``__reduce__``), so it crosses the worker processes of ``python -m derive``
    with its own message.
    """

    def __init__(self, model: str, quantity: str, problem: str):
        super().__init__(f"model '{model}': {quantity}: {problem}")
        self.model = model
        self.quantity = quantity
        self.problem = problem

    def __reduce__(self):
        return type(self), (self.model, self.quantity, self.problem)
