/* The stages every system shares, built into the host with the plugin vtable
 * so that the chain treats them like plugins. */
#ifndef CHUTEPERF_BUILTIN_H
#define CHUTEPERF_BUILTIN_H

#include "chuteperf/plugin.h"

extern const chute_plugin builtin_line_deployment;
extern const chute_plugin builtin_inflation;
extern const chute_plugin builtin_descent;

#endif
