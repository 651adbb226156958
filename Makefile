# dem2d: the two commands a user needs, plus developer targets. Every target installs missing
# Debian packages first (scripts/install_deps.sh) and builds with CMake into build/.
#   make report   build, run the default validation campaign, write reports/latest/index.html
#   make test     build and run every unit, validation and input test through CTest
#   make campaign CAMPAIGN=NAME [PROFILE=workflow/profiles/slurm]
#                 run the scenes of validation/shear/scenes/NAME through the Snakemake workflow,
#                 into runs/NAME/ (locally on $(JOBS) cores, or on SLURM with the profile)
#   make paper    the paper's case matrix (make campaign CAMPAIGN=paper)
#   make trade-study   the speed/accuracy trade campaign and its report section (after make report)
#   make study    the reproduction study campaign and its scorecard (reports/study/)
#   make test-cluster   the campaign workflow on a throw-away single-node SLURM cluster (root)
#   make acceptance SOLVER=lammps|dem2d   the analytic cases through a solver's adapter: reports/acceptance/SOLVER/
#   make mutants  planted physics defects, dem2d-validate per defect: reports/mutants/ (not in CI)
JOBS ?= $(shell nproc)
BUILD ?= build
CASES ?=
CAMPAIGN ?=
PROFILE ?=
SCENES ?= validation/shear/scenes
# The V&V side's Python steps are modules of one package tree rooted here (validation, reports,
# workflow, tests), run as `python3 -m validation.shear.shear_report ...`; the run-folder reader
# python/dem2d sits beside it. This is where make sets their path (CTest: tests/CMakeLists.txt,
# campaign jobs: workflow/Snakefile; docs/architecture.md, "Outside the solver").
export PYTHONPATH := $(CURDIR):$(CURDIR)/python
# Debian's Python, whose python3-* packages scripts/install_deps.sh installs (jinja2, jsonschema, markdown,
# numpy, vtk): not whichever python3 comes first on PATH
PYTHON := /usr/bin/python3

.PHONY: all deps build report test bench bench-parts bench-lammps acceptance mutants sanitize fuzz clean campaign test-cluster paper paper-report bless trade-study study
FUZZ_SECONDS ?= 60

all: build

deps:
	@bash scripts/install_deps.sh

build: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > /dev/null
	@cmake --build $(BUILD) -j $(JOBS)

# the analytic and cluster cases (dem2d-validate), then the quick shear campaign through the workflow
# and its checks (validation/shear/shear_report.py, run once: the campaign skips its own copy of the
# report, CAMPAIGN_REPORT=no); exits non-zero when any check's verdict is "fail"
# or an invariant is "violated" (reports/report_verdict.py reads the assembled results.json)
report: build
	@mkdir -p reports/latest
	@$(BUILD)/bin/dem2d-validate --out reports/latest $(foreach c,$(CASES),--case $(c)); status=$$?; \
	  if [ -z "$(CASES)" ] || echo "$(CASES)" | grep -q shear; then \
	    for c in quick w0-sweep; do SCENES=$(SCENES) CAMPAIGN_REPORT=no bash workflow/run_campaign.sh $$c --cores $(JOBS) > reports/latest/campaign_$$c.log 2>&1 \
	      || { echo "make report: the $$c campaign failed (reports/latest/campaign_$$c.log)"; status=1; }; done; \
	    $(PYTHON) -m validation.shear.shear_report --runs runs/quick --profile quick --report reports/latest --dem2d $(BUILD)/bin/dem2d \
	      --w0-runs runs/w0-sweep || status=1; \
	  fi; \
	  $(PYTHON) -m reports.make_report reports/latest || status=1; \
	  $(PYTHON) -m reports.report_verdict reports/latest || status=1; exit $$status

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# a campaign's cases only rerun when their scene, the solver binary or their input files changed
campaign: build
	@test -n "$(CAMPAIGN)" || { echo "make campaign: say which, e.g. make campaign CAMPAIGN=quick"; exit 2; }
	@SCENES=$(SCENES) bash workflow/run_campaign.sh $(CAMPAIGN) \
	  $(if $(PROFILE),--profile $(abspath $(PROFILE)),--cores $(JOBS))

# the paper's case matrix (validation/shear/scenes/paper: 46 runs), resumable; see README "Campaigns";
# ends with the campaign's total CPU time and particle-steps (workflow/summarize.py --totals)
paper:
	@$(MAKE) --no-print-directory campaign CAMPAIGN=paper; status=$$?; \
	  $(PYTHON) -m workflow.summarize --totals runs/paper/campaign_summary.json || status=1; exit $$status

# a report of the paper campaign alone (after make paper): reports/paper/index.html, and provenance.csv
# (workflow/provenance_table.py: every case's status, commit, binary and scene hashes, CPU time)
paper-report:
	@mkdir -p reports/paper && rm -f reports/paper/results.json
	@$(PYTHON) -m validation.shear.shear_report --runs runs/paper --profile paper --report reports/paper --dem2d $(BUILD)/bin/dem2d; \
	  status=$$?; $(PYTHON) -m workflow.provenance_table --scenes $(SCENES)/paper --runs runs/paper --out reports/paper/provenance.csv || status=1; \
	  $(PYTHON) -m reports.make_report reports/paper && exit $$status

# accept the current results as the golden regression values (review the report first): the small
# golden scenes (tests/golden/golden.py, CTest label golden) and the quick campaign's metrics
bless: build
	@$(PYTHON) tests/golden/golden.py bless --dem2d $(BUILD)/bin/dem2d
	@if [ -d runs/quick ]; then $(PYTHON) -m validation.shear.golden --bless --runs runs/quick --profile quick; \
	  else echo "bless: no runs/quick (make report first) -- the quick-campaign metrics were not blessed"; fi

# the trade-study campaign (validation/trade/make_trade_scenes.py: paired seed ensembles, about 1.1
# CPU-hours estimated, printed first), then its section "Speed and accuracy" in reports/latest (which
# make report writes first): trade/ensembles.csv, the figures and the presets derived from the
# ensembles. The campaign's exit status is not the verdict: a blow-up at a step above the documented
# range is one of the study's outcomes; trade_report.py's checks decide (exit 3 when one failed, e.g.
# when solver/scene/step_presets.hpp disagrees with the derived presets, which it prints).
trade-study: build
	@test -f reports/latest/results.json || { echo "make trade-study: no reports/latest/results.json: run make report first"; exit 2; }
	@$(PYTHON) -m validation.trade.make_trade_scenes --check
	@$(PYTHON) -m validation.trade.make_trade_scenes --cost
	@SCENES=$(SCENES) bash workflow/run_campaign.sh trade-study --cores $(JOBS) > reports/latest/campaign_trade-study.log 2>&1 \
	  || echo "make trade-study: not every case completed (reports/latest/campaign_trade-study.log); the report says which"; \
	  status=0; $(PYTHON) -m validation.trade.trade_report --runs runs/trade-study --report reports/latest || status=$$?; \
	  $(PYTHON) -m reports.make_report reports/latest && exit $$status

# the reproduction study (validation/study/make_study_scenes.py: about 3.7 CPU-hours, --cost), then its
# scorecard and report reports/study/ (validation/study/study_report.py). The campaign's exit status is
# not the verdict: a case that did not complete is named in the report and its claims are 'not tested'.
study: build
	@$(PYTHON) -m validation.study.make_study_scenes --check
	@SCENES=$(SCENES) bash workflow/run_campaign.sh study $(if $(PROFILE),--profile $(abspath $(PROFILE)),--cores $(JOBS)) \
	  || echo "make study: not every case completed (runs/study/campaign_summary.md); the report says which"
	@$(PYTHON) -m validation.study.study_report --runs runs/study --report reports/study

test-cluster: build
	@bash scripts/install_deps.sh --cluster
	@bash tests/cluster/test_slurm_campaign.sh

bench: build
	@$(BUILD)/bin/dem2d bench --json $(BUILD)/bench.json --write-state $(BUILD)/bench_states

# cost per particle-step of each optional part off vs on (scripts/bench_parts.py; not in CTest: timing)
bench-parts: build
	@$(PYTHON) scripts/bench_parts.py --dem2d $(BUILD)/bin/dem2d --out $(BUILD)/bench_parts

# the bench's disc packing (N = 2700) in dem2d and in LAMMPS (Debian's lmp) with the acceptance adapter's
# mapping, timed in interleaved rounds: both rates and their ratio (validation/acceptance/bench_lammps.py;
# not in CTest: timing). ROUNDS=3 by default.
ROUNDS ?= 3
bench-lammps: build
	@$(PYTHON) -m validation.acceptance.bench_lammps --dem2d $(BUILD)/bin/dem2d --rounds $(ROUNDS) --work $(BUILD)/bench_lammps

# the acceptance cases (validation/acceptance/cases/) through SOLVER's adapter beside dem2d's, into
# reports/acceptance/$(SOLVER)/ (docs/acceptance.md); SOLVER=dem2d also compares every mirrored check with
# dem2d-validate (exit 1 on a difference)
SOLVER ?= lammps
acceptance: build
	@$(PYTHON) -m validation.acceptance.run_acceptance --solver $(SOLVER) --dem2d $(BUILD)/bin/dem2d --out reports/acceptance/$(SOLVER) \
	  --work $(BUILD)/acceptance $(if $(filter dem2d,$(SOLVER)),--compare-validate $(BUILD)/bin/dem2d-validate)

# every planted defect of validation/mutants/mutants.toml built into a copy of the source (build-mutants/,
# kept between runs: only the mutated file is recompiled) and dem2d-validate run per defect: reports/mutants/
mutants: deps
	@$(PYTHON) -m validation.mutants.run_mutants --scratch build-mutants --out reports/mutants --jobs $(JOBS)

sanitize: deps
	@cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDEM2D_SANITIZE=ON > /dev/null
	@cmake --build build-sanitize -j $(JOBS)
	@cd build-sanitize && ctest --output-on-failure -j $(JOBS) -LE "slow|golden"

# libFuzzer (clang) on the scene and disc-state readers, FUZZ_SECONDS each; fails on any finding
fuzz: deps
	@bash tests/fuzz/run_fuzz.sh $(FUZZ_SECONDS)

clean:
	@rm -rf $(BUILD) build-sanitize
