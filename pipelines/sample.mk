# make sample: runs every stage that exists on data/sample and writes out/sample/report.md.
# Each stage is a target added to SAMPLE_STAGES (one block per tool, below).
SAMPLE_OUT := out/sample
SAMPLE_STAGES := sample-convert


.PHONY: sample $(SAMPLE_STAGES)
sample: tools
	@mkdir -p $(SAMPLE_OUT)
	@$(MAKE) --no-print-directory $(SAMPLE_STAGES)
	@scripts/sample_report.sh $(SAMPLE_OUT) > $(SAMPLE_OUT)/report.md.tmp && mv $(SAMPLE_OUT)/report.md.tmp $(SAMPLE_OUT)/report.md
	@echo "sample report: $(SAMPLE_OUT)/report.md"
	@! grep -q '\*\*FAIL\*\*' $(SAMPLE_OUT)/report.md || { echo "make sample: a check FAILED (see the report's Checks)" >&2; exit 1; }

# --- convert: import the lattice, export it for OVITO and LAMMPS -----------------------------------
sample-convert: $(SAMPLE_OUT)/fcc_lattice.h5 $(SAMPLE_OUT)/fcc_lattice.xyz $(SAMPLE_OUT)/fcc_lattice.dump
$(SAMPLE_OUT)/fcc_lattice.h5: data/sample/fcc_lattice.xyzr $(BIN)/convert
	@mkdir -p $(@D)
	$(BIN)/convert $< -o $@
$(SAMPLE_OUT)/fcc_lattice.xyz: $(SAMPLE_OUT)/fcc_lattice.h5
	$(BIN)/convert $< -o $@
$(SAMPLE_OUT)/fcc_lattice.dump: $(SAMPLE_OUT)/fcc_lattice.h5
	$(BIN)/convert $< --to lammps-dump -o $@

# --- granocentric-mc: the paper's two published parameter sets, lognormal sigma = 0.4 ------------
SAMPLE_STAGES += sample-model
SAMPLE_MC_CELLS ?= 300000
sample-model: $(SAMPLE_OUT)/mc_profiles.png
$(SAMPLE_OUT)/mc_%.h5 $(SAMPLE_OUT)/mc_%_profiles.csv $(SAMPLE_OUT)/mc_%.summary.csv: $(BIN)/granocentric-mc
	@mkdir -p $(@D)
	$(BIN)/granocentric-mc --preset $* --distribution lognormal --sigma 0.4 --cells $(SAMPLE_MC_CELLS) --seed 1 --quiet \
	  -o $(SAMPLE_OUT)/mc_$*.h5 --profiles $(SAMPLE_OUT)/mc_$*_profiles.csv --summary $(SAMPLE_OUT)/mc_$*.summary.csv
$(SAMPLE_OUT)/mc_profiles.png: $(SAMPLE_OUT)/mc_ad12_profiles.csv $(SAMPLE_OUT)/mc_non-adhesive_profiles.csv pipelines/plot_mc_profiles.gp
	gnuplot -e "ad12='$(word 1,$^)'; nonadh='$(word 2,$^)'; out='$@.tmp'" pipelines/plot_mc_profiles.gp && mv $@.tmp $@

# --- tessellate: exact navigation map of the lattice (clipped at the box top) and its summary -------
SAMPLE_STAGES += sample-tessellate
sample-tessellate: $(SAMPLE_OUT)/fcc_tess.h5 $(SAMPLE_OUT)/tessellate.summary.csv
$(SAMPLE_OUT)/fcc_tess.h5 $(SAMPLE_OUT)/fcc_cells.csv &: $(SAMPLE_OUT)/fcc_lattice.h5 $(BIN)/tessellate
	$(BIN)/tessellate $< -o $(SAMPLE_OUT)/fcc_tess.h5 --top-clip $$(grep -o 'Lz=[^ ]*' data/sample/fcc_lattice.xyzr | cut -d= -f2) --cells-csv $(SAMPLE_OUT)/fcc_cells.csv
$(SAMPLE_OUT)/tessellate.summary.csv: $(SAMPLE_OUT)/fcc_cells.csv
	awk -F, '/^#/ || /^id/ {next} {n++; v += $$2; p += $$3; nb += $$4; if ($$5 == 0) inner++} \
	  END {print "cells,interior_cells,mean_volume_m3,mean_phi_local,mean_n_neighbours"; printf "%d,%d,%.10g,%.10g,%.4f\n", n, inner, v/n, p/n, nb/n}' $< > $@

# --- localstats: local statistics of the lattice's interior cells (fitparams needs deposited runs) --
SAMPLE_STAGES += sample-localstats
sample-localstats: $(SAMPLE_OUT)/fcc_local.h5
$(SAMPLE_OUT)/fcc_local.h5 $(SAMPLE_OUT)/fcc_profiles.csv &: $(SAMPLE_OUT)/fcc_lattice.h5 $(SAMPLE_OUT)/fcc_tess.h5 $(BIN)/localstats
	$(BIN)/localstats $(SAMPLE_OUT)/fcc_lattice.h5 $(SAMPLE_OUT)/fcc_tess.h5 -o $(SAMPLE_OUT)/fcc_local.h5 --margin 0 --profiles $(SAMPLE_OUT)/fcc_profiles.csv

# --- the whole chain on the stored deposits: tessellate -> localstats -> fitparams -> granocentric-mc
# -> compare on data/sample/deposits (N = 2000, Gaussian sigma 0.1 and 0.3, Ad 12 and 2.4, made by
# `deposit`; data/sample/README.md gives the commands). The deposit stage is swapped for a copy of
# the stored packing (scripts/stored_deposit.sh), the way any stage can be swapped.
SAMPLE_STAGES += sample-stored
SAMPLE_STORED_DIR := data/sample/deposits
SAMPLE_STORED_ROOT := $(SAMPLE_OUT)/stored
SAMPLE_STORED_MC_CELLS ?= 300000
$(eval $(call study,$(SAMPLE_STORED_ROOT),gaussian,0.1 0.3,12 2.4,1,2000,$(SAMPLE_STORED_MC_CELLS)))
$(SAMPLE_STORED_ROOT)/%: DEPOSIT := scripts/stored_deposit.sh $(SAMPLE_STORED_DIR)
# Each copy is remade, and everything after it, when its stored packing changes.
$(foreach r,$($(SAMPLE_STORED_ROOT)_RUNS),$(eval $(r)/packing.h5: $(SAMPLE_STORED_DIR)/$(subst /,_,$(patsubst $(SAMPLE_STORED_ROOT)/%,%,$(r))).h5))
sample-stored: $(SAMPLE_STORED_ROOT)/compare/report.md
	@echo "stored-deposit study report: $(SAMPLE_STORED_ROOT)/compare/report.md"

# --- the whole chain, live, to show deposit working: deposit -> tessellate -> localstats ->
# fitparams -> granocentric-mc -> compare on the tiny study (3 Ad values, N = 60 fast grains;
# pipelines/study.mk), in seconds. A pipeline check, not results: its deposits stop at
# --max-steps before rest, and its report says so.
SAMPLE_STAGES += sample-study
sample-study:
	@$(MAKE) --no-print-directory -s tiny-study TINY_ROOT=$(SAMPLE_OUT)/study
	@echo "study report (a pipeline check, not results: its deposits are not at rest): $(SAMPLE_OUT)/study/compare/report.md"

# --- render: Fig. 1a of a stored deposit, ray-traced (docs/render.md) --------------------------------
SAMPLE_STAGES += sample-render
sample-render: $(SAMPLE_OUT)/packing_render.png
$(SAMPLE_OUT)/packing_render.png: $(SAMPLE_STORED_DIR)/gaussian_sigma0.3_ad12_seed1.h5 $(BIN)/render
	$(BIN)/render $< -o $@ --quiet

# --- a measured powder: a laser-diffraction style size table (volume %) through the whole chain:
# deposit -> tessellate -> localstats -> fitparams -> granocentric-mc -> compare, with
# --distribution table:FILE (docs/size-distributions.md). Fast settings as the tiny study's: the
# chain's mechanics on a real-looking distribution in seconds, not the physics.
SAMPLE_STAGES += sample-powder
SAMPLE_POWDER_TABLE := data/sample/powder_volume.csv
SAMPLE_POWDER := $(SAMPLE_OUT)/powder
SAMPLE_POWDER_DEPOSIT_OPTS ?= --n 300 --ad 12 --footprint 12 --feed-fraction 0.4 --insertion-gap 2 --gravity 1000 --check-every 500 --max-steps 150000 --threads 1 --seed 1
sample-powder: $(SAMPLE_POWDER)/compare/report.md
$(SAMPLE_POWDER)/packing.h5: $(SAMPLE_POWDER_TABLE) $(BIN)/deposit
	@mkdir -p $(@D)
	$(BIN)/deposit --distribution table:$< $(SAMPLE_POWDER_DEPOSIT_OPTS) --quiet -o $@
$(SAMPLE_POWDER)/tess.h5: $(SAMPLE_POWDER)/packing.h5 $(BIN)/tessellate
	$(BIN)/tessellate $< -o $@
$(SAMPLE_POWDER)/local.h5: $(SAMPLE_POWDER)/packing.h5 $(SAMPLE_POWDER)/tess.h5 $(BIN)/localstats
	$(BIN)/localstats $(word 1,$^) $(word 2,$^) --bulk-margin 1 -o $@
$(SAMPLE_POWDER)/params.csv: $(SAMPLE_POWDER)/local.h5 $(BIN)/fitparams
	$(BIN)/fitparams $< --allow-unfinished -o $@
$(SAMPLE_POWDER)/mc.h5: $(SAMPLE_POWDER)/params.csv $(SAMPLE_POWDER_TABLE) $(BIN)/granocentric-mc
	$(BIN)/granocentric-mc --params $< --row 0 --distribution table:$(SAMPLE_POWDER_TABLE) --cells 200000 --seed 1 --quiet \
	  -o $@ --summary $(SAMPLE_POWDER)/mc.summary.csv
$(SAMPLE_POWDER)/compare/report.md: $(SAMPLE_POWDER)/local.h5 $(SAMPLE_POWDER)/mc.h5 $(SAMPLE_POWDER)/params.csv $(BIN)/compare
	@mkdir -p $(@D)
	$(BIN)/compare --dem $(SAMPLE_POWDER)/local.h5 --model $(SAMPLE_POWDER)/mc.h5 --params $(SAMPLE_POWDER)/params.csv \
	  --packing $(SAMPLE_POWDER)/packing.h5 --allow-unfinished --figures $(@D) --report $@ -o $(@D)/agreement.csv
	@echo "powder report: $@"
