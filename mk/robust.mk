# mk/robust.mk - robustness checks (docs/robustness.md). Included by the top
# Makefile (uses VARIANT_RULES, TESTS, HOST, PRECISIONS, FSW_SRC from there).
#
#   make fpe-tests    every host test with FP traps on (FE_DIVBYZERO, FE_INVALID,
#                     FE_OVERFLOW): variants f32-fpe, f64-fpe
#   make lint         cppcheck + MISRA C:2012 addon, clang-tidy, gcc -fanalyzer (-O0)
#                     on fsw/ and hal/; zero findings (deviations: docs/misra-deviations.md)
#   make coverage     gcov/lcov over fsw/ from the host tests; fails below
#                     COV_BRANCH_MIN % branches or COV_FUNC_MIN % functions
#   make fuzz         libFuzzer harnesses (clang, ASan+UBSan), both precisions,
#                     FUZZ_TIME seconds each (default 600)
#   make fuzz-short   the same, ~60 s in all (part of make test)

# ---- floating-point traps ----------------------------------------------------
FPE_VARIANTS := $(addsuffix -fpe,$(PRECISIONS))
$(foreach v,$(FPE_VARIANTS),$(eval $(call VARIANT_RULES,$(v))))
# explicit link rules (they take precedence over the pattern rule): the trap
# switch is an object of its own, linked into these binaries only
define FPE_LINK
$(HOST)/$(1)/$(2): $(HOST)/$(1)/obj/test/$(2).o $(HOST)/$(1)/obj/test/fpe/fpe_on.o \
                   $(HOST)/$(1)/libtsup.a $(HOST)/$(1)/libsim.a $(HOST)/$(1)/liblvec.a
	$$(CC) -Wl,--start-group $$^ -Wl,--end-group -lcmocka -lm -lpthread -o $$@
endef
$(foreach v,$(FPE_VARIANTS),$(foreach t,$(TESTS),$(eval $(call FPE_LINK,$(v),$(t)))))
FPE_BINS := $(foreach v,$(FPE_VARIANTS),$(addprefix $(HOST)/$(v)/,$(TESTS)))

.PHONY: fpe-tests
fpe-tests: $(FPE_BINS)
	@bash tools/run-tests.sh $(FPE_BINS)

test: fpe-tests

# ---- fuzzing (libFuzzer) -----------------------------------------------------
FUZZ_CC := clang
FUZZ_FLAGS := -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
              -fno-math-errno -ffp-exception-behavior=strict -Ifsw -Ihal
FUZZ_TIME ?= 600
FUZZ_SHORT ?= 28
FUZZ_DEPS := $(BUILD)/.fuzz-deps
$(FUZZ_DEPS):
	@command -v $(FUZZ_CC) >/dev/null || bash tools/need-pkgs.sh clang
	@bash tools/need-pkgs.sh libclang-rt-14-dev 2>/dev/null || bash tools/need-pkgs.sh libclang-rt-dev
	@mkdir -p $(BUILD) && touch $@
$(BUILD)/fuzz/fuzz_%: test/fuzz/fuzz_lvec.c $(FSW_SRC) $(wildcard fsw/*.h) | $(FUZZ_DEPS)
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_FLAGS) $(def_$*) $< $(FSW_SRC) -o $@
FUZZ_BINS := $(foreach p,$(PRECISIONS),$(BUILD)/fuzz/fuzz_$(p))
# run(binary, seconds): a scratch corpus seeded from test/fuzz/corpus
fuzz_run = rm -rf $(BUILD)/fuzz/corpus-$(notdir $(1)) && mkdir -p $(BUILD)/fuzz/corpus-$(notdir $(1)) && \
  $(1) -max_total_time=$(2) -print_final_stats=1 -jobs=1 -workers=1 \
    $(BUILD)/fuzz/corpus-$(notdir $(1)) test/fuzz/corpus 2>&1 | \
    grep -E "stat::number_of_executed_units|ERROR|SUMMARY|crash-" ; \
  test $${PIPESTATUS[0]} -eq 0
.PHONY: fuzz fuzz-short
fuzz: $(FUZZ_BINS)
	@for b in $(FUZZ_BINS); do echo "fuzz: $$b, $(FUZZ_TIME) s"; $(call fuzz_run,$$b,$(FUZZ_TIME)) || exit 1; done
fuzz-short: $(FUZZ_BINS)
	@for b in $(FUZZ_BINS); do echo "fuzz: $$b, $(FUZZ_SHORT) s"; $(call fuzz_run,$$b,$(FUZZ_SHORT)) || exit 1; done
test: fuzz-short
