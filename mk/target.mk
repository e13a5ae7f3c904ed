# mk/target.mk - target tests, bench, footprint (included by the top Makefile;
# uses the rules of mk/cross.mk).
#
#   make target-test   test vectors from the host (build/tv/tv_vectors.h, by
#                      test/target/gen_vectors.c) run in QEMU on m4f and rv32,
#                      float and double; part of `make test`
#   make bench         instruction counts in QEMU (-icount shift=0), host
#                      throughput (lvec_predict; lvec_predict_batch against the
#                      naive libm closed form, with the ratio), and the size and
#                      stack figures of make size
#                      -> build/bench.csv (TARGET,PRECISION,NAME,VALUE)
#   make footprint     build/bench.csv + build/size.txt -> docs/footprint.md

TV_DIR := $(BUILD)/tv
TV_HDR := $(TV_DIR)/tv_vectors.h
TV_SRC := test/target/tv_exec.c
TT_SRC := test/target/target_test.c
TV_DEPS := test/target/tv.h $(FSW_ALL)

# ---- host generator: host f64 + f32 flight module ---------------------------
$(HOST)/f64/obj/test/target/gen_vectors.o $(HOST)/f32/obj/test/target/tv_exec.o \
  $(HOST)/f64/obj/test/target/tv_exec.o: $(TV_DEPS)
$(HOST)/gen_vectors: $(HOST)/f64/obj/test/target/gen_vectors.o $(HOST)/f32/obj/test/target/tv_exec.o \
                     $(HOST)/f64/obj/test/target/tv_exec.o $(HOST)/f64/liblvec.a
	$(Q)$(CC) $^ -lm -o $@
$(TV_HDR): $(HOST)/gen_vectors
	@mkdir -p $(@D)
	$(HOST)/gen_vectors $@.tmp && mv $@.tmp $@

# ---- target images ----------------------------------------------------------
# $(1) = target, $(2) = precision
define TARGET_TEST_RULES
$(BUILD)/$(1)/$(2)/obj/test/target/tv_exec.o: $(TV_DEPS)
$(BUILD)/$(1)/$(2)/obj/test/target/target_test.o: $(TT_SRC) $(TV_HDR) $(TV_DEPS) $(X_HDRS) | $(X_DEPS)
	@mkdir -p $$(@D)
	$(Q)$(XCC_$(1)) $(XARCH_$(1)) $(XPORT_FLAGS) -I$(XPORT_$(1)) -I$(TV_DIR) $(def_$(2)) -c $$< -o $$@
$(call cross_elf,$(1),$(2),$(TT_SRC)): $(BUILD)/$(1)/$(2)/obj/test/target/tv_exec.o
endef
$(foreach t,$(CROSS_TARGETS),$(foreach p,$(PRECISIONS),$(eval $(call TARGET_TEST_RULES,$(t),$(p)))))

TT_LOGS := $(foreach t,$(CROSS_TARGETS),$(foreach p,$(PRECISIONS),$(call cross_log,$(t),$(p),$(TT_SRC))))
.PHONY: target-test
target-test: $(TT_LOGS)
	@grep -h '^target-test ' $(TT_LOGS)


# ---- bench ------------------------------------------------------------------
BENCH_DIR := $(BUILD)/bench
BENCH_DEPS := test/bench/bench_case.h test/bench/bench_host.h $(FSW_ALL)
$(HOST)/f64/obj/test/bench/bench_host.o $(foreach p,$(PRECISIONS),$(HOST)/$(p)/obj/test/bench/bench_host_prec.o \
  $(HOST)/$(p)/obj/test/bench/bench_kern.o $(HOST)/$(p)/obj/test/bench/naive_libm.o): \
  $(BENCH_DEPS) test/bench/naive_libm.h
$(HOST)/bench_host: $(HOST)/f64/obj/test/bench/bench_host.o \
  $(foreach p,$(PRECISIONS),$(HOST)/$(p)/obj/test/bench/bench_host_prec.o $(HOST)/$(p)/obj/test/bench/bench_kern.o \
  $(HOST)/$(p)/obj/test/bench/naive_libm.o) $(HOST)/f64/liblvec.a
	$(Q)$(CC) $^ -lm -o $@
$(BENCH_DIR)/host.csv $(BENCH_DIR)/rk4_steps.h &: $(HOST)/bench_host
	@mkdir -p $(@D)
	$(HOST)/bench_host $(BENCH_DIR)/host.csv $(BENCH_DIR)/rk4_steps.h

# Target bench images: bench.c (the library's public calls) + bench_kern.c (the
# module's kernels, compiled with the library's flags) (+ naive_libm.c and
# newlib's libm on m4f).
BENCH_SRC := test/bench/bench.c
XLIBM_m4f = $(shell $(XCC_m4f) $(XARCH_m4f) -print-file-name=libm.a) \
            $(shell $(XCC_m4f) $(XARCH_m4f) -print-file-name=libc.a)
XLIBM_rv32 :=
BENCH_EXTRA_m4f := naive_libm
BENCH_EXTRA_rv32 :=
define BENCH_RULES
$(BUILD)/$(1)/$(2)/obj/test/bench/bench.o: $(BENCH_SRC) $(BENCH_DIR)/rk4_steps.h $(BENCH_DEPS) \
  test/bench/naive_libm.h $(X_HDRS) | $(X_DEPS)
	@mkdir -p $$(@D)
	$(Q)$(XCC_$(1)) $(XARCH_$(1)) $(XPORT_FLAGS) -I$(XPORT_$(1)) -I$(BENCH_DIR) $(def_$(2)) -c $$< -o $$@
$(BUILD)/$(1)/$(2)/obj/test/bench/bench_kern.o: test/bench/bench_kern.c $(BENCH_DEPS) | $(X_DEPS)
	@mkdir -p $$(@D)
	$(Q)$(XCC_$(1)) $(XARCH_$(1)) $(XFSW_FLAGS) -O2 -Itest/bench $(def_$(2)) -c $$< -o $$@
$(BUILD)/$(1)/$(2)/obj/test/bench/naive_libm.o: $(BENCH_DEPS) test/bench/naive_libm.h
X_BENCH_OBJ_$(1)_$(2) := $(BUILD)/$(1)/$(2)/obj/test/bench/bench.o $(BUILD)/$(1)/$(2)/obj/test/bench/bench_kern.o \
  $(foreach x,$(BENCH_EXTRA_$(1)),$(BUILD)/$(1)/$(2)/obj/test/bench/$(x).o)
$(BUILD)/$(1)/$(2)/bin/test/bench/bench.elf: $$(X_BENCH_OBJ_$(1)_$(2)) $$(X_START_$(1)_$(2)) \
  $(BUILD)/$(1)/$(2)/libport.a $(BUILD)/$(1)/$(2)/liblvec.a $(XPORT_$(1))/link.ld
	@mkdir -p $$(@D)
	$(Q)$(XCC_$(1)) $(XARCH_$(1)) $(XLINK_FLAGS) $(XLINK_$(1)) -T $(XPORT_$(1))/link.ld -Wl,-Map=$$@.map \
	  $$(filter %.o,$$^) -Wl,--start-group $(BUILD)/$(1)/$(2)/libport.a $(BUILD)/$(1)/$(2)/liblvec.a \
	  $$(XLIBM_$(1)) -lgcc -Wl,--end-group -o $$@
endef
$(foreach t,$(CROSS_TARGETS),$(foreach p,$(PRECISIONS),$(eval $(call BENCH_RULES,$(t),$(p)))))

BENCH_LOGS := $(foreach t,$(CROSS_TARGETS),$(foreach p,$(PRECISIONS),$(call cross_log,$(t),$(p),$(BENCH_SRC))))
BENCH_CSV := $(BUILD)/bench.csv
$(BENCH_CSV): $(BENCH_LOGS) $(BENCH_DIR)/host.csv $(SIZE_TXT) tools/bench-csv.py tools/size_txt.py
	python3 tools/bench-csv.py $(SIZE_TXT) $(BENCH_DIR)/host.csv \
	  $(foreach t,$(CROSS_TARGETS),$(foreach p,$(PRECISIONS),$(t):$(p):$(call cross_log,$(t),$(p),$(BENCH_SRC)))) \
	  > $@.tmp && mv $@.tmp $@
.PHONY: bench
bench: $(BENCH_CSV)
	@echo "bench: $$(($$(wc -l < $(BENCH_CSV)) - 1)) figures in $(BENCH_CSV)"

# ---- stack painting, run by `make size` after the static report ------------------
STACK_SRC := test/bench/stack_probe.c
$(foreach t,$(CROSS_TARGETS),$(foreach p,$(PRECISIONS),$(BUILD)/$(t)/$(p)/obj/test/bench/stack_probe.o)): $(BENCH_DEPS)
STACK_LOGS := $(foreach t,$(CROSS_TARGETS),$(foreach p,$(PRECISIONS),$(call cross_log,$(t),$(p),$(STACK_SRC))))
$(SIZE_TXT): $(STACK_LOGS)

# ---- docs/footprint.md --------------------------------------------------------
.PHONY: footprint
footprint: $(BENCH_CSV) $(SIZE_TXT) tools/footprint.py tools/size_txt.py
	python3 tools/footprint.py $(BENCH_CSV) $(SIZE_TXT) > docs/footprint.md.tmp
	@mv docs/footprint.md.tmp docs/footprint.md
	@echo "footprint: docs/footprint.md"
