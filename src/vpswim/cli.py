"""The ``vpswim`` command: ``vpswim swim``, ``vpswim cylinder``, ``vpswim optimise`` and
``vpswim table ship``.

Bad input exits with status 2 and one line naming the argument and its
allowed range; ``--json`` prints one JSON object on one line.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Sequence
from pathlib import Path

from vpswim._checks import ParameterError, require_choice, require_range

WAVEFORMS = ("sine", "sawtooth", "square")


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line and exit status 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        raise ParameterError(message)


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="vpswim", description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    s = sub.add_parser("swim", help="swimming speed, power and efficiency of a waving filament")
    s.add_argument("--waveform", default="sine", help="sine | sawtooth | square")
    s.add_argument("--sharpness", type=float, default=None, help="ς of the square wave (3.14)")
    s.add_argument("--a", type=float, required=True, help="amplitude / wavelength, > 0")
    s.add_argument("--n", type=float, default=1.0, help="power-law index, > 0")
    s.add_argument("--Bs", type=float, default=0.0, help="swimmer Bingham number (2.11), >= 0")
    s.add_argument("--forces", default="default",
                   help="default (the shipped table) | newtonian | PATH.nc (a force table)")
    s.add_argument("--json", action="store_true", help="one JSON object on one line")

    c = sub.add_parser("cylinder", help="drag on a cylinder moving at angle delta to its axis")
    c.add_argument("--n", type=float, required=True, help="power-law index")
    c.add_argument("--Bi", type=float, required=True, help="Bingham number (2.6), > 0")
    c.add_argument("--delta", type=float, required=True, help="motion angle to the axis (rad)")
    c.add_argument("--method", default=None, help="solver method")
    c.add_argument("--resolution", default="default", help="preset name or integer")
    c.add_argument("--tol", type=float, default=None, help="convergence tolerance")
    c.add_argument("--json", action="store_true", help="one JSON object on one line")
    c.add_argument("--fields", default=None, help="write the fields to this NetCDF file")

    t = sub.add_parser("table", help="the force table shipped with vpswim")
    ship = t.add_subparsers(dest="action", required=True, parser_class=_Parser).add_parser(
        "ship", help="ship a finished run's force table (every point certified) with vpswim")
    ship.add_argument("table", help="the table to ship, e.g. results/table.nc")
    ship.add_argument("--to", default=None, help="destination (default: the package's data)")
    ship.add_argument("--verify", type=int, default=3,
                      help="cheap points re-solved first, which must agree (0: none)")
    ship.add_argument("--json", action="store_true", help="one JSON object on one line")
    _add_optimise(sub)
    return p


def _add_optimise(sub) -> None:
    o = sub.add_parser("optimise", help="the most efficient symmetric gait at (n, B_s)")
    o.add_argument("--n", type=float, required=True, help="power-law index, > 0")
    o.add_argument("--Bs", type=float, required=True, help="swimmer Bingham number (2.11), >= 0")
    o.add_argument("--modes", type=int, default=8, help="odd harmonics M, 1..32")
    o.add_argument("--min-curvature-radius", type=float, default=2.0,
                   help="smallest radius of curvature / filament radius, >= 0 (0: none)")
    o.add_argument("--wavelength-over-radius", type=float, default=40.0,
                   help="lambda / R, the scale of the curvature bound (figure 6: 40)")
    o.add_argument("--forces", default="default",
                   help="default (the shipped table) | PATH.nc | newtonian")
    o.add_argument("--json", action="store_true", help="one JSON object on one line")


def _force_law(spec: str, n: float, B_s: float):
    """The force law named on the command line: ``default``, ``newtonian`` or a table path."""
    from vpswim.forcelaw import NewtonianLaw

    if spec == "default":
        from vpswim.shipped import default_table

        try:
            return default_table()
        except ParameterError as exc:
            raise ParameterError(f"--forces default: {exc} (or pass --forces PATH.nc)") from None

    if spec == "newtonian":
        if n != 1.0:
            raise ParameterError(f"--n must be 1 with --forces newtonian (2.7); got {n:g}")
        return NewtonianLaw()
    from vpswim.table import ForceTable, TableError

    path = Path(spec)
    if not path.is_file():
        raise ParameterError(
            f"--forces must be 'default', 'newtonian' or a table file; got {spec!r}")
    try:
        return ForceTable.from_netcdf(path)
    except (TableError, OSError, ValueError) as exc:
        raise ParameterError(f"--forces {spec}: not a vpswim force table ({exc})") from None


def _swim(args: argparse.Namespace) -> dict:
    from vpswim import asymptotics
    from vpswim.swimmer import swim
    from vpswim.waveforms import make_waveform

    a = require_range("--a", args.a, 0.0, None, lo_open=True)
    n = require_range("--n", args.n, 0.0, None, lo_open=True)
    B_s = require_range("--Bs", args.Bs, 0.0)
    require_choice("--waveform", args.waveform, WAVEFORMS)
    params = {}
    if args.waveform == "square":
        params["sharpness"] = require_range(
            "--sharpness", 2.0 if args.sharpness is None else args.sharpness, 0.0, None,
            lo_open=True,
        )
    waveform = make_waveform(args.waveform, a, **params)
    law = _force_law(args.forces, n, B_s)
    res = swim(waveform, n, B_s, law)
    out = {"W_s": res.W_s, "P": res.P, "eta": res.eta, "Q": res.Q, "converged": bool(res.converged)}
    out.update(asymptotics.swimmer.regime_hints(waveform, n, B_s))
    return out


def _cylinder(args: argparse.Namespace) -> dict:
    from vpswim.cylinder import DEFAULT_METHOD, solve_cylinder

    resolution: str | int = args.resolution
    if isinstance(resolution, str) and resolution.isdigit():
        resolution = int(resolution)
    if args.tol is not None:
        require_range("--tol", args.tol, 0.0, 1.0, lo_open=True, hi_open=True)
    try:
        sol = solve_cylinder(
            args.n, args.Bi, args.delta, method=args.method or DEFAULT_METHOD,
            resolution=resolution, tol=args.tol,
        )
    except ParameterError as exc:
        msg = str(exc)
        raise ParameterError(msg if msg.startswith("--") else "--" + msg) from None
    if args.fields:
        from vpswim.io import write_netcdf_atomic
        from vpswim.table import fields_record

        write_netcdf_atomic(fields_record(sol), args.fields)
    return sol.summary()


def _optimise(args: argparse.Namespace) -> dict:
    from vpswim.optimise import optimise

    n = require_range("--n", args.n, 0.0, None, lo_open=True)
    B_s = require_range("--Bs", args.Bs, 0.0)
    modes = require_range("--modes", args.modes, 1.0, 32.0)
    rho = require_range("--min-curvature-radius", args.min_curvature_radius, 0.0, 1e3)
    lam = require_range("--wavelength-over-radius", args.wavelength_over_radius, 1.0,
                        lo_open=True)
    law = _force_law(args.forces, n, B_s)
    opt = optimise(n, B_s, law, modes=int(modes), rho=rho, wavelength_over_radius=lam,
                   progress=lambda line: print(line, file=sys.stderr, flush=True))
    out = {"eta": opt.eta, "a": opt.a, "W_s": opt.W_s, "P": opt.P, "Q": opt.Q,
           "coefficients": [float(b) for b in opt.coefficients],
           "min_curvature_radius": opt.min_radius, "converged": opt.converged,
           "solves": opt.solves, "spread": opt.spread, "roots": opt.roots,
           "seconds": opt.seconds}
    for name, (a, eta, _) in opt.paper.items():
        out[f"{name}_a"], out[f"{name}_eta"] = a, eta
    out["margin"] = opt.margin
    out["margin_feasible"] = opt.margin_feasible
    return out


def _table_ship(args: argparse.Namespace) -> dict:
    from vpswim.shipped import provenance_summary, ship, shipped_path

    dest = Path(args.to) if args.to else shipped_path()
    ds = ship(args.table, dest, verify=int(require_range("--verify", args.verify, 0)))
    return {"path": str(dest), "bytes": dest.stat().st_size, **provenance_summary(ds)}


def _print(result: dict, as_json: bool) -> None:
    if as_json:
        print(json.dumps(_finite(result), separators=(",", ":"), allow_nan=False, default=str))
        return
    for key, value in result.items():
        print(f"{key:>12s}  {value:.8g}" if isinstance(value, float) else f"{key:>12s}  {value}")


def _finite(x):
    """JSON-safe copy: NumPy scalars to Python, NaN/inf to null."""
    if isinstance(x, dict):
        return {k: _finite(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [_finite(v) for v in x]
    if hasattr(x, "item"):
        x = x.item()
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit status."""
    try:
        args = _parser().parse_args(argv)
        result = {"swim": _swim, "cylinder": _cylinder, "optimise": _optimise,
                  "table": _table_ship}[args.command](args)
    except ParameterError as exc:
        print(f"vpswim: error: {exc}", file=sys.stderr)
        return 2
    _print(result, args.json)
    return 0
