"""OpenFAST output files (``.outb`` binary, ``.out`` text) as an xarray Dataset, read with
NREL's ``openfast_io``: one variable per channel, with OpenFAST's names and units, on
the ``time`` coordinate."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from fowtsim.io.errors import InputFileError, require_file


def read_openfast_output(path: str | Path) -> xr.Dataset:
    """The channels of an OpenFAST ``.outb`` or ``.out`` file."""
    p = require_file(path, "OpenFAST output file")
    try:
        from openfast_io.FAST_output_reader import FASTOutputFile
    except ImportError:  # pragma: no cover - a dependency of fowtsim
        from fowtsim.errors import DependencyError

        raise DependencyError("reading OpenFAST outputs needs openfast_io: pip install openfast_io") from None
    try:
        out = FASTOutputFile(str(p))
    except Exception as exc:  # openfast_io raises bare exceptions on a bad file
        raise InputFileError(p, f"not a readable OpenFAST output file ({type(exc).__name__}: {exc})") from None
    names = list(out.info["attribute_names"])
    units = list(out.info.get("attribute_units") or [""] * len(names))
    data = np.asarray(out.data, float)
    if data.ndim != 2 or data.shape[1] != len(names) or not names or names[0].lower() != "time":
        raise InputFileError(p, f"expected a Time column and {len(names)} channels, got data of shape {data.shape}")
    variables = {name: (("time",), data[:, k], {"units": units[k].strip("()[]").replace("-", " ")})
                 for k, name in enumerate(names) if k > 0}
    ds = xr.Dataset(variables, coords={"time": ("time", data[:, 0], {"units": "s"})})
    ds.attrs.update(source=str(p), code="OpenFAST")
    return ds
