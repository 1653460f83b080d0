"""vpswim: viscoplastic slender-body theory for undulatory swimmers.

Reproduces Hewitt & Balmforth (2022, J. Fluid Mech.), "Locomotion with a wavy
cylindrical filament in a yield-stress fluid".
"""

from vpswim._checks import ParameterError
from vpswim.cylinder import CylinderSolution, solve_cylinder

__version__ = "0.1.0"

__all__ = ["ParameterError", "CylinderSolution", "solve_cylinder", "__version__"]
