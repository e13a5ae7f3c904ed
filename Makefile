# lvec - top-level build.
#   make            host libraries (float + double, static and shared), build/host/lvec-sim and the
#                   ground library of the Python package (build/host/liblvec_ground.so); installs nothing
#   make deps       the Debian packages the tests and tools need, installed only when missing
#   make demo       run lvec-sim on the built-in scenario, show the L track
#   make test       everything TEST_SUITES lists (below): the one definition of `make test`
#   make install    PREFIX=/usr/local [DESTDIR=]: headers, libraries, pkg-config, CMake (mk/install.mk)
#   make clean
# Other targets come from mk/*.mk (cross builds, bench, size, robustness, validation,
# install, mutation testing: make mutate).

SHELL := /bin/bash
# Compiler command lines are shown with V=1.
Q := $(if $(V),,@)
BUILD := build
HOST := $(BUILD)/host
CC := gcc
PRECISIONS := f32 f64

WARN := -std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion -Werror
DEPFLAGS = -MMD -MP
FSW_FLAGS := $(WARN) -ffreestanding -fno-common -fno-math-errno -ffp-contract=off -O2 -g -Ifsw
HOST_FLAGS := $(WARN) -O2 -g -fno-math-errno -ffp-contract=off -Ifsw -Ihal -Iport/host -Isim_host \
              -Itest/support -Itest -D_DEFAULT_SOURCE
SAN_FLAGS := -O1 -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer

def_f32 := -DLVEC_DOUBLE=0
def_f64 := -DLVEC_DOUBLE=1

# The flight module: one translation unit per precision (it includes every
# file under fsw/), and the precision-free calls.
FSW_TU := fsw/lvec_f32.c fsw/lvec_f64.c fsw/lvec_common.c
# The module's build options (LVEC_WITH_*), read from their one definition,
# fsw/lvec_config.h; lvec_opts sets every one of them to $(1), and the size
# report's two small builds are every option 0 (the smallest module) and
# every option 0 but LVEC_WITH_A1.
LVEC_OPTIONS := $(shell sed -n 's/^\#ifndef \(LVEC_WITH_[A-Z0-9_]*\)$$/\1/p' fsw/lvec_config.h)
lvec_opts = $(foreach o,$(LVEC_OPTIONS),-D$(o)=$(1))
LVEC_OPTS_SMALLEST := $(call lvec_opts,0)
LVEC_OPTS_A1_ONLY := $(foreach o,$(filter-out LVEC_WITH_A1,$(LVEC_OPTIONS)),-D$(o)=0)
FSW_ALL := $(shell find fsw -name '*.c' -o -name '*.h')
PORT_SRC := $(sort $(wildcard port/host/*.c hal/*.c))
SIM_MAINS := sim_host/main.c sim_host/avg_run.c sim_host/accuracy.c sim_host/validate.c sim_host/montecarlo.c sim_host/plot.c \
             sim_host/validity.c sim_host/validity_fam.c sim_host/validity_lab.c
GROUND_SRC := sim_host/ground.c sim_host/ground_prec.c
SIM_SRC := $(sort $(filter-out $(SIM_MAINS) $(GROUND_SRC),$(wildcard sim_host/*.c)))
TEST_SRC := $(sort $(wildcard test/test_*.c))
TSUP_SRC := $(sort $(wildcard test/support/*.c))
TESTS := $(patsubst test/%.c,%,$(TEST_SRC))
# Tests of one precision only: the full-dynamics reference is double; the
# application step is the float flight configuration (hal/lvec_app.h).
F64_ONLY := test_full
F32_ONLY := test_app
tests_of = $(filter-out $(if $(filter f32,$(call prec,$(1))),$(F64_ONLY),$(F32_ONLY)),$(TESTS))

# Variants: <precision> and <precision>-san.
VARIANTS := $(PRECISIONS) $(addsuffix -san,$(PRECISIONS))
prec = $(firstword $(subst -, ,$(1)))
san = $(if $(findstring -san,$(1)),$(SAN_FLAGS))

.PHONY: all deps demo test test-suites clean host-tests cli-tests python-tests
all: $(HOST)/lvec-sim $(foreach p,$(PRECISIONS),$(HOST)/$(p)/liblvec.a) $(GROUND)

# ---- dependencies: every Debian package of every suite, in one step --------
# (one apt-get at a time: the suites run in parallel under make -j)
# Python: Debian's interpreter, which sees Debian's python3-* packages (a
# python3 earlier on PATH may be another build that does not).
PYTHON := /usr/bin/python3
DEBIAN_PKGS := libcmocka-dev qemu-system-arm qemu-system-misc lcov libclang-rt-14-dev \
               gcc-arm-none-eabi gcc-riscv64-unknown-elf clang cppcheck clang-tidy \
               python3-numpy python3-matplotlib python3-pytest cmake pkg-config
# The stamp is named after the package list: a list that changes (a package
# added here) makes `make deps` run again.
DEPS_STAMP := $(BUILD)/.deps-$(firstword $(shell printf '%s' '$(DEBIAN_PKGS)' | cksum))
$(DEPS_STAMP): tools/need-pkgs.sh
	@bash tools/need-pkgs.sh $(DEBIAN_PKGS)
	@for t in arm-none-eabi-gcc riscv64-unknown-elf-gcc qemu-system-arm qemu-system-riscv32 clang cppcheck \
	  cmake pkg-config $(PYTHON); do \
	  command -v $$t >/dev/null || { echo "lvec: $$t not found after make deps" >&2; exit 1; }; done
	@$(PYTHON) -c 'import numpy, matplotlib, pytest' || \
	  { echo "lvec: $(PYTHON) cannot import numpy, matplotlib, pytest after make deps" >&2; exit 1; }
	@mkdir -p $(BUILD) && rm -f $(BUILD)/.deps $(BUILD)/.deps-* && touch $@
deps: $(DEPS_STAMP)

# ---- per-variant rules -------------------------------------------------------
# The library of a variant holds both precisions (the CLI links both).
define VARIANT_RULES
$(HOST)/$(1)/fsw/%.o: fsw/%.c $(FSW_ALL)
	@mkdir -p $$(@D)
	$(Q)$$(CC) $$(FSW_FLAGS) $(call san,$(1)) -c $$< -o $$@
$(HOST)/$(1)/obj/%.o: %.c $(FSW_ALL)
	@mkdir -p $$(@D)
	$(Q)$$(CC) $$(HOST_FLAGS) $$(DEPFLAGS) $$(def_$(call prec,$(1))) $(call san,$(1)) -c $$< -o $$@
$(HOST)/$(1)/obj/test/%.o: test/%.c $(FSW_ALL) | $(DEPS_STAMP)
	@mkdir -p $$(@D)
	$(Q)$$(CC) $$(HOST_FLAGS) $$(DEPFLAGS) $$(def_$(call prec,$(1))) $(call san,$(1)) -c $$< -o $$@
$(HOST)/$(1)/liblvec.a: $(patsubst fsw/%.c,$(HOST)/$(1)/fsw/%.o,$(FSW_TU))
	@rm -f $$@ && ar rcs $$@ $$^
$(HOST)/$(1)/libsim.a: $(patsubst %.c,$(HOST)/$(1)/obj/%.o,$(PORT_SRC) $(SIM_SRC))
	@rm -f $$@ && ar rcs $$@ $$^
$(HOST)/$(1)/libtsup.a: $(patsubst %.c,$(HOST)/$(1)/obj/%.o,$(TSUP_SRC))
	@rm -f $$@ && ar rcs $$@ $$^
$(HOST)/$(1)/test_%: $(HOST)/$(1)/obj/test/test_%.o $(HOST)/$(1)/libtsup.a $(HOST)/$(1)/libsim.a $(HOST)/$(1)/liblvec.a
	$(Q)$$(CC) $(call san,$(1)) -Wl,--start-group $$^ -Wl,--end-group -lcmocka -lm -lpthread -o $$@
endef
$(foreach v,$(VARIANTS),$(eval $(call VARIANT_RULES,$(v))))

# ---- host CLI: links the float and the double flight module ------------------
# the precision-compiled host files of the float module (the double ones are in f64/libsim.a)
SIM_F32_OBJ := $(HOST)/f32/obj/sim_host/module_init.o $(HOST)/f32/obj/sim_host/fit_run.o
CLI_OBJ := $(HOST)/f64/obj/sim_host/main.o $(SIM_F32_OBJ) \
           $(HOST)/f32/obj/sim_host/avg_run.o $(HOST)/f64/obj/sim_host/avg_run.o
$(HOST)/lvec-sim: $(CLI_OBJ) $(HOST)/f64/libsim.a $(HOST)/f64/liblvec.a
	$(Q)$(CC) -Wl,--start-group $^ -Wl,--end-group -lm -lpthread -o $@

# ---- the ground library of the Python package (sim_host/python/lvec) ---------
# One shared library, position-independent: both precisions of the flight
# module, the host references of sim_host/ and sim_host/ground*.c (ground.h).
PIC := $(HOST)/pic
GROUND := $(HOST)/liblvec_ground.so
$(PIC)/fsw/%.o: fsw/%.c $(FSW_ALL)
	@mkdir -p $(@D)
	$(Q)$(CC) $(FSW_FLAGS) -fPIC -c $< -o $@
define PIC_RULES
$(PIC)/$(1)/%.o: %.c $(FSW_ALL)
	@mkdir -p $$(@D)
	$(Q)$$(CC) $$(HOST_FLAGS) $$(DEPFLAGS) $$(def_$(1)) -fPIC -c $$< -o $$@
endef
$(foreach p,$(PRECISIONS),$(eval $(call PIC_RULES,$(p))))
GROUND_OBJ := $(patsubst fsw/%.c,$(PIC)/fsw/%.o,$(FSW_TU)) \
              $(patsubst %.c,$(PIC)/f64/%.o,$(SIM_SRC) sim_host/ground.c) \
              $(foreach p,$(PRECISIONS),$(PIC)/$(p)/sim_host/ground_prec.o $(PIC)/$(p)/sim_host/avg_run.o) \
              $(PIC)/f32/sim_host/module_init.o
$(GROUND): $(GROUND_OBJ)
	$(Q)$(CC) -shared -Wl,-z,defs -o $@ $^ -lm

# The package's tests (pytest): against the CLI's output (build/host/lvec-sim).
PY_DIR := sim_host/python
python-tests: $(GROUND) $(HOST)/lvec-sim | $(DEPS_STAMP)
	@PYTHONPATH=$(CURDIR)/$(PY_DIR) PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg LVEC_SIM=$(CURDIR)/$(HOST)/lvec-sim \
	  $(PYTHON) -m pytest -q -p no:cacheprovider $(PY_DIR)/tests

# ---- accuracy of the flight module (docs/accuracy.md) ------------------------
ACC_OBJ := $(HOST)/f64/obj/sim_host/accuracy.o $(SIM_F32_OBJ) \
           $(HOST)/f32/obj/sim_host/avg_run.o $(HOST)/f64/obj/sim_host/avg_run.o
$(HOST)/lvec-accuracy: $(ACC_OBJ) $(HOST)/f64/libtsup.a $(HOST)/f64/libsim.a $(HOST)/f64/liblvec.a
	$(Q)$(CC) -Wl,--start-group $^ -Wl,--end-group -lm -lpthread -o $@
.PHONY: accuracy accuracy-check
accuracy: $(HOST)/lvec-accuracy
	$(HOST)/lvec-accuracy --md docs/accuracy.md

# ---- the test suites ---------------------------------------------------------
TEST_BINS := $(foreach v,$(VARIANTS),$(addprefix $(HOST)/$(v)/,$(call tests_of,$(v))))
host-tests: $(TEST_BINS)
	@bash tools/run-tests.sh $(TEST_BINS)
cli-tests: $(HOST)/lvec-sim
	@bash test/cli/test_cli.sh $(HOST)/lvec-sim
accuracy-check: $(HOST)/lvec-accuracy
	@set -o pipefail; $(HOST)/lvec-accuracy --check | tail -1

# Everything `make test` runs, in one place (the suites are defined here and
# in mk/*.mk; none of them installs anything: `make test` runs `make deps` first).
TEST_SUITES := host-tests cli-tests python-tests consumer-tests accuracy-check fpe-tests coverage lint \
               fuzz-short target-smoke target-test target-example layout-check mutate-check
test:
	@$(MAKE) --no-print-directory deps
	@$(MAKE) --no-print-directory test-suites
test-suites: $(TEST_SUITES)
	@echo "make test: $(words $(TEST_SUITES)) suites passed: $(TEST_SUITES)"

demo:
	@$(MAKE) --no-print-directory deps
	@$(MAKE) --no-print-directory $(HOST)/lvec-sim $(HOST)/lvec-plot
	@bash tools/demo.sh $(HOST)/lvec-sim

clean:
	rm -rf $(BUILD)

# keep objects between runs
.SECONDARY:


# ---- the generated tables of docs/interface.md --------------------------------
$(HOST)/gen_layout_%: tools/gen_layout.c $(FSW_ALL)
	@mkdir -p $(@D)
	$(Q)$(CC) $(HOST_FLAGS) $(def_$*) tools/gen_layout.c fsw/lvec_common.c -lm -o $@
.PHONY: layout-doc layout-check loops-doc
layout-doc: $(HOST)/gen_layout_f32 $(HOST)/gen_layout_f64
	@bash tools/layout-doc.sh $^ docs/interface.md docs/interface.md
	@echo "layout-doc: docs/interface.md tables regenerated"
loops-doc:
	@$(PYTHON) tools/loop-bounds.py --doc docs/robustness.md docs/robustness.md
	@echo "loops-doc: docs/robustness.md loop-bound table regenerated"
layout-check: $(HOST)/gen_layout_f32 $(HOST)/gen_layout_f64
	@bash tools/layout-doc.sh $^ docs/interface.md $(BUILD)/interface.md.check
	@diff -q docs/interface.md $(BUILD)/interface.md.check >/dev/null || \
	  { diff docs/interface.md $(BUILD)/interface.md.check | head -20; \
	    echo "layout-check: docs/interface.md is stale: run make layout-doc" >&2; exit 1; }
	@echo "layout-check: docs/interface.md tables match the field tables"
	@mkdir -p $(BUILD) && $(PYTHON) tools/loop-bounds.py --doc docs/robustness.md $(BUILD)/robustness.md.check
	@diff -q docs/robustness.md $(BUILD)/robustness.md.check >/dev/null || \
	  { diff docs/robustness.md $(BUILD)/robustness.md.check | head -20; \
	    echo "layout-check: the loop-bound table of docs/robustness.md is stale: run make loops-doc" >&2; exit 1; }
	@echo "layout-check: every loop in fsw/ has a bound comment, docs/robustness.md lists them"

-include $(sort $(wildcard mk/*.mk))
-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
