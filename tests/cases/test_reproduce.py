"""`fowtsim reproduce` (issue 14): the paper's studies end to end in quick mode, the
report's tables with the paper's printed values beside ours and a verdict per claim, a
resumed run that recomputes nothing finished, and the HTML rendered by a real headless
browser with its figures.

Kinds: paper (Table 5's printed values and the claims of Section 4.2.4 in the report),
behaviour (resume, changed cases, bad input)."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from pathlib import Path

import pytest
import xarray as xr
import yaml
from click.testing import CliRunner

from fowtsim.cases.openfast_comparison import openfast_cases
from fowtsim.cases.reproduce import paper, reproduce, study_names
from fowtsim.cases.reproduce.studies import Context, Table5Study
from fowtsim.cases.schema import parse_case
from fowtsim.cases.sweep import discard_if_changed
from fowtsim.cli import main
from fowtsim.io.errors import InputFileError
from fowtsim.post.report import VERDICTS

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


@pytest.fixture(scope="module")
def quick_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("reproduce")
    result = CliRunner().invoke(main, ["reproduce", "--quick", "--study", "table5", "--study", "gains",
                                       "--workers", "1", "--out", str(out)])
    assert result.exit_code == 0, result.output
    return out, result.output


def test_quick_report_has_the_papers_values_ours_and_verdicts(quick_report):
    out, output = quick_report
    md = (out / "report.md").read_text()
    # Table 5: the paper's printed values beside ours, with the difference
    table = md[md.index("**Table 5**"):]
    header = table.splitlines()[2]
    assert "pitch max [deg] fowtsim" in header and "pitch max [deg] paper" in header and "diff" in header
    modified = next(line for line in table.splitlines() if line.startswith("| present modified"))
    cells = [c.strip() for c in modified.strip("|").split("|")]
    assert cells[2] == f"{paper.TABLE5['modified'][0]:.4g}"  # the paper's 5.0561
    ours = float(cells[1])
    assert 4.0 < ours < 7.0 and ours != paper.TABLE5["modified"][0]
    assert re.fullmatch(r"[+-]\d+\.\d %", cells[3])
    # the claims table: a verdict per claim
    claims = json.loads((out / "report.json").read_text())["claims"]
    assert {c["study"] for c in claims} == {"gains", "table5"}
    assert all(c["verdict"] in VERDICTS and c["evidence"] for c in claims)
    assert "| study | where | the paper's claim | verdict | measured |" in md
    assert sum(c["study"] == "table5" for c in claims) == 4
    # provenance and wall time per study
    for key in ("fowtsim", "numpy", "rosco", "moordyn", "capytaine", "machine"):
        assert f"| {key} |" in md
    studies = json.loads((out / "report.json").read_text())["studies"]
    assert studies["table5"]["cases"]["ran"] == 4 and studies["table5"]["wall_time_s"] > 0
    # the cases' own run times are kept with them, so a resumed report still says what they cost
    assert 0 < studies["table5"]["case_time_s"] <= studies["table5"]["wall_time_s"]
    assert studies["table5"]["cases_untimed"] == 0
    assert "table5" in output and "holds" in output


def test_html_is_one_file_with_the_figures_embedded(quick_report):
    out, _ = quick_report
    page = (out / "report.html").read_text()
    assert page.count('src="data:image/png;base64,') >= 1  # Fig. 12
    assert not re.search(r'src="(?!data:)', page) and "<link" not in page  # nothing fetched from outside


def test_an_interrupted_run_resumes_without_recomputing_finished_cases(quick_report, tmp_path):
    source, _ = quick_report
    out = tmp_path / "resumed"
    shutil.copytree(source, out)
    folder = out / "cases" / "quick" / "table5"
    results = sorted(folder.glob("*.nc"))
    assert len(results) == 4
    # an interruption before the last case finished: its files never appeared
    lost = results[-1].stem
    for f in folder.glob(f"{lost}*"):
        f.unlink()
    kept = {p.name: p.stat().st_mtime_ns for p in folder.glob("*.nc")}
    report, _ = reproduce(out, ["table5"], quick=True, workers=1)
    (study,) = report.studies
    assert study.cases == {"ran": 1, "already done": 3}
    assert {p.name: p.stat().st_mtime_ns for p in folder.glob("*.nc") if p.name in kept} == kept
    assert (folder / f"{lost}.nc").is_file()


def test_a_case_whose_settings_changed_runs_again(quick_report, tmp_path):
    source, _ = quick_report
    folder = tmp_path / "table5"
    shutil.copytree(source / "cases" / "quick" / "table5", folder)
    ctx = Context(tmp_path, quick=True)
    case = Table5Study().groups(ctx)["table5"][0]
    assert not discard_if_changed(folder, case)  # the same settings: kept
    # a run stored before a key was added (here rotor.unsteady_aero): with the key's default
    # it is the same case, kept; stored with another value of it, it is not
    nc = folder / f"{case.name}.nc"
    for unsteady_aero, kept in ((None, True), ("hgm", False)):
        with xr.open_dataset(nc) as ds:
            ds = ds.load()
        stored = json.loads(ds.attrs["case_json"])
        stored["rotor"].pop("unsteady_aero", None)
        if unsteady_aero is not None:
            stored["rotor"]["unsteady_aero"] = unsteady_aero
        ds.attrs["case_json"] = json.dumps(stored)
        ds.to_netcdf(nc)
        assert (discard_if_changed(folder, case) is None) is kept
    shutil.copytree(source / "cases" / "quick" / "table5", folder, dirs_exist_ok=True)
    stored_duration = case.case.duration
    case.case = case.case.model_copy(update={"duration": 450.0})
    assert discard_if_changed(folder, case) == ("duration", 450.0, stored_duration)
    assert not list(folder.glob(f"{case.name}.*")) and not (folder / f"{case.name}_statistics.csv").exists()


def test_unknown_study_is_refused_with_the_list():
    with pytest.raises(InputFileError, match="table7.*expected one of all, steady"):
        study_names(["table7"])
    assert study_names([]) == study_names(["all"])
    assert study_names(["table6", "steady"]) == ["steady", "table6"]  # the paper's order


def test_the_openfast_study_runs_the_validation_examples():
    """The library's cases are the example files'; the comparison stays one definition."""
    for case in openfast_cases():
        data = yaml.safe_load((EXAMPLES / "validation" / f"{case.name}.yaml").read_text())
        assert case.case == parse_case(data)


def _chromium() -> str | None:
    return shutil.which("chromium") or shutil.which("chromium-browser") or shutil.which("google-chrome")


CHECK = """<script>window.addEventListener('load', () => {
const imgs = [...document.images]; const ok = imgs.filter(i => i.complete && i.naturalWidth > 100);
const d = document.createElement('div'); d.id = 'render-check';
d.textContent = `images ${ok.length} of ${imgs.length}, tables ${document.querySelectorAll('table').length}`;
document.body.appendChild(d);});</script></body>"""


@pytest.mark.skipif(_chromium() is None, reason="needs Chromium (Debian's chromium package; .ci/run installs it)")
def test_the_html_report_renders_in_a_headless_browser(quick_report, tmp_path):
    out, _ = quick_report
    page = tmp_path / "report.html"
    page.write_text((out / "report.html").read_text().replace("</body>", CHECK))
    flags = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             f"--user-data-dir={tmp_path / 'profile'}", "--virtual-time-budget=10000"]
    dom = subprocess.run([_chromium(), *flags, "--dump-dom", page.as_uri()], capture_output=True, text=True,
                         timeout=120).stdout
    found = re.search(r'<div id="render-check">images (\d+) of (\d+), tables (\d+)</div>', dom)
    assert found, dom[-2000:]
    decoded, total, tables = map(int, found.groups())
    assert total >= 1 and decoded == total  # every embedded figure decoded by the browser
    assert tables >= 4
    shot = tmp_path / "first_screen.png"
    subprocess.run([_chromium(), *flags, "--window-size=1280,900", f"--screenshot={shot}", page.as_uri()],
                   capture_output=True, timeout=120)
    assert shot.is_file() and shot.stat().st_size > 10_000


def test_the_dlc16_study_tabulates_each_strategys_loads(tmp_path):
    """The DEL table of the DLC 1.6 study (issue 13, beyond the paper) from the sweep's
    results: per wind speed the mean of the seeds' DELs, a cosine of amplitude A at f
    giving 2A f^(1/m) (here in MN m from kN m), the lifetime row, and the modified
    strategy's change against constant k_beta."""
    import numpy as np
    import xarray as xr

    from fowtsim.cases.reproduce.studies import Dlc16Study
    from fowtsim.post.report import StudyReport

    ctx = Context(out=tmp_path)
    folder = ctx.group_dir("dlc16")
    folder.mkdir(parents=True)
    t = np.linspace(0.0, 100.0, 2001)
    amplitude = {"baseline": 3000.0, "const_kbeta": 1000.0, "modified": 2000.0}  # kN m
    for strategy, amp in amplitude.items():
        for wind in (8.0, 12.0):
            for seed in (1, 2):
                a = amp * (wind / 8.0) * (1.0 if seed == 1 else 3.0)
                ds = xr.Dataset({"TwrBsMyt": (("time",), 1e5 + a * np.cos(0.2 * np.pi * t), {"units": "kN m"})},
                                coords={"time": t}, attrs={"strategy": strategy, "mean_wind_speed": wind})
                ds.to_netcdf(folder / f"dlc16_{wind:g}_{seed}_{strategy}.nc")
    report = StudyReport("dlc16", "DLC 1.6", "Table 4")
    Dlc16Study()._loads(ctx, report, [8.0, 12.0])
    table = report.tables[-1]
    assert table.columns[1:] == [f"TwrBsMyt DEL [MN m] {s}" for s in amplitude]
    unit_del = 2 * 0.1 ** 0.25 * 1e-3  # MN m per kN m of amplitude
    for row, wind in zip(table.rows[:2], (8.0, 12.0)):
        assert row[0] == wind
        for cell, amp in zip(row[1:], amplitude.values()):
            assert cell == pytest.approx(2.0 * amp * (wind / 8.0) * unit_del, rel=1e-6)  # mean of A and 3A
    assert table.rows[2][0] == "lifetime"
    assert table.rows[2][3] / table.rows[2][2] == pytest.approx(2.0, rel=1e-9)
    assert "TwrBsMyt +100 %" in report.notes[-1]
    assert (ctx.study_dir("dlc16") / "loads_lifetime.csv").is_file()
    assert report.figures and report.figures[-1].path.is_file()
