# nhgen: model spec -> derive -> emit -> generated/ -> runtime -> scenarios.
# Every target creates .venv and installs what it needs on first use.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed-stamp
SCENARIO ?= scenarios/paper000/fig5.toml
export PYTHONHASHSEED := 0
export MPLBACKEND := Agg

.PHONY: all derive check-generated test test-all mutation sim report bench lint fmt clean

all: sim

$(STAMP): pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -e '.[dev]'
	touch $@

## derive: regenerate generated/ for models whose inputs changed or whose files were edited by
## hand (content hashes, runtime/package/integrity.py; MODELS=DIR: also the model files of a folder
## outside the repo, into generated/ as well), then build their C kernels (runtime/package/cbuild.py;
## skipped when up to date; fails with the compiler's first error when a build fails, NumPy
## fallback with a notice when there is no compiler)
derive: $(STAMP)
	$(BIN)/python -m derive
	$(if $(MODELS),$(BIN)/python -m derive --models $(MODELS))
	$(BIN)/python -m runtime.package.cbuild

## check-generated: regenerate into a scratch folder, fail on any difference
check-generated: $(STAMP)
	$(BIN)/python -m derive --check

## test: the test suite without slow tests
test: $(STAMP)
	$(BIN)/python -m pytest -m "not slow"

test-all: $(STAMP)
	$(BIN)/python -m pytest

## mutation: apply each small mutation of tests/mutation.py in a scratch copy under /tmp and
## run the tests relevant to it; lists the survivors (~30-60 min; MUTATIONS=id,id for a few)
mutation: $(STAMP)
	$(BIN)/python tests/mutation.py $(if $(MUTATIONS),--only $(MUTATIONS))

## sim: the main job: derive if needed, then run SCENARIO with its figures (out/<scenario>/)
sim: derive
	$(BIN)/python -m runtime.sim $(SCENARIO)

## report: PDF of every generated/*/equations.tex (needs pdflatex), imported robots (make
## derive MODELS=DIR) included; run twice for the cross-references, then fail on any overfull
## box wider than 5 pt or any scaled formula, and on what derive/emit/texlint.py finds (a
## text-style fraction in a matrix, an ASCII formula, a multi-letter symbol set as a product,
## a word-length symbol in math, a scaled row, two number formats, a page budget exceeded)
REPORT_CHECK = awk '/^Overfull \\hbox/ { w = $$3; gsub(/[(pt]/, "", w); if (w + 0 > 5) { print FILENAME ": " $$0; bad = 1 } } END { exit bad }'
report: derive
	@command -v pdflatex >/dev/null || { echo "pdflatex not found: install it with" \
	  "'apt-get install texlive-latex-base texlive-latex-recommended' (Debian/Ubuntu)"; exit 1; }
	@mkdir -p out/report
	@for tex in generated/*/equations.tex; do \
	  m=$$(basename $$(dirname $$tex)); \
	  pdflatex -interaction=nonstopmode -halt-on-error -output-directory out/report \
	    -jobname $$m $$tex >out/report/$$m.log 2>&1 || { tail -30 out/report/$$m.log; exit 1; }; \
	  pdflatex -interaction=nonstopmode -halt-on-error -output-directory out/report \
	    -jobname $$m $$tex >out/report/$$m.log 2>&1 || { tail -30 out/report/$$m.log; exit 1; }; \
	  $(REPORT_CHECK) out/report/$$m.log || exit 1; \
	  ! grep -nE '\\(resizebox|scalebox|fitline)' $$tex || { echo "$$tex: scaled formula"; exit 1; }; \
	  $(BIN)/python -m derive.emit.texlint --pages out/report/$$m.log $$tex || exit 1; \
	  echo "out/report/$$m.pdf"; \
	done

## bench: speed of kernels, derivation and scenarios against the peers (out/bench/)
BENCH_STAMP := $(VENV)/.bench-stamp
$(BENCH_STAMP): $(STAMP) pyproject.toml
	@mkdir -p out/bench
	@$(BIN)/python -m pip install -q -e '.[bench]' >out/bench/install.log 2>&1 || \
	  for p in $$($(BIN)/python -c "import tomllib; print(' '.join(tomllib.load(open( \
	      'pyproject.toml', 'rb'))['project']['optional-dependencies']['bench']))"); do \
	    $(BIN)/python -m pip install -q "$$p" >>out/bench/install.log 2>&1 || \
	      echo "bench: $$p did not install (out/bench/install.log); reported as unavailable"; \
	  done
	touch $@

bench: derive $(BENCH_STAMP)
	$(BIN)/python -m bench

lint: $(STAMP)
	$(BIN)/python -m ruff check derive runtime tests

fmt: $(STAMP)
	$(BIN)/python -m ruff format derive runtime tests

clean:
	rm -rf out build *.egg-info generated/*/_ckernels*
