# make simulate  -> set up, build the FMUs, run every scenario, write results/ and plots
# make test      -> set up, build the FMUs, run the test suite
# EXPORTER=auto|builtin|omc selects the Modelica exporter (auto: omc when on PATH).

PYTHON  ?= python3
VENV    := .venv
PY      := $(VENV)/bin/python
EXPORTER ?= auto

.PHONY: all setup fmus simulate test check-modelica bench clean

all: simulate

# the pinned environment, then this checkout as an editable package (pyproject.toml):
# `pyharness ...` and `import pyharness` then work from any folder and from a notebook
$(VENV)/.installed: requirements.txt pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r requirements.txt
	$(PY) -m pip install --quiet --no-deps -e .
	touch $@

setup: $(VENV)/.installed

fmus: setup
	$(VENV)/bin/pyharness fmus --exporter $(EXPORTER)

simulate: fmus
	$(VENV)/bin/pyharness simulate-all --out results --plots

check-modelica: setup
	$(PY) tools/check_modelica.py modelica

test: fmus
	$(PY) -m pytest -q -n auto --dist loadfile

bench: fmus
	$(PY) benchmarks/bench_speed.py
	$(PY) benchmarks/bench_exporter.py

clean:
	rm -rf fmus/*.fmu fmus/.stamps fmus/.build results
