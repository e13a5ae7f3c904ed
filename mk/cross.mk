# mk/cross.mk - cross builds of the flight module and bare-metal test images
# run in QEMU. Included by the top Makefile (uses WARN, PRECISIONS, def_*,
# FSW_ALL and the quiet prefix Q from there).
#
#   make cross          build/<t>/<p>/liblvec.a for t in m4f rv32, p in f32 f64
#                       (the precision's unity TU and lvec_common.c at -O2; also
#                       -Os objects in fsw-Os/, -Os with every option of
#                       fsw/lvec_config.h 0 (LVEC_OPTS_SMALLEST: the smallest
#                       module) in fsw-Os-noa1/, and -Os with a1 but the other
#                       options 0 (LVEC_OPTS_A1_ONLY) in fsw-Os-a1/, for size),
#                       then tools/cross-check-lib.sh on each library
#   make target-smoke   infrastructure self-test on both targets, both precisions
#   make size           tools/size-report.sh: section sizes, worst-case stack
#                       (static, -O2, -Os, -Os without a1), stack painted in QEMU
#   make target-clock   instruction counter across SysTick wraps (slow, ~50 s)
#   make target-run T=m4f|rv32 P=f32|f64 MAIN=path/to/main.c [TIMEOUT=60]
#                       build MAIN into an image with the port and liblvec.a and
#                       run it in QEMU; fails if the program's status is non-zero
#   make build/<t>/<p>/bin/<path>.elf      image from <path>.c
#   make build/<t>/<p>/run/<path>.log      run it (log kept only on success)
# Other mk/*.mk files can use $(call cross_elf,t,p,src) and $(call cross_log,t,p,src).

CROSS_TARGETS := m4f rv32

XCC_m4f := arm-none-eabi-gcc
XCC_rv32 := riscv64-unknown-elf-gcc
XAR_m4f := arm-none-eabi-ar
XAR_rv32 := riscv64-unknown-elf-ar
XARCH_m4f := -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard
XARCH_rv32 := -march=rv32imf -mabi=ilp32f -mcmodel=medlow
XPORT_m4f := port/cortex-m4f
XPORT_rv32 := port/rv32imf
# Start-up objects are linked explicitly (the vector table / _start are not
# referenced by anything); the rest of the port goes into libport.a.
XSTART_m4f := port/cortex-m4f/startup.c
XSTART_rv32 := port/rv32imf/start.S

# Flight code: the host's warning flags and -ffreestanding; -fno-math-errno so
# that __builtin_sqrtf is the FPU instruction, not an errno-setting sqrtf call;
# -ffp-contract=off (implied by -std=c99, stated so that it stays): no fused
# multiply-add, so targets and host round alike (make target-test checks it).
XFSW_FLAGS := $(WARN) -ffreestanding -fno-common -fno-math-errno -ffp-contract=off -ffunction-sections \
              -fdata-sections -g -Ifsw -Ihal -fstack-usage -fcallgraph-info=su
# Port and test programs: same warnings; no loop -> memset/memcpy rewriting
# (port/common/tgt_libc.c implements those functions).
XPORT_FLAGS := $(WARN) -ffreestanding -fno-common -fno-math-errno -ffunction-sections \
               -fdata-sections -g -O2 -fno-tree-loop-distribute-patterns -Ifsw -Ihal \
               -Iport/common
XLINK_FLAGS := -nostdlib -nostartfiles -Wl,--gc-sections
XLINK_m4f :=
XLINK_rv32 := -Wl,--no-warn-rwx-segments
TIMEOUT ?= 60

X_DEPS := $(DEPS_STAMP)

X_HDRS := $(FSW_ALL) $(wildcard hal/*.h port/common/*.h)
# The flight library of one precision: its translation unit and the common calls.
FSW_TU_f32 := fsw/lvec_f32.c fsw/lvec_common.c
FSW_TU_f64 := fsw/lvec_f64.c fsw/lvec_common.c

cross_elf = $(BUILD)/$(1)/$(2)/bin/$(basename $(3)).elf
cross_log = $(BUILD)/$(1)/$(2)/run/$(basename $(3)).log

.PHONY: cross target-smoke target-clock size target-run
.DELETE_ON_ERROR:
# Keep the objects of test images (intermediate files of a pattern chain).
.PRECIOUS: $(foreach t,$(CROSS_TARGETS),$(foreach p,$(PRECISIONS),$(foreach d,obj pobj, \
  $(BUILD)/$(t)/$(p)/$(d)/%.o)))

# $(1) = target, $(2) = precision
define CROSS_RULES
X_$(1)_$(2) := $(BUILD)/$(1)/$(2)
X_PSRC_$(1) := $$(filter-out $(XSTART_$(1)),$$(sort $$(wildcard port/common/*.c $(XPORT_$(1))/*.c \
               $(XPORT_$(1))/*.S hal/*.c)))
$(BUILD)/$(1)/$(2)/fsw/%.o: fsw/%.c $(X_HDRS) | $(X_DEPS)
	@mkdir -p $$(@D)
	$(Q)$(XCC_$(1)) $(XARCH_$(1)) $(XFSW_FLAGS) -O2 -c $$< -o $$@
$(BUILD)/$(1)/$(2)/fsw-Os/%.o: fsw/%.c $(X_HDRS) | $(X_DEPS)
	@mkdir -p $$(@D)
	$(Q)$(XCC_$(1)) $(XARCH_$(1)) $(XFSW_FLAGS) -Os -c $$< -o $$@
$(BUILD)/$(1)/$(2)/fsw-Os-noa1/%.o: fsw/%.c $(X_HDRS) | $(X_DEPS)
	@mkdir -p $$(@D)
	$(Q)$(XCC_$(1)) $(XARCH_$(1)) $(XFSW_FLAGS) -Os $(LVEC_OPTS_SMALLEST) -c $$< -o $$@
$(BUILD)/$(1)/$(2)/fsw-Os-a1/%.o: fsw/%.c $(X_HDRS) | $(X_DEPS)
	@mkdir -p $$(@D)
	$(Q)$(XCC_$(1)) $(XARCH_$(1)) $(XFSW_FLAGS) -Os $(LVEC_OPTS_A1_ONLY) -c $$< -o $$@
$(BUILD)/$(1)/$(2)/liblvec.a: $(patsubst fsw/%.c,$(BUILD)/$(1)/$(2)/fsw/%.o,$(FSW_TU_$(2))) | $(X_DEPS)
	@mkdir -p $$(@D) && rm -f $$@ && $(XAR_$(1)) rcs $$@ $$^
$(BUILD)/$(1)/$(2)/fsw-Os.stamp: $(patsubst fsw/%.c,$(BUILD)/$(1)/$(2)/fsw-Os/%.o,$(FSW_TU_$(2)))
	@mkdir -p $$(@D) && touch $$@
$(BUILD)/$(1)/$(2)/fsw-Os-noa1.stamp: $(patsubst fsw/%.c,$(BUILD)/$(1)/$(2)/fsw-Os-noa1/%.o,$(FSW_TU_$(2)))
	@mkdir -p $$(@D) && touch $$@
$(BUILD)/$(1)/$(2)/fsw-Os-a1.stamp: $(patsubst fsw/%.c,$(BUILD)/$(1)/$(2)/fsw-Os-a1/%.o,$(FSW_TU_$(2)))
	@mkdir -p $$(@D) && touch $$@
$(BUILD)/$(1)/$(2)/pobj/%.o: %.c $(X_HDRS) $(wildcard $(XPORT_$(1))/*.h) | $(X_DEPS)
	@mkdir -p $$(@D)
	$(Q)$(XCC_$(1)) $(XARCH_$(1)) $(XPORT_FLAGS) -I$(XPORT_$(1)) $(def_$(2)) -c $$< -o $$@
$(BUILD)/$(1)/$(2)/pobj/%.o: %.S | $(X_DEPS)
	@mkdir -p $$(@D)
	$(Q)$(XCC_$(1)) $(XARCH_$(1)) -g -c $$< -o $$@
$(BUILD)/$(1)/$(2)/libport.a: $$(patsubst %,$(BUILD)/$(1)/$(2)/pobj/%.o,$$(basename $$(X_PSRC_$(1))))
	@rm -f $$@ && $(XAR_$(1)) rcs $$@ $$^
$(BUILD)/$(1)/$(2)/obj/%.o: %.c $(X_HDRS) $(wildcard test/support/*.h) | $(X_DEPS)
	@mkdir -p $$(@D)
	$(Q)$(XCC_$(1)) $(XARCH_$(1)) $(XPORT_FLAGS) -I$(XPORT_$(1)) -Itest/support $(def_$(2)) -c $$< -o $$@
X_START_$(1)_$(2) := $(BUILD)/$(1)/$(2)/pobj/$(basename $(XSTART_$(1))).o
$(BUILD)/$(1)/$(2)/bin/%.elf: $(BUILD)/$(1)/$(2)/obj/%.o $$(X_START_$(1)_$(2)) \
                              $(BUILD)/$(1)/$(2)/libport.a $(BUILD)/$(1)/$(2)/liblvec.a $(XPORT_$(1))/link.ld
	@mkdir -p $$(@D)
	$(Q)$(XCC_$(1)) $(XARCH_$(1)) $(XLINK_FLAGS) $(XLINK_$(1)) -T $(XPORT_$(1))/link.ld -Wl,-Map=$$@.map \
	  $$(filter %.o,$$^) -Wl,--start-group $(BUILD)/$(1)/$(2)/libport.a $(BUILD)/$(1)/$(2)/liblvec.a \
	  -lgcc -Wl,--end-group -o $$@
$(BUILD)/$(1)/$(2)/run/%.log: $(BUILD)/$(1)/$(2)/bin/%.elf tools/qemu-run.sh
	@mkdir -p $$(@D)
	@bash tools/qemu-run.sh $(1) $$< $(TIMEOUT) > $$@.tmp; rc=$$$$?; cat $$@.tmp; \
	  if [ $$$$rc -ne 0 ]; then echo "$$<: exit status $$$$rc" >&2; rm -f $$@.tmp; exit 1; fi; \
	  mv $$@.tmp $$@
endef
$(foreach t,$(CROSS_TARGETS),$(foreach p,$(PRECISIONS),$(eval $(call CROSS_RULES,$(t),$(p)))))

X_LIBS := $(foreach t,$(CROSS_TARGETS),$(foreach p,$(PRECISIONS),$(BUILD)/$(t)/$(p)/liblvec.a))
X_OS := $(foreach t,$(CROSS_TARGETS),$(foreach p,$(PRECISIONS),$(BUILD)/$(t)/$(p)/fsw-Os.stamp \
  $(BUILD)/$(t)/$(p)/fsw-Os-noa1.stamp $(BUILD)/$(t)/$(p)/fsw-Os-a1.stamp))

cross: $(X_LIBS) $(X_OS)
	@rc=0; for t in $(CROSS_TARGETS); do for p in $(PRECISIONS); do \
	  bash tools/cross-check-lib.sh $$t $$p $(BUILD)/$$t/$$p/liblvec.a || rc=1; done; done; exit $$rc

# The report is a file (build/size.txt, also read by make bench and make
# footprint); `make size` prints it. mk/target.mk adds the stack probe's logs.
SIZE_TXT := $(BUILD)/size.txt
$(SIZE_TXT): $(X_LIBS) $(X_OS) $(foreach t,$(CROSS_TARGETS),$(foreach p,$(PRECISIONS),$(BUILD)/$(t)/$(p)/libport.a)) \
             tools/size-report.sh tools/stack-report.py
	@bash tools/size-report.sh $(BUILD) > $@.tmp && mv $@.tmp $@
size: $(SIZE_TXT)
	@cat $(SIZE_TXT)

SMOKE := test/target/smoke.c test/target/smoke_fail.c test/target/smoke_trap.c
SMOKE_ELFS := $(foreach t,$(CROSS_TARGETS),$(foreach p,$(PRECISIONS),$(foreach s,$(SMOKE),$(call cross_elf,$(t),$(p),$(s)))))
target-smoke: $(SMOKE_ELFS)
	@for t in $(CROSS_TARGETS); do for p in $(PRECISIONS); do \
	  bash tools/target-smoke.sh $$t $(BUILD)/$$t/$$p/bin/test/target || exit 1; done; done

# Counter across wraps (~1.4 G instructions, ~25 s per target): not part of target-smoke.
target-clock: $(foreach t,$(CROSS_TARGETS),$(call cross_log,$(t),f32,test/target/clock_wrap.c))

target-run:
	@[ -n "$(T)" ] && [ -n "$(P)" ] && [ -n "$(MAIN)" ] || \
	  { echo "usage: make target-run T=m4f|rv32 P=f32|f64 MAIN=file.c [TIMEOUT=s]" >&2; exit 2; }
	@$(MAKE) --no-print-directory $(call cross_elf,$(T),$(P),$(MAIN))
	@bash tools/qemu-run.sh $(T) $(call cross_elf,$(T),$(P),$(MAIN)) $(TIMEOUT)

# The example firmware main (port/example/firmware_main.c) on both targets: a
# float image (the application step, hal/lvec_app.h, is the float module).
EXAMPLE_LOGS := $(foreach t,$(CROSS_TARGETS),$(call cross_log,$(t),f32,port/example/firmware_main.c))

# The same float image on M4F with the flight module built by clang (the
# README's integration notes): the same warnings, -Werror; clang calls the
# __aeabi_mem* helpers of port/common/tgt_libc.c, and the run proves them.
XCLANG_m4f := clang --target=arm-none-eabi $(XARCH_m4f)
XCLANG_FLAGS := $(WARN) -fshort-enums -ffreestanding -fno-common -fno-math-errno -ffp-contract=off \
                -ffunction-sections -fdata-sections -g -O2 -Ifsw -Ihal
$(BUILD)/m4f-clang/f32/fsw/%.o: fsw/%.c $(X_HDRS)
	@mkdir -p $(@D)
	$(Q)$(XCLANG_m4f) $(XCLANG_FLAGS) -c $< -o $@
$(BUILD)/m4f-clang/f32/liblvec.a: $(patsubst fsw/%.c,$(BUILD)/m4f-clang/f32/fsw/%.o,$(FSW_TU_f32))
	@rm -f $@ && $(XAR_m4f) rcs $@ $^
$(BUILD)/m4f-clang/f32/bin/firmware_main.elf: $(BUILD)/m4f/f32/obj/port/example/firmware_main.o \
    $(X_START_m4f_f32) $(BUILD)/m4f/f32/libport.a $(BUILD)/m4f-clang/f32/liblvec.a $(XPORT_m4f)/link.ld
	@mkdir -p $(@D)
	$(Q)$(XCC_m4f) $(XARCH_m4f) $(XLINK_FLAGS) $(XLINK_m4f) -Wl,-z,noexecstack -T $(XPORT_m4f)/link.ld \
	  $(filter %.o,$^) -Wl,--start-group $(BUILD)/m4f/f32/libport.a $(BUILD)/m4f-clang/f32/liblvec.a \
	  -lgcc -Wl,--end-group -o $@
$(BUILD)/m4f-clang/f32/run/firmware_main.log: $(BUILD)/m4f-clang/f32/bin/firmware_main.elf tools/qemu-run.sh
	@mkdir -p $(@D)
	@bash tools/qemu-run.sh m4f $< $(TIMEOUT) > $@.tmp; rc=$$?; cat $@.tmp; \
	  if [ $$rc -ne 0 ]; then echo "$<: exit status $$rc" >&2; rm -f $@.tmp; exit 1; fi; \
	  arm-none-eabi-nm -u $(BUILD)/m4f-clang/f32/liblvec.a | grep -q __aeabi_mem || \
	  { echo "clang module calls no __aeabi_mem* helper: the check proves nothing" >&2; exit 1; }; \
	  mv $@.tmp $@
EXAMPLE_LOGS += $(BUILD)/m4f-clang/f32/run/firmware_main.log
.PHONY: target-example
target-example: $(EXAMPLE_LOGS)
