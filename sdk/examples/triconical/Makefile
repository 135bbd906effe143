# Build the example canopy module against the installed chuteperf SDK:
#   make                      (PKG_CONFIG_PATH must find chuteperf-sdk.pc)
#   CHUTEPERF_PLUGIN_PATH=$PWD chuteperf run system.ini
# A canopy module is <type>.canopy.so.  CFLAGS and LDFLAGS are yours to set;
# what a module needs is added apart.
PKG_CONFIG ?= pkg-config
CFLAGS ?= -O2 -g
SDK_CFLAGS := -std=c11 -Wall -Wextra -fPIC -fvisibility=hidden \
              $(shell $(PKG_CONFIG) --cflags chuteperf-sdk)
# Export only the entry symbol; fail at link time on undefined symbols.
SDK_LDFLAGS := -shared -Wl,-z,defs \
               -Wl,--version-script=$(shell $(PKG_CONFIG) --variable=versionscript chuteperf-sdk)
SDK_LIBS := $(shell $(PKG_CONFIG) --libs chuteperf-sdk)

triconical.canopy.so: triconical.c
	$(CC) $(SDK_CFLAGS) $(CFLAGS) $(SDK_LDFLAGS) $(LDFLAGS) -o $@ $< $(SDK_LIBS)

clean:
	rm -f triconical.canopy.so

.PHONY: clean
