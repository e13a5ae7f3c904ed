# lvec - top-level build.
#   make            host library (float + double) and build/host/lvec-sim
#   make demo       run lvec-sim on the built-in scenario, show the L track
#   make test       every configuration: f32, f64, each also under ASan+UBSan
#   make clean
# Other targets come from mk/*.mk (cross builds, bench, size, ...).

SHELL := /bin/bash
BUILD := build
HOST := $(BUILD)/host
CC ?= gcc
PRECISIONS := f32 f64

WARN := -std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion -Werror
FSW_FLAGS := $(WARN) -ffreestanding -fno-common -fno-math-errno -ffp-contract=off -O2 -g -Ifsw -Ihal
HOST_FLAGS := $(WARN) -O2 -g -Ifsw -Ihal -Iport/host -Isim_host -Itest/support -Itest -D_DEFAULT_SOURCE
SAN_FLAGS := -O1 -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer

def_f32 := -DLVEC_DOUBLE=0
def_f64 := -DLVEC_DOUBLE=1

FSW_SRC := $(sort $(wildcard fsw/*.c))
PORT_SRC := $(sort $(wildcard port/host/*.c hal/*.c))
SIM_MAINS := sim_host/main.c sim_host/avg_run.c sim_host/accuracy.c sim_host/validate.c sim_host/montecarlo.c sim_host/plot.c
SIM_SRC := $(sort $(filter-out $(SIM_MAINS),$(wildcard sim_host/*.c)))
TEST_SRC := $(sort $(wildcard test/test_*.c))
TSUP_SRC := $(sort $(wildcard test/support/*.c))
TESTS := $(patsubst test/%.c,%,$(TEST_SRC))

# Variants: <precision> and <precision>-san.
VARIANTS := $(PRECISIONS) $(addsuffix -san,$(PRECISIONS))
prec = $(firstword $(subst -, ,$(1)))
san = $(if $(findstring -san,$(1)),$(SAN_FLAGS))

.PHONY: all deps demo test clean host-tests
all: $(HOST)/lvec-sim $(foreach p,$(PRECISIONS),$(HOST)/$(p)/liblvec.a)

# ---- dependencies (Debian packages, installed only when missing) -------------
DEPS_STAMP := $(BUILD)/.deps
$(DEPS_STAMP):
	@bash tools/need-pkgs.sh libcmocka-dev
	@mkdir -p $(BUILD) && touch $@
deps: $(DEPS_STAMP)

# ---- per-variant rules -------------------------------------------------------
define VARIANT_RULES
$(HOST)/$(1)/fsw/%.o: fsw/%.c $(wildcard fsw/*.h) | $(DEPS_STAMP)
	@mkdir -p $$(@D)
	$$(CC) $$(FSW_FLAGS) $$(def_$(call prec,$(1))) $(call san,$(1)) -c $$< -o $$@
$(HOST)/$(1)/obj/%.o: %.c $(wildcard fsw/*.h hal/*.h port/host/*.h sim_host/*.h test/support/*.h) | $(DEPS_STAMP)
	@mkdir -p $$(@D)
	$$(CC) $$(HOST_FLAGS) $$(def_$(call prec,$(1))) $(call san,$(1)) -c $$< -o $$@
$(HOST)/$(1)/liblvec.a: $(patsubst fsw/%.c,$(HOST)/$(1)/fsw/%.o,$(FSW_SRC))
	@rm -f $$@ && ar rcs $$@ $$^
$(HOST)/$(1)/libsim.a: $(patsubst %.c,$(HOST)/$(1)/obj/%.o,$(PORT_SRC) $(SIM_SRC))
	@rm -f $$@ && ar rcs $$@ $$^
$(HOST)/$(1)/libtsup.a: $(patsubst %.c,$(HOST)/$(1)/obj/%.o,$(TSUP_SRC))
	@rm -f $$@ && ar rcs $$@ $$^
$(HOST)/$(1)/test_%: $(HOST)/$(1)/obj/test/test_%.o $(HOST)/$(1)/libtsup.a $(HOST)/$(1)/libsim.a $(HOST)/$(1)/liblvec.a
	$$(CC) $(call san,$(1)) -Wl,--start-group $$^ -Wl,--end-group -lcmocka -lm -lpthread -o $$@
endef
$(foreach v,$(VARIANTS),$(eval $(call VARIANT_RULES,$(v))))

# ---- host CLI: links the float and the double flight module ------------------
CLI_OBJ := $(HOST)/f64/obj/sim_host/main.o \
           $(HOST)/f32/obj/sim_host/avg_run.o $(HOST)/f64/obj/sim_host/avg_run.o
$(HOST)/lvec-sim: $(CLI_OBJ) $(HOST)/f64/libsim.a $(HOST)/f32/liblvec.a $(HOST)/f64/liblvec.a
	$(CC) -Wl,--start-group $^ -Wl,--end-group -lm -lpthread -o $@

# ---- accuracy of the flight module (docs/accuracy.md) ------------------------
ACC_OBJ := $(HOST)/f64/obj/sim_host/accuracy.o \
           $(HOST)/f32/obj/sim_host/avg_run.o $(HOST)/f64/obj/sim_host/avg_run.o
$(HOST)/lvec-accuracy: $(ACC_OBJ) $(HOST)/f64/libtsup.a $(HOST)/f64/libsim.a $(HOST)/f32/liblvec.a $(HOST)/f64/liblvec.a
	$(CC) -Wl,--start-group $^ -Wl,--end-group -lm -lpthread -o $@
.PHONY: accuracy accuracy-check
accuracy: $(HOST)/lvec-accuracy
	$(HOST)/lvec-accuracy --md docs/accuracy.md

# ---- tests -------------------------------------------------------------------
TEST_BINS := $(foreach v,$(VARIANTS),$(addprefix $(HOST)/$(v)/,$(TESTS)))
TEST_EXTRA ?=
host-tests: $(TEST_BINS) $(HOST)/lvec-sim
	@bash tools/run-tests.sh $(TEST_BINS)
	@bash test/cli/test_cli.sh $(HOST)/lvec-sim
accuracy-check: $(HOST)/lvec-accuracy
	@set -o pipefail; $(HOST)/lvec-accuracy --check | tail -1
test: host-tests accuracy-check $(TEST_EXTRA)
	@echo "suites: $(words $(TEST_BINS) cli accuracy $(filter-out test,$(TEST_SUITES))) passed, 0 failed"

demo: $(HOST)/lvec-sim
	@bash tools/demo.sh $(HOST)/lvec-sim

clean:
	rm -rf $(BUILD)

# keep objects between runs
.SECONDARY:

-include $(sort $(wildcard mk/*.mk))
