/* The INI document as read (config_doc.c): its entries and sections,
 * file:line:key errors, --set read as a line.  Internal to system/. */
#ifndef CHUTEPERF_CONFIG_DOC_H
#define CHUTEPERF_CONFIG_DOC_H

#include "system/config_tables.h"

#include <stddef.h>
#include <stdio.h>

typedef struct entry {
    char *section, *key, *value;
    int line;
    int consumed; /* taken by a parser other than its section's table */
} entry;

typedef struct section_rec {
    char *name;
    int line;
} section_rec;

/* Open-addressing doc_index of strings (entries by "section\0key", sections by
 * name), so that parsing stays linear however many keys a file holds: the
 * duplicate checks and every look-up are one probe sequence, not a scan. */
typedef struct doc_index {
    size_t *slot; /* position + 1 in the entries or sections, 0 = empty */
    size_t cap;   /* a power of two, at least twice the count */
} doc_index;

typedef struct ini_doc {
    const char *path;
    FILE *f;
    int line;         /* line the reader last returned */
    char *err;        /* first error, "path:line: ..." */
    size_t errlen;
    int failed;
    entry *entries;
    size_t n_entries, cap_entries;
    section_rec *sections;
    size_t n_sections, cap_sections;
    doc_index by_key, by_section;
    size_t text_bytes;     /* of the entries stored */
    size_t stage_sections; /* sections that are not the host's */
    /* --set: line -(k + 1) is the k-th of these, "section.key=VALUE" */
    const config_set *sets;
    size_t n_sets;
} ini_doc;

char *config_strdup(const char *s);
/* The first failure, "path:line: ..." (a --set's line is negative: the
 * option names it; 0: the file). */
void doc_fail(ini_doc *d, int line, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* Parse d->f (already open) into entries and sections. */
int doc_read(ini_doc *d);
/* --set section.key=VALUE, each read as a line of the file would be. */
int doc_apply_sets(ini_doc *d);
void doc_free(ini_doc *d);
const section_rec *doc_section(const ini_doc *d, const char *name);
entry *doc_get(ini_doc *d, const char *section, const char *key);
/* The entry of a required host key, or NULL with the failure recorded. */
entry *config_require(ini_doc *d, const char *section, const char *key);
/* Any key of [section] that the table does not declare is an error. */
int reject_unknown_keys(ini_doc *d, const char *section, const chute_param *table);

#endif
