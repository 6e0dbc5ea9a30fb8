# hitmem: `make demo` runs a small default job, `make test` the test suite. Both install what they need.
VENV ?= .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
OUT ?= demo

.PHONY: setup test demo bench lint clean

setup: $(STAMP)

$(STAMP): pyproject.toml scripts/setup.sh
	bash scripts/setup.sh $(VENV)
	touch $(STAMP)

test: setup
	$(PY) -m pytest

demo: setup
	$(VENV)/bin/hitmem scenes render kitchen_1 --out $(OUT)/kitchen_1
	$(VENV)/bin/hitmem run --method expert --tasks smoke --out $(OUT)/expert --overwrite
	$(VENV)/bin/hitmem run --method hitmem --tasks smoke --out $(OUT)/hitmem --overwrite

bench: setup
	$(PY) benchmarks/bench_sim.py
	@echo "--- perception + memory per frame during pre-exploration (kitchen_1, default noise)"
	$(VENV)/bin/hitmem explore kitchen_1 --noise default
	@echo "--- memory update cost with 50 / 200 / 1000 nodes in memory (synthetic frames of 10 detections)"
	$(PY) -m pytest -q -s -p no:cacheprovider tests/test_memory.py -k "update_cost or update_timing" | grep "\[memory\]"
	@echo "--- full run: HitMem on the 60 Dyna tasks, 1 seed, 2 workers"
	$(PY) benchmarks/bench_run.py --workers 2

lint: setup
	$(VENV)/bin/ruff check hitmem_cli tests benchmarks

clean:
	rm -rf $(VENV) $(OUT) .pytest_cache
