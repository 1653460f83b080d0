"""vpswim: viscoplastic slender-body theory for undulatory swimmers.

Reproduces Hewitt & Balmforth (2022, J. Fluid Mech.), "Locomotion with a wavy
cylindrical filament in a yield-stress fluid". The flat API::

    from vpswim import solve_cylinder, ForceTable, make_waveform, swim, sweep

Its names are imported on first use (PEP 562), so that a workflow job that only
solves a cylinder does not pay for importing the swimmer and the table.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

__version__ = "0.1.0"

__all__ = [
    "CylinderSolution",
    "ForceTable",
    "NewtonianLaw",
    "ParameterError",
    "SwimResult",
    "TableError",
    "__version__",
    "make_waveform",
    "solve_cylinder",
    "sweep",
    "swim",
]

#: The module that defines each name of the flat API.
_HOME = {
    "CylinderSolution": "vpswim.cylinder",
    "ForceTable": "vpswim.table",
    "NewtonianLaw": "vpswim.forcelaw",
    "ParameterError": "vpswim._checks",
    "SwimResult": "vpswim.swimmer",
    "TableError": "vpswim.table",
    "make_waveform": "vpswim.waveforms",
    "solve_cylinder": "vpswim.cylinder",
    "sweep": "vpswim.swimmer",
    "swim": "vpswim.swimmer",
}

if TYPE_CHECKING:
    from vpswim._checks import ParameterError
    from vpswim.cylinder import CylinderSolution, solve_cylinder
    from vpswim.forcelaw import NewtonianLaw
    from vpswim.swimmer import SwimResult, sweep, swim
    from vpswim.table import ForceTable, TableError
    from vpswim.waveforms import make_waveform


def __getattr__(name: str) -> object:
    if name in _HOME:
        return getattr(importlib.import_module(_HOME[name]), name)
    raise AttributeError(f"module 'vpswim' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
