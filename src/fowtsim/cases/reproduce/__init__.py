"""``fowtsim reproduce``: every study of the paper in one command, and a report that puts
our numbers beside the paper's, claim by claim.

Each study (:data:`~fowtsim.cases.reproduce.studies.STUDIES`) names its cases; they run
through the sweep runner (Dask or serial) into ``OUT/cases/{full,quick}/<group>/``, one
file set per case, so an interrupted reproduction resumes where it stopped and a case
whose settings changed is refused rather than reused (``fowtsim.cases.sweep``). Then the
study reads its runs back and builds its tables, figures (``OUT/figures/``) and claims;
``OUT/report.md``, ``OUT/report.html`` (one file, figures embedded) and
``OUT/report.json`` (the claims) are written atomically at the end, with the model's and
the machine's provenance and the wall time of every study.
"""

from __future__ import annotations

import datetime as _dt
import json
import logging
import os
import platform
import subprocess
import time
from pathlib import Path
from typing import Callable, Sequence

from fowtsim.cases.reproduce.studies import STUDIES, Context, Study
from fowtsim.cases.sweep import discard_if_changed, run_sweep
from fowtsim.io.errors import InputFileError
from fowtsim.io.results import provenance
from fowtsim.io.tables import atomic_path
from fowtsim.post.report import Report, StudyReport, to_html, to_markdown

log = logging.getLogger(__name__)

__all__ = ["STUDIES", "reproduce", "study_names", "default_openfast_dir"]


def study_names(names: Sequence[str]) -> list[str]:
    """The studies to run, in the paper's order; ``all`` (or nothing) is every study."""
    if not names or "all" in names:
        return list(STUDIES)
    unknown = [n for n in names if n not in STUDIES]
    if unknown:
        raise InputFileError(None, f"--study {unknown[0]!r}: expected one of all, {', '.join(STUDIES)}", "study")
    return [n for n in STUDIES if n in names]


def default_openfast_dir() -> Path | None:
    """``$FOWTSIM_OPENFAST_DIR``, else ``shared/validation/openfast`` beside the checkout
    this package runs from (where this project's OpenFAST runs are kept), if it exists."""
    env = os.environ.get("FOWTSIM_OPENFAST_DIR")
    if env:
        return Path(env)
    here = Path(__file__).resolve()
    for parent in here.parents:
        candidate = parent / "shared" / "validation" / "openfast"
        if (candidate / "caseA-stats_last300.json").is_file():
            return candidate
    return None


def _git_commit() -> str:
    src = Path(__file__).resolve().parent
    try:
        commit = subprocess.run(["git", "rev-parse", "HEAD"], cwd=src, capture_output=True, text=True, timeout=10)
        if commit.returncode != 0:
            return "unknown (not a git checkout)"
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=src, capture_output=True,
                               text=True, timeout=10).stdout.strip()
        return commit.stdout.strip() + (" (with uncommitted changes)" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown (git not available)"


def _cpu() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def machine_provenance(workers: int, scheduler: str | None) -> dict[str, str]:
    info = {k.replace("_version", ""): v for k, v in provenance().items() if k.endswith("_version")}
    out = {"fowtsim": f"{info.pop('fowtsim', '?')}, commit {_git_commit()}"}
    out.update({k: v for k, v in info.items()})
    for name in ("scipy", "dask", "matplotlib"):
        try:
            from importlib import metadata

            out[name] = metadata.version(name)
        except Exception:  # noqa: BLE001 - an optional package
            pass
    out["python"] = platform.python_version()
    out["machine"] = f"{platform.system()} {platform.machine()}, {_cpu()}, {os.cpu_count()} cores"
    out["workers"] = f"Dask scheduler {scheduler}" if scheduler else (f"{workers} local Dask workers" if workers > 1
                                                                      else "serial (one process)")
    return out


def _run_time(path: Path) -> float | None:
    """The run time [s] a results file records, if it does."""
    if not path.is_file():
        return None
    import xarray as xr

    with xr.open_dataset(path) as ds:
        value = ds.attrs.get("run_time_s")
    return float(value) if value is not None else None


def run_study(study: Study, ctx: Context) -> StudyReport:
    """Run a study's cases (resuming), its computations and its analysis."""
    start = time.perf_counter()
    report = StudyReport(study.name, study.title, study.paper, study.description)
    # ran: finished in this run; already done: finished before; failed: now or before
    counts = {"ran": 0, "already done": 0, "failed": 0}
    groups = study.groups(ctx)
    for group, cases in groups.items():
        folder = ctx.group_dir(group)
        changed: dict[tuple[str, str, str], list[str]] = {}
        for c in cases:
            found = discard_if_changed(folder, c)
            if found is not None:
                key, now, then = found
                changed.setdefault((key, repr(then), repr(now)), []).append(c.name)
        for (key, then, now), names in changed.items():
            report.notes.append(f"run again, {len(names)} case(s) whose settings changed since they ran "
                                f"(first difference: {key} {then} then, {now} now): {', '.join(names)}")
        report_progress = ctx.progress
        progress = (None if report_progress is None else
                    lambda done, total, g=group: report_progress(f"{study.name}: {g}", done, total))
        result = run_sweep(cases, folder, workers=ctx.workers, serial=ctx.workers <= 1, scheduler=ctx.scheduler,
                           progress=progress)
        counts["ran"] += len(result.ran)
        counts["already done"] += len(result.skipped)
        counts["failed"] += len(result.failed) + len(result.failed_before)
        for c in cases:
            seconds = _run_time(folder / f"{c.name}.nc")
            if seconds is None:
                report.cases_untimed += (folder / f"{c.name}.nc").is_file()
            else:
                report.case_time_s += seconds
    study.compute(ctx)
    study.analyse(ctx, report)
    report.cases = {k: v for k, v in counts.items() if v or k == "ran"} if groups else {}
    report.wall_time_s = time.perf_counter() - start
    return report


def write_report(report: Report, out: Path, markdown_copy: Path | None = None) -> list[Path]:
    """``report.md``, ``report.html`` and ``report.json`` in ``out``; with
    ``markdown_copy``, the Markdown without figure links there too."""
    files = []
    texts = [(out / "report.md", to_markdown(report, out)), (out / "report.html", to_html(report))]
    if markdown_copy is not None:
        texts.append((Path(markdown_copy), to_markdown(report, out, figures=False)))
    for path, text in texts:
        with atomic_path(path) as tmp:
            Path(tmp).write_text(text, encoding="utf-8")
        files.append(path)
    claims = [{"study": s.name, "source": c.source, "claim": c.text, "verdict": c.verdict, "evidence": c.evidence,
               "note": c.note} for s, c in report.claims]
    with atomic_path(out / "report.json") as tmp:
        Path(tmp).write_text(json.dumps({"created_utc": report.created_utc, "quick": report.quick,
                                         "provenance": report.provenance, "wall_time_s": report.wall_time_s,
                                         "studies": {s.name: {"wall_time_s": s.wall_time_s, "cases": s.cases,
                                                              "case_time_s": s.case_time_s,
                                                              "cases_untimed": s.cases_untimed}
                                                     for s in report.studies},
                                         "claims": claims}, indent=1))
    files.append(out / "report.json")
    return files


def reproduce(out_dir: str | Path, studies: Sequence[str] = ("all",), *, quick: bool = False, workers: int = 2,
              scheduler: str | None = None, openfast_dir: str | Path | None = None,
              markdown_copy: str | Path | None = None,
              progress: Callable[[str, int, int], None] | None = None) -> tuple[Report, list[Path]]:
    """Run the named studies (``all``: every one) into ``out_dir`` and write the report.
    ``openfast_dir``: the OpenFAST outputs for the ``openfast`` study (default:
    :func:`default_openfast_dir`; the study reports "not comparable" without them).
    ``markdown_copy``: also write the Markdown there, without figure links."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    names = study_names(list(studies))
    ref = Path(openfast_dir) if openfast_dir is not None else default_openfast_dir()
    if openfast_dir is not None and not Path(openfast_dir).is_dir():
        raise InputFileError(openfast_dir, "--openfast-dir: folder not found", "openfast-dir")
    ctx = Context(out, quick=quick, workers=workers, scheduler=scheduler, openfast_dir=ref, progress=progress)
    start = time.perf_counter()
    created = _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")
    reports = []
    for name in names:
        log.info("study %s", name)
        reports.append(run_study(STUDIES[name], ctx))
    report = Report("fowtsim against Zhang, Stansby, Apsley & Mullings: the paper's studies", created, quick,
                    machine_provenance(workers, scheduler), reports, time.perf_counter() - start)
    return report, write_report(report, out, Path(markdown_copy) if markdown_copy is not None else None)
