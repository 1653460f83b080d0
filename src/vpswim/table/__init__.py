"""The force table: its NetCDF schema, the records the workflow writes, and :class:`ForceTable`.

:mod:`~vpswim.table.schema` (variables, dims, validation), :mod:`~vpswim.table.records`
(a point record per solve, the table assembled from them, field files),
:mod:`~vpswim.table.forcetable` (the force law over a table) and
:mod:`~vpswim.table.interpolate` (its vectorised PCHIP).
"""

from vpswim.table.forcetable import DELTA_SHEAR, S_PLATEAU, ForceTable
from vpswim.table.records import assemble_table, fields_record, point_record
from vpswim.table.schema import (
    FIELDS_SCHEMA,
    SCHEMA,
    THETA_Y,
    TITLE,
    TableError,
    make_table,
    validate_table,
)

__all__ = [
    "DELTA_SHEAR",
    "FIELDS_SCHEMA",
    "SCHEMA",
    "S_PLATEAU",
    "THETA_Y",
    "TITLE",
    "ForceTable",
    "TableError",
    "assemble_table",
    "fields_record",
    "make_table",
    "point_record",
    "validate_table",
]
