"""Pages of the workflow's HTML report (``snakemake --report results/report.html``).

The report shows figures 2-10 with captions (workflow/report/fig<N>.rst), the validation
table and the force table's provenance. The captions list the checks of
results/validation.csv whose source names their figure, with pass/fail:
:class:`ValidationResults` reads that file when Snakemake renders the captions (after the
run), not when it builds the workflow. :func:`validation_page` and :func:`provenance_page`
are the two HTML pages of the report's validation category.
"""

from __future__ import annotations

import csv
import html
import re
from collections.abc import Mapping, Sequence
from functools import cached_property
from pathlib import Path

#: The report's category of each figure: the cylinder problem (§2.1, App. A) or the swimmer (§3).
CATEGORY = {2: "cylinder", 3: "swimmer", 4: "swimmer", 5: "swimmer", 6: "swimmer",
            7: "swimmer", 8: "cylinder", 9: "cylinder", 10: "swimmer"}
_FIGURE = re.compile(r"\bfigure\s+(\d+)", re.IGNORECASE)
#: Characters with a meaning in reStructuredText inline text (|x| substitutes, *x* emphasises).
_RST_SPECIAL = re.compile(r"([\\*|_`])")
#: Colours of the verdicts in the HTML pages.
_STATUS_COLOR = {"pass": "#1b7a33", "FAIL": "#b3261e", "not checked": "#6b6b6b"}
_STYLE = ("body{font-family:sans-serif;font-size:13px;margin:1em}"
          "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 6px;"
          "vertical-align:top;text-align:left}th{background:#f0f0f0}")


def figures_named(source: str) -> set[int]:
    """The figure numbers that a check's ``source`` names ("figure 8, (3.18)" -> {8})."""
    return {int(k) for k in _FIGURE.findall(source)}


class ValidationResults:
    """The rows of results/validation.csv, read on first use (when a caption is rendered)."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)

    def __repr__(self) -> str:
        return f"ValidationResults({str(self.path)!r})"

    @cached_property
    def rows(self) -> list[dict[str, str]]:
        """Every check (the CSV's columns), in report order; none if the file is absent."""
        if not self.path.is_file():
            return []
        with self.path.open(newline="") as fh:
            return list(csv.DictReader(fh))

    def rst(self, number: int | str, also: Sequence[str] = ()) -> str:
        """A caption's list of the checks of figure ``number``, in reStructuredText.

        The checks whose source names the figure, and those whose id starts with one of
        ``also`` (checks of the figure's content that cite an equation instead).
        """
        rows = [r for r in self.rows if int(number) in figures_named(r["source"])
                or any(r["id"].startswith(p) for p in also)]
        if not self.rows:
            return f"*The checks were not run* ({self.path} is missing)."
        if not rows:
            return "No check of results/validation.md tests this figure."
        lines = [f"**Checks** (results/validation.md): {self.summary(rows)}.", ""]
        lines += [f"- ``{r['id']}`` ({_rst(r['source'])}): **{r['status']}**; "
                  f"{_rst(r['statement'])}" for r in rows]
        return "\n".join(lines)

    def summary(self, rows: Sequence[Mapping[str, str]] | None = None) -> str:
        """``"3 pass, 1 FAIL"``: the verdicts of ``rows`` (default: every check)."""
        rows = self.rows if rows is None else rows
        counts = {s: sum(r["status"] == s for r in rows) for s in _STATUS_COLOR}
        return ", ".join(f"{v} {k}" for k, v in counts.items() if v) or "no checks"


def _rst(text: str) -> str:
    """``text`` as literal reStructuredText inline text."""
    return _RST_SPECIAL.sub(r"\\\1", text)


def _page(title: str, body: str) -> str:
    return (f"<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>{html.escape(title)}"
            f"</title><style>{_STYLE}</style></head>\n<body><h1>{html.escape(title)}</h1>\n"
            f"{body}</body></html>\n")


def validation_page(results: ValidationResults) -> str:
    """The validation table as an HTML page: one row per check, the verdict coloured."""
    columns = ("id", "source", "statement", "ours", "paper", "tolerance", "status", "note")
    head = "".join(f"<th>{c}</th>" for c in columns)
    body = []
    for row in results.rows:
        cells = []
        for c in columns:
            text = html.escape(row.get(c, ""))
            if c == "status":
                text = f"<b style='color:{_STATUS_COLOR.get(row[c], 'black')}'>{text}</b>"
            cells.append(f"<td>{text}</td>")
        body.append(f"<tr class='check'>{''.join(cells)}</tr>")
    return _page("Validation against Hewitt & Balmforth (2022)",
                 f"<p><b>{html.escape(results.summary())}</b> of {len(results.rows)} checks "
                 "(results/validation.md; docs/validation.md discusses every disagreement)."
                 f"</p>\n<table id='validation'><tr>{head}</tr>\n" + "\n".join(body)
                 + "\n</table>\n")


def provenance_page(summary: Mapping[str, str]) -> str:
    """The force table's provenance (:func:`vpswim.shipped.provenance_summary`) as HTML."""
    rows = "\n".join(f"<tr><th>{html.escape(k)}</th><td>{html.escape(v)}</td></tr>"
                     for k, v in summary.items())
    return _page("The force table: provenance", f"<table id='provenance'>\n{rows}\n</table>\n")


__all__ = ["CATEGORY", "ValidationResults", "figures_named", "provenance_page",
           "validation_page"]
