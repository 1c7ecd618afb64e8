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

# OUT is where generated files go; the quick pipeline (QUICK=1, small meshes) builds into its own
# folder so it never mixes with the full report's figures.
QUICK ?= 0
OUT   ?= .
FIGURES   := $(OUT)/figures
NBBUILD   := $(OUT)/build/notebooks
PDF       := $(if $(filter .,$(OUT)),report/report.pdf,$(OUT)/report.pdf)
NOTEBOOKS := $(sort $(wildcard notebooks/[0-9][0-9]_*.py))
RESULTS   := $(patsubst notebooks/%.py,$(FIGURES)/%/results.json,$(NOTEBOOKS))
LIBSRC    := $(wildcard lib/meshlap/*.py lib/meshlap/*/*.py)
# Per notebook, the lib files it imports (directly or not), written by `meshlap notebook
# --print-deps`: a notebook reruns when what it uses changes, not when the CLI does.
DEPDIR    := $(OUT)/build/deps
DEPS      := $(patsubst notebooks/%.py,$(DEPDIR)/%.mk,$(NOTEBOOKS))
REPORTSRC := $(wildcard report/*.typ report/*.bib report/sections/*.typ)
QUICKFLAG := $(if $(filter 1,$(QUICK)),--quick)
HTMLDIR   := $(OUT)/build/html
PAGES     := $(patsubst notebooks/%.py,$(HTMLDIR)/%.html,$(NOTEBOOKS))
HTMLSTATIC := $(HTMLDIR)/_static/plotly.min.js

.PHONY: help setup system-deps test unit quick-report report html notebooks lint clean
help:
	@echo "make report       run every notebook headless, render figures, build report/report.pdf"
	@echo "make html         the offline HTML edition in build/html/ (open build/html/index.html)"
	@echo "make test         unit tests + the quick pipeline end to end"
	@echo "make unit         the unit tests only"
	@echo "make lab          JupyterLab on notebooks/ (a .py opens as a notebook and saves back)"
	@echo "make setup        create .venv with the pinned versions (the two above do it themselves)"
	@echo "make system-deps  install the Debian packages for offscreen OpenGL (root), or print the apt line"
	@echo "make clean        remove generated figures, build/ and the PDF"

setup: $(STAMP)

# One line of its own; pip's -q keeps the rest to warnings and errors.
$(STAMP): requirements.txt requirements-dev.txt requirements-cluster.txt pyproject.toml
	@echo "setting up $(VENV) with the pinned versions (about a minute, once)"
	@test -x $(PY) || $(PYTHON_SYS) -m venv $(VENV)
	@$(PY) -m pip install -q --upgrade pip
	@$(PY) -m pip install -q -r requirements-dev.txt
	@$(PY) -m pip install -q --no-deps -e .
	@touch $@

# Offscreen OpenGL for pyrender: EGL (Mesa llvmpipe) and, as the fallback, OSMesa. Chromium
# (with its SwiftShader WebGL) for the tests that read the HTML edition as a reader would.
SYSTEM_PACKAGES := libegl1 libegl-mesa0 libgl1-mesa-dri libgl1 libosmesa6 chromium
system-deps:
	@if [ "$$(id -u)" = 0 ]; then \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $(SYSTEM_PACKAGES); \
	else \
	  echo "run as root: apt-get install -y $(SYSTEM_PACKAGES)"; \
	fi

# Two notebooks at a time (JOBS), largest first: 07 (its sweep on both cores) in one slot, the
# others one after another in the other (04 first, which also runs two capped eigs beside its
# cells). Before any of them, alone, notebook 04's eigenbasis (k = 1000, both cores) is computed
# into its cache with the time it took (the report compares that CPU time with eigs'), so the
# time is a quiet machine's; notebook 04 reads it from there. Its other timed calls run on one
# BLAS thread per process, whose CPU time does not grow with the load. Order-only
# prerequisites: they order the runs, never add one. README.md gives the wall time.
JOBS   ?= 2
EIGEN_TIMED := $(OUT)/build/eigenbasis-timed.stamp
$(EIGEN_TIMED): notebooks/04_spectral.py $(LIBSRC) $(STAMP)
	@$(PY) -m meshlap.report.pipeline eigenbasis $< $(QUICKFLAG)
	@mkdir -p $(@D) && touch $@
$(RESULTS): | $(EIGEN_TIMED)
first_of = $(filter $(FIGURES)/$(1)_%/results.json,$(RESULTS))
ORDERED := $(foreach n,07 04 05 06 03 01 02 08,$(call first_of,$(n)))
ORDERED += $(filter-out $(ORDERED),$(RESULTS))

report:
	@$(MAKE) --no-print-directory -j$(JOBS) -Otarget $(PDF)

notebooks:
	@$(MAKE) --no-print-directory -j$(JOBS) -Otarget $(ORDERED)

# One notebook -> figures/NN_name/ (swapped in only when every cell succeeded) and its HTML.
$(FIGURES)/%/results.json: notebooks/%.py $(STAMP)
	@$(PY) -m meshlap notebook $< --figures $(FIGURES) --build $(NBBUILD) $(QUICKFLAG)

$(DEPDIR)/%.mk: notebooks/%.py $(LIBSRC) $(STAMP)
	@mkdir -p $(@D)
	@{ printf '%s:' '$(FIGURES)/$*/results.json'; \
	   $(PY) -m meshlap notebook $< --print-deps | sed 's/^/ /' | tr -d '\n'; echo; } > $@.tmp
	@mv $@.tmp $@

ifeq ($(filter help setup system-deps clean lint unit test,$(MAKECMDGOALS)),)
-include $(DEPS)
endif

# The layout rules (figures inside the text block, labels >= 7 pt, none after the bibliography,
# cited in order and within a page, no "between 38 and 38") are checked on every build: each
# break is printed and fails the build, full or quick (tests/test_pipeline.py checks the quick
# PDF too); the failed PDF is renamed *.layout-failed.pdf, so the next make builds it again.
# LAYOUT_STRICT=0 prints the breaks and keeps the PDF, for a draft.
LAYOUT_STRICT ?= 1
$(PDF): $(ORDERED) $(REPORTSRC) $(STAMP)
	@$(PY) -m meshlap pdf --figures $(FIGURES) --out $@
	@$(PY) -m meshlap.report.layout $@ $(FIGURES) || \
	  { echo "layout: the PDF breaks the rules above"; \
	    if [ "$(LAYOUT_STRICT)" = 1 ]; then mv -f $@ $(basename $@).layout-failed.pdf; \
	      echo "layout: kept as $(basename $@).layout-failed.pdf (LAYOUT_STRICT=0 keeps the PDF)"; \
	      exit 1; fi; }

# The HTML edition: a page per executed notebook, plotly.js and MathJax once in _static/, an
# index linking the pages and the PDF. A page is redone when its notebook reran.
html: $(HTMLDIR)/index.html

$(HTMLSTATIC): lib/meshlap/report/pipeline.py $(STAMP)
	@$(PY) -m meshlap.report.pipeline static $(HTMLDIR)

$(HTMLDIR)/%.html: $(FIGURES)/%/results.json $(HTMLSTATIC)
	@$(PY) -m meshlap.report.pipeline page $(NBBUILD)/$*.out.ipynb $@

$(HTMLDIR)/index.html: $(PAGES) $(PDF)
	@$(PY) -m meshlap.report.pipeline index $(HTMLDIR) $(PAGES) --pdf $(PDF)

# JupyterLab on the notebooks, installed into the venv on first use. jupytext's extension opens
# notebooks/NN_name.py as a notebook and saves it back to the .py (outputs are not kept; the
# pipeline's executed copies are in build/notebooks/). The settings override makes a double click
# open a .py as a notebook. Kernels start in notebooks/, so a hand run writes into figures/ as
# `make report` does; LAB_ARGS passes options on (e.g. LAB_ARGS="--no-browser --port 8890").
.PHONY: lab
LAB_STAMP     := $(VENV)/.lab-installed
LAB_OVERRIDES := $(VENV)/share/jupyter/lab/settings/overrides.json
$(LAB_STAMP): requirements-lab.txt $(STAMP)
	@echo "installing JupyterLab into $(VENV) (once)"
	@$(PY) -m pip install -q -r requirements-lab.txt
	@mkdir -p $(dir $(LAB_OVERRIDES))
	@printf '%s\n' '{"@jupyterlab/docmanager-extension:plugin":' \
	  '  {"defaultViewers": {"python": "Jupytext Notebook"}}}' > $(LAB_OVERRIDES)
	@touch $@
lab: $(LAB_STAMP)
	$(VENV)/bin/jupyter lab --ServerApp.root_dir=$(CURDIR) --LabApp.default_url=/lab/tree/notebooks \
	  $(if $(filter 0,$(shell id -u)),--allow-root) $(LAB_ARGS)

quick-report:
	$(MAKE) --no-print-directory QUICK=1 OUT=build/quick report

# Unit tests, then the quick pipeline end to end and the checks on what it produced. The last
# lines say what was skipped and why (tests/conftest.py), then the counts.
test: $(STAMP)
	@$(PY) -m pytest -q

# Only the unit tests (seconds, not minutes): what to run while editing lib/.
unit: $(STAMP)
	@$(PY) -m pytest -q -m "not pipeline"

lint: $(STAMP)
	$(VENV)/bin/ruff check lib tests bench notebooks

# build/README.md is tracked; everything else under build/ is generated.
CLEAN_BUILD = $(if $(filter .,$(OUT)),$(filter-out build/README.md,$(wildcard build/*)),$(OUT)/build)
clean:
	rm -rf $(CLEAN_BUILD) $(FIGURES)/[0-9]* $(FIGURES)/.[0-9]* $(PDF) $(basename $(PDF)).layout-failed.pdf
