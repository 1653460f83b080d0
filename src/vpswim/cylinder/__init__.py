"""Drag on a cylinder translating obliquely through a Herschel-Bulkley fluid.

``solve_cylinder`` is the one entry point; each method lives in its own
module and exposes ``solve(n, Bi, delta, *, resolution, tol, warm_start)``
for ``0 <= delta <= pi/2`` and ``settings(resolution)``, what fixes a solve
besides (n, Bi, delta) (the workflow's point cache compares it). Other angles
follow from the symmetries of the problem (App. A.1): x -> -x maps
delta -> -delta and z -> -z maps delta -> pi - delta.
"""

from __future__ import annotations

import ast
import hashlib
import importlib
import importlib.util
import math
import tokenize
from functools import cache
from pathlib import Path

import numpy as np

from vpswim._checks import ParameterError, require_choice, require_range
from vpswim.cylinder.solution import CylinderSolution

#: Method name -> module implementing it.
METHODS: dict[str, str] = {
    "alg2": "vpswim.cylinder.alg2",
    "conic": "vpswim.cylinder.conic",
}
DEFAULT_METHOD = "conic"
N_RANGE = (0.2, 3.0)
BI_RANGE = (0.0, 2.0**16)


def solve_cylinder(
    n: float,
    Bi: float,
    delta: float,
    *,
    method: str = DEFAULT_METHOD,
    resolution: str | int = "default",
    tol: float | None = None,
    warm_start: CylinderSolution | None = None,
) -> CylinderSolution:
    """Solve (A1)-(A6) for the flow and drag (Fx, Fz) at (n, Bi, delta).

    Parameters
    ----------
    n
        Power-law index, in [0.2, 3].
    Bi
        Bingham number (2.6), in (0, 65536].
    delta
        Angle between the motion and the axis (radians), any real value.
    method
        One of :data:`METHODS`.
    resolution
        A preset name of the method (``"coarse"``, ``"default"``, ``"paper"``; for conic
        also ``"p2"``, the P2 element of :mod:`vpswim.cylinder.conic_p2`) or an integer k:
        k radial cells for every method (conic: and k azimuthal cells on [0, pi], no
        extrapolation; alg2: 4k/5 Fourier modes).
    tol
        Convergence tolerance (method default if ``None``).
    warm_start
        A neighbouring solution to start from (same method).

    Returns
    -------
    CylinderSolution
        Forces, evidence of convergence and fields; for delta outside
        [0, pi/2] the reduced-angle solution mapped back by symmetry.
    """
    n = require_range("n", n, *N_RANGE)
    Bi = require_range("Bi", Bi, BI_RANGE[0], BI_RANGE[1], lo_open=True)
    delta = require_range("delta", delta)
    require_choice("method", method, tuple(METHODS))
    sx = 1.0 if math.sin(delta) >= 0 else -1.0
    sz = 1.0 if math.cos(delta) >= -1e-300 else -1.0
    if 0.0 <= delta <= 0.5 * math.pi:
        reduced = delta  # exactly as given: table coordinates must not move by an ulp
    else:
        reduced = math.asin(min(1.0, abs(math.sin(delta))))
    module = importlib.import_module(METHODS[method])
    try:
        sol = module.solve(n, Bi, reduced, resolution=resolution, tol=tol, warm_start=warm_start)
    except ParameterError:
        raise
    return _map_back(sol, delta, sx, sz)


def solver_settings(method: str, resolution: str | int) -> dict:
    """The settings of ``method`` that fix a solve at ``resolution`` besides (n, Bi, delta)
    (each method's ``settings``); two solves with equal settings and vpswim version give the
    same result."""
    require_choice("method", method, tuple(METHODS))
    module = importlib.import_module(METHODS[method])
    return {
        "method": method,
        "resolution": resolution,
        "revision": solver_revision(method),
        **module.settings(resolution),
    }


@cache
def solver_revision(method: str) -> str:
    """The :func:`source_revision` of ``method``'s module: any edit to the code a solve runs
    (or to its docstrings) changes it, so a cached or shipped result made by other code is
    recognised as stale."""
    require_choice("method", method, tuple(METHODS))
    return source_revision(METHODS[method])


def source_revision(root: str) -> str:
    """SHA-256 (first 16 hex digits) of the source of module ``root`` and of every ``vpswim``
    module it imports, transitively, without comments and blank lines."""
    digest = hashlib.sha256()
    for name in sorted(_vpswim_imports(root)):
        digest.update(name.encode())
        digest.update(_code(Path(importlib.util.find_spec(name).origin)).encode())
    return digest.hexdigest()[:16]


def _code(path: Path) -> str:
    """The source at ``path`` without its comments, trailing blanks and blank lines."""
    lines = path.read_text(encoding="utf-8").splitlines()
    with path.open("rb") as fh:
        for tok in tokenize.tokenize(fh.readline):
            if tok.type == tokenize.COMMENT:
                row, col = tok.start
                lines[row - 1] = lines[row - 1][:col]
    return "\n".join(line.rstrip() for line in lines if line.strip())


def _vpswim_imports(root: str) -> set[str]:
    """``root`` and the ``vpswim`` modules it imports, transitively (static: ``ast``)."""
    seen: set[str] = set()
    todo = [root]
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        tree = ast.parse(Path(importlib.util.find_spec(name).origin).read_bytes())
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                found = [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                found = [node.module, *(f"{node.module}.{a.name}" for a in node.names)]
            else:
                continue
            todo += [f for f in found if f.split(".")[0] == "vpswim" and _is_module(f)]
    return seen


def _is_module(name: str) -> bool:
    """Whether ``name`` is a module (not a name imported from one)."""
    try:
        return importlib.util.find_spec(name) is not None
    except ModuleNotFoundError:
        return False


def _map_back(sol: CylinderSolution, delta: float, sx: float, sz: float) -> CylinderSolution:
    """Apply x -> -x (sx < 0) and z -> -z (sz < 0) to a reduced-angle solution."""
    if sx > 0 and sz > 0:
        return sol
    u, v, w = sol.u, sol.v, sol.w
    if sx < 0:  # theta -> pi - theta, u_theta changes sign
        u, v, w = u[:, ::-1], -v[:, ::-1], w[:, ::-1]
        r_y = sol.r_yield[::-1]
        gd, tau = sol.gammadot[:, ::-1], sol.tau[:, ::-1]
    else:
        r_y, gd, tau = sol.r_yield, sol.gammadot, sol.tau
    if sz < 0:
        w = -w
    return CylinderSolution(
        **{
            **sol.__dict__,
            "delta": delta,
            "Fx": sx * sol.Fx,
            "Fz": sz * sol.Fz,
            "u": u,
            "v": v,
            "w": w,
            "gammadot": gd,
            "tau": tau,
            "r_yield": np.asarray(r_y),
        }
    )


__all__ = [
    "CylinderSolution",
    "solve_cylinder",
    "solver_settings",
    "solver_revision",
    "source_revision",
    "METHODS",
    "DEFAULT_METHOD",
]
