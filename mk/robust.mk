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
