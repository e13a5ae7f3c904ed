# mk/validate.mk - the averaged model against the full dynamics (docs/validation.md)
# and when it fails (docs/validity.md).
#   make validate        O(eps) study on sim_host/scenarios/validate/*.scn, float vs
#                        double, cost, full model vs an independent reference, a
#                        Monte Carlo (VAL_MC samples); writes docs/validation.md and
#                        docs/fig/*.svg from scratch; then the validity study:
#                        families, calibration (VAL_CAL samples, seed VAL_CAL_SEED),
#                        held-out (VAL_HOLD, seed VAL_HOLD_SEED) and the two earlier
#                        held-out sets again (VAL_RECHECK samples each) Monte Carlo,
#                        docs/validity.md and docs/fig/validity_*.svg (~15 min)
#   make montecarlo [N=2000] [SEED=2] [DIST=calib|holdout]
#                        the validity check on one Monte Carlo set, its table to
#                        stdout, exit 1 if a bar is missed (coverage, sharpness, recall)
#   make montecarlo-legacy [N=200] [SEED=20240601]  docs/validation.md's Monte Carlo alone
# build/host/lvec-plot (the track figure of an lvec-sim CSV) is also built here.

VAL_SCN := $(sort $(wildcard sim_host/scenarios/validate/*.scn))
VAL_MC ?= 100
VAL_CAL ?= 2000
VAL_CAL_SEED ?= 2
VAL_HOLD ?= 1000
VAL_HOLD_SEED ?= 9001
VAL_RECHECK ?= 1000
N ?= 2000
SEED ?= 2
DIST ?= calib

VAL_OBJ := $(HOST)/f64/obj/sim_host/validate.o $(HOST)/f64/obj/sim_host/montecarlo.o $(SIM_F32_OBJ) \
           $(HOST)/f32/obj/sim_host/avg_run.o $(HOST)/f64/obj/sim_host/avg_run.o
$(HOST)/lvec-validate: $(VAL_OBJ) $(HOST)/f64/libtsup.a $(HOST)/f64/libsim.a $(HOST)/f32/liblvec.a $(HOST)/f64/liblvec.a
	$(CC) -Wl,--start-group $^ -Wl,--end-group -lm -lpthread -o $@

$(HOST)/lvec-plot: $(HOST)/f64/obj/sim_host/plot.o $(HOST)/f64/libsim.a
	$(CC) $^ -lm -o $@

.PHONY: validate montecarlo montecarlo-legacy
validate: $(HOST)/lvec-validate $(HOST)/lvec-validity
	@mkdir -p docs/fig && rm -f docs/fig/*.svg
	$(HOST)/lvec-validate --md docs/validation.md --fig docs/fig --check --mc $(VAL_MC) $(VAL_SCN)
	$(HOST)/lvec-validity --study --md docs/validity.md --fig docs/fig --cal $(VAL_CAL) --cal-seed $(VAL_CAL_SEED) \
	    --hold $(VAL_HOLD) --hold-seed $(VAL_HOLD_SEED) --recheck $(VAL_RECHECK)
	@echo "wrote docs/validation.md, docs/validity.md and docs/fig/*.svg"

montecarlo: $(HOST)/lvec-validity
	$(HOST)/lvec-validity --mc $(N) --seed $(SEED) --dist $(DIST)

montecarlo-legacy: $(HOST)/lvec-validate
	$(HOST)/lvec-validate --mc $(N) --seed $(SEED)

demo: $(HOST)/lvec-plot
