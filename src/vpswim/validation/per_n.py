"""The loop the per-n checks share: one claim per tabulated power-law index n."""

from __future__ import annotations

from collections.abc import Callable
from functools import update_wrapper

from vpswim.validation.check import Check, Claim, Inputs

#: A per-n check body: (inputs, the claim at this n, n) -> the evaluated check.
Body = Callable[[Inputs, Claim, float], Check]


def per_n(name: str, source: str, statement: str, paper: float | Callable[[float], float],
          *, where: Callable[[float], bool] = lambda n: True,
          ) -> Callable[[Body], Callable[[Inputs], list[Check]]]:
    """Turn ``body`` into a check over every tabulated n satisfying ``where``.

    The claim at n has id ``name[n=...]``, group the first part of ``name`` and the
    paper's value ``paper`` (or ``paper(n)``). Without a suitable n there is one claim
    at n = NaN, reported as not checked.
    """
    group = name.split(".", 1)[0]

    def wrap(body: Body) -> Callable[[Inputs], list[Check]]:
        def checks(inp: Inputs) -> list[Check]:
            out = []
            for n in inp.n_or_nan(where=where):
                value = paper(n) if callable(paper) else paper
                claim = Claim(f"{name}[n={n:g}]", group, source, statement, value)
                out.append(claim.evaluate(lambda n=n, claim=claim: body(inp, claim, n)))
            return out

        return update_wrapper(checks, body, assigned=("__module__", "__name__", "__qualname__",
                                                      "__doc__"), updated=())

    return wrap
