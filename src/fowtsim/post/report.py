"""The report of a reproduction of the paper (``fowtsim reproduce``): studies with their
tables (the paper's printed values beside ours), figures and claims, each claim with a
verdict and the measured numbers behind it; written as Markdown and as one
self-contained HTML file (figures embedded as base64 PNG, readable offline).

Plain data and text only: the studies build a :class:`Report`, the figures are drawn by
``fowtsim.plots`` before it is written.
"""

from __future__ import annotations

import base64
import html
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

HOLDS = "holds"
DOES_NOT_HOLD = "does not hold"
NOT_COMPARABLE = "not comparable"
VERDICTS = (HOLDS, DOES_NOT_HOLD, NOT_COMPARABLE)


def verdict(ok: bool | None) -> str:
    """``holds`` / ``does not hold``; ``None`` (nothing to compare) is ``not comparable``."""
    if ok is None:
        return NOT_COMPARABLE
    return HOLDS if ok else DOES_NOT_HOLD


@dataclass
class Claim:
    """A claim of the paper, where it is made, our verdict and the numbers behind it."""

    text: str
    source: str
    verdict: str
    evidence: str
    note: str = ""  # why it differs, where that is known (docs/theory.md)

    def __post_init__(self) -> None:
        if self.verdict not in VERDICTS:
            raise ValueError(f"verdict {self.verdict!r}: expected one of {VERDICTS}")


@dataclass
class Table:
    """A table: column names and rows of cells (numbers are formatted when written)."""

    title: str
    columns: list[str]
    rows: list[list[Any]]
    note: str = ""


@dataclass
class Figure:
    path: Path
    caption: str


@dataclass
class StudyReport:
    name: str
    title: str
    paper: str  # the paper's figures and tables it reproduces
    description: str = ""
    tables: list[Table] = field(default_factory=list)
    figures: list[Figure] = field(default_factory=list)
    claims: list[Claim] = field(default_factory=list)
    cases: dict[str, int] = field(default_factory=dict)  # ran / already done / failed
    wall_time_s: float = float("nan")  # of this invocation (cases already done are read, not run)
    case_time_s: float = 0.0  # the cases' own run times, summed, in whichever run computed them
    cases_untimed: int = 0  # cases whose files record no run time
    notes: list[str] = field(default_factory=list)


@dataclass
class Report:
    title: str
    created_utc: str
    quick: bool
    provenance: dict[str, str]
    studies: list[StudyReport]
    wall_time_s: float = float("nan")

    @property
    def claims(self) -> list[tuple[StudyReport, Claim]]:
        return [(s, c) for s in self.studies for c in s.claims]


def cell(value: Any) -> str:
    """A table cell as text: numbers to four significant figures, NaN as an en dash."""
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        if math.isnan(value):
            return "–"
        if value != 0.0 and (abs(value) >= 1e5 or abs(value) < 1e-3):
            return f"{value:.3e}"
        return f"{value:.4g}"
    return str(value)


def relative_difference(ours: float, paper: float) -> float:
    """(ours - paper) / |paper|; NaN where either is missing or the paper's is zero."""
    if paper is None or ours is None or not math.isfinite(ours) or not math.isfinite(paper) or paper == 0.0:
        return float("nan")
    return (ours - paper) / abs(paper)


def percent(x: float) -> str:
    return "–" if not math.isfinite(x) else f"{100 * x:+.1f} %"


def _md_table(columns: Sequence[str], rows: Sequence[Sequence[Any]]) -> list[str]:
    def esc(text: str) -> str:
        return text.replace("|", "\\|").replace("\n", " ")

    lines = ["| " + " | ".join(esc(c) for c in columns) + " |", "|" + "---|" * len(columns)]
    lines += ["| " + " | ".join(esc(cell(v)) for v in row) + " |" for row in rows]
    return lines


def _provenance_rows(report: Report) -> list[list[str]]:
    return [[k, v] for k, v in report.provenance.items()]


def _summary_rows(report: Report) -> list[list[str]]:
    return [[s.name, c.source, c.text, c.verdict, c.evidence] for s, c in report.claims]


def _timing(s: StudyReport) -> str:
    text = f"Wall time {s.wall_time_s:.0f} s in this run"
    if s.cases:
        text += "; cases: " + ", ".join(f"{v} {k}" for k, v in s.cases.items())
        timed = sum(s.cases.values()) - s.cases.get("failed", 0)
        if s.case_time_s > 0:
            text += f"; their own run times sum to {s.case_time_s / 60:.1f} min (one worker's time, in the run that " \
                    "computed each)"
        if s.cases_untimed:
            text += f"; {s.cases_untimed} of {timed} finished cases record no run time (run before fowtsim kept it)"
    return text + "."


def _counts(report: Report) -> str:
    n = {v: sum(c.verdict == v for _, c in report.claims) for v in VERDICTS}
    return ", ".join(f"{n[v]} {v}" for v in VERDICTS)


def to_markdown(report: Report, base: Path, figures: bool = True) -> str:
    """The report as Markdown; figures linked relative to ``base`` (the report's folder),
    or, without ``figures``, named by their captions only (a copy kept apart from the
    run's folder, e.g. ``docs/paper-comparison.md``)."""
    mode = "quick (shortened durations, thinned sweeps: not the paper's conditions)" if report.quick else "full"
    out = [f"# {report.title}", "",
           f"Generated by `fowtsim reproduce` on {report.created_utc} ({mode}); "
           f"wall time of this invocation {report.wall_time_s / 60:.1f} min (cases already done are read, not run). "
           "Generated: do not edit, run it again.", "",
           "## Model and machine", ""]
    out += _md_table(["item", "value"], _provenance_rows(report)) + [""]
    out += ["## Claims", "", f"{len(report.claims)} claims: {_counts(report)}.", ""]
    out += _md_table(["study", "where", "the paper's claim", "verdict", "measured"], _summary_rows(report)) + [""]
    for s in report.studies:
        out += [f"## {s.title} (`{s.name}`; paper {s.paper})", ""]
        if s.description:
            out += [s.description, ""]
        out += [_timing(s), ""]
        out += [f"- {n}" for n in s.notes] + ([""] if s.notes else [])
        for t in s.tables:
            out += [f"**{t.title}**", ""] + _md_table(t.columns, t.rows) + [""]
            if t.note:
                out += [t.note, ""]
        if s.claims:
            out += ["Claims:", ""]
            for c in s.claims:
                out += [f"- **{c.verdict}** — {c.text} ({c.source}). Measured: {c.evidence}"
                        + (f" *{c.note}*" if c.note else "")]
            out += [""]
        if s.figures and not figures:
            out += ["Figures (in the run's report.html): " + "; ".join(f.caption for f in s.figures) + ".", ""]
        for f in s.figures if figures else ():
            try:
                rel = Path(f.path).resolve().relative_to(Path(base).resolve())
            except ValueError:
                rel = Path(f.path)
            out += [f"![{f.caption}]({rel.as_posix()})", "", f"*{f.caption}*", ""]
    return "\n".join(out).rstrip() + "\n"


_CSS = """
body{font-family:system-ui,-apple-system,Segoe UI,Helvetica,Arial,sans-serif;max-width:1200px;margin:1.5em auto;
padding:0 1em;color:#1b1f24;line-height:1.4}
h1{font-size:1.6em}h2{border-bottom:1px solid #d0d7de;padding-bottom:.2em;margin-top:1.8em}
table{border-collapse:collapse;margin:.6em 0 1em;font-size:.9em}th,td{border:1px solid #d0d7de;padding:.25em .55em;
vertical-align:top}th{background:#f6f8fa;text-align:left}td.num{text-align:right;font-variant-numeric:tabular-nums}
.v{font-weight:600;white-space:nowrap}.holds{color:#116329;background:#dafbe1}
.does-not-hold{color:#82071e;background:#ffebe9}.not-comparable{color:#57606a;background:#eaeef2}
figure{margin:1em 0}figure img{max-width:100%;border:1px solid #d0d7de}figcaption{font-size:.9em;color:#57606a}
.note{color:#57606a;font-size:.9em}nav a{margin-right:.8em}
"""


def _html_cell(value: Any, tag: str = "td") -> str:
    text = cell(value)
    if tag == "td" and value in VERDICTS:
        cls = str(value).replace(" ", "-")
        return f'<td class="v {cls}">{html.escape(text)}</td>'
    num = ' class="num"' if isinstance(value, (int, float)) and not isinstance(value, bool) else ""
    return f"<{tag}{num}>{html.escape(text)}</{tag}>"


def _html_table(columns: Sequence[str], rows: Sequence[Sequence[Any]]) -> str:
    head = "".join(_html_cell(c, "th") for c in columns)
    body = "".join("<tr>" + "".join(_html_cell(v) for v in row) + "</tr>" for row in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def _embedded(path: Path) -> str:
    data = base64.b64encode(Path(path).read_bytes()).decode("ascii")
    return f"data:image/png;base64,{data}"


def to_html(report: Report) -> str:
    """The report as one HTML file with its figures embedded (no external resource)."""
    mode = "quick (shortened durations, thinned sweeps: not the paper's conditions)" if report.quick else "full"
    e = html.escape
    parts = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
             f"<title>{e(report.title)}</title><style>{_CSS}</style></head><body>",
             f"<h1>{e(report.title)}</h1>",
             f"<p>Generated by <code>fowtsim reproduce</code> on {e(report.created_utc)} ({e(mode)}); "
             f"wall time of this invocation {report.wall_time_s / 60:.1f} min (cases already done are read, not "
             "run).</p>",
             "<nav>" + "".join(f'<a href="#{e(s.name)}">{e(s.name)}</a>' for s in report.studies) + "</nav>",
             f"<h2>Claims</h2><p>{len(report.claims)} claims: {e(_counts(report))}.</p>",
             _html_table(["study", "where", "the paper's claim", "verdict", "measured"], _summary_rows(report)),
             "<h2>Model and machine</h2>", _html_table(["item", "value"], _provenance_rows(report))]
    for s in report.studies:
        parts.append(f'<h2 id="{e(s.name)}">{e(s.title)} <small>(<code>{e(s.name)}</code>; paper '
                     f"{e(s.paper)})</small></h2>")
        if s.description:
            parts.append(f"<p>{e(s.description)}</p>")
        parts.append(f'<p class="note">{e(_timing(s))}</p>')
        if s.notes:
            parts.append("<ul>" + "".join(f"<li>{e(n)}</li>" for n in s.notes) + "</ul>")
        for t in s.tables:
            parts.append(f"<h3>{e(t.title)}</h3>" + _html_table(t.columns, t.rows))
            if t.note:
                parts.append(f'<p class="note">{e(t.note)}</p>')
        if s.claims:
            parts.append(_html_table(["the paper's claim", "where", "verdict", "measured", "note"],
                                     [[c.text, c.source, c.verdict, c.evidence, c.note] for c in s.claims]))
        for f in s.figures:
            parts.append(f'<figure><img alt="{e(f.caption)}" src="{_embedded(f.path)}">'
                         f"<figcaption>{e(f.caption)}</figcaption></figure>")
    parts.append("</body></html>")
    return "\n".join(parts) + "\n"
