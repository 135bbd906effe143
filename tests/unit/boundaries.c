/* Every declared boundary: each parameter of every table (the host's
 * sections, the built-in stages, every shipped plugin) at exactly its
 * minimum and maximum (accepted, the value exact) and just outside (the next
 * double beyond, refused with the bound named); every enumeration's choices
 * and a near miss; the booleans; integer counts one beyond their range.
 * The values are written in the SI unit, whose conversion is exact, so a
 * bound moved by one ulp, or made exclusive, fails here.
 *
 * usage: test_boundaries (CHUTEPERF_PLUGIN_PATH names the built plugins) */
#include "check.h"

#include "plugins/canopy.h"

#include "chuteperf/physics.h"

#include "system/config.h"
#include "plugins/loader.h"
#include "system/units.h"

#include <float.h>
#include <stdlib.h>

static units *u;
static int n_params;

/* Write v in the SI unit of dim, with every digit. */
static void si_text(char *buf, size_t len, double v, chute_dimension dim)
{
    if (dim == CHUTE_DIM_NONE)
        snprintf(buf, len, "%.17g", v);
    else
        snprintf(buf, len, "%.17g %s", v, units_si_symbol(dim));
}

/* Just outside a bound: the next double beyond it (for 0, the smallest
 * normal number, so the text stays an ordinary number). */
static double beyond(double bound, double direction)
{
    if (bound == 0.0)
        return direction * DBL_MIN;
    return nextafter(bound, direction * INFINITY);
}

static void real_bounds(const char *where, const chute_param *p, int minor)
{
    union {
        double d[64];
        chute_list l;       /* ABI 1.1's list */
        chute_list_1_0 l0;  /* ABI 1.0's */
    } field;
    char text[128], msg[512];
    const double at[2] = {p->min, p->max};
    for (int k = 0; k < 2; k++) {
        si_text(text, sizeof text, at[k], p->dim);
        memset(&field, 0, sizeof field);
        int rc = config_parse_param(u, p, minor, text, &field, msg, sizeof msg);
        CHECK(rc == 0, "%s '%s' = '%s' (its %s) refused: %s", where, p->key, text,
              k ? "maximum" : "minimum", msg);
        if (rc == 0 && p->kind == CHUTE_PARAM_REAL)
            CHECK(field.d[0] == at[k], "%s '%s' = '%s' gave %.17g", where, p->key, text,
                  field.d[0]);
        if (rc == 0 && p->kind == CHUTE_PARAM_LIST) {
            /* ABI 1.1's list points at the values, 1.0's holds them. */
            const chute_list *l = &field.l;
            const chute_list_1_0 *l0 = &field.l0;
            double first = minor ? (l->v ? l->v[0] : NAN) : l0->v[0];
            CHECK(l->n == 1 && first == at[k], "%s '%s' = '%s' gave %d items", where, p->key,
                  text, l->n);
            if (minor)
                free((void *)l->v);
        }
        double out = beyond(at[k], k ? 1.0 : -1.0);
        si_text(text, sizeof text, out, p->dim);
        rc = config_parse_param(u, p, minor, text, &field, msg, sizeof msg);
        CHECK(rc != 0, "%s '%s' = '%s' (beyond its %s) accepted", where, p->key, text,
              k ? "maximum" : "minimum");
        if (rc != 0)
            CHECK_CONTAINS(msg, k ? "is above the maximum" : "is below the minimum", p->key);
    }
    /* A list: the bounds as items among others. */
    if (p->kind == CHUTE_PARAM_LIST) {
        char list[400], lo[128], hi[128];
        si_text(lo, sizeof lo, p->min, p->dim);
        si_text(hi, sizeof hi, p->max, p->dim);
        snprintf(list, sizeof list, "%s, %s, %s", lo, hi, lo);
        CHECK(config_parse_param(u, p, minor, list, &field, msg, sizeof msg) == 0,
              "%s '%s' = '%s' refused: %s", where, p->key, list, msg);
        if (minor)
            free((void *)field.l.v);
        si_text(hi, sizeof hi, beyond(p->max, 1.0), p->dim);
        snprintf(list, sizeof list, "%s, %s", lo, hi);
        CHECK(config_parse_param(u, p, minor, list, &field, msg, sizeof msg) != 0,
              "%s '%s' = '%s' accepted", where, p->key, list);
    }
}

static void int_bounds(const char *where, const chute_param *p, int minor)
{
    int field[64];
    char text[64], msg[512];
    const double at[4] = {p->min, p->max, p->min - 1, p->max + 1};
    for (int k = 0; k < 4; k++) {
        snprintf(text, sizeof text, "%.0f", at[k]);
        int rc = config_parse_param(u, p, minor, text, field, msg, sizeof msg);
        if (k < 2)
            CHECK(rc == 0 && field[0] == (int)at[k], "%s '%s' = '%s' (a bound): %s", where,
                  p->key, text, msg);
        else
            CHECK(rc != 0 && strstr(msg, k == 2 ? "below the minimum" : "above the maximum"),
                  "%s '%s' = '%s' (beyond a bound) accepted", where, p->key, text);
    }
}

static void enum_choices(const char *where, const chute_param *p, int minor)
{
    int field[64];
    char msg[512], near[96];
    for (int i = 0; p->choices[i]; i++) {
        CHECK(config_parse_param(u, p, minor, p->choices[i], field, msg, sizeof msg) == 0 &&
                  field[0] == i,
              "%s '%s' = '%s': %s", where, p->key, p->choices[i], msg);
        snprintf(near, sizeof near, "%sx", p->choices[i]);
        CHECK(config_parse_param(u, p, minor, near, field, msg, sizeof msg) != 0, "%s '%s' = '%s' accepted",
              where, p->key, near);
    }
}

static void bool_values(const char *where, const chute_param *p, int minor)
{
    static const char *const yes[] = {"yes", "true", "on", "1"};
    static const char *const no[] = {"no", "false", "off", "0"};
    int field[64];
    char msg[512];
    for (int i = 0; i < 4; i++) {
        CHECK(config_parse_param(u, p, minor, yes[i], field, msg, sizeof msg) == 0 && field[0] == 1,
              "%s '%s' = '%s'", where, p->key, yes[i]);
        CHECK(config_parse_param(u, p, minor, no[i], field, msg, sizeof msg) == 0 && field[0] == 0,
              "%s '%s' = '%s'", where, p->key, no[i]);
    }
    CHECK(config_parse_param(u, p, minor, "2", field, msg, sizeof msg) != 0, "%s '%s' = '2' accepted",
          where, p->key);
}

static void table(const char *where, const chute_param *t, int minor)
{
    for (const chute_param *p = t; p->key; p++) {
        switch (p->kind) {
        case CHUTE_PARAM_REAL:
        case CHUTE_PARAM_LIST:
            real_bounds(where, p, minor);
            break;
        case CHUTE_PARAM_INT:
            int_bounds(where, p, minor);
            break;
        case CHUTE_PARAM_ENUM:
            enum_choices(where, p, minor);
            break;
        case CHUTE_PARAM_BOOL:
            bool_values(where, p, minor);
            break;
        default:
            continue; /* [system]'s free text */
        }
        n_params++;
    }
}

/* The host's own tables meet the rules the loader holds a 1.1 plugin's to
 * (no unused default, a choice's range its indices, defaults in range):
 * checked as the table of a plugin that owns a config_system. */
static int nop_create(const chute_host *h, const chute_system *s, const void *c, void **self,
                      char *err, size_t errlen)
{
    (void)h, (void)s, (void)c, (void)self, (void)err, (void)errlen;
    return CHUTE_OK;
}
static int nop_run(void *self, chute_state *st, char *err, size_t errlen)
{
    (void)self, (void)st, (void)err, (void)errlen;
    return CHUTE_OK;
}
static void nop_destroy(void *self)
{
    (void)self;
}

static void host_table_rules(const char *where, const chute_param *t)
{
    chute_param copy[64];
    size_t n = 0;
    for (const chute_param *p = t; p->key && n + 1 < 64; p++)
        if (p->kind < CHUTE_PARAM_KIND_COUNT_) /* not [system]'s free text */
            copy[n++] = *p;
    copy[n] = (chute_param)CHUTE_PARAM_END;
    const chute_plugin fake = {.hdr = CHUTE_ABI_HEADER(chute_plugin), .id = "host_table",
                               .summary = "a host table", .params = copy,
                               .config_size = sizeof(config_system), .create = nop_create,
                               .run = nop_run, .destroy = nop_destroy};
    char err[512] = "";
    CHECK(loader_check_plugin(&fake, where, err, sizeof err) == 0, "%s", err);
}

/* An int parameter's range may reach +-1e9, not beyond. */
static void int_range_edges(void)
{
    static const double mins[] = {-1e9, -1e9 - 1, 0, 0}, maxs[] = {1e9, 0, 1e9 + 1, 1e9};
    for (int k = 0; k < 4; k++) {
        chute_param t[2] = {{"n", "a count", CHUTE_PARAM_INT, CHUTE_DIM_NONE,
                             CHUTE_PARAM_REQUIRED, mins[k], maxs[k], 0, NULL, 0},
                            CHUTE_PARAM_END};
        const chute_plugin fake = {.hdr = CHUTE_ABI_HEADER(chute_plugin), .id = "ints",
                                   .summary = "int ranges", .params = t,
                                   .config_size = sizeof(int), .create = nop_create,
                                   .run = nop_run, .destroy = nop_destroy};
        char err[512] = "";
        int rc = loader_check_plugin(&fake, "ints", err, sizeof err);
        if (k == 0 || k == 3)
            CHECK(rc == 0, "int range [%g, %g] refused: %s", mins[k], maxs[k], err);
        else
            CHECK(rc != 0 && strstr(err, "does not fit an int"), "int range [%.10g, %.10g] "
                  "accepted (%s)", mins[k], maxs[k], err);
    }
}

/* [canopy] type's choices are the canopy modules, in order; the four types
 * of ABI 1.0 keep their chute_canopy_type values, and every module's
 * constants are its own (id, header, a source for every constant). */
static void canopy_modules(void)
{
    CHECK(canopy_count() == CANOPY_TYPES, "%zu modules for %d ids", canopy_count(), CANOPY_TYPES);
    for (size_t i = 0; i < canopy_count(); i++) {
        const canopy_module *m = canopy_at(i);
        const chute_canopy_constants *c = m->constants;
        CHECK(strcmp(m->id, canopy_type_ids[i]) == 0 && strcmp(c->id, m->id) == 0,
              "module %zu is '%s', its choice '%s', its constants '%s'", i, m->id,
              canopy_type_ids[i], c->id);
        CHECK(canopy_find(m->id) == m, "canopy_find('%s')", m->id);
        CHECK(i >= 4 || m->legacy_type == (int)i, "'%s' keeps chute_canopy_type %zu", m->id, i);
        CHECK(c->hdr.size == sizeof *c && c->hdr.major == CHUTE_ABI_MAJOR, "'%s': header", m->id);
        CHECK((c->fill_law == CHUTE_FILL_HAAK) == (c->filling != NULL), "'%s': a Haak law has "
              "its constants, another none", m->id);
        const chute_constant *k[] = {&c->growth_exponent, &c->cx, &c->fill_constant, &c->cd0,
                                     &c->added_mass_coefficient, &c->projected_diameter_ratio};
        for (size_t j = 0; j < 6; j++)
            CHECK(k[j]->source && k[j]->source[0] && (isnan(k[j]->value) || k[j]->value > 0),
                  "'%s': constant %zu has a source and a positive value or none", m->id, j);
        /* the constants lie in the ranges the file's overrides have */
        CHECK(isnan(c->cx.value) || (c->cx.value >= 1 && c->cx.value <= 5), "'%s': C_x", m->id);
        CHECK(isnan(c->growth_exponent.value) ||
                  (c->growth_exponent.value >= 0.5 && c->growth_exponent.value <= 10),
              "'%s': j", m->id);
    }
    CHECK(canopy_type_ids[CANOPY_TYPES] == NULL && canopy_find("no_such") == NULL,
          "the ids end; an unknown type has no module");
}

/* An enumeration's default is one of its choices: the last one too. */
static void enum_default_edges(void)
{
    static const char *const choices[] = {"one", "two", "three", NULL};
    for (int k = 0; k < 3; k++) {
        chute_param t[2] = {{"pick", "a choice", CHUTE_PARAM_ENUM, CHUTE_DIM_NONE,
                             CHUTE_PARAM_DEFAULT, 0, 2, k, choices, 0},
                            CHUTE_PARAM_END};
        const chute_plugin fake = {.hdr = CHUTE_ABI_HEADER(chute_plugin), .id = "enums",
                                   .summary = "enum defaults", .params = t,
                                   .config_size = sizeof(int), .create = nop_create,
                                   .run = nop_run, .destroy = nop_destroy};
        char err[512] = "";
        CHECK(loader_check_plugin(&fake, "enums", err, sizeof err) == 0,
              "enum default %d of 3 choices refused: %s", k, err);
    }
}

/* The UTF-8 of cp into buf (1 to 4 bytes); its length. */
static size_t utf8_of(unsigned cp, char *buf)
{
    if (cp < 0x80) {
        buf[0] = (char)cp;
        return 1;
    }
    if (cp < 0x800) {
        buf[0] = (char)(0xc0 | (cp >> 6));
        buf[1] = (char)(0x80 | (cp & 0x3f));
        return 2;
    }
    if (cp < 0x10000) {
        buf[0] = (char)(0xe0 | (cp >> 12));
        buf[1] = (char)(0x80 | ((cp >> 6) & 0x3f));
        buf[2] = (char)(0x80 | (cp & 0x3f));
        return 3;
    }
    buf[0] = (char)(0xf0 | (cp >> 18));
    buf[1] = (char)(0x80 | ((cp >> 12) & 0x3f));
    buf[2] = (char)(0x80 | ((cp >> 6) & 0x3f));
    buf[3] = (char)(0x80 | (cp & 0x3f));
    return 4;
}

/* Every format character a summary may not hold (it would reorder or hide
 * what a terminal shows, or show as nothing: the one definition of
 * printable text, text.h, as a system file's), and its neighbours that it
 * may. */
static void format_characters(void)
{
    static const unsigned refused_cp[] = {
        0x200b, 0x200e, 0x200f, 0x2028, 0x2029, 0x202a, 0x202b, 0x202c, 0x202d, 0x202e,
        0x2060, 0x2066, 0x2067, 0x2068, 0x2069, 0xfeff, 0x00ad, 0x034f, 0x061c, 0x115f,
        0x1160, 0x17b4, 0x180e, 0x3164, 0xfe0f, 0xffa0, 0xfff9, 0xfffa, 0xfffb, 0xe0001,
        0xe0020, 0xe007f};
    static const unsigned allowed_cp[] = {0x200d + 0x10, 0x2027, 0x202f, 0x2030, 0x2070, 0x00ae,
                                          0x061b, 0x1810, 0x3165, 0xfffc, 0x1f600};
    size_t n_refused = sizeof refused_cp / sizeof refused_cp[0];
    size_t n_allowed = sizeof allowed_cp / sizeof allowed_cp[0];
    for (size_t k = 0; k < n_refused + n_allowed; k++) {
        int refuse = k < n_refused;
        unsigned cp = refuse ? refused_cp[k] : allowed_cp[k - n_refused];
        char summary[32] = "a ";
        size_t n = utf8_of(cp, summary + 2);
        memcpy(summary + 2 + n, " b", 3);
        chute_param t[1] = {CHUTE_PARAM_END};
        const chute_plugin fake = {.hdr = CHUTE_ABI_HEADER(chute_plugin), .id = "fmt",
                                   .summary = summary, .params = t, .config_size = 0,
                                   .create = nop_create, .run = nop_run, .destroy = nop_destroy};
        char err[512] = "", want[64];
        int rc = loader_check_plugin(&fake, "fmt", err, sizeof err);
        snprintf(want, sizeof want, "character (U+%04X) at byte 2", cp);
        if (refuse)
            CHECK(rc != 0 && strstr(err, want), "U+%04X in a summary: %s", cp,
                  rc ? err : "accepted");
        else
            CHECK(rc == 0, "U+%04X in a summary refused: %s", cp, err);
    }
}

int main(void)
{
    chute_numerics_init(); /* the application sets GSL's handler, once */
    char err[2048];
    u = units_open(err, sizeof err);
    loader *ld = u ? loader_new(NULL, err, sizeof err) : NULL;
    if (!ld) {
        fprintf(stderr, "test_boundaries: %s\n", err);
        return 2;
    }
    static const char *const host[] = {"system", "conditions", "load", "canopy", "lines",
                                       "strength"};
    for (size_t i = 0; i < sizeof host / sizeof host[0]; i++) {
        char where[64];
        snprintf(where, sizeof where, "[%s]", host[i]);
        table(where, config_host_table(host[i]), 1);
        host_table_rules(where, config_host_table(host[i]));
    }
    static const char *const methods[] = {"line_deployment", "inflation", "descent",
                                          "static_line", "pilot_chute", "free_fall",
                                          "extraction", "reefed"};
    for (size_t i = 0; i < sizeof methods / sizeof methods[0]; i++) {
        const chute_plugin *p = NULL;
        int rc = loader_find(ld, methods[i], &p, err, sizeof err);
        CHECK(rc == 0, "method %s: %s", methods[i], err);
        if (rc == 0) {
            char where[64];
            snprintf(where, sizeof where, "[%s]", methods[i]);
            table(where, p->params, p->hdr.minor);
        }
    }
    printf("%d parameters checked at their boundaries\n", n_params);
    CHECK(n_params >= 40, "only %d parameters found", n_params);
    loader_free(ld);
    units_close(u);
    int_range_edges();
    canopy_modules();
    format_characters();
    enum_default_edges();
    return check_summary("test_boundaries");
}
