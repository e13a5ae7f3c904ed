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
#                     FUZZ_TIME seconds each (default 600); then the long modes
#                     (LVEC_TEST_LONG=1) of test_forgery and test_endurance
#                     (-san variants, both precisions; a few minutes in all)
#   make fuzz-short   the same, ~60 s in all (part of make test)

# ---- floating-point traps ----------------------------------------------------
FPE_VARIANTS := $(addsuffix -fpe,$(PRECISIONS))
$(foreach v,$(FPE_VARIANTS),$(eval $(call VARIANT_RULES,$(v))))
# explicit link rules (they take precedence over the pattern rule): the trap
# switch is an object of its own, linked into these binaries only
define FPE_LINK
$(HOST)/$(1)/$(2): $(HOST)/$(1)/obj/test/$(2).o $(HOST)/$(1)/obj/test/fpe/fpe_on.o \
                   $(HOST)/$(1)/libtsup.a $(HOST)/$(1)/libsim.a $(HOST)/$(1)/liblvec.a
	$(Q)$$(CC) -Wl,--start-group $$^ -Wl,--end-group -lcmocka -lm -lpthread -o $$@
endef
$(foreach v,$(FPE_VARIANTS),$(foreach t,$(TESTS),$(eval $(call FPE_LINK,$(v),$(t)))))
FPE_BINS := $(foreach v,$(FPE_VARIANTS),$(addprefix $(HOST)/$(v)/,$(call tests_of,$(v))))

.PHONY: fpe-tests
fpe-tests: $(FPE_BINS)
	@bash tools/run-tests.sh $(FPE_BINS)


# ---- fuzzing (libFuzzer) -----------------------------------------------------
FUZZ_CC := clang
FUZZ_FLAGS := -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
              -fno-math-errno -ffp-exception-behavior=strict -Ifsw -Ihal
FUZZ_TIME ?= 600
FUZZ_SHORT ?= 28
FUZZ_DEPS := $(DEPS_STAMP)
# the harness includes the module of its precision (fsw/lvec_module.c)
$(BUILD)/fuzz/fuzz_%: test/fuzz/fuzz_lvec.c $(FSW_ALL) | $(FUZZ_DEPS)
	@mkdir -p $(@D)
	$(Q)$(FUZZ_CC) $(FUZZ_FLAGS) $(def_$*) $< fsw/lvec_common.c -o $@
FUZZ_BINS := $(foreach p,$(PRECISIONS),$(BUILD)/fuzz/fuzz_$(p))
# run(binary, seconds): a scratch corpus seeded from test/fuzz/corpus
fuzz_run = rm -rf $(BUILD)/fuzz/corpus-$(notdir $(1)) && mkdir -p $(BUILD)/fuzz/corpus-$(notdir $(1)) && \
  $(1) -max_total_time=$(2) -print_final_stats=1 \
    $(BUILD)/fuzz/corpus-$(notdir $(1)) test/fuzz/corpus 2>&1 | \
    grep -E "stat::number_of_executed_units|ERROR|SUMMARY|crash-" ; \
  test $${PIPESTATUS[0]} -eq 0
# the long modes of the forged-checkpoint campaign and the re-anchor chains
FUZZ_LONG := $(foreach p,$(PRECISIONS),$(HOST)/$(p)-san/test_forgery $(HOST)/$(p)-san/test_endurance)
.PHONY: fuzz fuzz-short
fuzz: $(FUZZ_BINS) $(FUZZ_LONG)
	@for b in $(FUZZ_BINS); do echo "fuzz: $$b, $(FUZZ_TIME) s"; $(call fuzz_run,$$b,$(FUZZ_TIME)) || exit 1; done
	@set -o pipefail; for t in $(FUZZ_LONG); do echo "fuzz: $$t, LVEC_TEST_LONG=1"; \
	  LVEC_TEST_LONG=1 $$t 2>&1 | grep -E "mode:|anchors|in double|FAIL|ERROR|runtime error" || exit 1; done
fuzz-short: $(FUZZ_BINS)
	@for b in $(FUZZ_BINS); do echo "fuzz: $$b, $(FUZZ_SHORT) s"; $(call fuzz_run,$$b,$(FUZZ_SHORT)) || exit 1; done

# ---- static analysis ---------------------------------------------------------
LINT_SRC := $(FSW_TU) $(sort $(wildcard hal/*.c))
TIDY_CHECKS := -*,bugprone-*,clang-analyzer-*,cert-*,misc-*,performance-*,portability-*,$\
  -bugprone-easily-swappable-parameters,-misc-unused-parameters,-bugprone-macro-parentheses,$\
  -bugprone-suspicious-include
LINT_DEPS := $(DEPS_STAMP)
.PHONY: lint
lint: | $(LINT_DEPS)
	@mkdir -p $(BUILD)/lint; rc=0; for a in 1 0; do \
	  cppcheck --quiet --std=c99 --enable=warning,style,performance,portability --addon=misra \
	    --error-exitcode=1 --inline-suppr --suppressions-list=tools/misra.supp \
	    --cppcheck-build-dir=$(BUILD)/lint $(call lvec_opts,$$a) -Ifsw -Ihal $(LINT_SRC) \
	    > $(BUILD)/lint/cppcheck.out 2>&1 || rc=1; \
	  if [ -s $(BUILD)/lint/cppcheck.out ]; then cat $(BUILD)/lint/cppcheck.out; rc=1; fi; \
	  clang-tidy --quiet --warnings-as-errors='*' -checks='$(TIDY_CHECKS)' $(LINT_SRC) -- \
	    -std=c99 -ffreestanding -fno-math-errno -Ifsw -Ihal $(call lvec_opts,$$a) 2>/dev/null | \
	    grep -E "warning|error" && rc=1; \
	  for f in $(LINT_SRC); do $(CC) -std=c99 -O0 -fanalyzer -Werror -ffreestanding -fno-math-errno \
	    -Ifsw -Ihal $(call lvec_opts,$$a) -c $$f -o /dev/null || rc=1; done; \
	done; [ $$rc -eq 0 ] && echo "lint: cppcheck+MISRA, clang-tidy, gcc -fanalyzer: 0 findings (f32, f64; $(LVEC_OPTIONS) all 1 and all 0)"; exit $$rc

# ---- coverage (gcov/lcov) ----------------------------------------------------
COV_BRANCH_MIN ?= 95
COV_FUNC_MIN ?= 100
COV_VARIANTS := $(addsuffix -cov,$(PRECISIONS))
$(foreach v,$(COV_VARIANTS),$(eval $(call VARIANT_RULES,$(v))))
# fsw at -O0 with coverage; the rest as usual, linked with the gcov runtime
$(foreach v,$(COV_VARIANTS),$(HOST)/$(v)/%): FSW_FLAGS := $(filter-out -O2,$(FSW_FLAGS)) -O0 --coverage
$(foreach v,$(COV_VARIANTS),$(HOST)/$(v)/%): CC := $(CC) --coverage
# the tests that include the module (fsw/lvec_module.c) carry its counts too, at -O0
$(foreach v,$(COV_VARIANTS),$(HOST)/$(v)/obj/test/%): HOST_FLAGS := $(filter-out -O2,$(HOST_FLAGS)) -O0
COV_BINS := $(foreach v,$(COV_VARIANTS),$(addprefix $(HOST)/$(v)/,$(call tests_of,$(v))))
COV_DEPS := $(DEPS_STAMP)
LCOV := lcov --quiet --rc lcov_branch_coverage=1
.PHONY: coverage
coverage: $(COV_BINS) | $(COV_DEPS)
	@find $(HOST)/f32-cov $(HOST)/f64-cov -name '*.gcda' -delete
	@bash tools/run-tests.sh $(COV_BINS) >$(BUILD)/coverage-tests.log || { cat $(BUILD)/coverage-tests.log; exit 1; }
	@$(LCOV) --capture $(foreach v,$(COV_VARIANTS),--directory $(HOST)/$(v)/fsw --directory $(HOST)/$(v)/obj/test) \
	  --output-file $(BUILD)/coverage.info 2>/dev/null
	@$(LCOV) --extract $(BUILD)/coverage.info '*/fsw/*' --output-file $(BUILD)/coverage-fsw.info
	@lcov --rc lcov_branch_coverage=1 --summary $(BUILD)/coverage-fsw.info 2>&1 | \
	  grep -E "lines|functions|branches" | sed 's/^ */coverage (fsw, f32+f64): /' | tee $(BUILD)/coverage.txt
	@b=$$(grep branches $(BUILD)/coverage.txt | grep -oE '[0-9.]+%' | tr -d %); \
	 f=$$(grep functions $(BUILD)/coverage.txt | grep -oE '[0-9.]+%' | tr -d %); \
	 awk -v b=$$b -v f=$$f -v bm=$(COV_BRANCH_MIN) -v fm=$(COV_FUNC_MIN) 'BEGIN { \
	   if (b < bm || f < fm) { printf "coverage: below the bar (branches %s%% < %s%% or functions %s%% < %s%%)\n", b, bm, f, fm; exit 1 } \
	   printf "coverage: bar met (branches >= %s%%, functions >= %s%%)\n", bm, fm }'
