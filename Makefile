# sizetopo — top-level build: lib/ -> one static library, tools/NAME.cpp -> build/bin/NAME,
# tests/DIR/*.cpp -> build/tests/test_DIR, bench/*.cpp -> build/bench/NAME.
# `make help` lists the targets.

SHELL := bash
.SHELLFLAGS := -eu -o pipefail -c
.DEFAULT_GOAL := all
.DELETE_ON_ERROR:

PREFIX ?= /usr/local
CXX ?= g++
DEBUG ?= 0
ifeq ($(DEBUG),1)
  BUILD ?= build-debug
  OPTFLAGS := -O0 -g -fsanitize=address,undefined -fno-omit-frame-pointer
else
  BUILD ?= build
  OPTFLAGS := -O3 -g0 -DNDEBUG
endif

# All cores by default (top-level make only; sub-makes share its jobs); an explicit -jN wins.
ifeq ($(MAKELEVEL)$(filter -j% --jobserver%,$(MAKEFLAGS)),0)
  MAKEFLAGS += -j$(shell nproc 2>/dev/null || echo 1)
endif

# HDF5_CFLAGS and HDF5_LIBS come from pkg-config, read in $(DEPS_MK) after the packages are in
# (section "dependencies" below), never at parse time before the install.
CPPFLAGS += -Ilib -isystem /usr/include/eigen3 $(patsubst -I%,-isystem %,$(HDF5_CFLAGS)) -DCGAL_DISABLE_ROUNDING_MATH_CHECK
# -Wno-restrict: GCC 12 false positive on std::string concatenation at -O3 (GCC PR 105651).
CXXFLAGS += -std=c++20 $(OPTFLAGS) -Wall -Wextra -Wpedantic -Wno-restrict -fopenmp -MMD -MP
LDLIBS   += $(HDF5_LIBS) -lcrypto -lgmp -lmpfr -fopenmp
ifeq ($(DEBUG),1)
  LDFLAGS += -fsanitize=address,undefined
endif
# Sources with runtime-dispatched SIMD kernels (lib/core/simd.hpp): no FMA contraction, so every
# variant (baseline, AVX2, AVX-512) computes the same bits; no errno from sqrt and no trapping
# maths, so their loops vectorise (neither changes a value); -Wno-psabi: their SIMD vectors
# never cross a call (always inlined), so the ABI note does not apply.
SIMD_SRC := lib/dem/contact_registry.cpp lib/dem/contact_model.cpp lib/core/lane_rng.cpp lib/core/vector_math.cpp lib/core/ziggurat.cpp lib/model/fast_cells.cpp
$(patsubst %.cpp,$(BUILD)/obj/%.o,$(SIMD_SRC)): CXXFLAGS += -ffp-contract=off -fno-math-errno -fno-trapping-math -Wno-psabi

# Extra link libraries of one test folder (tests/DIR -> TEST_LDLIBS_DIR); one line per folder.
TEST_LDLIBS_tess := -lvoro++

LIB_SRC   := $(shell find lib -name '*.cpp' | sort)
LIB_OBJ   := $(patsubst %.cpp,$(BUILD)/obj/%.o,$(LIB_SRC)) $(BUILD)/obj/version.o
LIBRARY   := $(BUILD)/libsizetopo.a
TOOL_SRC  := $(wildcard tools/*.cpp)
TOOLS     := $(patsubst tools/%.cpp,$(BUILD)/bin/%,$(TOOL_SRC))
TEST_DIRS := $(sort $(patsubst tests/%/,%,$(dir $(wildcard tests/*/*.cpp))))
TESTS     := $(patsubst %,$(BUILD)/tests/test_%,$(TEST_DIRS))
BENCH_SRC := $(wildcard bench/*.cpp)
BENCHES   := $(patsubst bench/%.cpp,$(BUILD)/bench/%,$(BENCH_SRC))
# Objects reached only through pattern rules would count as intermediate and be deleted after each build.
.SECONDARY: $(LIB_OBJ) $(patsubst %.cpp,$(BUILD)/obj/%.o,$(TOOL_SRC) $(wildcard tests/*/*.cpp) $(BENCH_SRC))
BIN := $(BUILD)/bin

.PHONY: all tools tests benches test bench sample paper paper-small deps install clean help
all: tools
tools: $(TOOLS)
tests: $(TESTS)
benches: $(BENCHES)

help:
	@echo "make            build the tools into $(BUILD)/bin"
	@echo "make test       build and run every test (last line: N passed, N failed)"
	@echo "make sample     run the pipeline on data/sample; report under out/sample/"
	@echo "make bench      run the benchmarks"
	@echo "make bench-deposit-lammps   a whole deposition beside LAMMPS, 3 seeds (about an hour)"
	@echo "make deps       install the Debian packages (as root)"
	@echo "make install PREFIX=/usr/local   the tools and their man pages (make man: build/man/*.1)"
	@echo "DEBUG=1         -O0 -g with address and undefined-behaviour sanitizers (in build-debug/)"

# --- dependencies: one step before anything else, then the flags ---------------------------------
# $(DEPS_MK) is an included makefile, so GNU Make makes it first, alone, before any other target,
# and then re-reads the Makefile with it: one scripts/deps.sh call checks (as root: installs) the
# package groups the goals need, in one apt-get, and only then asks pkg-config for the HDF5 flags.
# As a normal user a missing package stops here with the exact apt-get line. The file is named
# after the groups, so `make test` after `make sample` checks the test group once more.
DEPS_GROUPS := build \
  $(if $(filter test tests %test %tests build/tests/% $(BUILD)/tests/%,$(MAKECMDGOALS)),test) \
  $(if $(filter bench bench-% benches $(BUILD)/bench/%,$(MAKECMDGOALS)),bench) \
  $(if $(filter sample sample-% paper paper-% reproduction %-study,$(MAKECMDGOALS)),sample)
DEPS_MK := $(BUILD)/.deps-$(subst $(eval) ,-,$(strip $(DEPS_GROUPS))).mk
NO_DEPS_GOALS := clean help deps
ifneq ($(or $(filter-out $(NO_DEPS_GOALS),$(MAKECMDGOALS)),$(if $(MAKECMDGOALS),,all)),)
  include $(DEPS_MK)
endif
$(BUILD)/.deps-%.mk: scripts/deps.sh
	@mkdir -p $(@D)
	@scripts/deps.sh check $(DEPS_GROUPS)
	@{ echo '# written by the Makefile after scripts/deps.sh check $(DEPS_GROUPS)'; \
	  echo "HDF5_CFLAGS := $$(pkg-config --cflags hdf5-serial)"; \
	  echo "HDF5_LIBS := $$(pkg-config --libs hdf5-serial)"; } > $@.tmp && mv $@.tmp $@
deps:
	@scripts/deps.sh install build test bench sample

# --- version: a generated source rewritten only when `git describe` changes ---------------------
VERSION := $(shell scripts/version.sh)
$(BUILD)/version.cpp: FORCE
	@mkdir -p $(@D)
	@printf '// generated by the Makefile (lib/core/version.hpp says why the array is so)\nnamespace sizetopo {\n__attribute__((section(".sizetopo.version"))) extern const char version_text[64];\nconst char version_text[64] = "%s";\nconst char* version_string() { return version_text; }\n}\n' '$(VERSION)' > $@.new
	@cmp -s $@.new $@ && rm $@.new || mv $@.new $@
FORCE:

# Writing a generated file only when its content changes: UPDATE for committed files (an unchanged
# one is dated to the epoch), UPDATE_KEEP for files never committed (it keeps its date);
# scripts/update_if_changed.sh says why.
UPDATE := scripts/update_if_changed.sh
UPDATE_KEEP := scripts/update_if_changed.sh --keep-date

# A tool's code stamp: the hash of its binary without the version section and the build id
# (scripts/code_stamp.sh), rewritten only when it changes. The study's group stages depend on it,
# not on the binary, so a relink for a new commit's version string alone re-runs none of them.
$(BUILD)/stamps/%: $(BUILD)/bin/% scripts/code_stamp.sh
	@scripts/code_stamp.sh $< | $(UPDATE_KEEP) $@
.SECONDARY: $(patsubst $(BUILD)/bin/%,$(BUILD)/stamps/%,$(TOOLS))

# --- compile and link ------------------------------------------------------------------------------
$(BUILD)/obj/%.o: %.cpp
	@mkdir -p $(@D)
	$(CXX) $(CPPFLAGS) $(CXXFLAGS) -c $< -o $@
$(BUILD)/obj/version.o: $(BUILD)/version.cpp
	@mkdir -p $(@D)
	$(CXX) $(CPPFLAGS) $(CXXFLAGS) -c $< -o $@
$(LIBRARY): $(LIB_OBJ)
	@rm -f $@
	ar rcs $@ $^
$(BUILD)/bin/%: $(BUILD)/obj/tools/%.o $(LIBRARY)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) $< $(LIBRARY) $(LDLIBS) -o $@

.SECONDEXPANSION:
$(BUILD)/tests/test_%: $$(addprefix $(BUILD)/obj/,$$(subst .cpp,.o,$$(wildcard tests/$$*/*.cpp))) $(LIBRARY)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) $(filter %.o,$^) $(LIBRARY) $(LDLIBS) $(TEST_LDLIBS_$*) -lgmock -lgtest_main -lgtest -pthread -o $@
$(BUILD)/bench/%: $(BUILD)/obj/bench/%.o $(LIBRARY)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) $< $(LIBRARY) $(LDLIBS) -lbenchmark -pthread -o $@

# --- test, bench, install ---------------------------------------------------------------------------
test: tools tests
	@BUILD=$(BUILD) tests/run.sh

# Benchmarks: each part adds its own target, e.g. `bench: bench-model` (see the blocks below and
# pipelines/*.mk); `make bench` builds them all and runs every prerequisite of `bench`.
bench: benches
	@echo "benchmarks done (figures above; machine: $$(nproc) cores)"

# bench-dem (issue 4): contact evaluations per second on one core for a touching polydisperse bed.
.PHONY: bench-dem
bench: bench-dem
bench-dem: $(BUILD)/bench/dem_contacts
	OMP_NUM_THREADS=1 $(BUILD)/bench/dem_contacts --benchmark_min_time=0.5

# bench-deposit (issue 5): deposit's particle-steps/s beside LAMMPS's on the same lattice, 1 and 2
# cores, scaling N = 1000…50 000, peak memory (bench/deposit.cpp, bench/lammps/deposit_lattice.in).
.PHONY: bench-deposit
bench: bench-deposit
bench-deposit: $(BUILD)/bench/deposit
	$(BUILD)/bench/deposit --benchmark_min_time=0.5 --benchmark_repetitions=3 \
	  --lammps-input=bench/lammps/deposit_lattice.in

# bench-deposit-lammps (issue 5): a whole N = 1000 deposition by deposit (LAMMPS-compatible mode)
# and by LAMMPS (bench/lammps/deposit_whole.in), 3 seeds each, bulk phi and Z measured by the same
# code; prints the table (scripts/bench_deposit_lammps.sh). About an hour on one core; not part of
# `make bench` or `make test`. Results are reused from build/bench-deposit-lammps (FRESH=1 reruns).
.PHONY: bench-deposit-lammps
bench-deposit-lammps: tools
	BIN=$(BIN) OUT=$(BUILD)/bench-deposit-lammps scripts/bench_deposit_lammps.sh

# bench-deposit-whole (issue 5): the whole 5000-sphere deposition of the speed target (under 3 minutes
# on 2 cores), timed; THREADS="2 1" and REPEAT=3 for more runs (scripts/bench_deposit_whole.sh).
# About 2.5 minutes a run on 2 threads; not part of `make bench` or `make test`.
.PHONY: bench-deposit-whole
bench-deposit-whole: tools
	BIN=$(BIN) OUT=$(BUILD)/bench-deposit-whole scripts/bench_deposit_whole.sh

# bench-deposit-study (issue 16): one deposition per Ad of the study (N = 5000, Gaussian sigma = 0.4,
# the study's options) to rest on 2 and 1 threads: wall time, particle-steps integrated against
# those an integrate-everything code needs, and that code's time at LAMMPS's settled-bed rate
# measured in the same run (scripts/bench_deposit_study.sh). Tens of minutes; not in `make bench`.
.PHONY: bench-deposit-study
bench-deposit-study: tools $(BUILD)/bench/deposit
	BIN=$(BIN) BUILD=$(BUILD) STUDY_DEPOSIT_OPTS='$(PAPER_DEPOSIT_OPTS)' STUDY_PAIRS='$(PAPER_PAIRS)' scripts/bench_deposit_study.sh

# --- granocentric-mc benchmark (issue 3): cells/s for 1e7 ad12 cells, lognormal sigma 0.4 ---------
.PHONY: bench-model
bench: bench-model
bench-model: $(BUILD)/bench/granocentric_mc
	$(BUILD)/bench/granocentric_mc

# --- tessellate benchmark (issue 6): 5000 spheres sigma = 0.4 on 1 and 2 threads, 20k and 100k -------
.PHONY: bench-tess
bench: bench-tess
bench-tess: $(BUILD)/bench/tessellate
	$(BUILD)/bench/tessellate

# Man pages from each tool's --help and --version (help2man), with the one-line NAME below.
MANPAGES := $(patsubst tools/%.cpp,$(BUILD)/man/%.1,$(TOOL_SRC))
MAN_NAME_collide := binary and sphere-wall collisions with the DEM contact model
MAN_NAME_compare := compare DEM cases with granocentric-model runs: distances, figures, report
MAN_NAME_convert := convert sphere packings between packing.h5 and text formats
MAN_NAME_deposit := DEM deposition of adhesive polydisperse spheres onto a floor
MAN_NAME_fitparams := fit the parameters of the granocentric model from localstats outputs
MAN_NAME_granocentric-mc := Monte Carlo of the modified granocentric model
MAN_NAME_localstats := local packing statistics of a packing and its tessellation
MAN_NAME_render := ray-trace a packing into a picture (POV-Ray)
MAN_NAME_tessellate := exact navigation map (set Voronoi) or radical tessellation of a packing
.PHONY: man
man: $(MANPAGES)
$(BUILD)/man/%.1: $(BUILD)/bin/%
	@mkdir -p $(@D)
	help2man --no-info --section 1 --source 'sizetopo' --version-string '$(VERSION)' \
	  --name '$(or $(MAN_NAME_$*),sizetopo tool $*)' --output $@.tmp $< && mv $@.tmp $@

install: tools man
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/share/man/man1
	install -m 755 $(TOOLS) $(DESTDIR)$(PREFIX)/bin/
	install -m 644 $(MANPAGES) $(DESTDIR)$(PREFIX)/share/man/man1/

clean:
	rm -rf build build-debug

-include $(shell find $(BUILD)/obj -name '*.d' 2>/dev/null)
# study.mk first: it defines the `study` macro the other fragments call.
include pipelines/study.mk
-include $(filter-out pipelines/study.mk,$(wildcard pipelines/*.mk))
