# From a fresh clone: `make demo` runs the main job, `make test` runs the suite.
PY      ?= python3
VENV    := .venv
BIN     := $(VENV)/bin
STAMP   := $(VENV)/.installed

.PHONY: demo test lint bench docs clean

$(STAMP): pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q -e '.[dev,fast,bench]'
	touch $(STAMP)

demo: $(STAMP)
	$(BIN)/python -m flexflight.demo --out demo-output

test: $(STAMP)
	$(BIN)/ruff check src tests bench docs/examples
	$(BIN)/mypy
	$(BIN)/lint-imports
	OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 $(BIN)/pytest -n 2

bench: $(STAMP)
	$(BIN)/python bench/realtime.py --write docs/performance.md
	$(BIN)/python bench/flutter_sweep.py --write docs/performance.md
	$(BIN)/python bench/frequency_response.py --write docs/performance.md
	$(BIN)/python bench/output_error.py --write docs/performance.md

docs: $(STAMP)
	OPENBLAS_NUM_THREADS=1 $(BIN)/python docs/examples/build_docs.py

clean:
	rm -rf $(VENV) demo-output .pytest_cache .mypy_cache .ruff_cache
