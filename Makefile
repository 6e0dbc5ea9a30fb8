# hitmem: `make demo` runs a small default job, `make test` the test suite. Both install what they need.
VENV ?= .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
OUT ?= demo
BENCH ?= runs/bench
TEST_WORKERS ?= 2

.PHONY: setup test demo bench lint clean

setup: $(STAMP)

$(STAMP): pyproject.toml scripts/setup.sh
	bash scripts/setup.sh $(VENV)
	touch $(STAMP)

test: setup  # TEST_WORKERS test processes (pytest-xdist); 0 runs them in this process
	$(PY) -m pytest $(if $(filter 0,$(TEST_WORKERS)),,-n $(TEST_WORKERS) --dist worksteal)

demo: setup
	$(VENV)/bin/hitmem scenes render kitchen_1 --out $(OUT)/kitchen_1
	$(VENV)/bin/hitmem run --method expert --tasks smoke --out $(OUT)/expert --overwrite
	$(VENV)/bin/hitmem run --method hitmem --tasks smoke --out $(OUT)/hitmem --overwrite

bench: setup  # every figure of BENCHMARKS.md, in one run (about 35 minutes on 2 cores)
	mkdir -p $(BENCH)
	$(PY) benchmarks/bench_sim.py --json $(BENCH)/sim.json
	$(PY) benchmarks/bench_run.py --methods hitmem --tasks houses --no-speedup --workers 2 --json $(BENCH)/houses.json
	$(PY) benchmarks/bench_scale.py --sizes-from $(BENCH)/houses.json --json $(BENCH)/scale.json
	@echo "--- perception + memory per frame during pre-exploration (kitchen_1, default noise)"
	$(VENV)/bin/hitmem explore kitchen_1 --noise default
	$(PY) benchmarks/bench_explore.py --json $(BENCH)/explore.json
	$(PY) benchmarks/bench_run.py --workers 2 --json $(BENCH)/run.json
	$(PY) benchmarks/report.py $(BENCH) --out BENCHMARKS.md

lint: setup
	$(VENV)/bin/ruff check hitmem_cli tests benchmarks

clean:
	rm -rf $(VENV) $(OUT) .pytest_cache
