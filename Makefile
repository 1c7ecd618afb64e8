# meshlap: `make report` builds the PDF, `make test` runs the tests. Both make the venv when missing.
SHELL := /bin/bash
.DEFAULT_GOAL := help

PYTHON_SYS ?= python3.11
VENV       := .venv
PY         := $(VENV)/bin/python
STAMP      := $(VENV)/.installed

# The original course meshes, when the shared folder sits beside the checkout (never copied in).
MESHLAP_MESH_DIR ?= $(if $(wildcard ../shared/meshes/SOURCES.md),$(abspath ../shared/meshes))
export MESHLAP_MESH_DIR

.PHONY: help setup system-deps test lint clean
help:
	@echo "make report       run every notebook headless, render figures, build report/report.pdf"
	@echo "make test         unit tests + the quick pipeline end to end"
	@echo "make setup        create .venv with the pinned versions (the two above do it themselves)"
	@echo "make system-deps  install the Debian packages for offscreen OpenGL (root), or print the apt line"
	@echo "make clean        remove generated figures, build/ and the PDF"

setup: $(STAMP)

$(STAMP): requirements.txt requirements-dev.txt pyproject.toml
	test -x $(PY) || $(PYTHON_SYS) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -r requirements-dev.txt
	$(PY) -m pip install -q --no-deps -e .
	touch $@

# Offscreen OpenGL for pyrender: EGL (Mesa llvmpipe) and, as the fallback, OSMesa.
SYSTEM_PACKAGES := libegl1 libegl-mesa0 libgl1-mesa-dri libgl1 libosmesa6
system-deps:
	@if [ "$$(id -u)" = 0 ]; then \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $(SYSTEM_PACKAGES); \
	else \
	  echo "run as root: apt-get install -y $(SYSTEM_PACKAGES)"; \
	fi

test: $(STAMP)
	$(PY) -m pytest -q

lint: $(STAMP)
	$(VENV)/bin/ruff check lib tests bench notebooks

clean:
	rm -rf build figures/[0-9]* report/report.pdf
