# mk/install.mk - the installed form of lvec (docs/install.md). Included by
# the top Makefile (uses HOST, PIC, FSW_TU, CROSS_TARGETS, PRECISIONS, GROUND,
# PYTHON from there and from mk/cross.mk).
#
#   make install [PREFIX=/usr/local] [DESTDIR=]
#       PREFIX/include/lvec/        lvec.h, lvec_config.h, lvec_fields.h, lvec_short.h
#       PREFIX/lib/                 liblvec_f32.a, liblvec_f64.a and liblvec_f32.so, liblvec_f64.so
#                                   (.so.VERSION, soname .so.MAJOR): the host module of each precision
#       PREFIX/lib/lvec/<target>/   liblvec_f32.a, liblvec_f64.a for m4f and rv32 (make cross)
#       PREFIX/lib/pkgconfig/       lvec-f32.pc, lvec-f64.pc
#       PREFIX/lib/cmake/lvec/      lvecConfig.cmake, lvecConfigVersion.cmake (find_package(lvec))
#       PREFIX/bin/                 lvec-sim, lvec-plot
#       PYTHON_SITE/lvec/           the Python package and its liblvec_ground.so
#   make consumer-tests     (part of make test) a staged install under build/stage and the two
#                           consumer projects of test/consumers built and run against it

VERSION := 0.1.0
MAJOR := $(firstword $(subst ., ,$(VERSION)))
PREFIX ?= /usr/local
DESTDIR ?=
PYTHON_SITE ?= $(PREFIX)/lib/python3/dist-packages

# ---- the host libraries of each precision: the unity TU and lvec_common.c ------
HOST_LIB := $(HOST)/lib
HOST_LIBS := $(foreach p,$(PRECISIONS),$(HOST_LIB)/liblvec_$(p).a $(HOST_LIB)/liblvec_$(p).so.$(VERSION))
$(HOST_LIB)/liblvec_%.a: $(HOST)/f64/fsw/lvec_%.o $(HOST)/f64/fsw/lvec_common.o
	@mkdir -p $(@D) && rm -f $@ && ar rcs $@ $^
$(HOST_LIB)/liblvec_%.so.$(VERSION): $(PIC)/fsw/lvec_%.o $(PIC)/fsw/lvec_common.o
	@mkdir -p $(@D)
	$(Q)$(CC) -shared -Wl,-soname,liblvec_$*.so.$(MAJOR) -Wl,-z,defs -o $@ $^
all: $(HOST_LIBS)

INSTALL_HDRS := fsw/lvec.h fsw/lvec_config.h fsw/lvec_fields.h fsw/lvec_short.h
PY_PKG := $(wildcard sim_host/python/lvec/*.py)
INSTALL_FROM := $(HOST_LIBS) $(X_LIBS) $(HOST)/lvec-sim $(HOST)/lvec-plot $(GROUND) $(INSTALL_HDRS) $(PY_PKG) \
                $(wildcard mk/pkg/*.in)
subst_pkg = sed -e 's|@PREFIX@|$(2)|g; s|@VERSION@|$(VERSION)|g; s|@MAJOR@|$(MAJOR)|g; \
  s|@CROSS_TARGETS@|$(CROSS_TARGETS)|g; s|@PREC@|$(3)|g; s|@REAL@|$(if $(filter f32,$(3)),float,double)|g' $(1)

# install_to(root, prefix, python): every file under root (DESTDIR + PREFIX) and the
# package under python (DESTDIR + PYTHON_SITE); the generated files name prefix, where
# they will be used. One shell command.
install_to = install -d $(1)/include/lvec $(1)/lib/pkgconfig $(1)/lib/cmake/lvec $(1)/bin $(3)/lvec \
	  $(foreach t,$(CROSS_TARGETS),$(1)/lib/lvec/$(t)) && \
	install -m 644 $(INSTALL_HDRS) $(1)/include/lvec/ && \
	$(foreach p,$(PRECISIONS),install -m 644 $(HOST_LIB)/liblvec_$(p).a $(1)/lib/ && \
	  install -m 755 $(HOST_LIB)/liblvec_$(p).so.$(VERSION) $(1)/lib/ && \
	  ln -sf liblvec_$(p).so.$(VERSION) $(1)/lib/liblvec_$(p).so.$(MAJOR) && \
	  ln -sf liblvec_$(p).so.$(MAJOR) $(1)/lib/liblvec_$(p).so && \
	  $(call subst_pkg,mk/pkg/lvec.pc.in,$(2),$(p)) > $(1)/lib/pkgconfig/lvec-$(p).pc && \
	  $(foreach t,$(CROSS_TARGETS),install -m 644 $(BUILD)/$(t)/$(p)/liblvec.a $(1)/lib/lvec/$(t)/liblvec_$(p).a && )) \
	$(call subst_pkg,mk/pkg/lvecConfig.cmake.in,$(2),) > $(1)/lib/cmake/lvec/lvecConfig.cmake && \
	$(call subst_pkg,mk/pkg/lvecConfigVersion.cmake.in,$(2),) > $(1)/lib/cmake/lvec/lvecConfigVersion.cmake && \
	install -m 755 $(HOST)/lvec-sim $(HOST)/lvec-plot $(1)/bin/ && \
	install -m 644 $(PY_PKG) $(3)/lvec/ && \
	install -m 755 $(GROUND) $(3)/lvec/

.PHONY: install consumer-tests
install: $(INSTALL_FROM)
	$(Q)$(call install_to,$(DESTDIR)$(PREFIX),$(PREFIX),$(DESTDIR)$(PYTHON_SITE))
	@echo "install: lvec $(VERSION) in $(DESTDIR)$(PREFIX) (Python package in $(DESTDIR)$(PYTHON_SITE)/lvec)"

# A staged install (DESTDIR) under build/, at a prefix that does not exist on the
# machine, and the consumers of test/consumers built against it.
STAGE := $(CURDIR)/$(BUILD)/stage
STAGE_PREFIX := /opt/lvec-test
consumer-tests: $(INSTALL_FROM) test/consumers/run.sh test/consumers/consumer.c | $(DEPS_STAMP)
	@rm -rf $(STAGE) $(BUILD)/consumers
	@$(call install_to,$(STAGE)$(STAGE_PREFIX),$(STAGE_PREFIX),$(STAGE)$(STAGE_PREFIX)/lib/python3/dist-packages)
	@bash test/consumers/run.sh $(STAGE) $(STAGE_PREFIX) $(CURDIR)/$(BUILD)/consumers $(PYTHON)
