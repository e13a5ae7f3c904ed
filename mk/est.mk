# mk/est.mk - the estimator's report (docs/estimation.md).
#   make est-report   docs/estimation.md and docs/fig/est/predict.svg from
#                     tools/est_report.c, the f32 and f64 runs of test_jac and
#                     test_est (the same runs `make test` asserts), build/bench.csv
#                     (make bench) and build/size.txt (make size); the figure has a
#                     directory of its own (make validate clears docs/fig/*.svg)
# The tests themselves are test/test_jac.c, test/test_est.c, test/test_noa1.c,
# built and run by `make test` like every test.

EST_DIR := $(BUILD)/est
EST_TESTS := test_jac test_est
$(HOST)/f32/obj/tools/est_report.o: tools/est_report.c $(FSW_ALL) test/support/est_sim.h
	@mkdir -p $(@D)
	$(Q)$(CC) $(HOST_FLAGS) $(DEPFLAGS) $(def_f32) -c $< -o $@
$(HOST)/est-report: $(HOST)/f32/obj/tools/est_report.o $(HOST)/f32/libtsup.a $(HOST)/f32/libsim.a \
                    $(HOST)/f32/liblvec.a
	$(Q)$(CC) -Wl,--start-group $^ -Wl,--end-group -lm -lpthread -o $@
.PHONY: est-report
est-report: $(HOST)/est-report $(foreach p,$(PRECISIONS),$(addprefix $(HOST)/$(p)/,$(EST_TESTS))) \
            $(BUILD)/bench.csv $(SIZE_TXT)
	@mkdir -p $(EST_DIR) docs/fig/est
	@for p in $(PRECISIONS); do : > $(EST_DIR)/test_$$p.txt; \
	  for t in $(EST_TESTS); do $(HOST)/$$p/$$t >> $(EST_DIR)/test_$$p.txt 2>&1 || exit 1; done; done
	$(HOST)/est-report --md docs/estimation.md --svg docs/fig/est/predict.svg \
	  --test32 $(EST_DIR)/test_f32.txt --test64 $(EST_DIR)/test_f64.txt --bench $(BENCH_CSV) --size $(SIZE_TXT)
