# make fuzz (issue 20): libFuzzer harnesses (fuzz/*.cpp) for the packing, tessellation,
# local-statistics and CSV/text readers, built with clang (Debian clang-14, libclang-rt-14-dev)
# with the address and undefined-behaviour sanitizers into build-fuzz/, each run for FUZZ_SECONDS
# from a seed corpus of real files (scripts/fuzz.sh). Not part of `make test`.
FUZZ_BUILD ?= build-fuzz
FUZZ_CXX ?= clang++
FUZZ_SECONDS ?= 120
FUZZ_CXXFLAGS := -std=c++20 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
FUZZ_NAMES := $(patsubst fuzz/%.cpp,%,$(wildcard fuzz/*.cpp))
# Only what the readers need (instrumented): the I/O layer, the core it uses, and the two local.h5 readers.
FUZZ_LIB_SRC := $(wildcard lib/io/*.cpp) lib/core/invocation.cpp lib/core/signals.cpp lib/fit/run_input.cpp \
  lib/compare/inputs.cpp lib/compare/distance.cpp
FUZZ_LIB_OBJ := $(patsubst %.cpp,$(FUZZ_BUILD)/obj/%.o,$(FUZZ_LIB_SRC)) $(FUZZ_BUILD)/obj/version.o
.SECONDARY: $(FUZZ_LIB_OBJ) $(patsubst %,$(FUZZ_BUILD)/obj/fuzz/%.o,$(FUZZ_NAMES))
.PHONY: fuzz fuzz-build
fuzz-build: $(patsubst %,$(FUZZ_BUILD)/fuzz_%,$(FUZZ_NAMES))
fuzz: tools fuzz-build
	BIN=$(BIN) FUZZ_BUILD=$(FUZZ_BUILD) FUZZ_SECONDS=$(FUZZ_SECONDS) scripts/fuzz.sh $(FUZZ_NAMES)
$(FUZZ_BUILD)/obj/%.o: %.cpp
	@mkdir -p $(@D)
	$(FUZZ_CXX) $(CPPFLAGS) $(FUZZ_CXXFLAGS) -MMD -MP -c $< -o $@
$(FUZZ_BUILD)/obj/version.o: $(BUILD)/version.cpp
	@mkdir -p $(@D)
	$(FUZZ_CXX) $(FUZZ_CXXFLAGS) -c $< -o $@
$(FUZZ_BUILD)/fuzz_%: $(FUZZ_BUILD)/obj/fuzz/%.o $(FUZZ_LIB_OBJ)
	$(FUZZ_CXX) -fsanitize=fuzzer,address,undefined $^ $(HDF5_LIBS) -lcrypto -o $@
-include $(shell find $(FUZZ_BUILD)/obj -name '*.d' 2>/dev/null)
