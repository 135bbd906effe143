/* What the files of config (system/README.md) share: the host's sections
 * (config_tables_internal.h), the INI document as read (config_doc.h), and
 * the steps of reading a system that one file does for another.  Internal
 * to system/. */
#ifndef CHUTEPERF_CONFIG_INTERNAL_H
#define CHUTEPERF_CONFIG_INTERNAL_H

#include "system/config.h"
#include "system/config_doc.h"
#include "system/config_tables_internal.h"

#include <stdio.h>

/* ---- [conditions] (config_conditions.c) --------------------------------- */

/* The cases: release altitudes, speeds, the landing zone, combine, the
 * path angle.  Returns 0, or -1 with the failure recorded. */
int parse_conditions(ini_doc *d, units *u, config_system *cs);

/* ---- The day's air (config_wind.c) ------------------------------------- */

/* [atmosphere] sounding, then [wind] and [conditions] heading; 0, or -1
 * with the failure recorded. */
int parse_sounding(ini_doc *d, units *u, config_system *cs);
int parse_wind(ini_doc *d, units *u, config_system *cs);

/* ---- Values (config_values.c) ------------------------------------------- */

void format_si(char *buf, size_t len, double v, chute_dimension dim);
/* The next item of a comma-separated value (blanks trimmed); 0 after the
 * last. */
int config_next_item(const char **s, const char **item, size_t *len);
int parse_angle(const char *value, double *rad, char *msg, size_t msglen);
int parse_param_value(units *u, const chute_param *p, int minor, const char *value,
                      void *field, char *msg, size_t msglen);
/* A parameter's value where the file does not give it. */
void set_default(const chute_param *p, void *field);

#endif
