/* list, describe and new: what is installed, what a section takes, and a
 * new system file that checks. */
#include "cli/cli_internal.h"

struct list_ctx {
    FILE *out;
    int broken;
};

/* What `list` gathers besides the table: which search directories were
 * skipped, to mark them in its "searched:" line. */
struct list_scan {
    struct list_ctx l;
    unsigned char *dir_skipped; /* one per search directory */
    size_t n_dirs;
    int width; /* of the id column: 16 for methods, 17 for canopy types */
};

/* One line per method id found, and per file that has an id but is not what
 * loader_find uses for it (refused, shadowed), so that `list` says why a
 * plugin one installed is not used.  Files and directories passed over as
 * untrusted or not regular are warnings only: they are not plugins. */
static void list_cb(void *ctx, const loader_entry *e)
{
    struct list_scan *s = ctx;
    FILE *out = s->l.out;
    switch (e->kind) {
    case LOADER_ENTRY_BUILTIN:
    case LOADER_ENTRY_PLUGIN:
        fprintf(out, "%-*s %-9s %s\n", s->width, e->id,
                e->kind == LOADER_ENTRY_PLUGIN ? (e->canopy ? "module" : "plugin") : "built-in",
                e->canopy ? e->canopy->summary : e->plugin->summary);
        break;
    case LOADER_ENTRY_REFUSED:
        fprintf(out, "%-*s %-9s %s\n", s->width, e->id, "refused", e->reason);
        fprintf(stderr, "chuteperf: warning: %s\n", e->reason);
        s->l.broken = 1;
        break;
    case LOADER_ENTRY_SHADOWED:
        fprintf(out, "%-*s %-9s '%s' is shadowed by '%s'\n", s->width, e->id, "shadowed",
                e->path, e->winner);
        break;
    case LOADER_ENTRY_SKIPPED:
        fprintf(stderr, "chuteperf: warning: %s; skipped\n", e->reason);
        break;
    case LOADER_ENTRY_DIR_SKIPPED:
        fprintf(stderr, "chuteperf: warning: %s; skipped\n", e->reason);
        if (e->dir < s->n_dirs)
            s->dir_skipped[e->dir] = 1;
        break;
    }
}

/* Exit status 0 whatever it finds: a broken plugin is a finding of `list`,
 * not a failure of it. */
int cmd_list(const options *o)
{
    loader *ld = open_loader();
    if (!ld)
        return CLI_BAD_INPUT;
    char *buf = NULL;
    size_t len = 0;
    size_t n_dirs = loader_dir_count(ld);
    unsigned char *skipped = calloc(n_dirs ? n_dirs : 1, 1);
    FILE *out = skipped ? open_memstream(&buf, &len) : NULL;
    if (!out) {
        free(skipped);
        loader_free(ld);
        return CLI_IO_ERROR;
    }
    struct list_scan s = {{out, 0}, skipped, n_dirs, 16};
    loader_scan(ld, list_cb, &s);
    fprintf(out, "\ncanopy types ([canopy] type; describe canopy:<type>):\n");
    for (size_t i = 0; i < canopy_count(); i++)
        fprintf(out, "%-17s %-9s %s\n", canopy_at(i)->id, "built-in", canopy_at(i)->summary);
    s.width = 17;
    loader_scan_canopies(ld, list_cb, &s);
    fprintf(out, "\nsearched:");
    for (size_t i = 0; i < n_dirs; i++)
        fprintf(out, "%s %s%s", i ? "," : "", loader_dir(ld, i),
                skipped[i] ? " (skipped)" : "");
    fputc('\n', out);
    fclose(out);
    int rc = write_buffer(o, ld, buf, len);
    free(buf);
    free(skipped);
    loader_free(ld);
    return rc;
}

/* describe canopy:<type>: the type's constants and their sources. */
static int describe_canopy(const options *o, const char *type)
{
    const canopy_module *m = canopy_find(type);
    loader *ld = NULL;
    if (!m) {
        char msg[3000];
        ld = open_loader();
        if (!ld)
            return CLI_BAD_INPUT;
        if (loader_find_canopy(ld, type, &m, msg, sizeof msg) != 0) {
            char shown[80];
            snprintf(shown, sizeof shown, "%.64s%s", type, strlen(type) > 64 ? "..." : "");
            text_sanitize(shown, 0);
            if (!loader_valid_id(type))
                fprintf(stderr, "chuteperf: describe: unknown canopy type '%s'", shown);
            else
                fprintf(stderr, "chuteperf: describe: %s", msg);
            fprintf(stderr, "; the built-in types: %s", canopy_type_ids[0]);
            for (size_t i = 1; canopy_type_ids[i]; i++)
                fprintf(stderr, ", %s", canopy_type_ids[i]);
            fputc('\n', stderr);
            loader_free(ld);
            return CLI_BAD_INPUT;
        }
    }
    char *buf = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&buf, &len);
    int rc = CLI_IO_ERROR;
    if (out) {
        canopy_describe(out, m);
        fclose(out);
        rc = write_buffer(o, ld, buf, len);
        free(buf);
    }
    loader_free(ld);
    return rc;
}

/* A plugin's notes on its parameters (ABI 1.5), where its struct has them. */
static const chute_param_note *plugin_notes(const chute_plugin *p)
{
    return p->hdr.minor >= 5 && p->hdr.size >= CHUTE_PLUGIN_SIZE_1_5 ? p->notes : NULL;
}

struct describe_list {
    FILE *out;
};

static void describe_list_cb(void *ctx, const loader_entry *e)
{
    struct describe_list *d = ctx;
    if ((e->kind == LOADER_ENTRY_BUILTIN || e->kind == LOADER_ENTRY_PLUGIN) && !e->canopy)
        fprintf(d->out, "  %-18s %s\n", e->id, e->plugin->summary);
}

/* describe with no argument: the sections a system file may have. */
static int describe_sections(const options *o)
{
    loader *ld = open_loader();
    if (!ld)
        return CLI_BAD_INPUT;
    char *buf = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&buf, &len);
    if (!out) {
        loader_free(ld);
        return CLI_IO_ERROR;
    }
    fputs("The sections of a system file (chuteperf describe SECTION for one's keys):\n\n"
          "host sections:\n", out);
    const char *summary;
    for (size_t i = 0; i < config_host_section_count(); i++) {
        const char *name = config_host_section(i, &summary);
        fprintf(out, "  %-18s %s\n", name, summary);
    }
    fputs("\none section per stage of the chain, named by the method's id:\n", out);
    struct describe_list d = {out};
    loader_scan(ld, describe_list_cb, &d);
    fputs("\ncanopy:TYPE gives a canopy type's constants (chuteperf list names the types);\n"
          "chuteperf new --chain A,B,... writes a whole file to start from.\n", out);
    fclose(out);
    int rc = write_buffer(o, ld, buf, len);
    free(buf);
    loader_free(ld);
    return rc;
}

int cmd_describe(const options *o, const char *name)
{
    if (!name)
        return describe_sections(o);
    if (strncmp(name, "canopy:", 7) == 0)
        return describe_canopy(o, name + 7);
    char *buf = NULL;
    size_t len = 0;
    const chute_param *host = config_host_table(name);
    loader *ld = NULL;
    const chute_plugin *p = NULL;
    if (!host) {
        ld = open_loader();
        if (!ld)
            return CLI_BAD_INPUT;
        char err[2048];
        if (loader_find(ld, name, &p, err, sizeof err) != 0) {
            /* the likely slip: a host section's name, or a method's, misspelt */
            const char *meant = loader_valid_id(name) ? loader_suggest(ld, name) : NULL;
            for (size_t i = 0; i < config_host_section_count(); i++)
                meant = suggest_better(name, config_host_section(i, NULL), meant);
            fprintf(stderr, "chuteperf: describe: %s%s%s%s\n", err,
                    meant ? " (did you mean '" : "", meant ? meant : "", meant ? "'?)" : "");
            loader_free(ld);
            return CLI_BAD_INPUT;
        }
    }
    FILE *out = open_memstream(&buf, &len);
    if (!out) {
        loader_free(ld);
        return CLI_IO_ERROR;
    }
    if (host && !strcmp(name, "dispersion"))
        fputs("[dispersion]\n"
              "; montecarlo's distributions: each key is section.key (section.key[i] for\n"
              "; item i of a list) of a numeric parameter, conditions.release_altitude or\n"
              "; conditions.speed (each replaces the file's list), or\n"
              "; atmosphere.temperature_offset; each argument in the parameter's units:\n"
              ";   normal(mean, standard deviation)\n"
              ";   uniform(min, max)\n"
              ";   truncnormal(mean, standard deviation, min, max)\n"
              ";   lognormal(median, standard deviation of the natural log)\n"
              ";   triangular(min, mode, max)\n"
              "; a draw outside the parameter's range is an error (use truncnormal)\n"
              "; load.weight = normal(250 lb, 15 lb)\n"
              "; conditions.speed = uniform(110 kt, 130 kt)\n",
              out);
    else if (host)
        config_describe(out, name, NULL, host, config_host_notes(name), NULL);
    else
        config_describe(out, p->id, p->summary, p->params, plugin_notes(p), NULL);
    fclose(out);
    int rc = write_buffer(o, ld, buf, len);
    free(buf);
    loader_free(ld);
    return rc;
}

/* A key new sets in a stage's section (its search of a choice the chain
 * needs: static_line's mode before line deployment). */
typedef struct new_override {
    const char *section, *key, *value;
} new_override;

/* new --chain A,B,... [--canopy TYPE]: the text of a complete system file
 * (every section the chain needs, every required key with a typical value
 * and its source, optional keys commented out) into out; include and omit
 * as config_describe's. */
static int new_text(FILE *out, const char *chain_ids, const char *canopy, loader *ld,
                    const char *const *include, const char *const *omit,
                    const new_override *ov, const char *const *typical, units *si, char *err,
                    size_t errlen)
{
    char shell[600];
    snprintf(shell, sizeof shell, "%s", chain_ids);
    for (char *c = shell, *w = shell; ; c++) /* "a, b" as the command line had it: "a,b" */
        if (*c != ' ' && !(*w++ = *c))
            break;
    fprintf(out, "; A system file to start from, written by chuteperf new --chain %s --canopy %s%s.\n"
                 "; Every required key has a typical value with its source (the canopy type's\n"
                 "; own where it gives one%s): replace them with\n"
                 "; your system's.  Optional keys are commented out: remove the ';' to give\n"
                 "; one.  `chuteperf describe SECTION` says more of each key; `chuteperf check\n"
                 "; FILE` checks the file.\n\n", shell, canopy, si ? " --units si" : "",
            si ? "; in SI units" : "");
    /* (a name without commas: a CSV's first field) */
    const char *sys_values[] = {"name", "new system: replace with its name", "chain", chain_ids,
                                NULL};
    config_template t = {sys_values, include, omit, NULL, si};
    config_describe(out, "system", NULL, config_host_table("system"), NULL, &t);
    static const char *const host[] = {"conditions", "load", "canopy", "lines", "strength"};
    const char *canopy_values[] = {"type", canopy, NULL};
    for (size_t i = 0; i < sizeof host / sizeof host[0]; i++) {
        int is_canopy = !strcmp(host[i], "canopy");
        config_template h = {is_canopy ? canopy_values : NULL, include, omit,
                             is_canopy ? typical : NULL, si};
        fputc('\n', out);
        config_describe(out, host[i], NULL, config_host_table(host[i]),
                        config_host_notes(host[i]), &h);
    }
    char ids[600];
    snprintf(ids, sizeof ids, "%s", chain_ids);
    for (char *save = NULL, *id = strtok_r(ids, ", ", &save); id;
         id = strtok_r(NULL, ", ", &save)) {
        const chute_plugin *p;
        if (loader_find(ld, id, &p, err, errlen) != 0)
            return -1;
        if (!p->params[0].key)
            continue; /* a stage without keys needs no section */
        const char *vals[3] = {NULL, NULL, NULL};
        if (ov && ov->section && !strcmp(ov->section, p->id)) {
            vals[0] = ov->key;
            vals[1] = ov->value;
        }
        config_template st = {vals, include, omit, NULL, si};
        fputc('\n', out);
        config_describe(out, p->id, p->summary, p->params, plugin_notes(p), &st);
    }
    return 0;
}

/* The file of new_text, read and its chain made as check would: 0, or -1
 * with why in err; the chain's host inputs in *inputs. */
static int new_check(const char *text, size_t len, units *u, loader *ld, unsigned *inputs,
                     char *err, size_t errlen)
{
    FILE *f = fmemopen((void *)text, len ? len : 1, "r");
    if (!f) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    config_system *cs = config_load_stream("the file new would write", f, u, ld, err, errlen);
    fclose(f);
    chain *ch = cs ? chain_new(cs, err, errlen) : NULL;
    if (ch)
        *inputs = chain_inputs(ch);
    int ok = ch != NULL;
    chain_free(ch);
    config_free(cs);
    return ok ? 0 : -1;
}

/* First with every key a stage may read, then without the ones the
 * chain's stages say they do not (K, the launch speeds) */
static const char *const new_all[] = {"k_factor", "speeds", NULL};
/* with a canopy type that gives no fill constant or growth exponent */
static const char *const new_more[] = {"k_factor", "speeds", "fill_constant", "growth_exponent",
                                       NULL};
/* or the stage's own, where the type takes none of its own (Haak's
 * filling equation): staged reefing's per stage */
static const char *const new_stage_own[] = {"k_factor", "speeds", "fill_constants",
                                            "growth_exponents", NULL};

/* new's search of a file that passes check: what it writes, the keys it
 * includes and omits, the choice it has changed, and the file it made. */
typedef struct new_search {
    const char *spec, *canopy; /* the chain as the file writes it, the canopy type */
    units *u, *in_si;          /* in_si: new --units si */
    loader *ld;
    const char *const *inc;
    const char *omit[3];
    const char **typical; /* the canopy type's typical values */
    new_override ov;
    size_t si, pi, ci; /* the next choice to try: stage si, its parameter pi, choice ci */
    char *text;        /* the file made */
    size_t len;
    char err[4400];
} new_search;

/* The canopy module of --canopy TYPE, built in or a plugin's: 0, or -1
 * said. */
static int new_canopy_module(loader *ld, const char *canopy, const canopy_module **module)
{
    char err[4400];
    const canopy_module *m = canopy_find(canopy);
    if (!m && loader_find_canopy(ld, canopy, &m, err, sizeof err) != 0) {
        const char *meant = strstr(err, "did you mean") ? NULL
                                                        : config_canopy_suggest(ld, canopy);
        fprintf(stderr, "chuteperf: new: --canopy: %s%s%s%s\n", err,
                meant ? " (did you mean '" : "", meant ? meant : "", meant ? "'?)" : "");
        return -1;
    }
    *module = m;
    return 0;
}

/* "a,b, c" as the file writes it: "a, b, c" */
static void chain_spec(const char *chain_ids, char *spec, size_t len)
{
    char ids[600];
    spec[0] = '\0';
    snprintf(ids, sizeof ids, "%s", chain_ids);
    for (char *save = NULL, *id = strtok_r(ids, ", ", &save); id;
         id = strtok_r(NULL, ", ", &save)) {
        size_t w = strlen(spec);
        snprintf(spec + w, len - w, "%s%s", w ? ", " : "", id);
    }
}

/* The next choice to try into s->ov (from stage s->si, its parameter s->pi,
 * choice s->ci on): 1, or 0 where none is left. */
static int next_choice(new_search *s, char *why, size_t whylen)
{
    const chute_plugin *p = NULL;
    char idb[600];
    for (;;) {
        snprintf(idb, sizeof idb, "%s", s->spec);
        char *save = NULL, *id = strtok_r(idb, ", ", &save);
        for (size_t k = 0; id && k < s->si; k++)
            id = strtok_r(NULL, ", ", &save);
        if (!id || loader_find(s->ld, id, &p, why, whylen) != 0)
            return 0;
        const chute_param *q = &p->params[s->pi];
        if (!q->key) {
            s->si++, s->pi = 0, s->ci = 0;
            continue;
        }
        if (q->kind != CHUTE_PARAM_ENUM || !q->choices[s->ci]) {
            s->pi++, s->ci = 0;
            continue;
        }
        s->ov = (new_override){p->id, q->key, q->choices[s->ci++]};
        return 1;
    }
}

/* One pass of the search: the typical values, else one stage's choice
 * changed (the first that makes the chain join: a static line's mode, say);
 * the second pass (pass 1) writes once, without the keys the first found
 * unread.  *grc 0 when a file was made (checked, but on the second pass),
 * -1 with why in s->err; the chain's host inputs in *inputs.  CLI_OK, or
 * CLI_IO_ERROR. */
static int new_pass(new_search *s, int pass, unsigned *inputs, int *grc)
{
    *grc = -1;
    s->si = s->pi = s->ci = 0;
    for (;;) {
        free(s->text);
        s->text = NULL;
        FILE *out = open_memstream(&s->text, &s->len);
        if (!out)
            return CLI_IO_ERROR;
        *grc = new_text(out, s->spec, s->canopy, s->ld, s->inc, s->omit, &s->ov, s->typical,
                        s->in_si, s->err, sizeof s->err);
        fclose(out);
        char why[4400];
        if (*grc == 0 && new_check(s->text, s->len, s->u, s->ld, inputs, why, sizeof why) == 0)
            break;
        if (*grc == 0 && !s->ov.section)
            snprintf(s->err, sizeof s->err, "%s", why); /* the typical values' failure */
        if (*grc != 0 || pass)
            break;
        int law = strstr(why, "fill constant") || strstr(why, "growth exponent") ||
                  strstr(why, "fill_constant") || strstr(why, "growth_exponent");
        if (law && s->inc != new_stage_own) {
            /* the canopy's own n and j with their typical values, else the
             * stage's */
            s->inc = s->inc == new_all ? new_more : new_stage_own;
            continue;
        }
        if (!next_choice(s, why, sizeof why)) {
            *grc = -1;
            break;
        }
    }
    return CLI_OK;
}

/* The search's two passes, the file made in s->text: CLI_OK, or the exit
 * status (said). */
static int new_search_file(const options *o, new_search *s)
{
    int rc = CLI_OK;
    for (int pass = 0; pass < 2 && rc == CLI_OK; pass++) {
        unsigned inputs = 0;
        int grc = -1;
        rc = new_pass(s, pass, &inputs, &grc);
        if (rc != CLI_OK)
            break;
        if (grc != 0 || (pass && new_check(s->text, s->len, s->u, s->ld, &inputs, s->err,
                                           sizeof s->err) != 0)) {
            fprintf(stderr, "chuteperf: new: no file for --chain %s --canopy %s passes check "
                            "(with the typical values, and each choice tried): ",
                    o->chain, s->canopy);
            print_error(s->err);
            rc = CLI_BAD_INPUT;
            break;
        }
        size_t n = 0;
        if (!(inputs & CHUTE_INPUT_K_FACTOR))
            s->omit[n++] = "k_factor";
        if (!(inputs & CHUTE_INPUT_SPEED))
            s->omit[n++] = "speeds";
    }
    return rc;
}

int cmd_new(const options *o)
{
    if (!o->chain) {
        fputs("chuteperf: new: give the chain, --chain static_line,inflation,descent (chuteperf "
              "describe lists the methods)\nTry 'chuteperf --help'.\n", stderr);
        return CLI_BAD_INPUT;
    }
    const char *canopy = o->canopy ? o->canopy : "extended_skirt";
    session ses;
    if (session_open(&ses) != CLI_OK)
        return CLI_BAD_INPUT;
    const canopy_module *new_canopy;
    if (new_canopy_module(ses.ld, canopy, &new_canopy) != 0) {
        session_close(&ses);
        return CLI_BAD_INPUT;
    }
    char spec[600];
    chain_spec(o->chain, spec, sizeof spec);
    /* each typical value the canopy type gives, its own */
    const char *typical[22];
    char typical_buf[2000];
    canopy_new_typicals(new_canopy, typical, typical_buf, sizeof typical_buf);
    new_search s = {.spec = spec, .canopy = canopy, .u = ses.u, .ld = ses.ld,
                    .in_si = o->units == UNITS_SI ? ses.u : NULL, /* new --units si */
                    .inc = new_all, .omit = {NULL, NULL, NULL}, .typical = typical,
                    .ov = {NULL, NULL, NULL}};
    int rc = new_search_file(o, &s);
    if (rc == CLI_OK)
        rc = write_buffer(o, ses.ld, s.text, s.len);
    free(s.text);
    session_close(&ses);
    return rc;
}
