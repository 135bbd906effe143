/* The simulation's budget, as a property over random legal systems: each
 * shipped system (conf/systems/, conf/examples/) with one to four of its
 * keys (the host's sections and its chain's methods', from their own
 * parameter tables) drawn anywhere in their declared ranges (log-uniform
 * where a range spans decades), is simulated at the program's own
 * tolerance (1e-10) and step budget.  Each case either ends or fails with a
 * message; none runs into the step budget, the mark of a case that would
 * run on for minutes (an event that never comes, lines too stiff for the
 * step).  It prints the figures: systems simulated, the most steps, the
 * slowest case's time (a figure, not a bound that can flake:
 * chuteperf_bench is where speed is measured).
 *
 * usage: test_sim_budget PLUGIN_DIR REPO_ROOT [SYSTEMS [SEED]] */
#include "check.h"

#include "engine/chain.h"
#include "chuteperf/physics.h"
#include "system/config.h"
#include "plugins/loader.h"
#include "engine/simulate.h"
#include "system/units.h"

#include <glob.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <time.h>

static uint64_t rng = 0x9e3779b97f4a7c15ull;

static uint64_t next(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return rng;
}

static double uniform(void)
{
    return (double)(next() >> 11) / 9007199254740992.0;
}

static double draw(double lo, double hi)
{
    if (lo > 0 && hi / lo > 100)
        return lo * pow(hi / lo, uniform());
    return lo + uniform() * (hi - lo);
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* A --set of one REAL or INT key of table t (of section), drawn in its
 * range, into buf; 0 where t has none. */
static int random_set(char *buf, size_t len, const char *section, const chute_param *t)
{
    size_t n = 0;
    for (const chute_param *p = t; p && p->key; p++)
        n += p->kind == CHUTE_PARAM_REAL || p->kind == CHUTE_PARAM_INT;
    if (!n)
        return 0;
    size_t pick = next() % n;
    for (const chute_param *p = t; p->key; p++) {
        if (!(p->kind == CHUTE_PARAM_REAL || p->kind == CHUTE_PARAM_INT))
            continue;
        if (pick--)
            continue;
        double v = draw(p->min, p->max);
        const char *unit = p->dim == CHUTE_DIM_NONE ? "" : units_si_symbol(p->dim);
        if (p->kind == CHUTE_PARAM_INT)
            snprintf(buf, len, "%s.%s=%.0f", section, p->key, floor(v));
        else
            snprintf(buf, len, "%s.%s=%.17g %s", section, p->key, v, unit);
        return 1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: test_sim_budget PLUGIN_DIR REPO_ROOT [SYSTEMS [SEED]]\n");
        return 2;
    }
    setenv("CHUTEPERF_PLUGIN_PATH", argv[1], 1);
    int systems = argc > 3 ? atoi(argv[3]) : 400;
    if (argc > 4)
        rng ^= strtoull(argv[4], NULL, 10) * 0x2545f4914f6cdd1dull;
    chute_numerics_init();
    char err[4096], pattern[4096];
    units *u = units_open(err, sizeof err);
    loader *ld = u ? loader_new(NULL, err, sizeof err) : NULL;
    if (!ld) {
        fprintf(stderr, "test_sim_budget: %s\n", err);
        return 2;
    }
    glob_t g;
    snprintf(pattern, sizeof pattern, "%s/conf/systems/*.ini", argv[2]);
    glob(pattern, 0, NULL, &g);
    snprintf(pattern, sizeof pattern, "%s/conf/examples/*.ini", argv[2]);
    glob(pattern, GLOB_APPEND, NULL, &g);
    CHECK(g.gl_pathc >= 10, "the shipped systems found (%zu)", g.gl_pathc);
    if (g.gl_pathc == 0)
        return check_summary("test_sim_budget");
    int simulated = 0, ended = 0, failed = 0, budget = 0, refused = 0;
    size_t most_steps = 0;
    double slowest = 0.0, total = 0.0;
    char slowest_what[9000] = "";
    sim_workspace *ws = sim_workspace_new();
    static sim_result res;
    for (int k = 0; k < systems; k++) {
        const char *file = g.gl_pathv[next() % g.gl_pathc];
        /* the file as it is, for its chain's sections */
        config_system *base = config_load_with(file, NULL, NULL, 0, u, ld, err, sizeof err);
        chain *bch = base ? chain_new(base, err, sizeof err) : NULL;
        CHECK(bch != NULL, "%s loads: %s", file, err);
        if (!bch) {
            config_free(base);
            continue;
        }
        static const char *const host[] = {"load", "canopy", "lines", "conditions"};
        int n_sets = 1 + (int)(next() % 4);
        char texts[4][512];
        config_set sets[4];
        int made = 0;
        for (int s = 0; s < n_sets; s++) {
            size_t n_sections = 4 + chain_stage_count(bch);
            size_t pick = next() % n_sections;
            const char *section;
            const chute_param *t;
            if (pick < 4) {
                section = host[pick];
                t = config_host_table(section);
            } else {
                section = chain_stage_id(bch, pick - 4);
                const chute_plugin *p = NULL;
                t = loader_find(ld, section, &p, err, sizeof err) == 0 ? p->params : NULL;
            }
            if (t && random_set(texts[made], sizeof texts[made], section, t)) {
                sets[made] = (config_set){texts[made], "--set"};
                made++;
            }
        }
        chain_free(bch);
        config_free(base);
        config_system *cs = config_load_with(file, NULL, sets, (size_t)made, u, ld, err, sizeof err);
        chain *ch = cs ? chain_new(cs, err, sizeof err) : NULL;
        if (!ch) {
            refused++; /* a combination the checks refuse: nothing to simulate */
            chain_free(ch);
            config_free(cs);
            continue;
        }
        size_t n_cases = config_case_count(cs);
        size_t c = n_cases ? next() % n_cases : 0;
        double alt, landing, v0;
        chute_state st;
        if (n_cases) {
            config_case_at(cs, c, &alt, &landing, &v0);
            if (chain_run(ch, alt, landing, v0, &st, err, sizeof err) == CHUTE_OK &&
                sim_check(ch, err, sizeof err) == 0) {
                sim_options o = {.rel_tol = 1e-10, .abs_tol = 1e-9, .gravity_ms2 = NAN, .ws = ws};
                err[0] = '\0';
                double t0 = now_s();
                int rc = sim_case(ch, cs, alt, landing, v0, &o, &res, err, sizeof err);
                double dt = now_s() - t0;
                simulated++;
                total += dt;
                char what[8192];
                int w = snprintf(what, sizeof what, "%s, case %zu", file, c + 1);
                for (int s = 0; s < made && w > 0 && (size_t)w < sizeof what; s++)
                    w += snprintf(what + w, sizeof what - (size_t)w, " --set '%s'", texts[s]);
                if (rc == CHUTE_OK) {
                    ended++;
                } else {
                    failed++;
                    if (getenv("SIM_BUDGET_SHOW_FAILED"))
                        printf("failed: %s: %s\n", what, err);
                    CHECK(err[0] != '\0', "%s: a failed simulation says why", what);
                    if (strstr(err, "steps")) {
                        budget++;
                        CHECK(0, "%s ran into the step budget: %s", what, err);
                    }
                }
                if (res.n_steps > most_steps)
                    most_steps = res.n_steps;
                if (dt > slowest) {
                    slowest = dt;
                    snprintf(slowest_what, sizeof slowest_what, "%s (%zu steps)", what,
                             res.n_steps);
                }
            }
        }
        chain_free(ch);
        config_free(cs);
    }
    sim_workspace_free(ws);
    globfree(&g);
    CHECK(simulated >= systems / 4, "at least a quarter of the systems simulated (%d of %d)",
          simulated, systems);
    printf("%d systems drawn, %d refused by the checks; %d simulated: %d ended, %d failed "
           "with a reason, %d ran into the step budget; most steps %zu; slowest case %.3f s "
           "(%s), mean %.4f s\n",
           systems, refused, simulated, ended, failed, budget, most_steps, slowest, slowest_what,
           simulated ? total / simulated : 0.0);
    loader_free(ld);
    units_close(u);
    return check_summary("test_sim_budget");
}
