# mk/validate.mk - the averaged model against the full dynamics (docs/validation.md).
#   make validate        O(eps) study on sim_host/scenarios/validate/*.scn, float vs
#                        double, cost, full model vs an independent reference, a
#                        Monte Carlo (VAL_MC samples); writes docs/validation.md and
#                        docs/fig/*.svg from scratch
#   make montecarlo [N=200] [SEED=...]   the Monte Carlo alone, to stdout
# build/host/lvec-plot (the track figure of an lvec-sim CSV) is also built here.

VAL_SCN := $(sort $(wildcard sim_host/scenarios/validate/*.scn))
VAL_MC ?= 100
N ?= 200
SEED ?= 20240601

VAL_OBJ := $(HOST)/f64/obj/sim_host/validate.o $(HOST)/f64/obj/sim_host/montecarlo.o $(SIM_F32_OBJ) \
           $(HOST)/f32/obj/sim_host/avg_run.o $(HOST)/f64/obj/sim_host/avg_run.o
$(HOST)/lvec-validate: $(VAL_OBJ) $(HOST)/f64/libtsup.a $(HOST)/f64/libsim.a $(HOST)/f32/liblvec.a $(HOST)/f64/liblvec.a
	$(Q)$(CC) -Wl,--start-group $^ -Wl,--end-group -lm -lpthread -o $@

$(HOST)/lvec-plot: $(HOST)/f64/obj/sim_host/plot.o $(HOST)/f64/libsim.a
	$(Q)$(CC) $^ -lm -o $@

.PHONY: validate montecarlo
validate: $(HOST)/lvec-validate
	@mkdir -p docs/fig && rm -f docs/fig/*.svg
	$(HOST)/lvec-validate --md docs/validation.md --fig docs/fig --check --mc $(VAL_MC) $(VAL_SCN)
	@echo "wrote docs/validation.md and docs/fig/*.svg"

montecarlo: $(HOST)/lvec-validate
	$(HOST)/lvec-validate --mc $(N) --seed $(SEED)

