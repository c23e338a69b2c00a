# make tsan (issue 20): the threaded tools (deposit, tessellate, granocentric-mc) built by clang-14
# with ThreadSanitizer and LLVM's OpenMP runtime (libomp-14-dev), whose synchronisation TSan is
# told about by the Archer tool (libarcher.so, OMP_TOOL_LIBRARIES), into build-tsan/; GCC's
# libgomp is opaque to TSan, so its barriers show as races. scripts/tsan.sh runs each tool on two
# threads and counts the reports. Not part of `make test`.
TSAN_BUILD ?= build-tsan
TSAN_CXX ?= clang++
TSAN_CXXFLAGS := -std=c++20 -O1 -g -fno-omit-frame-pointer -fsanitize=thread -fopenmp=libomp -Wno-psabi -Wno-ignored-attributes -MMD -MP
TSAN_TOOLS := deposit tessellate granocentric-mc
TSAN_LIB_OBJ := $(patsubst %.cpp,$(TSAN_BUILD)/obj/%.o,$(LIB_SRC)) $(TSAN_BUILD)/obj/version.o
.SECONDARY: $(TSAN_LIB_OBJ) $(patsubst %,$(TSAN_BUILD)/obj/tools/%.o,$(TSAN_TOOLS))
.PHONY: tsan tsan-build
tsan-build: $(patsubst %,$(TSAN_BUILD)/bin/%,$(TSAN_TOOLS))
tsan: tsan-build
	TSAN_BUILD=$(TSAN_BUILD) scripts/tsan.sh $(TSAN_TOOLS)
$(TSAN_BUILD)/obj/%.o: %.cpp
	@mkdir -p $(@D)
	$(TSAN_CXX) $(CPPFLAGS) $(TSAN_CXXFLAGS) -c $< -o $@
$(TSAN_BUILD)/obj/version.o: $(BUILD)/version.cpp
	@mkdir -p $(@D)
	$(TSAN_CXX) $(TSAN_CXXFLAGS) -c $< -o $@
$(TSAN_BUILD)/libsizetopo.a: $(TSAN_LIB_OBJ)
	@rm -f $@
	ar rcs $@ $^
$(TSAN_BUILD)/bin/%: $(TSAN_BUILD)/obj/tools/%.o $(TSAN_BUILD)/libsizetopo.a
	@mkdir -p $(@D)
	$(TSAN_CXX) -fsanitize=thread -fopenmp=libomp $^ $(HDF5_LIBS) -lcrypto -lgmp -lmpfr -o $@
-include $(shell find $(TSAN_BUILD)/obj -name '*.d' 2>/dev/null)
