# mk/target.mk - target tests, bench, footprint (included by the top Makefile;
# uses the rules of mk/cross.mk).
#
#   make target-test   test vectors from the host (build/tv/tv_vectors.h, by
#                      test/target/gen_vectors.c) run in QEMU on m4f and rv32,
#                      float and double; part of `make test`
#   make bench         instruction counts in QEMU (-icount shift=0) and host
#                      throughput -> build/bench.csv
#   make footprint     bench + size -> docs/footprint.md

TV_DIR := $(BUILD)/tv
TV_HDR := $(TV_DIR)/tv_vectors.h
TV_SRC := test/target/tv_exec.c
TT_SRC := test/target/target_test.c
TV_DEPS := test/target/tv.h $(wildcard fsw/*.h)

# ---- host generator: host f64 + f32 flight module ---------------------------
$(HOST)/f64/obj/test/target/gen_vectors.o $(HOST)/f32/obj/test/target/tv_exec.o \
  $(HOST)/f64/obj/test/target/tv_exec.o: $(TV_DEPS)
$(HOST)/gen_vectors: $(HOST)/f64/obj/test/target/gen_vectors.o $(HOST)/f32/obj/test/target/tv_exec.o \
                     $(HOST)/f64/obj/test/target/tv_exec.o $(HOST)/f32/liblvec.a $(HOST)/f64/liblvec.a
	$(CC) $^ -lm -o $@
$(TV_HDR): $(HOST)/gen_vectors
	@mkdir -p $(@D)
	$(HOST)/gen_vectors $@.tmp && mv $@.tmp $@

# ---- target images ----------------------------------------------------------
# $(1) = target, $(2) = precision
define TARGET_TEST_RULES
$(BUILD)/$(1)/$(2)/obj/test/target/tv_exec.o: $(TV_DEPS)
$(BUILD)/$(1)/$(2)/obj/test/target/target_test.o: $(TT_SRC) $(TV_HDR) $(TV_DEPS) $(X_HDRS) | $(X_DEPS)
	@mkdir -p $$(@D)
	$(XCC_$(1)) $(XARCH_$(1)) $(XPORT_FLAGS) -I$(XPORT_$(1)) -I$(TV_DIR) $(def_$(2)) -c $$< -o $$@
$(call cross_elf,$(1),$(2),$(TT_SRC)): $(BUILD)/$(1)/$(2)/obj/test/target/tv_exec.o
endef
$(foreach t,$(CROSS_TARGETS),$(foreach p,$(PRECISIONS),$(eval $(call TARGET_TEST_RULES,$(t),$(p)))))

TT_LOGS := $(foreach t,$(CROSS_TARGETS),$(foreach p,$(PRECISIONS),$(call cross_log,$(t),$(p),$(TT_SRC))))
.PHONY: target-test
target-test: $(TT_LOGS)
	@grep -h '^target-test ' $(TT_LOGS)

test: target-test
