# mk/validity.mk - when the averaged theory fails (docs/validity.md).
#   build/host/lvec-validity   the study, the calibration Monte Carlo, the figures
# The Monte Carlo checks the flight module's own class and err_bound
# (fsw/model/validity.c, lvec_*_diag and every prediction); the study's family
# research uses the independent double reference sim_host/validity_ref.c.

VTY_OBJ := $(HOST)/f64/obj/sim_host/validity.o $(HOST)/f64/obj/sim_host/validity_fam.o \
           $(HOST)/f64/obj/sim_host/validity_lab.o $(HOST)/f64/obj/sim_host/montecarlo.o \
           $(HOST)/f32/obj/sim_host/avg_run.o $(HOST)/f64/obj/sim_host/avg_run.o \
           $(HOST)/f32/obj/sim_host/module_init.o
$(HOST)/lvec-validity: $(VTY_OBJ) $(HOST)/f64/libsim.a $(HOST)/f32/liblvec.a $(HOST)/f64/liblvec.a
	$(Q)$(CC) -Wl,--start-group $^ -Wl,--end-group -lm -lpthread -o $@

# test/test_validity.c runs the Monte Carlo check with the flight module of its own
# precision: it links montecarlo.o and avg_run.o of its variant (not in libsim.a); the
# float variants also take the double avg_run.o (avg_time_ms), module_init.o and module, as
# the tools do (every name is precision-suffixed).
# The same for the FP-trap and coverage variants of mk/robust.mk.
VTY_TVARIANTS := $(VARIANTS) $(FPE_VARIANTS) $(COV_VARIANTS)
$(foreach v,$(VTY_TVARIANTS),$(eval $(HOST)/$(v)/test_validity: $(HOST)/$(v)/obj/sim_host/montecarlo.o $(HOST)/$(v)/obj/sim_host/avg_run.o))
$(foreach v,$(filter f32%,$(VTY_TVARIANTS)),$(eval $(HOST)/$(v)/test_validity: \
    $(HOST)/$(patsubst f32%,f64%,$(v))/obj/sim_host/avg_run.o \
    $(HOST)/$(patsubst f32%,f64%,$(v))/obj/sim_host/module_init.o $(HOST)/$(patsubst f32%,f64%,$(v))/liblvec.a))
