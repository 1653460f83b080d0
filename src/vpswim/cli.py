"""The ``vpswim`` command: ``swim``, ``cylinder``, ``optimise``, ``table ship``, ``check-config``.

Every argument is checked before any work: a number must be finite and in the range its
help states (the ranges of the workflow's config schema), a path must be usable. Bad
input exits with status 2 and one line naming the argument, its value and its allowed
range; an unexpected failure exits with status 1 and one line (``VPSWIM_TRACEBACK=1``
shows the traceback). ``--json`` prints one JSON object on one line.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

from vpswim._checks import ParameterError, interval, require_choice, require_range
from vpswim.waveforms import WAVEFORMS, parameter_names

#: Motion angles ``vpswim cylinder`` accepts; outside [0, pi/2] the solution is mapped by
#: the symmetries x -> -x (delta -> -delta) and z -> -z (delta -> pi - delta), App. A.1.
DELTA_RANGE = (-math.pi, math.pi)


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line and exit status 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        raise ParameterError(message)


def _range(name: str) -> tuple[float | None, float | None, bool, bool]:
    """The range of the config schema's ``$defs.<name>`` (one source for CLI and config)."""
    from vpswim.workflow.config import schema_range

    return schema_range(name)


def _checked(name: str, value: float, range_name: str) -> float:
    """``value`` of argument ``name`` checked against the schema's range ``range_name``."""
    lo, hi, lo_open, hi_open = _range(range_name)
    return require_range(name, value, lo, hi, lo_open=lo_open, hi_open=hi_open)


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="vpswim", description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)
    a, n, B_s = (interval(*_range(k)) for k in ("amplitude", "power_index", "swimmer_bingham"))
    Bi, res = interval(*_range("bingham")), interval(*_range("base_resolution"))

    s = sub.add_parser("swim", help="swimming speed, power and efficiency of a waving filament")
    s.add_argument("--waveform", default="sine", help=" | ".join(WAVEFORMS))
    s.add_argument("--sharpness", type=float, default=None,
                   help="ς of the square wave (3.14), in (0, 100]")
    s.add_argument("--terms", type=float, default=None,
                   help="odd harmonics of the sawtooth (3.13), an integer in [1, 1000]")
    s.add_argument("--coefficients", default=None,
                   help="b_1,b_2,... of the fourier waveform (odd harmonics)")
    s.add_argument("--a", type=float, required=True, help=f"amplitude / wavelength, in {a}")
    s.add_argument("--n", type=float, default=1.0, help=f"power-law index, in {n}")
    s.add_argument("--Bs", type=float, default=0.0,
                   help=f"swimmer Bingham number (2.11), in {B_s}; 0 with --forces newtonian")
    s.add_argument("--forces", default="default",
                   help="default (the shipped table) | newtonian (2.7) | PATH.nc, a force table")
    s.add_argument("--json", action="store_true", help="one JSON object on one line")

    c = sub.add_parser("cylinder", help="drag on a cylinder moving at angle delta to its axis")
    c.add_argument("--n", type=float, required=True, help=f"power-law index, in {n}")
    c.add_argument("--Bi", type=float, required=True, help=f"Bingham number (2.6), in {Bi}")
    c.add_argument("--delta", type=float, required=True,
                   help=f"motion angle to the axis (rad), in {interval(*DELTA_RANGE)}; outside "
                        "[0, pi/2] mapped by symmetry (App. A.1)")
    c.add_argument("--method", default=None, help="solver method: conic (default) | alg2")
    c.add_argument("--resolution", default="default",
                   help=f"coarse | default | paper | p2 (conic only: the P2 element) | an integer "
                        f"in {res} (memory-safe maximum)")
    c.add_argument("--tol", type=float, default=None, help="convergence tolerance, in (0, 1)")
    c.add_argument("--json", action="store_true", help="one JSON object on one line")
    c.add_argument("--fields", default=None, help="write the fields to this NetCDF file")

    k = sub.add_parser("check-config", help="check a workflow config file, naming any bad key")
    k.add_argument("file", help="a config file (config.yaml, config/coarse.yaml, ...)")
    k.add_argument("--json", action="store_true", help="one JSON object on one line")

    t = sub.add_parser("table", help="the force table shipped with vpswim")
    ship = t.add_subparsers(dest="action", required=True, parser_class=_Parser).add_parser(
        "ship", help="ship a finished run's force table (every point certified) with vpswim")
    ship.add_argument("table", help="the table to ship, e.g. results/table.nc")
    ship.add_argument("--to", default=None, help="destination (default: the package's data)")
    ship.add_argument("--verify", type=int, default=3,
                      help="cheap points re-solved first, which must agree (0: none)")
    ship.add_argument("--json", action="store_true", help="one JSON object on one line")
    g = sub.add_parser("optima", help="the optimal gaits (figure 10) shipped with vpswim")
    ship = g.add_subparsers(dest="action", required=True, parser_class=_Parser).add_parser(
        "ship", help="ship a finished quick-path run's optima, computed over the shipped table")
    ship.add_argument("folder", help="the run's optimum files, e.g. results/optimise")
    ship.add_argument("--to", default=None, help="destination (default: the package's data)")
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
    """The force law named on the command line: ``default`` (the shipped table),
    ``newtonian`` or a full force table."""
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
        if B_s != 0.0:
            raise ParameterError(
                f"--Bs must be 0 with --forces newtonian (the Newtonian law (2.7) has no yield "
                f"stress); got {B_s:g}: give --forces TABLE.nc (e.g. results/table.nc)")
        return NewtonianLaw()
    from vpswim.io import read_netcdf
    from vpswim.table import ForceTable, validate_table

    if not Path(spec).is_file():
        raise ParameterError(
            f"--forces must be 'default', 'newtonian' or a force-table file; got {spec!r}")
    try:
        ds = read_netcdf(spec)
        validate_table(ds)
    except ParameterError as exc:
        raise ParameterError(f"--forces {spec}: not a vpswim force table ({exc})") from None
    if ds.sizes["Bi"] < 2:
        raise ParameterError(
            f"--forces {spec} holds one (n, Bi) row (n = {float(ds['n'][0]):g}, Bi = "
            f"{float(ds['Bi'][0]):g}) of a table, not a force table: give the gathered "
            "table (results/table.nc)")
    lo, hi = float(ds["n"][0]), float(ds["n"][-1])
    if not lo <= n <= hi:
        raise ParameterError(f"--n must lie in the range of --forces {spec}, "
                             f"{interval(lo, hi)}; got {n:g}")
    try:
        return ForceTable(ds)
    except ParameterError as exc:
        raise ParameterError(f"--forces {spec}: not a usable force table ({exc})") from None


def _waveform_params(args: argparse.Namespace) -> dict:
    """The waveform's parameters given on the command line, each checked to apply."""
    given = {"sharpness": args.sharpness, "terms": args.terms, "coefficients": args.coefficients}
    given = {k: v for k, v in given.items() if v is not None}
    allowed = parameter_names(args.waveform)
    for key in given:
        if key not in allowed:
            raise ParameterError(f"--{key} does not apply to --waveform {args.waveform} (its "
                                 f"parameters: {', '.join(allowed) or 'none'})")
    if "coefficients" in given:
        try:
            given["coefficients"] = [float(x) for x in given["coefficients"].split(",")]
        except ValueError:
            raise ParameterError("--coefficients must be numbers separated by commas; got "
                                 f"{args.coefficients!r}") from None
    return given


def _swim(args: argparse.Namespace) -> dict:
    from vpswim import asymptotics
    from vpswim.swimmer import swim
    from vpswim.waveforms import make_waveform

    a = _checked("--a", args.a, "amplitude")
    n = _checked("--n", args.n, "power_index")
    B_s = _checked("--Bs", args.Bs, "swimmer_bingham")
    require_choice("--waveform", args.waveform, tuple(WAVEFORMS))
    try:
        waveform = make_waveform(args.waveform, a, **_waveform_params(args))
    except ParameterError as exc:
        msg = str(exc)
        raise ParameterError(msg if msg.startswith("--") else "--" + msg) from None
    law = _force_law(args.forces, n, B_s)
    res = swim(waveform, n, B_s, law)
    out = {"W_s": res.W_s, "P": res.P, "eta": res.eta, "Q": res.Q, "converged": bool(res.converged)}
    out.update(asymptotics.swimmer.regime_hints(waveform, n, B_s))
    return out


def _resolution(value: str) -> str | int:
    """A preset name or an integer base resolution within the memory-safe range."""
    lo, hi, _, _ = _range("base_resolution")
    presets = ("coarse", "default", "paper", "p2")
    if value in presets:
        return value
    try:
        k = int(value)
    except ValueError:
        k = None
    if k is None or not lo <= k <= hi:
        raise ParameterError(f"--resolution must be one of {', '.join(presets)} or an integer "
                             f"in {interval(lo, hi)}; got {value!r}")
    return k


def _output_file(name: str, value: str) -> Path:
    """``value`` as a file the command can write (checked before any solve)."""
    path = Path(value)
    if path.is_dir():
        raise ParameterError(f"{name} must name a file, not the folder {value!r}")
    folder = path.absolute().parent
    while not folder.exists():
        folder = folder.parent
    if not folder.is_dir():
        raise ParameterError(f"{name} {value!r}: {str(folder)!r} is a file, not a folder")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise ParameterError(f"{name} {value!r}: the folder {str(folder)!r} is not writable")
    return path


def _cylinder(args: argparse.Namespace) -> dict:
    from vpswim.cylinder import DEFAULT_METHOD, METHODS, solve_cylinder

    n = _checked("--n", args.n, "power_index")
    Bi = _checked("--Bi", args.Bi, "bingham")
    delta = require_range("--delta", args.delta, *DELTA_RANGE)
    method = require_choice("--method", args.method or DEFAULT_METHOD, tuple(METHODS))
    resolution = _resolution(args.resolution)
    if args.tol is not None:
        require_range("--tol", args.tol, 0.0, 1.0, lo_open=True, hi_open=True)
    fields = _output_file("--fields", args.fields) if args.fields else None
    try:
        sol = solve_cylinder(n, Bi, delta, method=method, resolution=resolution, tol=args.tol)
    except ParameterError as exc:
        msg = str(exc)
        raise ParameterError(msg if msg.startswith("--") else "--" + msg) from None
    if fields is not None:
        from vpswim.io import write_netcdf_atomic
        from vpswim.table import fields_record

        write_netcdf_atomic(fields_record(sol), fields)
    return sol.summary()


def _optimise(args: argparse.Namespace) -> dict:
    from vpswim.optimise import optimise

    n = _checked("--n", args.n, "power_index")
    B_s = _checked("--Bs", args.Bs, "swimmer_bingham")
    modes = require_range("--modes", args.modes, 1.0, 32.0)
    rho = require_range("--min-curvature-radius", args.min_curvature_radius, 0.0, 1e3)
    lam = require_range("--wavelength-over-radius", args.wavelength_over_radius, 1.0, 1e6,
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
    ds = ship(args.table, dest, verify=int(require_range("--verify", args.verify, 0, 1000)))
    return {"path": str(dest), "bytes": dest.stat().st_size, **provenance_summary(ds)}


def _optima_ship(args: argparse.Namespace) -> dict:
    from vpswim import optima
    from vpswim.shipped import load_shipped

    paths = optima.ship(args.folder, load_shipped(), args.to)
    return {"folder": str(paths[0].parent), "files": len(paths),
            "bytes": sum(p.stat().st_size for p in paths),
            "optimiser_revision": optima.optimiser_revision()}


def _check_config(args: argparse.Namespace) -> dict:
    from vpswim.workflow import grids
    from vpswim.workflow.config import check_config, read_config_file

    config = check_config(read_config_file(args.file))
    rows, deltas = grids.rows(config), grids.delta_values(config["grid"]["delta"])
    return {"file": args.file, "valid": True, "rows": len(rows), "deltas": len(deltas),
            "points": len(rows) * len(deltas), "sweeps": len(config["sweeps"]),
            "figures": len(config["figures"])}


#: Subcommand -> the function computing its result.
COMMANDS: dict[str, Callable[[argparse.Namespace], dict]] = {
    "swim": _swim,
    "cylinder": _cylinder,
    "check-config": _check_config,
    "optimise": _optimise,
    "table": _table_ship,
    "optima": _optima_ship,
}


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
    """Run the command line; return the exit status (0, 2 for bad input, 1 on failure)."""
    try:
        args = _parser().parse_args(argv)
        result = COMMANDS[args.command](args)
        _print(result, args.json)
    except ParameterError as exc:
        return _fail(str(exc), 2)
    except MemoryError:
        return _fail("out of memory: lower --resolution", 2)
    except OSError as exc:
        where = f": {exc.filename}" if exc.filename else ""
        return _fail(f"{exc.strerror or exc}{where}", 2)
    except KeyboardInterrupt:
        return _fail("interrupted", 130)
    except Exception as exc:
        if os.environ.get("VPSWIM_TRACEBACK") == "1":
            raise
        first = str(exc).splitlines()[0] if str(exc) else ""
        return _fail(f"internal error, {type(exc).__name__}: {first} (VPSWIM_TRACEBACK=1 shows "
                     "the traceback)", 1)
    return 0


def _fail(message: str, status: int) -> int:
    print(f"vpswim: error: {message}", file=sys.stderr)
    return status
