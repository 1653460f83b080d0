"""vpswim: viscoplastic slender-body theory for undulatory swimmers.

Reproduces Hewitt & Balmforth (2022, J. Fluid Mech.), "Locomotion with a wavy
cylindrical filament in a yield-stress fluid". The flat API::

    from vpswim import solve_cylinder, ForceTable, make_waveform, swim, sweep
"""

from vpswim._checks import ParameterError
from vpswim.cylinder import CylinderSolution, solve_cylinder
from vpswim.forcelaw import NewtonianLaw
from vpswim.swimmer import SwimResult, sweep, swim
from vpswim.table import ForceTable, TableError
from vpswim.waveforms import make_waveform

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
