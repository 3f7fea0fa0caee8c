"""Dynamic path following (paper 000): scenarios, runs and figures; the controller is runtime.controllers.path_following."""
