# jointpnp — set-up and everyday commands. `make run` and `make test` work on a fresh clone.
VENV    ?= .venv
PYTHON  ?= python3
PY      := $(VENV)/bin/python
PIP     := $(PY) -m pip
PNP     := $(VENV)/bin/pnp
STAMP   := $(VENV)/.installed
export PIP_CONSTRAINT := $(CURDIR)/constraints.txt

.PHONY: install run test test-fast lint format perf clean

install: $(STAMP)

$(STAMP): pyproject.toml constraints.txt
	$(PYTHON) -m venv $(VENV)
	$(PIP) install -q -U pip
	$(PIP) install -q "torch==2.13.0+cpu"           # the CPU build first, so nothing pulls a CUDA torch
	$(PIP) install -q -e ".[dev]"
	@$(MAKE) --no-print-directory syslibs
	@$(PY) -c "import open3d, pybullet, ompl, torch, pytorch_kinematics" && touch $(STAMP)

# open3d needs libusb-1.0 from the system.
.PHONY: syslibs
syslibs:
	@if ldconfig -p | grep -q 'libusb-1.0.so.0'; then :; \
	elif [ "$$(id -u)" = "0" ] && command -v apt-get >/dev/null; then \
		echo "installing Debian's libusb-1.0-0 (needed by open3d)"; \
		(apt-get install -y -q libusb-1.0-0 >/dev/null 2>&1 || \
		 (apt-get update -q >/dev/null && apt-get install -y -q libusb-1.0-0 >/dev/null)); \
	else \
		echo "open3d needs libusb-1.0: run 'sudo apt-get install libusb-1.0-0' (Debian/Ubuntu) and re-run make"; exit 1; \
	fi

run: install
	$(PNP) plan scenes/examples/quickstart.yaml --method joint --out results/quickstart

test: install
	$(PY) -m pytest -n 2 --durations=25 tests

test-fast: install
	$(PY) -m pytest -n 2 -m "not slow" tests

lint: install
	$(VENV)/bin/ruff check jointpnp_cli tests benchmarks
	$(VENV)/bin/ruff format --check jointpnp_cli tests benchmarks
	$(VENV)/bin/mypy jointpnp_cli
	$(VENV)/bin/lint-imports

format: install
	$(VENV)/bin/ruff format jointpnp_cli tests benchmarks
	$(VENV)/bin/ruff check --fix jointpnp_cli tests benchmarks

perf: install
	@for f in benchmarks/perf_*.py; do [ -e "$$f" ] || continue; echo "== $$f"; $(PY) $$f || exit 1; done

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache .mypy_cache .ruff_cache
