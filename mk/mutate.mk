# mk/mutate.mk - mutation testing (docs/robustness.md, "Mutation testing").
# Included by the top Makefile (uses TESTS, tests_of, HOST, PRECISIONS).
#
#   make mutate         every mutant of tools/mutants.txt, each in a scratch copy
#                       (build/mutate/<id>), against the host tests of f32 and f64,
#                       the CLI suite and layout-check; score table on stdout,
#                       build/mutate.csv. Not part of make test (~20 min on 2 cores).
#                       MUTATE_ARGS: e.g. --only M01,M02, --all-tests, --keep, --jobs 4
#   make mutate-check   the table alone: every original text occurs exactly once in
#                       its file (part of make test: a table that has rotted fails at once)

MUTATE_BINS := $(foreach p,$(PRECISIONS),$(addprefix $(HOST)/$(p)/,$(call tests_of,$(p))))
MUTATE_JOBS ?= 2
MUTATE_ARGS ?=

.PHONY: mutate mutate-check
mutate: | $(DEPS_STAMP)
	@/usr/bin/python3 tools/mutate.py --jobs $(MUTATE_JOBS) --bins "$(MUTATE_BINS)" $(MUTATE_ARGS)
mutate-check:
	@/usr/bin/python3 tools/mutate.py --check
