"""The paper's studies as ``fowtsim reproduce`` runs them: for each, the cases (built here
from the paper's conditions, run through the sweep runner so an interrupted run resumes),
any direct computation, and the analysis into tables beside the paper's printed values,
figures with the paper's numbers, and the paper's claims with a verdict each.

A claim's verdict follows a criterion written into its evidence (e.g. "unstable: platform
pitch std above 1 deg or the run stopped"), so a reader can check it against the numbers.
Where several studies need the same run (the modified strategy's DLC 1.6 cases feed
Table 6 and the steady-against-turbulent comparison) they build it with the same
function, under the same name in the same folder, and it runs once.
"""

from __future__ import annotations

import csv
import json
import logging
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Sequence

import numpy as np

from fowtsim.cases.reproduce import paper
from fowtsim.cases.sweep import Sweep, SweepCase, expand_sweep
from fowtsim.io.errors import InputFileError
from fowtsim.post.report import Claim, Figure, StudyReport, Table, percent, relative_difference, verdict

log = logging.getLogger(__name__)

TURBINE = "IEA-15-240-RWT"
NOTES = "docs/paper-comparison-notes.md"  # the hand-written analyses behind the verdicts


@dataclass
class Context:
    """Where a reproduction writes, how long its runs are, and what runs them."""

    out: Path
    quick: bool = False
    workers: int = 2
    scheduler: str | None = None
    openfast_dir: Path | None = None
    progress: Callable[[str, int, int], None] | None = None

    def group_dir(self, group: str) -> Path:
        return self.out / "cases" / ("quick" if self.quick else "full") / group

    def study_dir(self, study: str) -> Path:
        path = self.out / "studies" / study
        path.mkdir(parents=True, exist_ok=True)
        return path

    def figure(self, name: str) -> Path:
        return self.out / "figures" / name


# --- the cases ------------------------------------------------------------------------------

CONTROL = {
    "baseline": {"strategy": "baseline"},
    "baseline_8deg_s": {"strategy": "baseline", "parameters": {"max_pitch_rate": 8.0}},
    "const_kbeta": {"strategy": "const_kbeta"},
    "modified": {"strategy": "modified"},
    "conventional": {"strategy": "conventional"},
    "detuned": {"strategy": "detuned"},
    "detuned_w0.04": {"strategy": "detuned", "parameters": {"pitch_omega": 0.04}},
}
PAPER_STRATEGIES = ("baseline", "const_kbeta", "modified")  # Table 3
TABLE_STRATEGIES = ("conventional", "detuned", "detuned_w0.04", "modified")  # Tables 5 and 6


def strategy_of(values: dict) -> str:
    """The key of :data:`CONTROL` a case's ``control`` override is."""
    for key, control in CONTROL.items():
        if values.get("control") == control:
            return key
    raise KeyError(f"no known strategy in {values}")


def build_cases(prefix: str, base: dict, rows: list[dict]) -> list[SweepCase]:
    """Validated cases named ``prefix`` and their overrides (the sweep's naming)."""
    return expand_sweep(Sweep(kind="sweep", name=prefix, base=base, rows=rows))


def _floating(duration: str, statistics_after: str, **kw) -> dict:
    return {"kind": "floating-turbine", "turbine": TURBINE, "mass": "paper-table1", "duration": duration,
            "output": {"statistics_after": statistics_after, "plots": False}, **kw}


def dlc16_cases(ctx: Context, winds: Iterable[float], seeds: Iterable[int], strategies: Iterable[str],
                prefix: str = "dlc16") -> list[SweepCase]:
    """DLC 1.6 (Table 4): IEC class B turbulence, JONSWAP seas, one hour (quick: 900 s),
    statistics after 300 s; the same seed for the wind and the waves."""
    base = _floating("900 s" if ctx.quick else "1 h", "300 s",
                     waves={"kind": "jonswap", "gamma": paper.JONSWAP_GAMMA, "seed": 1, "ramp": "60 s"},
                     wind={"kind": "turbulent", "class": "B", "shear": 0.14, "seed": 1}, thrust_ramp="60 s")
    rows = []
    for seed in seeds:
        for v in winds:
            hs, tp = paper.TABLE4[float(v)]
            for s in strategies:
                rows.append({"wind.mean": float(v), "waves.hs": hs, "waves.tp": tp, "wind.seed": int(seed),
                             "waves.seed": int(seed), "control": CONTROL[s]})
    return build_cases(prefix, base, rows)


def steady_wind_cases(ctx: Context, winds: Iterable[float], seed: int = 1) -> list[SweepCase]:
    """The DLC 1.6 seas of Table 4 under steady uniform wind, the modified strategy
    (Section 4.2.3)."""
    base = _floating("900 s" if ctx.quick else "1 h", "300 s",
                     waves={"kind": "jonswap", "gamma": paper.JONSWAP_GAMMA, "seed": seed, "ramp": "60 s"},
                     wind={"kind": "steady", "shear": 0.0}, thrust_ramp="60 s", control=CONTROL["modified"])
    rows = [{"wind.mean": float(v), "waves.hs": paper.TABLE4[float(v)][0], "waves.tp": paper.TABLE4[float(v)][1]}
            for v in winds]
    return build_cases("steadywind", base, rows)


def regular_wave_cases(ctx: Context, winds: Iterable[float], strategies: Iterable[str], name: str) -> list[SweepCase]:
    """Steady uniform wind and regular waves H 5 m, T 10 s (Section 4.2.2.1, Table 5), wave
    and thrust ramps 100 s; 700 s with statistics over the last 300 s (quick: 500 s, the
    last 200 s)."""
    base = _floating("500 s" if ctx.quick else "700 s", "300 s" if ctx.quick else "400 s",
                     waves={"kind": "regular", "height": "5 m", "period": "10 s", "ramp": "100 s"},
                     wind={"kind": "steady", "mean": 12.0, "shear": 0.0}, thrust_ramp="100 s")
    rows = [{"wind.mean": float(v), "control": CONTROL[s]} for s in strategies for v in winds]
    return build_cases(name, base, rows)


# --- reading the results --------------------------------------------------------------------


@dataclass
class CaseResult:
    name: str
    values: dict
    status: str  # ok, failed, not run
    message: str
    folder: Path
    stats: dict[str, dict[str, float]] = field(default_factory=dict)

    def stat(self, channel: str, what: str) -> float:
        return self.stats.get(channel, {}).get(what, float("nan"))

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    def dataset(self):
        """The run's time series (a failed run's up to its failure), or None."""
        import xarray as xr

        for path in (self.folder / f"{self.name}.nc", self.folder / f"{self.name}_failed.nc"):
            if path.is_file():
                with xr.open_dataset(path) as ds:
                    return ds.load()
        return None

    @property
    def strategy(self) -> str:
        return strategy_of(self.values)


def read_results(ctx: Context, group: str, cases: Sequence[SweepCase]) -> list[CaseResult]:
    folder = ctx.group_dir(group)
    out = []
    for c in cases:
        failed = folder / f"{c.name}_failed.json"
        stats_file = folder / f"{c.name}_statistics.csv"
        if stats_file.is_file() and (folder / f"{c.name}.nc").is_file():
            with open(stats_file, newline="") as fh:
                stats = {r["channel"]: {k: float(r[k]) for k in ("mean", "std", "min", "max")} for r in csv.DictReader(fh)}
            out.append(CaseResult(c.name, c.values, "ok", "", folder, stats))
        elif failed.is_file():
            out.append(CaseResult(c.name, c.values, "failed", json.loads(failed.read_text()).get("message", ""), folder))
        else:
            out.append(CaseResult(c.name, c.values, "not run", "", folder))
    return out


def overspeed(r: CaseResult) -> float:
    """Maximum rotor speed over rated, minus one (Fig. 25); NaN for a run that stopped."""
    return r.stat("RotSpeed", "max") / paper.RATED_ROTOR_SPEED - 1.0 if r.ok else float("nan")


def _by(results: Iterable[CaseResult], key: Callable[[CaseResult], Any]) -> dict[Any, list[CaseResult]]:
    out: dict[Any, list[CaseResult]] = {}
    for r in results:
        out.setdefault(key(r), []).append(r)
    return out


def _wind(r: CaseResult) -> float:
    return float(r.values["wind.mean"])


def _fmt(values: Iterable[float], digits: int = 3) -> str:
    return "/".join("stopped" if not math.isfinite(x) else f"{x:.{digits}g}" for x in values)


def _failed_note(results: Iterable[CaseResult]) -> list[str]:
    return [f"{r.name}: {r.status}{': ' + r.message[:160] if r.message else ''}" for r in results if not r.ok]


# --- the studies ----------------------------------------------------------------------------


class Study:
    name = ""
    title = ""
    paper = ""
    description = ""

    def groups(self, ctx: Context) -> dict[str, list[SweepCase]]:
        """The cases to run, by the folder they run in."""
        return {}

    def compute(self, ctx: Context) -> None:
        """What the study computes directly (not as cases); done on every run."""

    def analyse(self, ctx: Context, report: StudyReport) -> None:
        raise NotImplementedError


class SteadyStudy(Study):
    name, title, paper = "steady", "Steady-state operating points of the bottom-fixed turbine", "Figs. 7-9"
    description = ("Steady uniform wind 3-25 m/s, 50 x 36 sectors: the operating points of the three regions, "
                   "Cp/Ct surfaces, and Cp, Ct against ROSCO's Cp_Ct_Cq table of the same rotor (NREL's own BEM; the "
                   "paper compares with the NREL report, digitised).")

    def compute(self, ctx: Context) -> None:
        from fowtsim.cases.steady_study import steady_study
        from fowtsim.io.turbines import MissingDependencyError, load_turbine, rosco_performance_table

        try:
            reference = rosco_performance_table()
        except MissingDependencyError:
            reference = None
        self._reference = reference
        self._study = steady_study(load_turbine(TURBINE), ctx.study_dir(self.name), plots=True,
                                   reference_table=reference)

    def analyse(self, ctx: Context, report: StudyReport) -> None:
        from fowtsim.cases.steady_study import reference_coefficients

        st = self._study
        c = {k: np.asarray(v) for k, v in st.columns.items()}
        region2 = c["region"] == "2"
        rated_rpm = float(np.max(c["rotor_speed_rpm"]))
        tsr2 = float(np.median(c["tsr"][region2])) if region2.any() else float("nan")
        min_rpm = float(np.min(c["rotor_speed_rpm"]))
        rows = [["rated wind speed [m/s]", paper.RATED_WIND_SPEED, st.rated_wind_speed,
                 percent(relative_difference(st.rated_wind_speed, paper.RATED_WIND_SPEED))],
                ["rated rotor speed [rpm]", paper.RATED_ROTOR_SPEED, rated_rpm,
                 percent(relative_difference(rated_rpm, paper.RATED_ROTOR_SPEED))],
                ["minimum rotor speed [rpm]", paper.MIN_ROTOR_SPEED, min_rpm,
                 percent(relative_difference(min_rpm, paper.MIN_ROTOR_SPEED))],
                ["Region 2 tip-speed ratio", paper.OPTIMAL_TSR, tsr2, percent(relative_difference(tsr2, paper.OPTIMAL_TSR))]]
        report.tables.append(Table("Operating points (Section 4.1.1)", ["quantity", "paper", "fowtsim", "difference"],
                                   rows))
        ok = abs(st.rated_wind_speed / paper.RATED_WIND_SPEED - 1) < 0.01 and abs(rated_rpm / paper.RATED_ROTOR_SPEED - 1) < 0.01
        report.claims.append(Claim(
            "the rated wind speed is 10.59 m/s and the rated rotor speed 7.56 rpm", "Section 4.1.1, Fig. 7", verdict(ok),
            f"{st.rated_wind_speed:.3f} m/s, {rated_rpm:.3f} rpm (criterion: within 1 %)"))
        rated_claim = report.claims[-1]
        if self._reference is not None:
            ref = reference_coefficients(self._reference, st.columns)
            v = np.asarray(st.columns["wind_speed"], float)
            keep = np.isin(v, ref["wind_speed"])
            operating = keep & (c["region"] != "1.5")
            d_cp = np.asarray(c["cp"], float)[operating] - ref["cp"][np.isin(ref["wind_speed"], v[operating])]
            d_ct = np.asarray(c["ct"], float)[operating] - ref["ct"][np.isin(ref["wind_speed"], v[operating])]
            worst_cp, worst_ct = float(np.max(np.abs(d_cp))), float(np.max(np.abs(d_ct)))
            in2 = region2[keep]
            if in2.any():
                ours_cp2, ref_cp2 = float(np.median(c["cp"][keep][in2])), float(np.median(ref["cp"][in2]))
                rated_claim.note = (f"Our Region-2 Cp ({ours_cp2:.3f}) is {percent(ours_cp2 / ref_cp2 - 1)} against "
                                    f"ROSCO's table for the same rotor ({ref_cp2:.3f}) at the same tip-speed ratio and "
                                    "pitch: rated power comes at a lower wind speed. The paper's 10.59 m/s is the NREL "
                                    "report's.")
            report.tables.append(Table("Cp and Ct against ROSCO's table at the same tip-speed ratio and pitch",
                                       ["wind [m/s]", "Cp fowtsim", "Cp ROSCO", "Ct fowtsim", "Ct ROSCO"],
                                       [[float(vv), float(a), float(b), float(x), float(y)] for vv, a, b, x, y in
                                        zip(ref["wind_speed"], np.asarray(c["cp"], float)[keep], ref["cp"],
                                            np.asarray(c["ct"], float)[keep], ref["ct"])
                                        if abs(vv - round(vv)) < 1e-9]))
            report.claims.append(Claim(
                "the BEMT's Cp and Ct with rotor control closely match NREL's", "Section 4.1.1, Fig. 9",
                verdict(worst_cp < 0.02 and worst_ct < 0.03),
                f"largest difference from ROSCO's Cp_Ct_Cq table over Regions 2 and 3: Cp {worst_cp:.4f}, Ct "
                f"{worst_ct:.4f} (criterion: below 0.02 and 0.03)"))
        names = {"fig7_operating_points.png": "Fig. 7: steady-state operating points",
                 "fig8_performance_surfaces.png": "Fig. 8: Cp and Ct surfaces with the operating points",
                 "fig9_cp_ct.png": "Fig. 9: Cp and Ct against wind speed, with ROSCO's table"}
        for f in st.files:
            if Path(f).name in names:
                report.figures.append(Figure(Path(f), names[Path(f).name]))


class FixedStudy(Study):
    name, title, paper = "fixed", "Bottom-fixed turbine in turbulent wind: HHwind against RAwind", "Table 2, Figs. 10-11"
    description = ("Table 2's six turbulent shear winds (shear 0.14, seed 1), 600 s at dt 0.05 s (quick: 8, 15 and "
                   "20 m/s, 300 s), the baseline controller fed the hub-height wind or the rotor-disk average "
                   "(Eqs. 32-33); statistics after 60 s.")

    def _winds(self, ctx: Context) -> list[float]:
        return [8.0, 15.0, 20.0] if ctx.quick else list(paper.TABLE2)

    def groups(self, ctx: Context) -> dict[str, list[SweepCase]]:
        base = {"kind": "fixed-turbine", "turbine": TURBINE, "duration": "300 s" if ctx.quick else "600 s",
                "dt": "0.05 s", "wind": {"kind": "turbulent", "mean": 10.0, "shear": 0.14, "seed": 1},
                "control": {"strategy": "baseline"}, "output": {"statistics_after": "60 s", "plots": False}}
        rows = [{"wind.mean": v, "wind.ti": paper.TABLE2[v], "control.wind_signal": signal}
                for v in self._winds(ctx) for signal in ("hub", "rotor_average")]
        return {"fixed": build_cases("fixed", base, rows)}

    def analyse(self, ctx: Context, report: StudyReport) -> None:
        from fowtsim.plots.fixed import plot_fixed_summary
        from fowtsim.plots.paper import plot_overlaid_series

        results = read_results(ctx, "fixed", self.groups(ctx)["fixed"])
        report.notes += _failed_note(results)
        pairs = {v: {r.values["control.wind_signal"]: r for r in rs} for v, rs in _by(results, _wind).items()}
        channels = ("RtFldFxh", "GenPwr", "RotSpeed", "BldPitch1")
        rows, smaller = [], {}
        for v, pair in sorted(pairs.items()):
            hh, ra = pair.get("hub"), pair.get("rotor_average")
            row: list[Any] = [v, paper.TABLE2[v]]
            for ch in channels:
                a, b = hh.stat(ch, "std"), ra.stat(ch, "std")
                row += [a, b, b / a if a else float("nan")]
                smaller[(v, ch)] = b < a
            rows.append(row)
        cols = ["wind [m/s]", "TI"] + [f"{ch} std {w}" for ch in channels for w in ("HH", "RA", "RA/HH")]
        report.tables.append(Table("Standard deviations with HHwind and RAwind control (Fig. 11)", cols, rows))
        above = [v for v in pairs if v > paper.RATED_WIND_SPEED]
        ok = all(smaller.get((v, ch), False) for v in above for ch in ("RtFldFxh", "GenPwr", "RotSpeed"))
        ratios = "; ".join(f"{v:g} m/s " + ", ".join(f"{ch} {pairs[v]['rotor_average'].stat(ch, 'std') / pairs[v]['hub'].stat(ch, 'std'):.2f}"
                                                    for ch in ("RtFldFxh", "GenPwr", "RotSpeed")) for v in sorted(above))
        report.claims.append(Claim(
            "RAwind control gives smaller thrust, power and rotor-speed fluctuations than HHwind, particularly above "
            "rated", "Section 4.1.2, Fig. 11", verdict(ok if above else None),
            f"std RA/HH above rated: {ratios} (criterion: below 1 for the three at every above-rated speed)"))
        summary = {"mean_wind_speed": [], "wind_signal": []}
        for ch in channels:
            summary[f"{ch}_mean"], summary[f"{ch}_std"] = [], []
        for r in results:
            if not r.ok:
                continue
            summary["mean_wind_speed"].append(_wind(r))
            summary["wind_signal"].append(r.values["control.wind_signal"])
            for ch in channels:
                summary[f"{ch}_mean"].append(r.stat(ch, "mean"))
                summary[f"{ch}_std"].append(r.stat(ch, "std"))
        report.figures.append(Figure(plot_fixed_summary(summary, ctx.figure("fig11_fixed_statistics.png")),
                                     "Fig. 11: mean and std against wind speed, HHwind and RAwind control"))
        if 15.0 in pairs and all(p.ok for p in pairs[15.0].values()):
            runs = [pairs[15.0]["hub"].dataset(), pairs[15.0]["rotor_average"].dataset()]
            report.figures.append(Figure(plot_overlaid_series(
                runs, ["HHwind control", "RAwind control"], ("RtFldFxh", "GenPwr", "RotSpeed", "BldPitch1"),
                ctx.figure("fig10_fixed_15mps.png"), "15 m/s, TI 10 %", wind_channels=["Wind1VelX", "RAwind"]),
                "Fig. 10: 15 m/s, TI 10 %: wind, thrust, power, rotor speed and blade pitch"))


class GainsStudy(Study):
    name, title, paper = "gains", "Controller gains and the scheduled k_beta", "Fig. 12"
    description = "The gain schedule (Eqs. 16-20, 29, 31) from the steady operating points (50 x 36 sectors)."

    def compute(self, ctx: Context) -> None:
        from fowtsim.cases.control_study import control_schedule, gain_study
        from fowtsim.io.turbines import load_turbine

        turbine = load_turbine(TURBINE)
        self._files = gain_study(turbine, ctx.study_dir(self.name), plots=True)
        self._schedule = control_schedule(turbine)[0]

    def analyse(self, ctx: Context, report: StudyReport) -> None:
        cs = self._schedule
        c = cs.columns()
        v = np.asarray(c["wind_speed"])
        kb = np.asarray(c["k_beta_deg_s_per_m"])
        rows = []
        for target in (10.0, 11.0, 12.0, 14.0, 16.0, 20.0, 25.0):
            k = int(np.argmin(np.abs(v - target)))
            rows.append([float(v[k]), float(c["k_beta_eq29_deg_s_per_m"][k]), float(kb[k]),
                         float(c["k_beta_linear_deg_s_per_m"][k]), paper.CONSTANT_K_BETA,
                         float(c["pitch_kp_s"][k]), float(c["pitch_ki"][k])])
        report.tables.append(Table("k_beta [deg/(m/s)] and the pitch PI gains",
                                   ["wind [m/s]", "Eq. (29)", "with transition", "linearised (modified's default)",
                                    "constant (paper)", "pitch kp [s]", "pitch ki [-]"], rows,
                                   "The modified strategy's default feedback uses the linearised gain "
                                   "(docs/theory.md, 'The modified strategy near rated')."))
        below = v < cs.rated_wind_speed
        far = v >= cs.rated_wind_speed + 2.0
        decreasing = bool(np.all(np.diff(kb[far]) <= 1e-12))
        zero_below = bool(np.all(kb[below] == 0.0))
        report.claims.append(Claim(
            "k_beta is 0 below rated and decreases as the wind speed increases above rated", "Section 4.2, Fig. 12",
            verdict(decreasing and zero_below),
            f"k_beta below rated all zero: {zero_below}; non-increasing from rated + 2 m/s to 25 m/s: {decreasing} "
            f"({kb[far][0]:.2f} -> {kb[far][-1]:.2f} deg/(m/s))"))
        k12 = float(np.interp(12.0, v, kb))
        report.claims.append(Claim(
            "the constant k_beta (3.54) is larger than the scheduled one around 12 m/s", "Section 4.2.2.1",
            verdict(k12 < paper.CONSTANT_K_BETA), f"scheduled k_beta at 12 m/s {k12:.2f} deg/(m/s)"))
        for f in self._files:
            if Path(f).suffix == ".png":
                report.figures.append(Figure(Path(f), "Fig. 12: k_beta against wind speed"))


class StillWaterStudy(Study):
    name, title, paper = "still-water", "Negative damping in still water", "Fig. 13"
    description = ("Still water, steady uniform 12 m/s, thrust ramped over 100 s, pitch rate limit 8 deg/s, the "
                   "three strategies of Table 3; 600 s (quick: 400 s), statistics after 300 s.")

    def groups(self, ctx: Context) -> dict[str, list[SweepCase]]:
        base = {"kind": "floating-turbine", "turbine": TURBINE, "mass": "paper-table1",
                "duration": "400 s" if ctx.quick else "600 s", "dt": "0.05 s", "waves": {"kind": "still"},
                "wind": {"kind": "steady", "mean": 12.0, "shear": 0.0}, "thrust_ramp": "100 s",
                "output": {"statistics_after": "300 s", "plots": False}}
        rows = [{"control": {**CONTROL[s], "parameters": {"max_pitch_rate": 8.0}}} for s in PAPER_STRATEGIES]
        return {"still": build_cases("still", base, rows)}

    def analyse(self, ctx: Context, report: StudyReport) -> None:
        from fowtsim.plots.paper import plot_overlaid_series

        results = read_results(ctx, "still", self.groups(ctx)["still"])
        report.notes += _failed_note(results)
        named = dict(zip(PAPER_STRATEGIES, results))
        report.tables.append(Table("Platform pitch after 300 s", ["strategy", "mean [deg]", "std [deg]", "status"],
                                   [[s, r.stat("PtfmPitch", "mean"), r.stat("PtfmPitch", "std"), r.status]
                                    for s, r in named.items()]))
        std = {s: r.stat("PtfmPitch", "std") if r.ok else math.inf for s, r in named.items()}
        thrust = {s: r.stat("RtFldFxh", "std") / r.stat("RtFldFxh", "mean") if r.ok else math.inf
                  for s, r in named.items()}
        settled = all(std[s] < 0.2 and thrust[s] < 0.02 for s in ("const_kbeta", "modified"))
        report.claims.append(Claim(
            "the baseline grows into large pitch oscillations (negative damping); constant k_beta and the modified "
            "strategy settle to a static offset and a constant thrust", "Section 4.2.1, Fig. 13",
            verdict(std["baseline"] > 1.0 and settled),
            f"pitch std after 300 s: baseline {std['baseline']:.3g}, constant k_beta {std['const_kbeta']:.3g}, "
            f"modified {std['modified']:.3g} deg; thrust std / mean {thrust['const_kbeta']:.3g}, "
            f"{thrust['modified']:.3g} (criterion, as tests/sim/test_floating.py: baseline above 1 deg; the others "
            "below 0.2 deg and 2 %)"))
        runs = [r.dataset() for r in results]
        if all(d is not None for d in runs):
            report.figures.append(Figure(plot_overlaid_series(
                runs, list(named), ("PtfmPitch", "RelWindX", "BldPitch1", "RtFldFxh"),
                ctx.figure("fig13_still_water.png"), "still water, steady 12 m/s"),
                "Fig. 13: platform pitch, relative wind at the hub, blade pitch and thrust"))


class ImposedMotionStudy(Study):
    name, title, paper = "imposed-motion", "Aerodynamic damping under imposed platform motion", "Fig. 14"
    description = ("Steady 12 m/s; imposed surge 1 m at 0.1 Hz and pitch 1 deg at 0.036 Hz about the CoM; the thrust "
                   "in phase with the hub velocity fitted over cycles 4-12 (the ellipse's slope).")

    def compute(self, ctx: Context) -> None:
        from fowtsim.cases.imposed_study import imposed_motion_study
        from fowtsim.io.turbines import load_turbine

        self._study = imposed_motion_study(load_turbine(TURBINE), 12.0)

    def analyse(self, ctx: Context, report: StudyReport) -> None:
        from fowtsim.plots.floating import plot_thrust_loops

        st = self._study
        natural = st.rotor_damping
        rows = [[dof, s, st.damping[(dof, s)] / 1e3, st.damping[(dof, s)] / natural]
                for dof in st.frequency for s in PAPER_STRATEGIES]
        report.tables.append(Table("Aerodynamic damping [kN s/m]", ["motion", "strategy", "damping", "/ rotor's dF/dV"],
                                   rows, f"The rotor's own dF/dV at fixed speed and pitch: {natural / 1e3:.0f} kN s/m."))
        for dof in st.frequency:
            b, k, m = (st.damping[(dof, s)] for s in PAPER_STRATEGIES)
            ok = b < 0 < k and abs(m) < 0.3 * natural
            report.claims.append(Claim(
                f"imposed {dof}: the aerodynamic damping is negative with the baseline, positive with constant k_beta "
                "and about zero with the modified strategy", "Section 4.2.1, Fig. 14", verdict(ok),
                f"{b / 1e3:.0f} / {k / 1e3:.0f} / {m / 1e3:.0f} kN s/m (criterion for 'about zero': below 0.3 of the "
                f"rotor's own {natural / 1e3:.0f} kN s/m)"))
            runs = [st.runs[(dof, s)] for s in PAPER_STRATEGIES]
            labels = [f"{s} ({st.damping[(dof, s)] / 1e3:.0f} kN s/m)" for s in PAPER_STRATEGIES]
            f = st.frequency[dof]
            report.figures.append(Figure(plot_thrust_loops(runs, labels, ctx.figure(f"fig14_imposed_{dof}.png"),
                                                           start=8 / f, title=f"imposed {dof}, 12 m/s"),
                                         f"Fig. 14: thrust against hub velocity, imposed {dof}"))


def _summary_rows(results: Sequence[CaseResult], label: Callable[[CaseResult], str]) -> dict[str, list]:
    """The rows :func:`fowtsim.plots.floating.plot_floating_summary` draws, averaged over
    the seeds of each (label, wind speed); stopped runs left out."""
    keys = ("PtfmPitch_mean", "PtfmPitch_std", "PtfmPitch_max", "RtFldFxh_max", "RotSpeed_mean", "RotSpeed_std",
            "GenPwr_mean", "overspeed_ratio")
    rows: dict[str, list] = {"mean_wind_speed": [], "strategy": [], **{k: [] for k in keys}}
    for (name, v), rs in sorted(_by([r for r in results if r.ok], lambda r: (label(r), _wind(r))).items()):
        rows["mean_wind_speed"].append(v)
        rows["strategy"].append(name)
        for k in keys:
            if k == "overspeed_ratio":
                x = [overspeed(r) for r in rs]
            else:
                ch, what = k.rsplit("_", 1)
                x = [r.stat(ch, what) for r in rs]
            rows[k].append(float(np.mean(x)))
    return rows


def _pitch_spectra(results: Sequence[CaseResult], label: Callable[[CaseResult], str], path: Path, title: str):
    from fowtsim.plots.floating import plot_pitch_spectra
    from fowtsim.post.spectra import power_spectrum

    curves = []
    for r in results:
        ds = r.dataset()
        if ds is None:
            continue
        start = float(json.loads(ds.attrs["case_json"])["output"]["statistics_after"]) if "case_json" in ds.attrs else 0.0
        w = ds.sel(time=slice(start, None))
        dt = float(ds.attrs.get("dt", float(ds.time[1] - ds.time[0])))
        f, psd = power_spectrum(w.PtfmPitch.values, dt, segment=min(600.0, w.time.size * dt))
        curves.append((label(r) + ("" if r.ok else " (stopped)"), f, psd))
    return Figure(plot_pitch_spectra(curves, path), title) if curves else None


class RegularWavesStudy(Study):
    name, title, paper = "regular-waves", "Steady wind and regular waves, 8-18 m/s", "Figs. 15-21"
    description = ("Regular waves H 5 m, T 10 s and steady uniform wind 8-18 m/s (quick: 10, 12, 16 m/s), the three "
                   "strategies of Table 3 (the baseline with an 8 deg/s pitch rate limit, as the paper), 700 s with "
                   "statistics over the last 300 s (quick: 500 s, the last 200 s).")

    def _winds(self, ctx: Context) -> list[float]:
        return [10.0, 12.0, 16.0] if ctx.quick else list(paper.REGULAR_WAVE_WINDS)

    def groups(self, ctx: Context) -> dict[str, list[SweepCase]]:
        return {"regular": regular_wave_cases(ctx, self._winds(ctx), ("baseline_8deg_s", "const_kbeta", "modified"),
                                              "regular")}

    def analyse(self, ctx: Context, report: StudyReport) -> None:
        from fowtsim.plots.floating import plot_floating_summary, plot_thrust_loops
        from fowtsim.plots.paper import plot_overlaid_series

        results = read_results(ctx, "regular", self.groups(ctx)["regular"])
        report.notes += _failed_note(results)

        def strategy(r):
            return "baseline" if r.strategy.startswith("baseline") else r.strategy

        grid = {(strategy(r), _wind(r)): r for r in results}
        winds = self._winds(ctx)
        rows = []
        for v in winds:
            row: list[Any] = [v]
            for s in PAPER_STRATEGIES:
                r = grid[(s, v)]
                row += [r.stat("PtfmPitch", "std"), r.stat("RotSpeed", "std"), r.stat("RtFldFxh", "max")]
            rows.append(row)
        report.tables.append(Table("Platform pitch std [deg], rotor speed std [rpm], maximum thrust [kN]",
                                   ["wind [m/s]"] + [f"{s} {q}" for s in PAPER_STRATEGIES
                                                     for q in ("pitch std", "rotor std", "thrust max")], rows))

        def unstable(r):
            return not r.ok or r.stat("PtfmPitch", "std") > 1.0

        base_unstable = [v for v in winds if unstable(grid[("baseline", v)])]
        expect = [v for v in winds if v in paper.BASELINE_UNSTABLE]
        report.claims.append(Claim(
            "the baseline is unstable from 11 to 14 m/s and stable at 8, 10, 16 and 18 m/s", "Section 4.2.2.1, Figs. 19-21",
            verdict(base_unstable == expect),
            f"baseline unstable at {base_unstable or 'none'} of {winds} m/s; pitch std "
            f"{_fmt(grid[('baseline', v)].stat('PtfmPitch', 'std') for v in winds)} deg "
            "(criterion: unstable when the pitch std exceeds 1 deg or the run stopped)"))
        others = [v for v in winds for s in ("const_kbeta", "modified") if unstable(grid[(s, v)])]
        report.claims.append(Claim(
            "constant k_beta and the modified strategy remove the instability at every wind speed", "Section 4.2.2.1, Fig. 19",
            verdict(not others), f"unstable cases: {others or 'none'}; largest pitch std "
            f"{max(grid[(s, v)].stat('PtfmPitch', 'std') for v in winds for s in ('const_kbeta', 'modified')):.3f} deg"))
        low = [v for v in winds if v < 16.0]
        smallest = [v for v in low if grid[("modified", v)].stat("RotSpeed", "std")
                    <= min(grid[(s, v)].stat("RotSpeed", "std") for s in PAPER_STRATEGIES)]
        report.claims.append(Claim(
            "the modified strategy gives the smallest rotor-speed std at every wind speed below 16 m/s",
            "Section 4.2.2.1, Fig. 21", verdict(smallest == low if low else None),
            f"smallest at {smallest} of {low} m/s; modified "
            f"{_fmt(grid[('modified', v)].stat('RotSpeed', 'std') for v in winds)} rpm, constant k_beta "
            f"{_fmt(grid[('const_kbeta', v)].stat('RotSpeed', 'std') for v in winds)} rpm"))
        above = [v for v in winds if v > paper.RATED_WIND_SPEED]
        thrust_ok = [v for v in above if grid[("modified", v)].stat("RtFldFxh", "max")
                     <= min(grid[(s, v)].stat("RtFldFxh", "max") for s in PAPER_STRATEGIES)]
        report.claims.append(Claim(
            "the modified strategy gives the smallest maximum thrust at every above-rated wind speed",
            "Section 4.2.2.1, Fig. 20", verdict(thrust_ok == above if above else None),
            f"smallest at {thrust_ok} of {above} m/s"))
        ck = [grid[("const_kbeta", v)].stat("RotSpeed", "std") for v in above]
        report.claims.append(Claim(
            "with constant k_beta the rotor-speed std grows with the wind speed above rated", "Section 4.2.2.1, Fig. 21",
            verdict(bool(np.all(np.diff(ck) > 0)) if len(ck) > 1 else None), f"{_fmt(ck)} rpm at {above} m/s"))
        report.figures.append(Figure(plot_floating_summary(_summary_rows(results, strategy),
                                                           ctx.figure("fig19_21_regular_statistics.png")),
                                     "Figs. 19-21: platform pitch, thrust and rotor statistics against wind speed"))
        for v, fig in ((12.0, "15"), (16.0, "16")):
            if all((s, v) in grid for s in PAPER_STRATEGIES):
                runs = [grid[(s, v)].dataset() for s in PAPER_STRATEGIES]
                if all(d is not None for d in runs):
                    report.figures.append(Figure(plot_overlaid_series(
                        runs, list(PAPER_STRATEGIES), ("PtfmPitch", "RotSpeed", "BldPitch1", "RtFldFxh"),
                        ctx.figure(f"fig{fig}_regular_{v:g}mps.png"), f"steady {v:g} m/s, regular waves H 5 m T 10 s"),
                        f"Fig. {fig}: {v:g} m/s: platform pitch, rotor speed, blade pitch and thrust"))
                    spectra = _pitch_spectra([grid[(s, v)] for s in PAPER_STRATEGIES], strategy,
                                             ctx.figure(f"fig17_regular_pitch_psd_{v:g}mps.png"),
                                             f"Fig. 17: platform pitch spectra at {v:g} m/s")
                    if spectra:
                        report.figures.append(spectra)
                    start = float(runs[0].time[-1]) - 300.0
                    report.figures.append(Figure(plot_thrust_loops(
                        [d.sel(time=slice(start, None)) for d in runs], list(PAPER_STRATEGIES),
                        ctx.figure(f"fig18_regular_loops_{v:g}mps.png"), title=f"{v:g} m/s, regular waves"),
                        f"Fig. 18: thrust against hub velocity at {v:g} m/s"))


def _strategy_table(title: str, results: Sequence[CaseResult], printed: dict) -> tuple[Table, dict[str, tuple]]:
    """Tables 5 and 6: max and std of platform pitch and rotor speed per strategy, the mean
    over the seeds beside the paper's, with each seed's value."""
    rows, means = [], {}
    by = _by(results, lambda r: r.strategy)
    for s in TABLE_STRATEGIES:
        rs = by.get(s, [])
        figures = [[r.stat(ch, what) for r in rs] for ch, what in
                   (("PtfmPitch", "max"), ("PtfmPitch", "std"), ("RotSpeed", "max"), ("RotSpeed", "std"))]
        means[s] = tuple(float(np.mean(x)) if x and all(math.isfinite(y) for y in x) else float("nan") for x in figures)
        row: list[Any] = [paper.TABLE_STRATEGIES[s]]
        for k in range(4):
            row += [means[s][k], printed[s][k], percent(relative_difference(means[s][k], printed[s][k]))]
        if len(rs) > 1:
            row.append("; ".join(_fmt(x, 4) for x in figures))
        rows.append(row)
    cols = ["strategy"] + [f"{q} {w}" for q in ("pitch max [deg]", "pitch std [deg]", "rotor max [rpm]",
                                                  "rotor std [rpm]") for w in ("fowtsim", "paper", "diff")]
    if any(len(r) > len(cols) for r in rows):
        cols.append("per seed (pitch max; pitch std; rotor max; rotor std)")
    return Table(title, cols, rows), means


def _best_claims(report: StudyReport, means: dict, source: str) -> None:
    names = ("platform-pitch max", "platform-pitch std", "rotor-speed max", "rotor-speed std")
    best = [min(TABLE_STRATEGIES, key=lambda s: means[s][k] if math.isfinite(means[s][k]) else math.inf)
            for k in range(4)]
    for k, q in enumerate(names):
        report.claims.append(Claim(
            f"the modified strategy has the smallest {q} of the four", source, verdict(best[k] == "modified"),
            "; ".join(f"{s} {means[s][k]:.4g}" for s in TABLE_STRATEGIES) + f" (smallest: {best[k]})"))


class Table5Study(Study):
    name, title, paper = "table5", "Against conventional controllers: steady wind and regular waves", "Table 5"
    description = ("Steady uniform 12 m/s, regular waves H 5 m, T 10 s; the conventional baseline (omega_des 0.3, "
                   "operating point at the inflow wind), the detuned 0.2 and 0.04 and the modified strategy; 700 s "
                   "(quick: 500 s), statistics after 400 s (quick: 300 s).")

    def groups(self, ctx: Context) -> dict[str, list[SweepCase]]:
        return {"table5": regular_wave_cases(ctx, [12.0], TABLE_STRATEGIES, "table5")}

    def analyse(self, ctx: Context, report: StudyReport) -> None:
        results = read_results(ctx, "table5", self.groups(ctx)["table5"])
        report.notes += _failed_note(results)
        table, means = _strategy_table("Table 5", results, paper.TABLE5)
        report.tables.append(table)
        _best_claims(report, means, "Section 4.2.4, Table 5")
        report.claims[-3].note = "The paper's own Table 5 has detuned 0.04 ahead in pitch std (0.456 against 0.477)."


class Dlc16Study(Study):
    name, title, paper = "dlc16", "DLC 1.6: turbulent wind and irregular waves", "Table 4, Figs. 22-25"
    description = ("Table 4's seven sea states with IEC class B turbulence (shear 0.14), one hour each, statistics "
                   "after 300 s, the three strategies of Table 3, seeds 1-3 of the wind and the waves (quick: 12, 16, "
                   "20 m/s, seed 1, 900 s).")

    def _grid(self, ctx: Context) -> tuple[list[float], list[int]]:
        return ([12.0, 16.0, 20.0], [1]) if ctx.quick else (list(paper.TABLE4), [1, 2, 3])

    def groups(self, ctx: Context) -> dict[str, list[SweepCase]]:
        winds, seeds = self._grid(ctx)
        return {"dlc16": dlc16_cases(ctx, winds, seeds, PAPER_STRATEGIES)}

    def analyse(self, ctx: Context, report: StudyReport) -> None:
        from fowtsim.plots.floating import plot_floating_summary
        from fowtsim.plots.paper import plot_against_wind

        winds, seeds = self._grid(ctx)
        results = read_results(ctx, "dlc16", self.groups(ctx)["dlc16"])
        report.notes += _failed_note(results)
        grid = _by(results, lambda r: (r.strategy, _wind(r)))
        rows = []
        for v in winds:
            row: list[Any] = [v]
            for s in PAPER_STRATEGIES:
                rs = grid[(s, v)]
                row += [_fmt([overspeed(r) for r in rs]), _fmt([r.stat("PtfmPitch", "std") for r in rs]),
                        _fmt([r.stat("RotSpeed", "std") for r in rs])]
            rows.append(row)
        report.tables.append(Table(
            f"Per seed ({'/'.join(map(str, seeds))}): overspeed ratio, platform pitch std [deg], rotor speed std [rpm]",
            ["wind [m/s]"] + [f"{s} {q}" for s in PAPER_STRATEGIES for q in ("overspeed", "pitch std", "rotor std")],
            rows, "'stopped': the run stopped (the rotor stalled or the platform ran away) before the hour ended."))
        over = {(s, v): [overspeed(r) for r in grid[(s, v)]] for s in PAPER_STRATEGIES for v in winds}
        mod = [x for v in winds for x in over[("modified", v)]]
        report.claims.append(Claim(
            "the modified strategy keeps the overspeed below 20 % at every wind speed of Table 4", "Section 4.2.2.2, Fig. 25",
            verdict(all(math.isfinite(x) and x < paper.OVERSPEED_THRESHOLD for x in mod)),
            "modified, per seed: " + "; ".join(f"{v:g} m/s {_fmt(over[('modified', v)])}" for v in winds),
            f"The overspeed grows with the wind speed with the hull's small pitch damping ({NOTES}, 'Hydrodynamic "
            "pitch damping is small'); at 20 m/s the hour's maximum is a chaotic statistic (an initial pitch 1e-6 deg "
            f"different moved seed 2's by 0.017, another host's last bits by up to 0.12: {NOTES}, 'Above 22 m/s: a "
            "roll-pitch mode'); issue 10."))
        high = [v for v in winds if v > 16.0]
        ck = [x for v in high for x in over[("const_kbeta", v)]]
        report.claims.append(Claim(
            "constant k_beta exceeds the 20 % threshold at the largest wind speeds (above 16 m/s)",
            "Section 4.2.2.2, Fig. 25",
            verdict(all(x > paper.OVERSPEED_THRESHOLD for x in ck) if ck else None),
            "constant k_beta, per seed: " + "; ".join(f"{v:g} m/s {_fmt(over[('const_kbeta', v)])}" for v in winds)))

        def mean(s, v, ch, what):
            x = [r.stat(ch, what) for r in grid[(s, v)]]
            return float(np.mean(x)) if all(math.isfinite(y) for y in x) else math.inf

        above = [v for v in winds if v > paper.RATED_WIND_SPEED]
        better = [v for v in above if mean("modified", v, "RotSpeed", "std") < mean("const_kbeta", v, "RotSpeed", "std")
                  and mean("modified", v, "RotSpeed", "max") < mean("const_kbeta", v, "RotSpeed", "max")]
        report.claims.append(Claim(
            "the modified strategy reduces the rotor-speed std and maximum against constant k_beta above rated",
            "Section 4.2.2.2, Fig. 24", verdict(better == above if above else None),
            f"both smaller at {better} of {above} m/s (means over seeds)"))
        band = [v for v in winds if 10.0 <= v <= 16.0]
        reduced = [v for v in band if all(mean(s, v, "PtfmPitch", q) < mean("baseline", v, "PtfmPitch", q)
                                          for s in ("const_kbeta", "modified") for q in ("std", "max"))]
        report.claims.append(Claim(
            "constant k_beta and the modified strategy reduce the platform-pitch std and maximum against the baseline "
            "from 10 to 16 m/s", "Section 4.2.2.2, Fig. 22", verdict(reduced == band if band else None),
            f"both reduced at {reduced} of {band} m/s (means over seeds; a stopped baseline run counts as larger)"))
        report.figures.append(Figure(plot_floating_summary(_summary_rows(results, lambda r: r.strategy),
                                                           ctx.figure("fig22_24_dlc16_statistics.png")),
                                     "Figs. 22, 24, 25: platform pitch, rotor and overspeed statistics (mean of seeds; "
                                     "stopped runs left out)"))
        curves = {}
        for s in PAPER_STRATEGIES:
            x = np.array([over[(s, v)] for v in winds], float)
            curves[s] = (np.nanmean(x, axis=1), np.nanmin(x, axis=1), np.nanmax(x, axis=1))
        report.figures.append(Figure(plot_against_wind(winds, curves, "overspeed ratio [-]", ctx.figure("fig25_overspeed.png"),
                                                       "band: min-max over seeds", threshold=paper.OVERSPEED_THRESHOLD),
                                     "Fig. 25: overspeed ratio against wind speed, 20 % threshold dashed"))
        for v in (12.0, 14.0):
            if v in winds:
                first = [grid[(s, v)][0] for s in PAPER_STRATEGIES]
                fig = _pitch_spectra(first, lambda r: r.strategy, ctx.figure(f"fig23_dlc16_pitch_psd_{v:g}mps.png"),
                                     f"Fig. 23: platform pitch PSD at {v:g} m/s (seed {seeds[0]})")
                if fig:
                    report.figures.append(fig)
        self._loads(ctx, report, winds)

    def _loads(self, ctx: Context, report: StudyReport, winds: list[float]) -> None:
        """Beyond the paper: what each strategy costs in fatigue (``fowtsim loads`` on the
        sweep): short-term DELs per wind speed (mean of seeds) and lifetime DELs (IEC
        class I Weibull, Rayleigh mean 10 m/s), the tower-base fore-aft and side-side
        moments (steel, m = 4), the blade-root flap moment (composite, m = 10) and the
        shaft thrust."""
        from fowtsim.cases.loads_study import loads_report

        try:
            loads = loads_report(ctx.group_dir("dlc16"), out_dir=ctx.study_dir("dlc16"))
        except InputFileError as exc:  # no finished run yet
            report.notes.append(f"loads: {exc}")
            return
        channels = [c for c in ("TwrBsMyt", "TwrBsMxt", "RootMyc1", "RotThrust") if f"{c}_del" in loads.runs]
        if not channels:
            return
        units = {"TwrBsMyt": "MN m", "TwrBsMxt": "MN m", "RootMyc1": "MN m", "RotThrust": "kN"}
        scale = {"MN m": 1e-3, "kN": 1.0}  # the channels are in kN m and kN
        runs = loads.runs
        rows = []
        for v in winds:
            row: list[Any] = [v]
            for c in channels:
                for s in PAPER_STRATEGIES:
                    x = [runs[f"{c}_del"][k] for k in range(len(runs["case"]))
                         if runs["strategy"][k] == s and runs["mean_wind_speed"][k] == v]
                    row.append(float(np.mean(x)) * scale[units[c]] if x else math.nan)
            rows.append(row)
        life = loads.lifetime
        by_strategy = {s: k for k, s in enumerate(life["strategy"])}
        row = ["lifetime"]
        for c in channels:
            for s in PAPER_STRATEGIES:
                k = by_strategy.get(s)
                row.append(life[f"{c}_lifetime_del"][k] * scale[units[c]] if k is not None else math.nan)
        rows.append(row)
        incomplete = [f"{s} (no {life['missing_wind_speeds'][k]} m/s)" for s, k in by_strategy.items()
                      if life["missing_wind_speeds"][k]]
        report.tables.append(Table(
            "Beyond the paper: damage-equivalent loads (1 Hz, exact ASTM E1049 count; mean of seeds; last row: lifetime, "
            "IEC class I Weibull, mean 10 m/s)",
            ["wind [m/s]"] + [f"{c} DEL [{units[c]}] {s}" for c in channels for s in PAPER_STRATEGIES], rows,
            "m = 4 for the tower and shaft, 10 for the blade root (RootMyc1: out of plane, coned frame). A stopped "
            "run is left out of its mean and of the lifetime DEL" + (": " + ", ".join(incomplete) + " lacks those wind "
            "speeds, so its lifetime DEL is not comparable" if incomplete else "") + "."))
        fig = [f for f in loads.files if f.suffix == ".png"]
        if fig:
            report.figures.append(Figure(fig[0], "Beyond the paper: DEL against wind speed per strategy (fowtsim loads)"))
        if "const_kbeta" in by_strategy and "modified" in by_strategy:
            k_c, k_m = by_strategy["const_kbeta"], by_strategy["modified"]
            change = "; ".join(
                f"{c} {100 * (life[f'{c}_lifetime_del'][k_m] / life[f'{c}_lifetime_del'][k_c] - 1):+.0f} %"
                for c in channels)
            report.notes.append("Loads (beyond the paper): the modified strategy's lifetime DEL against constant k_beta: "
                                + change + ".")


class Table6Study(Study):
    name, title, paper = "table6", "Against conventional controllers: DLC 1.6 at 12 m/s", "Table 6"
    description = ("12 m/s IEC class B turbulence, JONSWAP Hs 8.5 m, Tp 13.1 s, one hour, statistics after 300 s, "
                   "seeds 1-3 (quick: seed 1, 900 s); the four strategies of Table 5 (the modified strategy's runs "
                   "are the DLC 1.6 study's).")

    def _seeds(self, ctx: Context) -> list[int]:
        return [1] if ctx.quick else [1, 2, 3]

    def groups(self, ctx: Context) -> dict[str, list[SweepCase]]:
        seeds = self._seeds(ctx)
        return {"table6": dlc16_cases(ctx, [12.0], seeds, TABLE_STRATEGIES[:3], prefix="table6"),
                "dlc16": dlc16_cases(ctx, [12.0], seeds, ["modified"])}

    def analyse(self, ctx: Context, report: StudyReport) -> None:
        groups = self.groups(ctx)
        results = read_results(ctx, "table6", groups["table6"]) + read_results(ctx, "dlc16", groups["dlc16"])
        report.notes += _failed_note(results)
        table, means = _strategy_table(f"Table 6 (mean of seeds {self._seeds(ctx)})", results, paper.TABLE6)
        report.tables.append(table)
        _best_claims(report, means, "Section 4.2.4, Table 6")
        for claim in report.claims[-4:-2]:
            claim.note = ("Where it does not hold: the modified strategy leaves no aerodynamic damping at the platform "
                          f"frequency by design, the detuned 0.04 loop keeps the rotor's own ({NOTES}, 'Platform pitch "
                          "in Table 6').")


class SteadyVsTurbulentStudy(Study):
    name, title, paper = "steady-vs-turbulent", "Turbulent against steady wind (modified strategy)", "Figs. 26-29"
    description = ("The seas of Table 4 with steady uniform wind against the DLC 1.6 turbulent runs (seed 1), the "
                   "modified strategy, one hour (quick: 12, 16, 20 m/s, 900 s).")

    def _winds(self, ctx: Context) -> list[float]:
        return [12.0, 16.0, 20.0] if ctx.quick else list(paper.TABLE4)

    def groups(self, ctx: Context) -> dict[str, list[SweepCase]]:
        winds = self._winds(ctx)
        return {"dlc16": dlc16_cases(ctx, winds, [1], ["modified"]), "steadywind": steady_wind_cases(ctx, winds)}

    def analyse(self, ctx: Context, report: StudyReport) -> None:
        from fowtsim.plots.floating import plot_floating_summary
        from fowtsim.plots.paper import plot_against_wind

        winds = self._winds(ctx)
        groups = self.groups(ctx)
        turb = {_wind(r): r for r in read_results(ctx, "dlc16", groups["dlc16"])}
        steady = {_wind(r): r for r in read_results(ctx, "steadywind", groups["steadywind"])}
        report.notes += _failed_note([*turb.values(), *steady.values()])
        rows, inc, ratio, dpitch, dthrust = [], [], [], [], []
        for v in winds:
            t, s = turb[v], steady[v]
            inc.append(t.stat("RotSpeed", "max") / s.stat("RotSpeed", "max") - 1.0)
            ratio.append(t.stat("RotSpeed", "std") / s.stat("RotSpeed", "std"))
            dpitch.append(t.stat("PtfmPitch", "std") - s.stat("PtfmPitch", "std"))
            dthrust.append(t.stat("RtFldFxh", "std") - s.stat("RtFldFxh", "std"))
            rows.append([v, s.stat("PtfmPitch", "std"), t.stat("PtfmPitch", "std"), s.stat("RotSpeed", "max"),
                         t.stat("RotSpeed", "max"), percent(inc[-1]), ratio[-1], dthrust[-1]])
        report.tables.append(Table("Steady against turbulent wind", ["wind [m/s]", "pitch std steady", "pitch std turbulent",
                                                                     "rotor max steady", "rotor max turbulent",
                                                                     "max rotor increase", "rotor std ratio",
                                                                     "thrust std difference [kN]"], rows))
        lo, hi = paper.TURBULENT_MAX_ROTOR_INCREASE
        finite = [x for x in inc if math.isfinite(x)]
        report.claims.append(Claim(
            "turbulence raises the maximum rotor speed by 7.9 % to 23.7 % over the wind speeds of Table 4",
            "Section 4.2.3, Fig. 29", verdict(bool(finite) and len(finite) == len(inc) and min(finite) >= lo and max(finite) <= hi),
            f"{', '.join(percent(x) for x in inc)} at {winds} m/s (criterion: every speed within 7.9-23.7 %)",
            f"{NOTES}, 'Turbulent against steady wind'"))
        rlo, rhi = paper.TURBULENT_ROTOR_STD_RATIO
        report.claims.append(Claim(
            "turbulence multiplies the rotor-speed std by about 6.8 to 16.2", "Section 4.2.3, Fig. 29",
            verdict(all(rlo <= x <= rhi for x in ratio)), f"{_fmt(ratio)} at {winds} m/s (criterion: every speed in range)"))
        report.claims.append(Claim(
            "turbulent wind gives a larger platform-pitch std than steady wind, the difference falling with wind speed",
            "Section 4.2.3, Figs. 27-28",
            verdict(all(x > 0 for x in dpitch) and len(dpitch) > 1 and np.polyfit(winds, dpitch, 1)[0] < 0),
            f"difference {_fmt(dpitch)} deg at {winds} m/s (criterion: all positive, least-squares slope negative)"))
        report.claims.append(Claim(
            "the thrust std difference between turbulent and steady wind falls with wind speed", "Section 4.2.3, Fig. 28",
            verdict(len(dthrust) > 1 and np.polyfit(winds, dthrust, 1)[0] < 0),
            f"{_fmt(dthrust, 4)} kN at {winds} m/s (criterion: least-squares slope negative)"))
        labelled = [*turb.values(), *steady.values()]
        report.figures.append(Figure(plot_floating_summary(
            _summary_rows(labelled, lambda r: "turbulent" if r.name.startswith("dlc16") else "steady"),
            ctx.figure("fig27_29_turbulent_statistics.png")),
            "Figs. 27, 29: platform pitch and rotor statistics, turbulent ('turbulent') against steady wind"))
        report.figures.append(Figure(plot_against_wind(
            winds, {"platform pitch std [deg]": (dpitch, dpitch, dpitch)}, "turbulent - steady",
            ctx.figure("fig28_std_difference_pitch.png"), "Fig. 28 (a): platform pitch std difference"),
            "Fig. 28: platform pitch std, turbulent minus steady"))
        report.figures.append(Figure(plot_against_wind(
            winds, {"thrust std [kN]": (dthrust, dthrust, dthrust)}, "turbulent - steady",
            ctx.figure("fig28_std_difference_thrust.png"), "Fig. 28 (b): thrust std difference"),
            "Fig. 28: thrust std, turbulent minus steady"))
        for v in (10.0, 14.0, 18.0):
            if v in winds:
                fig = _pitch_spectra([turb[v], steady[v]], lambda r: "turbulent" if r.name.startswith("dlc16") else "steady",
                                     ctx.figure(f"fig26_pitch_psd_{v:g}mps.png"), f"Fig. 26: platform pitch PSD at {v:g} m/s")
                if fig:
                    report.figures.append(fig)


class StabilityStudy(Study):
    name, title, paper = "stability", "Stability map of the platform-pitch mode (fowtsim's own)", "Section 4.2.1"
    description = ("Coupled free decays (2 deg pitch offset, still water, steady wind, 400 s at dt 0.1 s; quick: six "
                   "wind speeds, 300 s): the damping ratio of the platform-pitch mode per strategy and wind speed; "
                   "negative is the paper's negative damping. Not a figure of the paper.")

    def _winds(self, ctx: Context) -> list[float]:
        return [11.0, 12.0, 14.0, 18.0, 22.0, 25.0] if ctx.quick else [float(x) for x in np.arange(10.5, 25.01, 0.5)]

    def groups(self, ctx: Context) -> dict[str, list[SweepCase]]:
        from fowtsim.cases.stability import stability_cases

        return {"stability": stability_cases(list(PAPER_STRATEGIES), self._winds(ctx),
                                             duration=300.0 if ctx.quick else 400.0)}

    def analyse(self, ctx: Context, report: StudyReport) -> None:
        from fowtsim.cases.stability import stability_map

        cases = self.groups(ctx)["stability"]
        # the map's runs are done (the runner ran them); this reads them and draws the map
        result = stability_map(cases, ctx.group_dir("stability"), workers=1, serial=True, plots=True)
        t = result["table"]
        zeta = {(s, v): z for s, v, z in zip(t["strategy"], t["wind_speed"], t["damping_ratio"])}
        winds = self._winds(ctx)
        report.tables.append(Table("Damping ratio of the platform-pitch mode [-]", ["wind [m/s]", *PAPER_STRATEGIES],
                                   [[v, *(zeta[(s, v)] for s in PAPER_STRATEGIES)] for v in winds]))
        near = [v for v in winds if 11.0 <= v <= 14.0]
        negative = [v for v in near if zeta[("baseline", v)] < 0]
        report.claims.append(Claim(
            "with the baseline the platform pitch is negatively damped above rated", "Section 4.2.1, Eq. (28)",
            verdict(bool(negative) if near else None),
            f"baseline zeta {_fmt(zeta[('baseline', v)] for v in near)} at {near} m/s (criterion: negative at some)"))
        from_rated = [v for v in winds if v >= paper.RATED_WIND_SPEED + 0.5]
        for s in ("const_kbeta", "modified"):
            bad = [v for v in from_rated if not zeta[(s, v)] > 0]
            report.claims.append(Claim(
                f"{s}: the platform-pitch mode is damped at every wind speed from rated + 0.5 m/s to 25 m/s",
                "Section 4.2.1 ('eliminates the negative damping'); issue 10's target", verdict(not bad),
                f"zeta {min(zeta[(s, v)] for v in from_rated):.4f} .. {max(zeta[(s, v)] for v in from_rated):.4f}; "
                f"not positive at {bad or 'none'}",
                f"{NOTES}, 'Stability map' and 'Above 22 m/s: a roll-pitch mode': the decays that grow are a mode of "
                "roll and pitch together; with roll held (fowtsim stability --dofs surge,sway,heave,pitch,yaw) the "
                "pitch mode is damped at every speed" if s == "modified" else ""))
        for f in result["files"]:
            if Path(f).suffix == ".png":
                report.figures.append(Figure(Path(f), "Damping ratio of the platform-pitch mode against wind speed"))


class OpenFastStudy(Study):
    name, title, paper = "openfast", "fowtsim against OpenFAST v5 on the same deck", "docs/validation.md"
    description = ("The IEA-15 UMaineSemi deck with ROSCO, steady 12 m/s, regular waves H 5 m T 10 s, 600 s: fowtsim "
                   "quasi-steady (OpenFAST case A2), with unsteady airfoil aerodynamics (case A1), with dynamic "
                   "inflow alone and with both (case A), the last 300 s. Needs the OpenFAST outputs "
                   "(--openfast-dir).")

    def groups(self, ctx: Context) -> dict[str, list[SweepCase]]:
        if ctx.openfast_dir is None:
            return {}
        from fowtsim.cases.openfast_comparison import openfast_cases

        return {"openfast": openfast_cases()}

    def analyse(self, ctx: Context, report: StudyReport) -> None:
        if ctx.openfast_dir is None:
            report.notes.append("not run: no OpenFAST outputs given (--openfast-dir DIR with caseX-stats_last300.json and "
                                "caseX-key_channels.csv.gz)")
            report.claims.append(Claim("fowtsim's standard deviations within 15 % of OpenFAST's on the key channels",
                                       "docs/validation.md (issue 12's target)", verdict(None), "no OpenFAST outputs"))
            return
        from fowtsim.cases.openfast_comparison import OPENFAST_RUNS, compare_run

        rows, worst = [], {}
        for r in read_results(ctx, "openfast", self.groups(ctx)["openfast"]):
            ds = r.dataset()
            if ds is None or not r.ok:
                report.notes.append(f"{r.name}: {r.status} {r.message}")
                continue
            label, table = compare_run(ds, r.name, ctx.openfast_dir)
            _, inflow, unsteady_aero, models_the_case = OPENFAST_RUNS[r.name]
            rotor = f"{inflow}, unsteady aero {unsteady_aero}"
            for ch, (mean, ref_mean, std, ref_std, amp, ref_amp) in table.items():
                rows.append([label, rotor, ch, mean, ref_mean, std, ref_std, percent(std / ref_std - 1.0), amp,
                             ref_amp])
                if models_the_case and ch in ("PtfmPitch", "RotSpeed", "BldPitch1", "RtFldFxh"):
                    worst[(label, ch)] = std / ref_std - 1.0
        report.tables.append(Table("Last 300 s against OpenFAST (amplitudes at the wave frequency 0.1 Hz)",
                                   ["OpenFAST case", "fowtsim rotor", "channel", "mean", "OpenFAST mean", "std",
                                    "OpenFAST std", "std diff", "amplitude", "OpenFAST amplitude"], rows))
        report.notes.append(f"What dynamic inflow and the unsteady airfoil change in the paper's Tables 5 and 6 (the "
                            f"ordering of the strategies): {NOTES}, 'With dynamic inflow' and 'With unsteady airfoil "
                            "aerodynamics as well' (examples/sweeps/table5_unsteady_aero.yaml, table6_dynamic_inflow.yaml, "
                            "table6_unsteady_aero.yaml).")
        bad = {k: v for k, v in worst.items() if not abs(v) <= 0.15}
        report.claims.append(Claim(
            "fowtsim's standard deviations within 15 % of OpenFAST's on platform pitch, rotor speed, blade pitch and "
            "thrust", "docs/validation.md (issue 12's target)", verdict(not bad if worst else None),
            "; ".join(f"{c} {ch} {percent(x)}" for (c, ch), x in worst.items()),
            "Each OpenFAST case against the fowtsim rotor that models it (case A: dynamic inflow and unsteady airfoil "
            "aerodynamics); cases A1 and A also run the tower's potential flow, shadow and drag, which fowtsim does "
            "not model (docs/validation.md)."))


STUDIES: dict[str, Study] = {s.name: s for s in (
    SteadyStudy(), FixedStudy(), GainsStudy(), StillWaterStudy(), ImposedMotionStudy(), RegularWavesStudy(),
    Table5Study(), Dlc16Study(), Table6Study(), SteadyVsTurbulentStudy(), StabilityStudy(), OpenFastStudy())}
