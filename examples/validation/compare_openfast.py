"""fowtsim against the OpenFAST v5.0 reference runs of the IEA-15 UMaineSemi deck
(docs/validation.md): runs the case files of this folder and prints, per case and
channel, the mean, the standard deviation and the amplitude at the wave frequency
(0.1 Hz) over the last 300 s beside OpenFAST's, and the differences. The same
comparison is the `openfast` study of `fowtsim reproduce --openfast-dir DIR`.

    python examples/validation/compare_openfast.py [REFERENCE_DIR]

REFERENCE_DIR holds caseX-stats_last300.json and caseX-key_channels.csv.gz (default:
../shared/validation/openfast next to the repository). Prints a JSON line last with the
relative differences of the standard deviations and the means, keyed by the fowtsim case.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import fowtsim
from fowtsim.cases.openfast_comparison import OPENFAST_CASES, compare_run

HERE = Path(__file__).resolve().parent


def main(ref_dir: Path) -> dict:
    summary = {}
    for name in OPENFAST_CASES:
        run = fowtsim.simulate(HERE / f"{name}.yaml")
        of_case, table = compare_run(run.dataset, name, ref_dir)
        print(f"\n{name}.yaml against OpenFAST case {of_case}")
        print(f"{'channel':10s} {'mean':>10s} {'OpenFAST':>10s} {'std':>9s} {'OpenFAST':>9s} {'diff':>7s} "
              f"{'amp 0.1Hz':>9s} {'OpenFAST':>9s}")
        for ours, (mean, ref_mean, std, ref_std, amp, ref_amp) in table.items():
            diff = std / ref_std - 1.0
            summary[f"{name}_{ours}_std"] = round(diff, 4)
            summary[f"{name}_{ours}_mean"] = round(mean / ref_mean - 1.0, 4)
            print(f"{ours:10s} {mean:10.3f} {ref_mean:10.3f} {std:9.4f} {ref_std:9.4f} {100 * diff:+6.1f}% "
                  f"{amp:9.4f} {ref_amp:9.4f}")
    print(json.dumps(summary))
    return summary


if __name__ == "__main__":
    default = HERE.parents[2] / "shared" / "validation" / "openfast"
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else default)
