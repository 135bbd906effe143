# Build the example plugin against the installed chuteperf SDK:
#   make                      (PKG_CONFIG_PATH must find chuteperf-sdk.pc)
#   CHUTEPERF_PLUGIN_PATH=$PWD chuteperf run system.ini
# CFLAGS and LDFLAGS are yours to set; what a plugin needs is added apart.
PKG_CONFIG ?= pkg-config
CFLAGS ?= -O2 -g
SDK_CFLAGS := -std=c11 -Wall -Wextra -fPIC -fvisibility=hidden \
              $(shell $(PKG_CONFIG) --cflags chuteperf-sdk)
# Export only chute_plugin_entry_v1; fail at link time on undefined symbols.
SDK_LDFLAGS := -shared -Wl,-z,defs \
               -Wl,--version-script=$(shell $(PKG_CONFIG) --variable=versionscript chuteperf-sdk)
SDK_LIBS := $(shell $(PKG_CONFIG) --libs chuteperf-sdk)

sail.so: sail.c
	$(CC) $(SDK_CFLAGS) $(CFLAGS) $(SDK_LDFLAGS) $(LDFLAGS) -o $@ $< $(SDK_LIBS)

clean:
	rm -f sail.so

.PHONY: clean
