# `make run` and `make test` each build .venv on first use, then run.
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
OUT    ?= results

.PHONY: run test bench reproduce clean

$(VENV)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test]'
	# rosco ships libdiscon.so and the IEA-15-240-RWT OpenFAST model; its declared
	# dependencies (WISDEM, 124 packages) are not needed, so it is installed alone.
	$(PY) -m pip install --quiet --no-deps rosco==2.10.6
	touch $@

run: $(VENV)/.installed
	$(VENV)/bin/fowtsim steady --out $(OUT)/steady
	$(VENV)/bin/fowtsim decay --out $(OUT)/decay
	$(VENV)/bin/fowtsim run examples/platform_jonswap.yaml --out $(OUT)/jonswap
	$(VENV)/bin/fowtsim run examples/fixed_table2/fixed_15mps_RA.yaml examples/fixed_table2/fixed_15mps_HH.yaml --out $(OUT)/fixed
	$(VENV)/bin/fowtsim run examples/floating/table5_regular_12mps_modified.yaml examples/floating/table5_regular_12mps_conventional.yaml --out $(OUT)/floating

test: $(VENV)/.installed
	$(VENV)/bin/lint-imports
	$(PY) -m pyflakes src tests benchmarks examples
	$(PY) -m pytest -q

# every study of the paper and the report (results/reproduce/report.html); resumable
reproduce: $(VENV)/.installed
	$(VENV)/bin/fowtsim reproduce --out $(OUT)/reproduce

bench: $(VENV)/.installed
	$(PY) benchmarks/bench_bemt.py
	$(PY) benchmarks/bench_platform.py
	$(PY) benchmarks/bench_wind.py
	$(PY) benchmarks/bench_fixed.py
	$(PY) benchmarks/bench_floating.py
	$(PY) benchmarks/bench_rosco.py

clean:
	rm -rf $(VENV) $(OUT)
