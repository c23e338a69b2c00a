# The study as a Make pipeline: for each case (size distribution, sigma, Ad) and seed, one run
# directory ROOT/<dist>/sigma<S>/ad<A>/seed<K>/ holding
#   deposit.args -> packing.h5 -> tess.args -> tess.h5 -> local.args -> local.h5 + profiles.csv
# then per study ROOT/fit/{params.csv,laws.csv}, ROOT/mc/<dist>_sigma<S>_ad<A>.{h5,profiles.csv,
# summary.csv} and ROOT/compare/{agreement.csv,report.md,figures}.
#
# Every *.args file holds one stage's options and is rewritten only when they change, so changing
# e.g. TESS_OPTS re-runs tessellate, localstats and what follows, and nothing upstream.
# Every heavy command is prefixed with $(RUN) (empty: local). On a Slurm cluster:
#   make -j64 paper RUN="srun -n1 -c2 --exclusive"
# Any stage can be replaced: DEPOSIT=/path/to/other-deposit, TESSELLATE=..., etc.
# Ad label 'nonadh' means no adhesion (gamma = 0; plotted at Ad = 1e-5 as the paper does).

RUN ?=
DEPOSIT ?= $(BIN)/deposit
TESSELLATE ?= $(BIN)/tessellate
LOCALSTATS ?= $(BIN)/localstats
FITPARAMS ?= $(BIN)/fitparams
GRANOCENTRIC_MC ?= $(BIN)/granocentric-mc
COMPARE ?= $(BIN)/compare
DEPOSIT_OPTS ?=
# Options that do not change a deposit's result (e.g. --threads 1): on its command line, not in
# deposit.args, so changing them re-runs nothing. A checkpoint every 10 minutes lets a long sweep
# survive a killed session.
DEPOSIT_RUN_OPTS ?= --checkpoint-wall 600
# How a packing is stored, not what it is; on the command line too. The study's packings are
# committed by the hundred, so their contacts' forces and overlaps are kept as float32 (positions
# and radii stay double; docs/formats.md).
PACKING_STORE_OPTS ?= --contact-precision single
TESS_OPTS ?=
LOCAL_OPTS ?=
FIT_OPTS ?=
MC_OPTS ?=
# The model variant run beside the paper's in every study: the measured ingredients (--measured,
# always) and these options; the default is our occlusion geometry (docs/model.md).
VARIANT_OPTS ?= --redistribute occlusion
COMPARE_OPTS ?=
STUDY_ARGS := scripts/study_args.sh

# --- per-run stages (pattern rules; the stem is ROOT/<dist>/sigma<S>/ad<A>/seed<K>) --------------
%/deposit.args: FORCE
	@$(STUDY_ARGS) deposit $* '$(STUDY_N)' '$(STUDY_DEPOSIT_OPTS) $(DEPOSIT_OPTS)' '$(STUDY_PAIRS)' | $(UPDATE) $@
%/tess.args: FORCE
	@echo '$(TESS_OPTS)' | $(UPDATE) $@
%/local.args: FORCE
	@echo '$(STUDY_LOCAL_OPTS) $(LOCAL_OPTS)' | $(UPDATE) $@

# Our own stage binaries are order-only prerequisites: a parallel make links a rebuilt one before
# any run starts with it (a run once met a half-written binary: "Permission denied"), and a new
# binary re-runs nothing (hours of deposits); a binary given from elsewhere is used as it is.
STAGE_BINARY = $(filter $(BIN)/%,$(1))
# The group stages (fits, model runs, compare) depend on our own binary's code stamp instead
# (Makefile, $(BUILD)/stamps/): a tool whose code changed re-makes them, a relink for a new
# commit's version string does not; a binary given from elsewhere is a prerequisite as it is.
STAGE_CODE = $(patsubst $(BIN)/%,$(BUILD)/stamps/%,$(1))
# The local.h5 of one case among a study's LOCALS ($(2)); the case as the model runs name it, its
# directories joined by _ (gaussian_sigma0.4_ad12). Stripped: the list, written to the case's
# .inputs, must not change with the number of other runs.
case_locals = $(strip $(foreach l,$(2),$(if $(findstring /$(subst _,/,$(1))/seed,$(l)),$(l))))
# A deposit interrupted (Ctrl-C, a session's end: SIGTERM) leaves packing.h5.ckpt.h5; the next make
# continues it bit for bit when it is newer than deposit.args (else it is stale and starts over).
%/packing.h5: %/deposit.args | $(call STAGE_BINARY,$(DEPOSIT))
	@if [ -s $@.ckpt.h5 ] && [ $@.ckpt.h5 -nt $< ]; then echo "$@: continuing its checkpoint"; \
	  set -x; $(RUN) $(DEPOSIT) --resume $@.ckpt.h5 $(DEPOSIT_RUN_OPTS) $(PACKING_STORE_OPTS) --quiet -o $@; \
	else set -x; $(RUN) $(DEPOSIT) $$(cat $<) $(DEPOSIT_RUN_OPTS) $(PACKING_STORE_OPTS) --quiet -o $@; fi
%/tess.h5: %/packing.h5 %/tess.args | $(call STAGE_BINARY,$(TESSELLATE))
	$(RUN) $(TESSELLATE) $< $$(cat $*/tess.args) -o $@
%/local.h5 %/profiles.csv: %/packing.h5 %/tess.h5 %/local.args | $(call STAGE_BINARY,$(LOCALSTATS))
	$(RUN) $(LOCALSTATS) $*/packing.h5 $*/tess.h5 $$(cat $*/local.args) -o $*/local.h5 --profiles $*/profiles.csv

# --- a study: $(call study,ROOT,DISTS,SIGMAS,ADS,SEEDS,N,MC_CELLS[,DEPOSIT_OPTS[,LOCAL_OPTS[,LEFT_OUT[,PAIRS]]]]) -------------
# LEFT_OUT: cases of the product DISTS x SIGMAS x ADS not to run (e.g. gaussian/sigma0.3/ad2.4).
# PAIRS: r_p0 (and U0) per Ad, "A=R0[:U0] ..." (scripts/study_args.sh); an Ad not listed keeps
# deposit's default r_p0 = 10 um.
# sigma 0 is monodisperse whatever the distribution, so it is run once, as 'mono'.
define study_cases
$(sort $(foreach d,$(2),$(foreach s,$(3),$(foreach a,$(4),$(if $(filter 0,$(s)),mono,$(d))/sigma$(s)/ad$(a)))))
endef
define study
$(1)_CASES := $(filter-out $(10),$(call study_cases,$(1),$(2),$(3),$(4)))
$(1)_RUNS := $$(foreach c,$$($(1)_CASES),$$(foreach k,$(5),$(1)/$$(c)/seed$$(k)))
$(1)_ALL_RUNS := $$($(1)_RUNS)
# FINISHED_ONLY=1: the group stages (fits, model, compare) over the runs whose packing exists, and
# no new deposit: the report of a sweep that is still running.
ifneq ($$(FINISHED_ONLY),)
$(1)_RUNS := $$(foreach r,$$($(1)_RUNS),$$(if $$(wildcard $$(r)/packing.h5),$$(r)))
$(1)_CASES := $$(sort $$(foreach r,$$($(1)_RUNS),$$(patsubst $(1)/%/,%,$$(dir $$(r)))))
endif
$(1)_LOCALS := $$(addsuffix /local.h5,$$($(1)_RUNS))
$(1)_MC := $$(foreach c,$$($(1)_CASES),$(1)/mc/$$(subst /,_,$$(c)).summary.csv)
# The model variant with measured ingredients beside the paper's (granocentric-mc --measured).
$(1)_VARIANT := $$(patsubst %.summary.csv,%.measured.h5,$$($(1)_MC))
# The paper's model at the paper's own values (granocentric-mc --paper-values), for the cases at the
# Ad it gives them for: 12 and non-adhesive.
$(1)_PAPER := $$(foreach c,$$(filter %/ad12 %/adnonadh,$$($(1)_CASES)),$(1)/mc/$$(subst /,_,$$(c)).paper.h5)
$(1)_GAPS := $$(foreach c,$$($(1)_CASES),$(1)/fit/gaps/$$(subst /,_,$$(c)).csv)
$(1)_CASE_FITS := $$(foreach c,$$($(1)_CASES),$(1)/fit/cases/$$(subst /,_,$$(c)).csv)
# Keep every per-run file (they are intermediate to Make's pattern chains, not temporary).
.SECONDARY: $$(foreach r,$$($(1)_RUNS),$$(addprefix $$(r)/,deposit.args packing.h5 tess.args tess.h5 local.args profiles.csv))
.SECONDARY: $$($(1)_CASE_FITS) $$($(1)_CASE_FITS:.csv=.inputs) $$($(1)_GAPS)
$(1)/%: STUDY_N := $(6)
$(1)/%: STUDY_MC_CELLS := $(7)
$(1)/%: STUDY_DEPOSIT_OPTS := $(8)
$(1)/%: STUDY_LOCAL_OPTS := $(9)
$(1)/%: STUDY_PAIRS := $(11)

# The laws in Ad (a + b exp(c x), three coefficients) need three Ad values; a study with fewer
# fits the per-case parameters only.
$(1)_LAWS := $$(if $$(word 3,$$(sort $$(foreach c,$$($(1)_CASES),$$(notdir $$(c))))),$(1)/fit/laws.csv)
# Two fits of the same runs: the study's (params.csv and the laws in Ad, for the report) and one
# per case (the same row, and the case's gap histogram), from which that case's model runs start,
# so that a new run re-makes its own case's model runs only. Each fit's list of inputs is a file
# (*.inputs), so a run that leaves the list (FINISHED_ONLY) re-makes the fit too. A fitparams whose
# code changed re-makes the fits, a granocentric-mc the model runs (about half a minute each at
# 10^7 cells), a compare the report; no deposit, tessellation or statistics (hours) is re-made for
# a new binary.
$(1)/fit/params.csv $$($(1)_LAWS) &: $$($(1)_LOCALS) $(1)/fit/fit.inputs $(1)/fit/fit.args $$(call STAGE_CODE,$$(FITPARAMS))
	@mkdir -p $(1)/fit
	$$(RUN) $$(FITPARAMS) $$($(1)_LOCALS) $$$$(cat $(1)/fit/fit.args) -o $(1)/fit/params.csv $$(addprefix --laws ,$$($(1)_LAWS))
$(1)/fit/cases/%.csv $(1)/fit/gaps/%.csv: $$$$(call case_locals,$$$$*,$$$$($(1)_LOCALS)) $(1)/fit/cases/%.inputs $(1)/fit/fit.args $$(call STAGE_CODE,$$(FITPARAMS))
	@mkdir -p $(1)/fit/cases $(1)/fit/gaps
	$$(RUN) $$(FITPARAMS) $$(filter %/local.h5,$$^) $$$$(cat $(1)/fit/fit.args) -o $(1)/fit/cases/$$*.csv --gap-histograms $(1)/fit/gaps
	@[ -f $(1)/fit/gaps/$$*.csv ] || { echo "study: fitparams wrote no $(1)/fit/gaps/$$*.csv: write the study's sigma and Ad as fitparams prints numbers (0.1, not 0.10)" >&2; exit 1; }
$(1)/fit/fit.inputs: FORCE
	@echo '$$($(1)_LOCALS)' | $$(UPDATE_KEEP) $$@
$(1)/fit/cases/%.inputs: FORCE
	@echo '$$(call case_locals,$$*,$$($(1)_LOCALS))' | $$(UPDATE_KEEP) $$@
$(1)/fit/fit.args: FORCE
	@echo '$$(FIT_OPTS)' | $$(UPDATE_KEEP) $$@
$(1)/mc/mc.args: FORCE
	@echo '$$(STUDY_MC_CELLS) $$(MC_OPTS)' | $$(UPDATE_KEEP) $$@
$(1)/mc/%.summary.csv $(1)/mc/%.h5 $(1)/mc/%.profiles.csv: $(1)/fit/cases/%.csv $(1)/mc/mc.args $$(call STAGE_CODE,$$(GRANOCENTRIC_MC))
	$$(RUN) $$(GRANOCENTRIC_MC) $$$$($$(STUDY_ARGS) mc $$* '' '') --params $(1)/fit/cases/$$*.csv --cells $$$$(cat $(1)/mc/mc.args) -o $(1)/mc/$$*.h5 --profiles $(1)/mc/$$*.profiles.csv --summary $(1)/mc/$$*.summary.csv
# The variant: the case's row with its measured ingredients and its own gap histogram (written
# with the case's fit), and VARIANT_OPTS.
$(1)/mc/variant.args: FORCE
	@echo '$$(VARIANT_OPTS)' | $$(UPDATE_KEEP) $$@
$(1)/mc/%.measured.h5 $(1)/mc/%.measured.summary.csv $(1)/mc/%.measured.profiles.csv &: $(1)/fit/cases/%.csv $(1)/fit/gaps/%.csv $(1)/mc/mc.args $(1)/mc/variant.args $$(call STAGE_CODE,$$(GRANOCENTRIC_MC))
	$$(RUN) $$(GRANOCENTRIC_MC) $$$$($$(STUDY_ARGS) mc $$* '' '') --params $(1)/fit/cases/$$*.csv --measured --gap hist:$(1)/fit/gaps/$$*.csv --cells $$$$(cat $(1)/mc/mc.args) $$$$(cat $(1)/mc/variant.args) -o $(1)/mc/$$*.measured.h5 --profiles $(1)/mc/$$*.measured.profiles.csv --summary $(1)/mc/$$*.measured.summary.csv
$(1)/mc/%.paper.h5 $(1)/mc/%.paper.summary.csv $(1)/mc/%.paper.profiles.csv &: $(1)/fit/cases/%.csv $(1)/mc/mc.args $$(call STAGE_CODE,$$(GRANOCENTRIC_MC))
	$$(RUN) $$(GRANOCENTRIC_MC) $$$$($$(STUDY_ARGS) mc $$* '' '') --params $(1)/fit/cases/$$*.csv --paper-values --cells $$$$(cat $(1)/mc/mc.args) -o $(1)/mc/$$*.paper.h5 --profiles $(1)/mc/$$*.paper.profiles.csv --summary $(1)/mc/$$*.paper.summary.csv
$(1)/compare/compare.args: FORCE
	@echo '$$(COMPARE_OPTS)' | $$(UPDATE_KEEP) $$@
# The report, its figures, agreement.csv and the claims table (claims.csv) are made together; a new
# compare re-makes them (the claims are computed by it).
$(1)/compare/report.md: $$($(1)_MC) $$($(1)_VARIANT) $$($(1)_PAPER) $(1)/fit/params.csv $(1)/compare/compare.args $$(call STAGE_CODE,$$(COMPARE))
	@mkdir -p $(1)/compare
	$$(COMPARE) --dem $$($(1)_LOCALS) --model $$(patsubst %.summary.csv,%.h5,$$($(1)_MC)) --variant $$($(1)_VARIANT) $$(if $$($(1)_PAPER),--paper-values $$($(1)_PAPER)) --params $(1)/fit/params.csv $$(addprefix --laws ,$$($(1)_LAWS)) --packing $$(firstword $$($(1)_RUNS))/packing.h5 $$$$(cat $(1)/compare/compare.args) -o $(1)/compare/agreement.csv --figures $(1)/compare --claims $(1)/compare/claims.csv --report $$@
endef

# --- the paper's study and a reduced one --------------------------------------------------------------
PAPER_ROOT ?= runs
PAPER_DISTS ?= gaussian lognormal
PAPER_SIGMAS ?= 0 0.1 0.2 0.3 0.4
PAPER_ADS ?= 12 2.4 0.48 0.015 nonadh
PAPER_SEEDS ?= 1 2 3
PAPER_N ?= 5000
PAPER_MC_CELLS ?= 10000000
# (r_p0, U0) per Ad inside the paper's Table 1 (r_p0 2-100 um, U0 0.5-2 m/s): Ad = 12, 2.4, 0.48 are
# U0 = 0.5 m/s with r_p0 = 2, 10, 50 um and Ad = 0.015 is 100 um at 2 m/s, the only reading in
# which the paper's Ad values are Table 1's corners (docs/deposit.md, "Ad alone does not set the
# packing"); the non-adhesive case uses Ad = 0.015's pair. Radii truncated at r > 0.25 r_p0 so the
# smallest pair does not set a vanishing step. Expected cost in docs/pipelines.md.
PAPER_PAIRS ?= 12=2e-6 2.4=10e-6 0.48=50e-6 0.015=100e-6 nonadh=100e-6:2
PAPER_DEPOSIT_OPTS ?= --r-min 0.25 --feed-fraction 0.02
$(eval $(call study,$(PAPER_ROOT),$(PAPER_DISTS),$(PAPER_SIGMAS),$(PAPER_ADS),$(PAPER_SEEDS),$(PAPER_N),$(PAPER_MC_CELLS),$(PAPER_DEPOSIT_OPTS),,,$(PAPER_PAIRS)))

# The reduced study (docs/paper-small/ holds the report of one run): 8 cases of N = 1000 at
# r_p0 = 10 um, one seed, in about half an hour on 2 cores. Its deposits trade accuracy for time,
# and say so in their /parameters: radii truncated at r > 0.25 r_p0, a dense feed (at Ad = 12 it
# makes the packing a third denser than the dilute feed: docs/deposit.md, the feed rate), a 5 ns step
# (T_R/13 of the smallest pair, inside the stability bound; the default accuracy criterion is ~20x
# smaller) and a limit of 4 ms simulated (fill 1.2-2.7 ms, then relaxation; at_rest=false when the
# limit stops a run, which is reproducible, unlike a wall-clock limit).
SMALL_ROOT ?= runs-small
SMALL_DISTS ?= gaussian lognormal
SMALL_SIGMAS ?= 0.2 0.4
SMALL_ADS ?= 12 2.4
SMALL_SEEDS ?= 1
SMALL_N ?= 1000
SMALL_MC_CELLS ?= 1000000
SMALL_DEPOSIT_OPTS ?= --r-min 0.25 --feed-fraction 0.2 --dt 5e-9 --max-time 0.004 --threads 1
$(eval $(call study,$(SMALL_ROOT),$(SMALL_DISTS),$(SMALL_SIGMAS),$(SMALL_ADS),$(SMALL_SEEDS),$(SMALL_N),$(SMALL_MC_CELLS),$(SMALL_DEPOSIT_OPTS)))
# Its deposits stop at the time limit, not at rest: fitparams and compare use them only when told
# (--allow-unfinished), and mark their outputs so.
$(SMALL_ROOT)/%: FIT_OPTS := --allow-unfinished $(FIT_OPTS)
$(SMALL_ROOT)/%: COMPARE_OPTS := --allow-unfinished $(COMPARE_OPTS)

.PHONY: paper paper-small paper-runs paper-subset paper-status paper-small-runs reproduction
paper: tools $(PAPER_ROOT)/compare/report.md
	@echo "report: $(PAPER_ROOT)/compare/report.md"
# docs/reproduction/: the paper study's report over the runs finished so far (all of them once the
# sweep is done), its figures and tables, and the list of the runs that remain.
REPRODUCTION ?= docs/reproduction
reproduction: tools
	$(MAKE) paper FINISHED_ONLY=1
	@scripts/publish_report.sh $(PAPER_ROOT) $(REPRODUCTION) $(filter-out $(patsubst %/packing.h5,%,$(wildcard $(addsuffix /packing.h5,$($(PAPER_ROOT)_ALL_RUNS)))),$($(PAPER_ROOT)_ALL_RUNS))
paper-small: tools $(SMALL_ROOT)/compare/report.md
	@echo "report: $(SMALL_ROOT)/compare/report.md"
# Only the DEM runs and their local statistics (useful on a cluster before the group stages).
paper-runs: tools $($(PAPER_ROOT)_LOCALS)
# The runs every figure needs, to make first when the whole sweep cannot finish: sigma = 0.4 of
# both distributions at every Ad (Fig. 5, 6, 7), then every other sigma at Ad = 12 and
# non-adhesive (Fig. 2, 3), seed by seed, so that each finished seed completes a set. Make starts
# prerequisites in this order.
PAPER_SUBSET_SIGMA ?= 0.4
PAPER_SUBSET_ADS ?= 12 nonadh
PAPER_SUBSET_CASES := $(call study_cases,$(PAPER_ROOT),$(PAPER_DISTS),$(PAPER_SUBSET_SIGMA),$(PAPER_ADS)) \
                      $(call study_cases,$(PAPER_ROOT),$(PAPER_DISTS),$(filter-out $(PAPER_SUBSET_SIGMA),$(PAPER_SIGMAS)),$(PAPER_SUBSET_ADS))
PAPER_SUBSET_RUNS := $(foreach k,$(PAPER_SEEDS),$(foreach c,$(PAPER_SUBSET_CASES),$(PAPER_ROOT)/$(c)/seed$(k)))
paper-subset: tools $(addsuffix /local.h5,$(PAPER_SUBSET_RUNS))
# How far the sweep is (reads the run directories only; safe while it runs).
paper-status:
	@scripts/study_status.sh "$(PAPER_ROOT), every case" $($(PAPER_ROOT)_ALL_RUNS)
	@scripts/study_status.sh --list "$(PAPER_ROOT), the subset every figure needs" $(PAPER_SUBSET_RUNS)
paper-small-runs: tools $($(SMALL_ROOT)_LOCALS)

# A tiny study for the pipeline tests (tests/tools/pipeline.sh, tests/tools/slurm.sh).
TINY_ROOT ?= out/tiny-study
TINY_DISTS ?= gaussian
TINY_SIGMAS ?= 0.3
TINY_ADS ?= 12 2.4 0.48
TINY_SEEDS ?= 1
TINY_N ?= 60
TINY_MC_CELLS ?= 20000
# Small, fast grains under strong gravity and a step limit: the tiny study tests the pipeline's
# mechanics in seconds, not the physics (tests/deposit and tests/tools/deposit.sh do that).
TINY_DEPOSIT_OPTS ?= --footprint 8 --r0 2e-6 --feed-fraction 0.4 --insertion-gap 2 --gravity 1000 --check-every 500 --max-steps 150000 --threads 1 --bulk-margin 1
TINY_LOCAL_OPTS ?= --margin 1
$(eval $(call study,$(TINY_ROOT),$(TINY_DISTS),$(TINY_SIGMAS),$(TINY_ADS),$(TINY_SEEDS),$(TINY_N),$(TINY_MC_CELLS),$(TINY_DEPOSIT_OPTS),$(TINY_LOCAL_OPTS)))
# Its deposits stop at --max-steps, not at rest: a pipeline check, marked so by fitparams and compare.
$(TINY_ROOT)/%: FIT_OPTS := --allow-unfinished $(FIT_OPTS)
$(TINY_ROOT)/%: COMPARE_OPTS := --allow-unfinished $(COMPARE_OPTS)
.PHONY: tiny-study
tiny-study: tools $(TINY_ROOT)/compare/report.md
