# A consumer of the installed lvec through pkg-config (test/consumers/run.sh):
#   make [O=outdir]      consumer (shared libraries) and consumer_static
PKG_CONFIG ?= pkg-config
O ?= .
CFLAGS := -std=c99 -O2 -Wall -Wextra -Werror $(shell $(PKG_CONFIG) --cflags lvec-f32 lvec-f64)
LIBS := $(shell $(PKG_CONFIG) --libs lvec-f32 lvec-f64)
LIBDIR := $(shell $(PKG_CONFIG) --variable=libdir lvec-f32)

all: $(O)/consumer $(O)/consumer_static
$(O)/consumer: ../consumer.c
	$(CC) $(CFLAGS) $< $(LIBS) -o $@
# the same program with the static libraries (both carry lvec_common.o; the link takes one)
$(O)/consumer_static: ../consumer.c
	$(CC) $(CFLAGS) $< $(LIBDIR)/liblvec_f32.a $(LIBDIR)/liblvec_f64.a -o $@
