# Build the example plugin against the installed chuteperf SDK:
#   make                      (PKG_CONFIG_PATH must find chuteperf-sdk.pc)
#   CHUTEPERF_PLUGIN_PATH=$PWD chuteperf run system.ini
PKG_CONFIG ?= pkg-config
CFLAGS ?= -O2 -g
CFLAGS += -std=c11 -Wall -Wextra -fPIC -fvisibility=hidden \
          $(shell $(PKG_CONFIG) --cflags chuteperf-sdk)
VERSION_SCRIPT := $(shell $(PKG_CONFIG) --variable=versionscript chuteperf-sdk)
LDFLAGS += -shared -Wl,-z,defs -Wl,--version-script=$(VERSION_SCRIPT)
LDLIBS += $(shell $(PKG_CONFIG) --libs chuteperf-sdk)

sail.so: sail.c
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $< $(LDLIBS)

clean:
	rm -f sail.so

.PHONY: clean
