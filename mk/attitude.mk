# mk/attitude.mk - the measured parts of docs/attitude.md.
#   make attitude-report  test_attitude in double and in float with ATT_STUDY=1 (every a0
#                         scenario of sim_host/scenarios/validate over its whole run at eps,
#                         eps/2 and eps/4, with the bounds of make test asserted; about a
#                         minute), then tools/att_report.c writes its tables into
#                         docs/attitude.md between the "<!-- attitude: begin NAME -->" and
#                         "<!-- attitude: end -->" markers and draws the figures of docs/fig/att (a
#                         directory of its own: make validate clears docs/fig/*.svg)
# The test itself is test/test_attitude.c, built and run by `make test` like every test.

ATT_DIR := $(BUILD)/att
$(HOST)/att-report: $(HOST)/f64/obj/tools/att_report.o $(HOST)/f64/libsim.a
	$(Q)$(CC) $^ -lm -o $@
.PHONY: attitude-report
attitude-report: $(HOST)/att-report $(foreach p,$(PRECISIONS),$(HOST)/$(p)/test_attitude)
	@mkdir -p $(ATT_DIR) docs/fig/att
	@for p in $(PRECISIONS); do \
	  ATT_STUDY=1 $(HOST)/$$p/test_attitude > $(ATT_DIR)/test_$$p.txt 2>&1 || \
	    { tail -40 $(ATT_DIR)/test_$$p.txt; echo "attitude-report: test_attitude ($$p) failed" >&2; exit 1; }; done
	$(HOST)/att-report --doc docs/attitude.md --fig docs/fig/att --test64 $(ATT_DIR)/test_f64.txt \
	  --test32 $(ATT_DIR)/test_f32.txt
