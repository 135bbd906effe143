/* The host's services to a chain's stages (chute_host): log, density,
 * declared results, refused keys, the case's warnings and events. */
#include "engine/chain_internal.h"
#include "system/sounding.h"

#include "chuteperf/physics.h"
#include "base/text.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static void host_log(void *ctx, int level, const char *message)
{
    static const char *const names[] = {"error", "warning", "info", "debug"};
    const stage *s = ctx;
    const char *lv = level >= 0 && level <= CHUTE_LOG_DEBUG ? names[level] : "note";
    if (level > CHUTE_LOG_WARNING || !message)
        return;
    /* At most a line's worth of the plugin's text, ended and cleaned here. */
    char line[1024];
    size_t n = strnlen(message, sizeof line - 1);
    memcpy(line, message, n);
    line[n] = '\0';
    text_sanitize(line, 0);
    fputs("chuteperf: ", stderr);
    text_fputs_clean(s->c->cs->path, stderr);
    fprintf(stderr, ": %s: %s: %s\n", s->p->id, lv, line);
}

static void host_case_warning(void *ctx, const char *message)
{
    stage *s = ctx;
    struct chain *c = s->c;
    if (c->current != s) {
        snprintf(c->misuse, sizeof c->misuse, "case_warning called outside run");
        return;
    }
    if (!message)
        return;
    if (c->n_warnings == CHUTE_CASE_WARNINGS) {
        c->warnings_dropped++;
        return;
    }
    char *w = c->warnings[c->n_warnings++];
    int n = snprintf(w, CHAIN_WARNING, "%s: ", s->p->id);
    size_t k = n > 0 && (size_t)n < CHAIN_WARNING ? (size_t)n : 0;
    size_t len = strnlen(message, CHAIN_WARNING - 1 - k);
    memcpy(w + k, message, len);
    w[k + len] = '\0';
    text_sanitize(w, 0);
}

const char *chain_warning(const chain *c, size_t i, size_t *n, size_t *dropped)
{
    *n = c->n_warnings;
    *dropped = c->warnings_dropped;
    return i < c->n_warnings ? c->warnings[i] : NULL;
}

/* The density of the system's atmosphere: the standard one, or a day
 * warmer by [atmosphere] temperature_offset at the same pressure.  The
 * standard temperature and pressure of the last few altitudes are kept
 * (a case asks for the same ones, and so does each Monte Carlo sample). */
static double system_density(chain *c, double altitude_m)
{
    if (c->cs->sounding) /* the day's: [atmosphere] sounding (docs/wind.md) */
        return sounding_density(c->cs->sounding, altitude_m, NULL, NULL);
    size_t i = 0;
    while (i < c->atm_n && c->atm_alt[i] != altitude_m)
        i++;
    if (i == c->atm_n) {
        double t, p;
        if (isnan(chute_atmosphere_ussa1976(altitude_m, &t, &p)))
            return NAN; /* outside the model */
        if (c->atm_n < CHAIN_ATM_MEMO) {
            i = c->atm_n++;
        } else {
            i = c->atm_next;
            c->atm_next = (c->atm_next + 1) % CHAIN_ATM_MEMO;
        }
        c->atm_alt[i] = altitude_m;
        c->atm_t[i] = t;
        c->atm_p[i] = p;
    }
    double dt = c->cs->temperature_offset_k;
    /* chute_density_ussa1976's quotient where there is no offset */
    return c->atm_p[i] / (CHUTE_GAS_CONSTANT_AIR * (dt == 0.0 ? c->atm_t[i] : c->atm_t[i] + dt));
}

void chain_air_span(const chain *c, double *lo_m, double *hi_m, const char **what)
{
    const sounding *s = c->cs->sounding;
    if (s && s->thermo.n) {
        *lo_m = s->thermo.z_m[0];
        *hi_m = s->thermo.z_m[s->thermo.n - 1];
        *what = "the sounding";
    } else {
        *lo_m = CHUTE_ATMOSPHERE_MIN_M;
        *hi_m = CHUTE_ATMOSPHERE_MAX_M;
        *what = "the atmosphere model";
    }
}

double chain_system_density(chain *c, double altitude_m)
{
    return system_density(c, altitude_m);
}

static double host_density(void *ctx, double altitude_m)
{
    const stage *s = ctx;
    return system_density(s->c, altitude_m);
}

/* A string a plugin passes to a host service during the call (a declared
 * result's name, symbol, help): anywhere in its memory, copied; NULL, or
 * longer than len - 1 bytes, is refused. */
static const char *copy_arg(const char *text, char *out, size_t len)
{
    if (!text)
        return "is missing (NULL)";
    if (strnlen(text, len) >= len)
        return "is too long";
    memcpy(out, text, strlen(text) + 1);
    if (!text_is_clean(out))
        return "is not UTF-8 text without control characters";
    return NULL;
}

/* Names a declared result may not take: the CSV's columns and the JSON's
 * keys beside the results (the margins' members, ...), and the unit
 * suffixes of the CSV's columns, which would make two columns one. */
static const char *reserved_name(const char *name, chute_dimension dim)
{
    static const char *const words[] = {"system", "release_altitude", "landing_altitude",
                                        "v0", "line_strength", "design_factor", "x", "file",
                                        "error", "status", "results", "margins", "events",
                                        "lines", "risers", "extraction_line", "negative"};
    for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
        if (strcmp(name, words[i]) == 0)
            return "is one of the output's own columns or keys";
    static const char *const prefixes[] = {"margin_", "riser_margin_",
                                           "extraction_line_margin_"};
    for (size_t i = 0; i < sizeof prefixes / sizeof prefixes[0]; i++)
        if (strncmp(name, prefixes[i], strlen(prefixes[i])) == 0)
            return "begins like a margin's column";
    static const char *const suffixes[] = {"_lbf", "_n", "_ft", "_m", "_fts", "_ms", "_s",
                                           "_lb", "_kg", "_ft2", "_m2"};
    /* A dimensionless result's column is its bare name (fill_distance_n:
     * n is the fill constant); the columns of two results never meet, which
     * declare_result checks. */
    size_t n = strlen(name);
    for (size_t i = 0; dim != CHUTE_DIM_NONE && i < sizeof suffixes / sizeof suffixes[0]; i++) {
        size_t k = strlen(suffixes[i]);
        if (n > k && strcmp(name + n - k, suffixes[i]) == 0)
            return "ends in a unit suffix of the CSV's columns";
    }
    return NULL;
}

/* Whether the CSV columns of two results, in either unit system, are one:
 * a dimensionless result's is its name, another's <name>_<suffix>. */
static int same_column(const char *a, chute_dimension da, const char *b, chute_dimension db)
{
    static const char *const imperial[CHUTE_DIM_COUNT_] = {"", "_ft", "_ft2", "_lb", "_lbf",
                                                           "_fts", "_s", "_deg"};
    static const char *const si[CHUTE_DIM_COUNT_] = {"", "_m", "_m2", "_kg", "_n", "_ms", "_s",
                                                     "_deg"};
    if ((unsigned)da >= CHUTE_DIM_COUNT_ || (unsigned)db >= CHUTE_DIM_COUNT_)
        return 0; /* refused for its dimension */
    for (int u = 0; u < 2; u++) {
        const char *const *sfx = u ? si : imperial;
        char ca[80], cb[80];
        snprintf(ca, sizeof ca, "%s%s", a, sfx[da]);
        snprintf(cb, sizeof cb, "%s%s", b, sfx[db]);
        if (strcmp(ca, cb) == 0)
            return 1;
    }
    return 0;
}

/* Members whose strength the host's own [strength] keys give. */
static int reserved_member(const char *name)
{
    static const char *const words[] = {"line", "lines", "suspension_line", "suspension_lines",
                                        "riser", "risers", "extraction_line", "design"};
    for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
        if (strcmp(name, words[i]) == 0)
            return 1;
    return 0;
}

static int declare_fail(stage *s, char *err, size_t errlen, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

static int declare_fail(stage *s, char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(s->c->declare_error, sizeof s->c->declare_error, fmt, ap);
    va_end(ap);
    if (err && errlen)
        snprintf(err, errlen, "%s", s->c->declare_error);
    return -1;
}

static int host_declare_result(void *ctx, const chute_result_decl *d, char *err, size_t errlen)
{
    stage *s = ctx;
    struct chain *c = s->c;
    if (c->creating != s) {
        snprintf(c->misuse, sizeof c->misuse, "declare_result called outside create");
        if (err && errlen)
            snprintf(err, errlen, "%s", c->misuse);
        return -1;
    }
    if (!d || d->hdr.major != CHUTE_ABI_MAJOR || d->hdr.size < CHUTE_RESULT_DECL_SIZE_1_1)
        return declare_fail(s, err, errlen, "a result declared without a chute_result_decl "
                                             "header of ABI %d.1", CHUTE_ABI_MAJOR);
    chain_declared r;
    memset(&r, 0, sizeof r);
    const char *why = copy_arg(d->name, r.name, sizeof r.name);
    if (why || !loader_valid_id(r.name))
        return declare_fail(s, err, errlen, "a declared result's name %s",
                            why ? why : "is not [a-z0-9_]+");
    for (int k = 0; k < CHUTE_RESULT_COUNT; k++) {
        static const char *const builtin[] = {
#define X(id, name, symbol, dim, field, column, help) #name,
            CHUTE_RESULTS(X)
#undef X
        };
        if (strcmp(builtin[k], r.name) == 0)
            return declare_fail(s, err, errlen, "result '%s' is a built-in result's name",
                                r.name);
    }
    if ((why = reserved_name(r.name, d->dim)) != NULL)
        return declare_fail(s, err, errlen, "result '%s': the name %s", r.name, why);
    for (size_t k = 0; k < c->n_declared; k++) {
        if (strcmp(c->declared[k].name, r.name) == 0)
            return declare_fail(s, err, errlen, "result '%s' is declared by stage '%s' "
                                                 "already", r.name, c->declared[k].stage);
        if (same_column(c->declared[k].name, c->declared[k].dim, r.name, d->dim))
            return declare_fail(s, err, errlen, "result '%s' would have the CSV column of "
                                                 "result '%s' of stage '%s'", r.name,
                                c->declared[k].name, c->declared[k].stage);
    }
    if ((unsigned)d->dim >= CHUTE_DIM_COUNT_)
        return declare_fail(s, err, errlen, "result '%s': unknown dimension %d", r.name,
                            (int)d->dim);
    if (d->dim == CHUTE_DIM_ANGLE && s->p->hdr.minor < 4)
        return declare_fail(s, err, errlen, "result '%s': dimension %d, an angle, came with "
                                             "ABI 1.4, and the stage declares %d.%d", r.name,
                            (int)d->dim, s->p->hdr.major, s->p->hdr.minor);
    if (d->member < CHUTE_MEMBER_NONE || d->member > CHUTE_MEMBER_OTHER)
        return declare_fail(s, err, errlen, "result '%s': member %d is not a chute_member",
                            r.name, d->member);
    if (d->member != CHUTE_MEMBER_NONE && d->dim != CHUTE_DIM_FORCE)
        return declare_fail(s, err, errlen, "result '%s': a load on a member is a force",
                            r.name);
    if (d->symbol && d->symbol[0]) {
        if ((why = copy_arg(d->symbol, r.symbol, sizeof r.symbol)) != NULL)
            return declare_fail(s, err, errlen, "result '%s': its symbol %s (at most %zu "
                                                 "bytes)", r.name, why, sizeof r.symbol - 1);
    } else {
        snprintf(r.symbol, sizeof r.symbol, "%.*s", (int)sizeof r.symbol - 1, r.name);
    }
    if ((why = copy_arg(d->help, r.help, sizeof r.help)) != NULL || !r.help[0])
        return declare_fail(s, err, errlen, "result '%s': its help %s", r.name,
                            why ? why : "is empty");
    if (d->member == CHUTE_MEMBER_OTHER) {
        if ((why = copy_arg(d->member_name, r.member_name, sizeof r.member_name)) != NULL ||
            !loader_valid_id(r.member_name))
            return declare_fail(s, err, errlen, "result '%s': its member's name %s", r.name,
                                why ? why : "is not [a-z0-9_]+");
        if (reserved_member(r.member_name))
            return declare_fail(s, err, errlen, "result '%s': the member '%s' is one the "
                                                 "host's own [strength] keys name: declare "
                                                 "CHUTE_MEMBER_LINES or _RISERS, or another "
                                                 "name", r.name, r.member_name);
    }
    if (c->n_declared == CHAIN_MAX_DECLARED)
        return declare_fail(s, err, errlen, "more than %d results declared in one chain",
                            CHAIN_MAX_DECLARED);
    r.dim = d->dim;
    r.member = d->member;
    r.stage = s->p->id;
    c->owner[c->n_declared] = s->index;
    c->declared[c->n_declared] = r;
    return (int)c->n_declared++;
}

static void host_set_result(void *ctx, int handle, double value)
{
    stage *s = ctx;
    struct chain *c = s->c;
    /* Only a stage's own results, only while it runs. */
    if (c->current != s) {
        snprintf(c->misuse, sizeof c->misuse, "set_result called outside run");
        return;
    }
    if (handle < 0 || (size_t)handle >= c->n_declared || c->owner[handle] != s->index) {
        snprintf(c->misuse, sizeof c->misuse, "set_result with handle %d, which is not one of "
                                              "its declared results", handle);
        return;
    }
    c->values[handle] = value;
    c->values_have |= (uint64_t)1 << handle;
}

/* The key of the stage's section a refusal is about: one of its parameters
 * (another name is no key of the section, and the message points at the
 * section). */
static void host_refuse_key(void *ctx, const char *key)
{
    stage *s = ctx;
    if (s->c->creating != s) {
        snprintf(s->c->misuse, sizeof s->c->misuse, "refuse_key called outside create");
        return;
    }
    s->refused_key[0] = '\0';
    char name[72];
    if (copy_arg(key, name, sizeof name) != NULL)
        return;
    for (const chute_param *p = s->p->params; p && p->key; p++)
        if (strcmp(p->key, name) == 0) {
            snprintf(s->refused_key, sizeof s->refused_key, "%s", name);
            return;
        }
}

/* The sink of chute_record_event: every event, copied (its name must be a
 * string in the recording stage's object or libchuteperf's), checked as it
 * arrives; a bad one fails the case after the stage. */
void chain_host_event(void *ctx, const chute_event *e)
{
    struct chain *c = ctx;
    if (c->event_error)
        return;
    if (c->events_off) {
        /* Monte Carlo: the events are not reported; their times, speeds and
         * forces are still checked (a stage's bad event fails its case), not
         * their names, which nothing reads */
        if (!isfinite(e->t_s) || e->t_s < 0 || e->t_s < c->last_event_t ||
            isinf(e->v_load_ms) || isinf(e->v_canopy_ms) || isinf(e->force_n) ||
            e->v_load_ms < 0 || e->v_canopy_ms < 0 || e->force_n < 0) {
            snprintf(c->event_why, sizeof c->event_why, "event %zu: its time is negative, not "
                     "finite or before the one before it, or a speed or force is negative or "
                     "infinite", c->n_events + 1);
            c->event_error = c->event_why;
        }
        c->last_event_t = e->t_s;
        c->n_events++;
        return;
    }
    if (c->n_events == CHAIN_MAX_EVENTS) {
        snprintf(c->event_why, sizeof c->event_why, "more than %d events in one case",
                 CHAIN_MAX_EVENTS);
        c->event_error = c->event_why;
        return;
    }
    if (c->n_events == c->cap_events) {
        size_t cap = c->cap_events ? 2 * c->cap_events : 32;
        chute_event *ne = realloc(c->events, cap * sizeof *ne);
        if (ne)
            c->events = ne;
        event_name *nn = ne ? realloc(c->names, cap * sizeof *nn) : NULL;
        if (!ne || !nn) {
            c->event_error = "out of memory for its events";
            return;
        }
        for (size_t i = c->cap_events; i < cap; i++)
            nn[i].src = NULL;
        c->names = nn;
        c->cap_events = cap;
        for (size_t i = 0; i < c->n_events; i++)
            c->events[i].what = c->names[i].shown;
    }
    size_t i = c->n_events;
    event_name *memo = &c->names[i];
    /* The memo's pointer was checked (readable, its NUL within its segment)
     * when the memo was made, so strcmp reads no further than that NUL. */
    if (e->what && e->what == memo->src && memo->by == (const void *)c->current &&
        strcmp(e->what, memo->raw) == 0 && isfinite(e->t_s) && e->t_s >= 0 &&
        (i == 0 || e->t_s >= c->events[i - 1].t_s) && !isinf(e->v_load_ms) &&
        !isinf(e->v_canopy_ms) && !isinf(e->force_n) && !(e->v_load_ms < 0) &&
        !(e->v_canopy_ms < 0) && !(e->force_n < 0)) {
        c->events[i] = *e;
        c->events[i].what = memo->shown;
        c->n_events++;
        return;
    }
    const char *problem = c->current ? loader_text_problem(c->ld, c->current->p, e->what) : NULL;
    if (problem) {
        snprintf(c->event_why, sizeof c->event_why, "event %zu: its name %s", i + 1, problem);
    } else if (!isfinite(e->t_s) || e->t_s < 0 || (i > 0 && e->t_s < c->events[i - 1].t_s)) {
        snprintf(c->event_why, sizeof c->event_why, "event %zu: its time %g s is negative, not "
                 "finite or before the one before it", i + 1, e->t_s);
    } else if (isinf(e->v_load_ms) || isinf(e->v_canopy_ms) || isinf(e->force_n) ||
               e->v_load_ms < 0 || e->v_canopy_ms < 0 || e->force_n < 0) {
        snprintf(c->event_why, sizeof c->event_why,
                 "event %zu: a speed or force is negative or infinite", i + 1);
    } else {
        /* the name copied, cut at CHAIN_EVENT_NAME - 1 bytes; printable
         * ASCII is kept as it is, anything else goes through text_sanitize */
        char *name = memo->shown;
        size_t len = strnlen(e->what, CHAIN_EVENT_NAME - 1);
        memcpy(name, e->what, len);
        name[len] = '\0';
        int cut = e->what[len] != '\0';
        memcpy(memo->raw, name, len + 1);
        memo->src = cut ? NULL : e->what;
        memo->by = c->current;
        for (size_t k = 0; k < len; k++)
            if ((unsigned char)name[k] < 0x20 || (unsigned char)name[k] >= 0x7F) {
                text_sanitize(name, 0);
                break;
            }
        c->events[i] = *e;
        c->events[i].what = memo->shown;
        c->n_events++;
        return;
    }
    c->event_error = c->event_why;
}

chute_host chain_host_of(stage *s)
{
    return (chute_host){.hdr = CHUTE_ABI_HEADER(chute_host),
                        .ctx = s,
                        .log = host_log,
                        .density = host_density,
                        .declare_result = host_declare_result,
                        .set_result = host_set_result,
                        .refuse_key = host_refuse_key,
                        .case_warning = host_case_warning};
}
