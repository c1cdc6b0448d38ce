"""ARDL: adaptive robot dynamics learning.

The names are the C++ library's (include/ardl/): load a model, make a Workspace for it, and call
the algorithms with numpy arrays; every function returns a new array. Errors are ardl.Error and
its subclasses (DimensionError, NonFiniteError, InvalidArgumentError, ModelError,
PhysicalConsistencyError) with the library's messages.
"""
from ._ardl import *  # noqa: F401,F403
from ._ardl import __version__  # noqa: F401
