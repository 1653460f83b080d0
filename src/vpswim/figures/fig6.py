"""Figure 6: yield surfaces around the sinusoidal swimmer (in progress)."""

from __future__ import annotations

from collections.abc import Mapping

import xarray as xr
from matplotlib.figure import Figure

INPUTS: tuple[str, ...] = ("table",)


def make(data: Mapping[str, xr.Dataset], config: Mapping | None = None) -> Figure:
    """Not yet available: needs ``vpswim.sheath`` and ``vpswim.table.ForceTable``."""
    raise NotImplementedError("figure 6 needs vpswim.sheath and vpswim.table.ForceTable")
