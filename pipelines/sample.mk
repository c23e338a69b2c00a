# make sample: runs every stage that exists on data/sample and writes out/sample/report.md.
# Each stage is a target added to SAMPLE_STAGES (one block per tool, below).
SAMPLE_OUT := out/sample
SAMPLE_STAGES := sample-convert


.PHONY: sample $(SAMPLE_STAGES)
sample: tools $(call DEPS_STAMP,sample)
	@mkdir -p $(SAMPLE_OUT)
	@$(MAKE) --no-print-directory $(SAMPLE_STAGES)
	@scripts/sample_report.sh $(SAMPLE_OUT) > $(SAMPLE_OUT)/report.md.tmp && mv $(SAMPLE_OUT)/report.md.tmp $(SAMPLE_OUT)/report.md
	@echo "sample report: $(SAMPLE_OUT)/report.md"

# --- convert: import the lattice, export it for OVITO and LAMMPS -----------------------------------
sample-convert: $(SAMPLE_OUT)/fcc_lattice.h5 $(SAMPLE_OUT)/fcc_lattice.xyz $(SAMPLE_OUT)/fcc_lattice.dump
$(SAMPLE_OUT)/fcc_lattice.h5: data/sample/fcc_lattice.xyzr $(BIN)/convert
	@mkdir -p $(@D)
	$(BIN)/convert $< -o $@
$(SAMPLE_OUT)/fcc_lattice.xyz: $(SAMPLE_OUT)/fcc_lattice.h5
	$(BIN)/convert $< -o $@
$(SAMPLE_OUT)/fcc_lattice.dump: $(SAMPLE_OUT)/fcc_lattice.h5
	$(BIN)/convert $< --to lammps-dump -o $@
