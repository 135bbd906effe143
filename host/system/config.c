#include "system/config_internal.h"
#include "system/sounding.h"

#include "system/materials.h"

#include "plugins/canopy.h"

#include "chuteperf/physics.h"
#include "base/suggest.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

const char *config_canopy_suggest(loader *ld, const char *id)
{
    const char *best = ld && loader_valid_id(id) ? loader_suggest_canopy(ld, id) : NULL;
    for (size_t i = 0; i < canopy_count(); i++)
        best = suggest_better(id, canopy_at(i)->id, best);
    /* a prefix of one type's name ("flat" for flat_circular) */
    for (size_t i = 0; !best && i < canopy_count(); i++)
        if (strncmp(canopy_at(i)->id, id, strlen(id)) == 0 && strlen(id) >= 3)
            best = canopy_at(i)->id;
    return best;
}

/* ---- The system --------------------------------------------------------- */

/* Fill `base` from [section] through a parameter table; for a stage, record
 * its keys' lines and own its lists' values. */
static int fill_table(ini_doc *d, units *u, const char *section, const chute_param *table,
                      void *base, const char *owner, int minor, config_stage *st)
{
    const section_rec *sec = doc_section(d, section);
    /* A misspelt key is reported before the required key it leaves out. */
    if (reject_unknown_keys(d, section, table) != 0)
        return -1;
    for (const chute_param *p = table; p->key; p++) {
        if (p->kind == CONFIG_PARAM_CANOPY || p->kind == CONFIG_PARAM_TEXT ||
            p->kind == CONFIG_PARAM_FILE || p->kind == CONFIG_PARAM_DIRECTIONS)
            continue; /* resolve_canopy's, or parsed by hand */
        void *field = (char *)base + p->offset;
        entry *e = doc_get(d, section, p->key);
        if (!e) {
            if (p->need == CHUTE_PARAM_REQUIRED) {
                if (sec)
                    doc_fail(d, sec->line, "[%s] missing required key '%s' (%s)", section,
                             p->key, p->help);
                else
                    doc_fail(d, 0, "missing section [%s]: %s requires '%s' (%s)", section,
                             owner, p->key, p->help);
                return -1;
            }
            set_default(p, field);
            continue;
        }
        char msg[512];
        if (parse_param_value(u, p, minor, e->value, field, msg, sizeof msg) != 0) {
            doc_fail(d, e->line, "[%s] '%s': %s", section, p->key, msg);
            return -1;
        }
        if (st) {
            config_key *k = &st->keys[st->n_keys++];
            snprintf(k->key, sizeof k->key, "%s", p->key);
            k->line = e->line;
            if (p->kind == CHUTE_PARAM_LIST && minor >= 1 && ((chute_list *)field)->v)
                st->lists[st->n_lists++] = (double *)((chute_list *)field)->v;
        }
    }
    return 0;
}

static int parse_chain(ini_doc *d, loader *ld, config_system *cs)
{
    entry *e = config_require(d, "system", "chain");
    if (!e)
        return -1;
    const char *s = e->value;
    size_t items = 1;
    for (const char *c = s; *c; c++)
        items += *c == ',';
    if (items > CONFIG_MAX_CHAIN) {
        doc_fail(d, e->line, "[system] 'chain': %zu stages, more than the %d a chain may have",
                 items, CONFIG_MAX_CHAIN);
        return -1;
    }
    const char *it;
    size_t len;
    while (config_next_item(&s, &it, &len)) {
        if (len == 0) {
            doc_fail(d, e->line, "[system] 'chain': empty item %zu in '%s'", cs->n_stages + 1,
                     e->value);
            return -1;
        }
        config_stage *st = &cs->stages[cs->n_stages];
        if (len >= sizeof st->id) {
            doc_fail(d, e->line, "[system] 'chain': '%.20s...' is not a method id: too long", it);
            return -1;
        }
        memcpy(st->id, it, len);
        st->id[len] = '\0';
        st->line = e->line;
        if (!loader_valid_id(st->id)) {
            doc_fail(d, e->line,
                     "[system] 'chain': '%s' is not a method id: an id is [a-z0-9_]+, never a path",
                     st->id);
            return -1;
        }
        for (size_t i = 0; i < cs->n_stages; i++)
            if (strcmp(cs->stages[i].id, st->id) == 0) {
                doc_fail(d, e->line, "[system] 'chain': '%s' appears twice", st->id);
                return -1;
            }
        char msg[1024];
        if (loader_find(ld, st->id, &st->plugin, msg, sizeof msg) != 0) {
            doc_fail(d, e->line, "[system] 'chain': %s", msg);
            return -1;
        }
        cs->n_stages++;
    }
    return 0;
}

/* Every section must be a host section or a stage of the chain. */
static int check_sections(ini_doc *d, loader *ld, const config_system *cs)
{
    for (size_t i = 0; i < d->n_sections; i++) {
        const char *name = d->sections[i].name;
        if (config_host_table(name))
            continue;
        int in_chain = 0;
        for (size_t k = 0; k < cs->n_stages; k++)
            if (strcmp(cs->stages[k].id, name) == 0)
                in_chain = 1;
        if (in_chain)
            continue;
        const char *best = NULL;
        for (size_t k = 0; k < host_section_count(); k++)
            best = suggest_better(name, host_section_name(k), best);
        for (size_t k = 0; k < cs->n_stages; k++)
            best = suggest_better(name, cs->stages[k].id, best);
        const char *method = loader_valid_id(name) ? loader_suggest(ld, name) : NULL;
        if (method && strcmp(method, name) == 0) {
            char chain_ids[400] = "";
            for (size_t k = 0; k < cs->n_stages; k++) {
                size_t w = strlen(chain_ids);
                snprintf(chain_ids + w, sizeof chain_ids - w, "%s%s", k ? ", " : "",
                         cs->stages[k].id);
            }
            doc_fail(d, d->sections[i].line,
                     "section [%s] configures a method that is not in the chain (%s)", name,
                     chain_ids);
        }
        else if (best)
            doc_fail(d, d->sections[i].line, "unknown section [%s] (did you mean [%s]?)", name,
                     best);
        else
            doc_fail(d, d->sections[i].line,
                     "unknown section [%s]: expected [system], [conditions], [atmosphere], "
                     "[wind], [load], [canopy], [lines], [strength], [dispersion] or a stage "
                     "of the chain", name);
        return -1;
    }
    return 0;
}

/* The canopy type's constants, with the fill constant the file gives in
 * place of the type's (its source then the file's line); the type 1.0 and
 * 1.1 stages see.  A fill constant is refused where the type's filling law
 * has none: it would change nothing. */
static void given_source(char *buf, size_t len, int line)
{
    if (line < 0)
        snprintf(buf, len, "given on the command line");
    else
        snprintf(buf, len, "given in the system file, line %d", line);
}

static int resolve_canopy(ini_doc *d, config_system *cs, loader *ld)
{
    const chute_param *canopy_table = config_host_table("canopy");
    const section_rec *sec = doc_section(d, "canopy");
    cs->canopy_line = sec ? sec->line : 0;
    for (size_t i = 0; canopy_table[i].key && i < 16; i++) {
        entry *e = doc_get(d, "canopy", canopy_table[i].key);
        cs->canopy_key_line[i] = e ? e->line : 0;
    }
    entry *te = doc_get(d, "canopy", "type");
    if (!te) {
        doc_fail(d, cs->canopy_line, "[canopy] missing required key 'type' (%s)",
                 canopy_table[0].help);
        return -1;
    }
    te->consumed = 1;
    const canopy_module *m = NULL;
    char msg[3000];
    if (!*te->value) {
        doc_fail(d, te->line, "[canopy] 'type': no value given");
        return -1;
    }
    if (!(m = canopy_find(te->value)) &&
        (!ld || loader_find_canopy(ld, te->value, &m, msg, sizeof msg) != 0)) {
        const char *meant = ld && strstr(msg, "did you mean") ? NULL
                                                              : config_canopy_suggest(ld, te->value);
        doc_fail(d, te->line, "[canopy] 'type': %s%s%s%s", ld ? msg : "unknown canopy type",
                 meant ? " (did you mean '" : "", meant ? meant : "", meant ? "'?)" : "");
        return -1;
    }
    cs->canopy_module = m;
    cs->canopy = *m->constants;
    if (!isnan(cs->canopy_fill_constant)) {
        entry *e = doc_get(d, "canopy", "fill_constant");
        int line = e ? e->line : 0;
        if (cs->canopy.fill_law != CHUTE_FILL_CONSTANT_N) {
            doc_fail(d, line, "[canopy] 'fill_constant': canopy type '%s' %s, which has no fill "
                              "constant",
                     m->id, cs->canopy.fill_law == CHUTE_FILL_HAAK
                                ? "fills by Haak's filling equation"
                                : "has no finite-mass filling law");
            return -1;
        }
        given_source(cs->canopy_source, sizeof cs->canopy_source, line);
        cs->canopy.fill_constant.value = cs->canopy_fill_constant;
        cs->canopy.fill_constant.source = cs->canopy_source;
    }
    /* As used: what the JSON's parameters show (none where the law takes
     * no fill constant). */
    /* j and C_x the file gives, for the methods beside Eqn 4 */
    const struct {
        const char *key;
        double v;
        chute_constant *k;
        char *source;
    } given[] = {{"growth_exponent", cs->canopy_growth_exponent, &cs->canopy.growth_exponent,
                  cs->canopy_source_j},
                 {"cx", cs->canopy_cx, &cs->canopy.cx, cs->canopy_source_cx},
                 {"added_mass_coefficient", cs->canopy_added_mass,
                  &cs->canopy.added_mass_coefficient, cs->canopy_source_ka},
                 {"projected_diameter_ratio", cs->canopy_dp_ratio,
                  &cs->canopy.projected_diameter_ratio, cs->canopy_source_dp}};
    for (size_t i = 0; i < sizeof given / sizeof given[0]; i++) {
        if (isnan(given[i].v))
            continue;
        entry *e = doc_get(d, "canopy", given[i].key);
        given_source(given[i].source, sizeof cs->canopy_source, e ? e->line : 0);
        given[i].k->value = given[i].v;
        given[i].k->source = given[i].source;
    }
    cs->canopy_fill_constant = cs->canopy.fill_law == CHUTE_FILL_CONSTANT_N
                                   ? cs->canopy.fill_constant.value
                                   : NAN;
    cs->system.canopy_type = m->legacy_type;
    cs->system.canopy = &cs->canopy;
    return 0;
}

/* chute_system.line_damping_ratio from [lines]: damping_ratio as given,
 * else the one whose snatch loses the hysteresis given, else the
 * material's (chute_line_damping_of_hysteresis). */
static void lines_damping(config_system *cs)
{
    const line_material *m = line_material_at(cs->line_material);
    double h = !isnan(cs->line_hysteresis) ? cs->line_hysteresis : m ? m->hysteresis : NAN;
    cs->system.line_damping_ratio = !isnan(cs->line_damping_ratio)
                                        ? cs->line_damping_ratio
                                        : chute_line_damping_of_hysteresis(h);
    cs->line_damping_estimated = isnan(cs->line_damping_ratio) && isnan(cs->line_hysteresis) &&
                                 m && !m->measured;
}

static int resolve_lines(ini_doc *d, config_system *cs)
{
    entry *eh = doc_get(d, "lines", "hysteresis"), *ez = doc_get(d, "lines", "damping_ratio");
    if (eh && ez) {
        doc_fail(d, ez->line > eh->line ? ez->line : eh->line,
                 "[lines] 'damping_ratio' and 'hysteresis' both set the lines' damping: give "
                 "one of them");
        return -1;
    }
    if (cs->line_material == LINE_CUSTOM && !eh && !ez) {
        entry *em = doc_get(d, "lines", "material");
        doc_fail(d, em ? em->line : 0,
                 "[lines] 'material': custom needs 'hysteresis' (the share of a load cycle's "
                 "energy the lines do not give back) or 'damping_ratio'");
        return -1;
    }
    lines_damping(cs);
    return 0;
}

static int parse_members(ini_doc *d, units *u, config_system *cs)
{
    static const chute_param member = {"member_strength", "breaking strength of a member",
                                       CHUTE_PARAM_REAL, CHUTE_DIM_FORCE, CHUTE_PARAM_REQUIRED,
                                       1e-3, 1e9, 0, NULL, 0};
    for (size_t i = 0; i < d->n_entries; i++) {
        entry *e = &d->entries[i];
        if (strcmp(e->section, "strength") != 0 || !is_member_key(e->key))
            continue;
        config_member m = {"", NAN, e->line};
        snprintf(m.name, sizeof m.name, "%.*s", (int)(strlen(e->key) - strlen(MEMBER_SUFFIX)),
                 e->key);
        char msg[512];
        if (!loader_valid_id(m.name)) {
            doc_fail(d, e->line, "[strength] '%s': '%s' is not a member's name ([a-z0-9_]+)",
                     e->key, m.name);
            return -1;
        }
        if (parse_param_value(u, &member, 1, e->value, &m.strength_n, msg, sizeof msg) != 0) {
            doc_fail(d, e->line, "[strength] '%s': %s", e->key, msg);
            return -1;
        }
        config_member *nm = realloc(cs->members, (cs->n_members + 1) * sizeof *nm);
        if (!nm) {
            doc_fail(d, e->line, "out of memory");
            return -1;
        }
        cs->members = nm;
        cs->members[cs->n_members++] = m;
        e->consumed = 1;
    }
    return 0;
}

config_system *config_load(const char *path, units *u, loader *ld, char *err, size_t errlen)
{
    return config_load_with(path, NULL, NULL, 0, u, ld, err, errlen);
}

config_system *config_load_stream(const char *path, FILE *f, units *u, loader *ld, char *err,
                                  size_t errlen)
{
    return config_load_with(path, f, NULL, 0, u, ld, err, errlen);
}

static config_system *load_stream(const char *path, FILE *f, const config_set *sets,
                                  size_t n_sets, units *u, loader *ld, char *err,
                                  size_t errlen);

config_system *config_load_with(const char *path, FILE *f, const config_set *sets,
                                size_t n_sets, units *u, loader *ld, char *err, size_t errlen)
{
    if (f)
        return load_stream(path, f, sets, n_sets, u, ld, err, errlen);
    struct stat st;
    if (stat(path, &st) != 0) {
        snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return NULL;
    }
    if (S_ISDIR(st.st_mode)) {
        snprintf(err, errlen, "%s: is a directory, not a system file", path);
        return NULL;
    }
    f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return NULL;
    }
    config_system *cs = load_stream(path, f, sets, n_sets, u, ld, err, errlen);
    fclose(f);
    return cs;
}

/* The --set values as "--set 'text'", for config_where. */
static int keep_sets(config_system *cs, const config_set *sets, size_t n_sets)
{
    if (n_sets && !(cs->sets = calloc(n_sets, sizeof *cs->sets)))
        return -1;
    for (size_t k = 0; k < n_sets; k++)
    {
        size_t len = strlen(sets[k].option) + strlen(sets[k].text) + 4;
        if (!(cs->sets[k] = malloc(len)))
            return -1;
        cs->n_sets++;
        snprintf(cs->sets[k], len, "%s '%s'", sets[k].option, sets[k].text);
    }
    return 0;
}

/* [system]: the name and the chain, then every section a host section or a
 * stage of the chain. */
static int parse_system(ini_doc *d, loader *ld, config_system *cs)
{
    entry *name = config_require(d, "system", "name");
    if (!name)
        return -1;
    if (!*name->value) {
        doc_fail(d, name->line, "[system] 'name': no value given");
        return -1;
    }
    cs->name = config_strdup(name->value);
    if (parse_chain(d, ld, cs) != 0)
        return -1;
    if (check_sections(d, ld, cs) != 0)
        return -1;
    if (reject_unknown_keys(d, "system", config_host_table("system")) != 0)
        return -1;
    return 0;
}

/* [dispersion]: kept as given, for montecarlo (dispersion.c) */
static int keep_dispersion(ini_doc *d, config_system *cs)
{
    for (size_t i = 0; i < d->n_entries; i++) {
        entry *e = &d->entries[i];
        if (strcmp(e->section, "dispersion") != 0)
            continue;
        config_entry *more = realloc(cs->dispersion, (cs->n_dispersion + 1) * sizeof *more);
        if (!more)
            return -1;
        cs->dispersion = more;
        config_entry *x = &cs->dispersion[cs->n_dispersion];
        x->key = config_strdup(e->key);
        x->value = config_strdup(e->value);
        x->line = e->line;
        cs->n_dispersion++;
        if (!x->key || !x->value)
            return -1;
        e->consumed = 1;
    }
    return 0;
}

/* The host's sections after [conditions]: [load], [canopy], [lines],
 * [atmosphere], [dispersion], [strength]. */
static int parse_host_sections(ini_doc *d, units *u, loader *ld, config_system *cs)
{
    chute_system *sys = &cs->system;
    sys->hdr = (chute_abi_header)CHUTE_ABI_HEADER(chute_system);
    sys->name = cs->name;
    sys->file = cs->path;
    /* [load] may be absent (an extraction chute's primary body is the
     * aircraft); when present, its keys are required. */
    if (!doc_section(d, "load")) {
        sys->load_mass_kg = NAN;
        sys->load_drag_area_m2 = NAN;
    } else if (fill_table(d, u, "load", config_host_table("load"), sys, "every system", 1,
                          NULL) != 0) {
        return -1;
    }
    if (
        fill_table(d, u, "canopy", config_host_table("canopy"), cs, "every system", 1, NULL) != 0 ||
        resolve_canopy(d, cs, ld) != 0 ||
        fill_table(d, u, "lines", config_host_table("lines"), cs, "every system", 1, NULL) != 0 ||
        resolve_lines(d, cs) != 0)
        return -1;
    /* [atmosphere] is optional: the standard day without it. */
    {
        const section_rec *sec = doc_section(d, "atmosphere");
        cs->atmosphere_line = sec ? sec->line : 0;
        if (fill_table(d, u, "atmosphere", config_host_table("atmosphere"), cs, "the atmosphere",
                       1, NULL) ||
            parse_sounding(d, u, cs) != 0 || parse_wind(d, u, cs) != 0)
            return -1;
    }
    if (keep_dispersion(d, cs) != 0)
        return -1;
    /* [strength] is optional: without it no margins are computed. */
    if (!doc_section(d, "strength")) {
        cs->design_factor = NAN;
        cs->riser_strength_n = NAN;
        cs->extraction_line_strength_n = NAN;
    } else if (parse_members(d, u, cs) != 0 ||
               fill_table(d, u, "strength", config_host_table("strength"), cs, "the margins", 1,
                          NULL) != 0) {
        return -1;
    }
    if (sys->canopy_mass_kg > sys->parachute_mass_kg) {
        entry *e = doc_get(d, "canopy", "canopy_weight");
        doc_fail(d, e ? e->line : 0,
                 "[canopy] 'canopy_weight': the canopy cannot weigh more than the complete "
                 "parachute ('parachute_weight')");
        return -1;
    }
    return 0;
}

/* Each stage's section through its plugin's parameter table. */
static int parse_stages(ini_doc *d, units *u, config_system *cs)
{
    for (size_t i = 0; i < cs->n_stages; i++) {
        config_stage *st = &cs->stages[i];
        st->config = calloc(1, st->plugin->config_size ? st->plugin->config_size : 1);
        if (!st->config) {
            doc_fail(d, st->line, "out of memory");
            return -1;
        }
        const section_rec *sec = doc_section(d, st->id);
        st->section_line = sec ? sec->line : st->line;
        char owner[128];
        snprintf(owner, sizeof owner, "the method '%s'", st->id);
        size_t n_params = 0;
        for (const chute_param *p = st->plugin->params; p->key; p++)
            n_params++;
        st->keys = calloc(n_params + 1, sizeof *st->keys);
        st->lists = calloc(n_params + 1, sizeof *st->lists);
        if (!st->keys || !st->lists) {
            doc_fail(d, st->line, "out of memory");
            return -1;
        }
        if (fill_table(d, u, st->id, st->plugin->params, st->config, owner,
                       st->plugin->hdr.minor, st) != 0)
            return -1;
    }
    return 0;
}

static config_system *load_stream(const char *path, FILE *f, const config_set *sets,
                                  size_t n_sets, units *u, loader *ld, char *err,
                                  size_t errlen)
{
    ini_doc d = {0};
    d.path = path;
    d.f = f;
    d.sets = sets;
    d.n_sets = n_sets;
    d.err = err;
    d.errlen = errlen;
    err[0] = '\0';
    config_system *cs = calloc(1, sizeof *cs);
    if (!cs) {
        snprintf(err, errlen, "%s: out of memory", path);
        return NULL;
    }
    cs->landing_elevation_m = NAN; /* (0 would be a landing zone at sea level) */
    if (doc_read(&d) != 0 || doc_apply_sets(&d) != 0)
        goto fail;
    cs->loader = ld;
    cs->path = config_strdup(path);
    if (keep_sets(cs, sets, n_sets) != 0 || parse_system(&d, ld, cs) != 0 ||
        parse_conditions(&d, u, cs) != 0 || parse_host_sections(&d, u, ld, cs) != 0 ||
        parse_stages(&d, u, cs) != 0)
        goto fail;
    doc_free(&d);
    return cs;
fail:
    if (!d.failed)
        snprintf(err, errlen, "%s: out of memory", path);
    doc_free(&d);
    config_free(cs);
    return NULL;
}

void config_free(config_system *cs)
{
    if (!cs)
        return;
    for (size_t i = 0; i < cs->n_stages; i++) {
        free(cs->stages[i].config);
        free(cs->stages[i].keys);
        for (size_t k = 0; k < cs->stages[i].n_lists; k++)
            free(cs->stages[i].lists[k]);
        free(cs->stages[i].lists);
    }
    for (size_t k = 0; k < cs->n_dispersion; k++) {
        free(cs->dispersion[k].key);
        free(cs->dispersion[k].value);
    }
    free(cs->dispersion);
    for (size_t k = 0; k < cs->n_sets; k++)
        free(cs->sets[k]);
    free(cs->sets);
    if (cs->wind_owned)
        sounding_free(cs->wind);
    sounding_free(cs->sounding);
    free(cs->release_altitudes_m);
    free(cs->speeds_ms);
    free(cs->members);
    free(cs->path);
    free(cs->name);
    free(cs);
}

const char *config_where(const config_system *cs, int line, char *buf, size_t len)
{
    if (line > 0)
        snprintf(buf, len, "%s:%d", cs->path, line);
    else if (line < 0 && (size_t)-line <= cs->n_sets)
        snprintf(buf, len, "%s: %s", cs->path, cs->sets[-line - 1]);
    else
        snprintf(buf, len, "%s", cs->path);
    return buf;
}

int config_host_line(const config_system *cs, const char *section, const char *key)
{
    if (strcmp(section, "canopy") != 0)
        return 0;
    const chute_param *canopy_table = config_host_table("canopy");
    for (size_t i = 0; canopy_table[i].key && i < 16; i++)
        if (strcmp(canopy_table[i].key, key) == 0 && cs->canopy_key_line[i] > 0)
            return cs->canopy_key_line[i];
    return cs->canopy_line;
}

int config_refresh(config_system *cs, char *msg, size_t msglen)
{
    if (cs->canopy.fill_law == CHUTE_FILL_CONSTANT_N)
        cs->canopy.fill_constant.value = cs->canopy_fill_constant;
    if (!isnan(cs->canopy_growth_exponent))
        cs->canopy.growth_exponent.value = cs->canopy_growth_exponent;
    if (!isnan(cs->canopy_cx))
        cs->canopy.cx.value = cs->canopy_cx;
    if (!isnan(cs->canopy_added_mass))
        cs->canopy.added_mass_coefficient.value = cs->canopy_added_mass;
    if (!isnan(cs->canopy_dp_ratio))
        cs->canopy.projected_diameter_ratio.value = cs->canopy_dp_ratio;
    lines_damping(cs);
    if (cs->system.canopy_mass_kg > cs->system.parachute_mass_kg) {
        snprintf(msg, msglen, "[canopy] 'canopy_weight': the canopy cannot weigh more than the "
                              "complete parachute ('parachute_weight')");
        return -1;
    }
    for (size_t i = 0; i < cs->n_altitudes; i++) {
        double landing;
        if (config_landing(cs, cs->release_altitudes_m[i], &landing, msg, msglen) != 0)
            return -1;
    }
    return 0;
}
