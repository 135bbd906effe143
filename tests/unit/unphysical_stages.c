/* A stage that writes a negative or zero time, speed, force, mass or rate of
 * descent where none can be, or times out of order, is an error of the case
 * that names the stage and the field (tests/plugins/unphysical.c). */
#include "check.h"

#include "chuteperf/physics.h"

#include "engine/chain.h"
#include "system/config.h"
#include "plugins/loader.h"
#include "system/units.h"

#include <stdlib.h>
#include <unistd.h>

static const struct {
    const char *id, *want;
} cases[] = {
    {"negative_time", "negative_time: the stage left a negative t_s in the state"},
    {"negative_speed", "negative_speed: the stage left a negative v_load_ms in the state"},
    {"zero_v_s", "zero_v_s: the stage left a zero or negative v_s_ms in the state"},
    {"negative_force", "negative_force: the stage left a zero or negative f_o_n in the state"},
    {"zero_rate_of_descent", "zero_rate_of_descent: the stage left a zero or negative v_e_ms"},
    {"negative_mass", "negative_mass: the stage left a negative pack_mass_kg in the state"},
    {"v0_used", "v0_used: the stage set the launch speed it deployed at (v0_used_ms), and its "
                "contract does not replace the speed"},
    {"event_backwards", "event_backwards: the stage recorded a bad event: event 2: its time -1 "
                        "s is negative"},
    {"event_nan_time", "event_nan_time: the stage recorded a bad event: event 2: its time nan s "
                       "is negative, not finite"},
    {"t_o_before_t_dt", "t_o_before_t_dt: the stage left an out-of-order t_o_s (not after t_dt_s)"},
    {"event_bad_name", "event_bad_name: the stage recorded a bad event: event 2: its name "
                       "points outside the plugin's mapped segments"},
    {"event_heap_name", "event_heap_name: the stage recorded a bad event: event 2: its name "
                        "points outside the plugin's mapped segments"},
    {"too_many_events", "too_many_events: the stage recorded a bad event: more than 10000 "
                        "events in one case"},
    {"event_inf_on_error", "event_inf_on_error: the stage recorded a bad event: event 2: a "
                           "speed or force is negative or infinite"},
    {"case_conditions", "case_conditions: the stage wrote the case's conditions, which are the host's"},
    {"unterminated_error", "unterminated_error: xxxxxxxx"},
    {"control_error", "control_error: bad ?[31mred?[0m ? text?second?line"},
    {"unterminated_create_error", "stage 'unterminated_create_error' refused the system: ccccc"},
};

int main(int argc, char **argv)
{
    chute_numerics_init(); /* the application sets GSL's handler, once */
    if (argc != 2) {
        fprintf(stderr, "usage: test_unphysical PLUGIN_DIR\n");
        return 2;
    }
    setenv("CHUTEPERF_PLUGIN_PATH", argv[1], 1);
    char err[2048];
    units *u = units_open(err, sizeof err);
    loader *ld = u ? loader_new(NULL, err, sizeof err) : NULL;
    if (!ld) {
        fprintf(stderr, "test_unphysical: %s\n", err);
        return 2;
    }
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char ini[1024];
        snprintf(ini, sizeof ini,
                 "[system]\nname = unphysical\nchain = %s\n"
                 "[conditions]\nrelease_altitudes = 6500 ft\nheight_above_ground = 1500 ft\n"
                 "speeds = 60 kt\n[load]\nweight = 250 lb\ndrag_area = 6 ft^2\n"
                 "[canopy]\ntype = extended_skirt\nnominal_diameter = 35 ft\n"
                 "drag_coefficient = 0.7\nk_factor = 1.3\ncanopy_weight = 11.7 lb\n"
                 "parachute_weight = 14.13 lb\npack_drag_area = 1.925 ft^2\n"
                 "[lines]\ncount = 30\nstrength = 375 lbf\nlength = 25.5 ft\nelongation = 32 %%\n",
                 cases[i].id);
        FILE *f = fmemopen(ini, strlen(ini), "r");
        config_system *cs = config_load_stream("unphysical.ini", f, u, ld, err, sizeof err);
        fclose(f);
        CHECK(cs != NULL, "%s: %s", cases[i].id, err);
        chain *c = cs ? chain_new(cs, err, sizeof err) : NULL;
        if (strstr(cases[i].id, "create")) {
            /* The plugin's 512-byte buffer, every byte written: the host
             * ends it, so the message is 511 of them after the prefix. */
            CHECK(c == NULL, "%s: refused", cases[i].id);
            CHECK_CONTAINS(err, cases[i].want, cases[i].id);
            const char *m = strstr(err, ": ccc");
            CHECK(m && strlen(m + 2) == 511, "%s: the message ends at the buffer", cases[i].id);
            config_free(cs);
            continue;
        }
        CHECK(c != NULL, "%s: chain: %s", cases[i].id, err);
        if (c) {
            chute_state st;
            int rc = chain_run(c, 1981.2, 1524.0, 30.87, &st, err, sizeof err);
            int misuse = !strcmp(cases[i].id, "case_conditions") || !strcmp(cases[i].id, "v0_used");
            CHECK(rc == (misuse ? CHUTE_ERR_INPUT : CHUTE_ERR_PHYSICS),
                  "%s: refused (status %d)", cases[i].id, rc);
            CHECK_CONTAINS(err, cases[i].want, cases[i].id);
            CHECK(st.have == 0, "%s: a refused case keeps no results", cases[i].id);
            size_t n_events;
            chain_events(c, &n_events);
            CHECK(strncmp(cases[i].id, "event", 5) != 0 || n_events == 1,
                  "%s: only checked events are left (%zu)", cases[i].id, n_events);
            if (!strcmp(cases[i].id, "unterminated_error")) {
                const char *m = strstr(err, ": xxx");
                CHECK(m && strlen(m + 2) == 511, "%s: the message ends at the buffer", cases[i].id);
            }
            printf("%-22s -> %.100s\n", cases[i].id, err);
        }
        chain_free(c);
        config_free(cs);
    }
    /* 100 events are all kept; the deprecated 1.0 array, written directly, is
     * not what the host reads. */
    static const char *const fine[] = {"many_events", "array_events"};
    for (size_t i = 0; i < 2; i++) {
        char ini[1024];
        snprintf(ini, sizeof ini,
                 "[system]\nname = events\nchain = %s\n[conditions]\n"
                 "release_altitudes = 6500 ft\nheight_above_ground = 1500 ft\nspeeds = 60 kt\n"
                 "[load]\nweight = 250 lb\ndrag_area = 6 ft^2\n[canopy]\ntype = extended_skirt\n"
                 "nominal_diameter = 35 ft\ndrag_coefficient = 0.7\nk_factor = 1.3\n"
                 "canopy_weight = 11.7 lb\nparachute_weight = 14.13 lb\n"
                 "pack_drag_area = 1.925 ft^2\n[lines]\ncount = 30\nstrength = 375 lbf\n"
                 "length = 25.5 ft\nelongation = 32 %%\n", fine[i]);
        FILE *f = fmemopen(ini, strlen(ini), "r");
        config_system *cs = config_load_stream("events.ini", f, u, ld, err, sizeof err);
        fclose(f);
        chain *c = cs ? chain_new(cs, err, sizeof err) : NULL;
        CHECK(c != NULL, "%s: %s", fine[i], err);
        if (c) {
            chute_state st;
            int rc = chain_run(c, 1981.2, 1524.0, 30.87, &st, err, sizeof err);
            size_t n;
            const chute_event *e = chain_events(c, &n);
            CHECK(rc == CHUTE_OK, "%s: %s", fine[i], err);
            CHECK(n == (i == 0 ? 101u : 1u), "%s: %zu events kept", fine[i], n);
            CHECK(n > 0 && strcmp(e[0].what, "release") == 0 &&
                      (i != 0 || strcmp(e[100].what, "one of many") == 0),
                  "%s: the events in order", fine[i]);
        }
        chain_free(c);
        config_free(cs);
    }

    /* An event name in a buffer the stage rewrites before each case: each
     * case shows the name of its own, cleaned where it is unclean. */
    {
        char ini[1024];
        snprintf(ini, sizeof ini,
                 "[system]\nname = names\nchain = changing_name\n[conditions]\n"
                 "release_altitudes = 6500 ft\nheight_above_ground = 1500 ft\nspeeds = 60 kt\n"
                 "[load]\nweight = 250 lb\ndrag_area = 6 ft^2\n[canopy]\ntype = extended_skirt\n"
                 "nominal_diameter = 35 ft\ndrag_coefficient = 0.7\nk_factor = 1.3\n"
                 "canopy_weight = 11.7 lb\nparachute_weight = 14.13 lb\n"
                 "pack_drag_area = 1.925 ft^2\n[lines]\ncount = 30\nstrength = 375 lbf\n"
                 "length = 25.5 ft\nelongation = 32 %%\n");
        FILE *f = fmemopen(ini, strlen(ini), "r");
        config_system *cs = config_load_stream("names.ini", f, u, ld, err, sizeof err);
        fclose(f);
        chain *c = cs ? chain_new(cs, err, sizeof err) : NULL;
        CHECK(c != NULL, "changing_name: %s", err);
        static const char *const want[] = {"first", "second ?[31m", "second ?[31m", "third",
                                           "first"};
        for (size_t k = 0; c && k < sizeof want / sizeof want[0]; k++) {
            chute_state st;
            int rc = chain_run(c, 1981.2, 1524.0, 30.87, &st, err, sizeof err);
            size_t n;
            const chute_event *e = chain_events(c, &n);
            CHECK(rc == CHUTE_OK && n == 2 && strcmp(e[1].what, want[k]) == 0,
                  "changing_name: case %zu shows '%s', not '%s'", k + 1,
                  n == 2 ? e[1].what : "(none)", want[k]);
        }
        chain_free(c);
        config_free(cs);
    }

    /* A parameter table the stage rewrites in its create, once the host
     * checked it (its key's offset a MiB past its config): the next file
     * the host reads goes by the host's copy, the value lands in the config
     * (an overflow ASan would catch otherwise), and the rewritten range is
     * not the one checked. */
    for (int pass = 0; pass < 3; pass++) {
        char ini[1024];
        snprintf(ini, sizeof ini,
                 "[system]\nname = table\nchain = table_rewrite\n[conditions]\n"
                 "release_altitudes = 6500 ft\nheight_above_ground = 1500 ft\nspeeds = 60 kt\n"
                 "[load]\nweight = 250 lb\ndrag_area = 6 ft^2\n[canopy]\ntype = extended_skirt\n"
                 "nominal_diameter = 35 ft\ndrag_coefficient = 0.7\nk_factor = 1.3\n"
                 "canopy_weight = 11.7 lb\nparachute_weight = 14.13 lb\n"
                 "pack_drag_area = 1.925 ft^2\n[lines]\ncount = 30\nstrength = 375 lbf\n"
                 "length = 25.5 ft\nelongation = 32 %%\n[table_rewrite]\nvalue = %s\n",
                 pass == 2 ? "1e200" : "7.5");
        FILE *f = fmemopen(ini, strlen(ini), "r");
        config_system *cs = config_load_stream("table.ini", f, u, ld, err, sizeof err);
        fclose(f);
        chain *c = cs ? chain_new(cs, err, sizeof err) : NULL;
        if (pass < 2) {
            CHECK(c != NULL, "table_rewrite, file %d: read by the checked table: %s", pass + 1,
                  err);
        } else {
            CHECK(cs == NULL && strstr(err, "'value'"),
                  "table_rewrite: 1e200 refused by the checked range (0 to 10): %s", err);
        }
        chain_free(c);
        config_free(cs);
    }

    /* A stage before line deployment that leaves no masses: line
     * deployment refuses to divide by them (J_b, J_c of Eqn 9). */
    {
        char ini[1024];
        snprintf(ini, sizeof ini,
                 "[system]\nname = masses\nchain = no_masses, line_deployment, inflation, "
                 "descent\n[conditions]\nrelease_altitudes = 6500 ft\nheight_above_ground = "
                 "1500 ft\nspeeds = 60 kt\n[load]\nweight = 250 lb\ndrag_area = 6 ft^2\n"
                 "[canopy]\ntype = extended_skirt\nnominal_diameter = 35 ft\n"
                 "drag_coefficient = 0.7\nk_factor = 1.3\ncanopy_weight = 11.7 lb\n"
                 "parachute_weight = 14.13 lb\npack_drag_area = 1.925 ft^2\n[lines]\ncount = "
                 "30\nstrength = 375 lbf\nlength = 25.5 ft\nelongation = 32 %%\n");
        FILE *f = fmemopen(ini, strlen(ini), "r");
        config_system *cs = config_load_stream("masses.ini", f, u, ld, err, sizeof err);
        fclose(f);
        chain *c = cs ? chain_new(cs, err, sizeof err) : NULL;
        CHECK(c != NULL, "no_masses: the chain: %s", err);
        if (c) {
            chute_state st;
            int rc = chain_run(c, 1981.2, 1524.0, 30.87, &st, err, sizeof err);
            CHECK(rc != CHUTE_OK && strstr(err, "line_deployment: the stage before left no "
                                                "masses for J_b and J_c"),
                  "no_masses: line deployment refuses (%d): %s", rc, err);
            CHECK(st.have == 0, "no_masses: no results kept");
        }
        chain_free(c);
        config_free(cs);
    }

    /* Case warnings (ABI 1.2): from run, kept per case (8 at most, the rest
     * counted), cleaned, cleared by the next case; from create, the system
     * is refused. */
    static const char *const warn[] = {"case_warnings", "warn_in_create"};
    for (size_t i = 0; i < 2; i++) {
        char ini[1024];
        snprintf(ini, sizeof ini,
                 "[system]\nname = warnings\nchain = %s\n[conditions]\n"
                 "release_altitudes = 6500 ft\nheight_above_ground = 1500 ft\nspeeds = 60 kt\n"
                 "[load]\nweight = 250 lb\ndrag_area = 6 ft^2\n[canopy]\ntype = extended_skirt\n"
                 "nominal_diameter = 35 ft\ndrag_coefficient = 0.7\nk_factor = 1.3\n"
                 "canopy_weight = 11.7 lb\nparachute_weight = 14.13 lb\n"
                 "pack_drag_area = 1.925 ft^2\n[lines]\ncount = 30\nstrength = 375 lbf\n"
                 "length = 25.5 ft\nelongation = 32 %%\n", warn[i]);
        FILE *f = fmemopen(ini, strlen(ini), "r");
        config_system *cs = config_load_stream("warnings.ini", f, u, ld, err, sizeof err);
        fclose(f);
        CHECK(cs != NULL, "%s: %s", warn[i], err);
        chain *c = cs ? chain_new(cs, err, sizeof err) : NULL;
        if (i == 1) {
            CHECK(c == NULL && strstr(err, "case_warning called outside run"),
                  "a case warning from create refuses the system: %s", c ? "created" : err);
        } else if (c) {
            chute_state st;
            for (int round = 0; round < 2; round++) {
                int rc = chain_run(c, 1981.2, 1524.0, 30.87, &st, err, sizeof err);
                size_t n = 0, dropped = 0;
                const char *w0 = chain_warning(c, 0, &n, &dropped);
                CHECK(rc == CHUTE_OK && n == 8 && dropped == 2 && chain_warning(c, 8, &n, &dropped) == NULL,
                      "round %d: 8 warnings kept, 2 counted (%zu, %zu)", round, n, dropped);
                CHECK(w0 && strcmp(w0, "case_warnings: out of ?[31mrange?of its data") == 0,
                      "the first named by its stage, cleaned: '%s'", w0 ? w0 : "(none)");
            }
        }
        chain_free(c);
        config_free(cs);
    }

    /* A warning a plugin logs from create: one line, at most 1,023 bytes of
     * its text, control characters and tabs cleaned. */
    {
        char ini[1024];
        snprintf(ini, sizeof ini,
                 "[system]\nname = log\nchain = control_log\n[conditions]\n"
                 "release_altitudes = 6500 ft\nheight_above_ground = 1500 ft\nspeeds = 60 kt\n"
                 "[load]\nweight = 250 lb\ndrag_area = 6 ft^2\n[canopy]\ntype = extended_skirt\n"
                 "nominal_diameter = 35 ft\ndrag_coefficient = 0.7\nk_factor = 1.3\n"
                 "canopy_weight = 11.7 lb\nparachute_weight = 14.13 lb\n"
                 "pack_drag_area = 1.925 ft^2\n[lines]\ncount = 30\nstrength = 375 lbf\n"
                 "length = 25.5 ft\nelongation = 32 %%\n");
        FILE *f = fmemopen(ini, strlen(ini), "r");
        config_system *cs = config_load_stream("log.ini", f, u, ld, err, sizeof err);
        fclose(f);
        CHECK(cs != NULL, "log system: %s", err);
        FILE *capture = tmpfile();
        fflush(stderr);
        int saved = dup(2);
        dup2(fileno(capture), 2);
        chain *c = cs ? chain_new(cs, err, sizeof err) : NULL;
        fflush(stderr);
        dup2(saved, 2);
        close(saved);
        char line[4096] = "";
        rewind(capture);
        size_t n = fread(line, 1, sizeof line - 1, capture);
        line[n] = '\0';
        fclose(capture);
        CHECK_CONTAINS(line, "chuteperf: log.ini: control_log: warning: tab?here ?[31mwww", "log");
        char *nl = strchr(line, '\n');
        CHECK(nl && nl[1] == '\0', "the warning is one line: '%s'", line);
        const char *text = strstr(line, "tab?here");
        CHECK(text && nl && nl - text == 1023, "the warning holds 1,023 bytes of the text (%ld)",
              text && nl ? (long)(nl - text) : -1L);
        chain_free(c);
        config_free(cs);
    }
    loader_free(ld);
    units_close(u);
    return check_summary("test_unphysical");
}
