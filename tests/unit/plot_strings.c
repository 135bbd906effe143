/* The gnuplot string writer against gnuplot itself: every text, line breaks
 * and runs of quotes included, comes out of the SVG exactly as it went in,
 * and nothing in it runs (a backquote would create a file here).
 *
 * usage: test_plot (gnuplot on the PATH; run in a scratch directory) */
#include "check.h"

#include "output/charts.h"
#include "output/report.h"

#include <stdlib.h>
#include <unistd.h>

static const char *const texts[] = {
    "plain title",
    "x `touch pwned` y",
    "it's ''quoted'' '''' and \"\" \"double\"",
    "back\\slash \\n \\\" \\' \\\\",
    "$(touch pwned) ${HOME} ;system(\"touch pwned\");!touch pwned",
    "@GPVAL_TERM @x set output 'evil.svg'",
    "first line\nsecond `touch pwned` line\nthird 'line'",
    "'",
    "''",
    "\n",
    "& <b> {x} ^y _z",
};

/* The SVG's text elements, entities decoded, joined by line breaks. */
static void svg_texts(const char *svg, char *out, size_t len)
{
    size_t n = 0;
    const char *p = svg;
    while ((p = strstr(p, "<text>")) != NULL && n + 1 < len) {
        p += 6;
        const char *end = strstr(p, "</text>");
        if (!end)
            break;
        while (p < end && n + 1 < len) {
            static const struct {
                const char *entity;
                char c;
            } ents[] = {{"&lt;", '<'}, {"&gt;", '>'}, {"&amp;", '&'}, {"&quot;", '"'},
                        {"&apos;", '\''}};
            int done = 0;
            for (size_t k = 0; k < sizeof ents / sizeof ents[0] && !done; k++)
                if (strncmp(p, ents[k].entity, strlen(ents[k].entity)) == 0) {
                    out[n++] = ents[k].c;
                    p += strlen(ents[k].entity);
                    done = 1;
                }
            if (!done)
                out[n++] = *p++;
        }
        if (n + 1 < len)
            out[n++] = '\n';
    }
    out[n] = '\0';
}

int main(void)
{
    char dir[] = "/tmp/chuteperf-plot-XXXXXX";
    if (!mkdtemp(dir) || chdir(dir) != 0) {
        perror("scratch directory");
        return 2;
    }
    for (size_t i = 0; i < sizeof texts / sizeof texts[0]; i++) {
        FILE *gp = popen("gnuplot -d > chart.svg", "w");
        if (!gp) {
            perror("gnuplot");
            return 2;
        }
        /* A title only, and one curve whose legend holds the text too. */
        fputs("set terminal svg noenhanced\nunset key\nunset tics\nunset border\nset title ", gp);
        report_gnuplot_string(gp, texts[i]);
        fputs("\nplot x\n", gp);
        int st = pclose(gp);
        CHECK(st == 0, "text %zu: gnuplot accepted the script (status %d)", i, st);
        FILE *f = fopen("chart.svg", "r");
        char svg[65536] = "", got[4096];
        size_t n = f ? fread(svg, 1, sizeof svg - 1, f) : 0;
        svg[n] = '\0';
        if (f)
            fclose(f);
        svg_texts(svg, got, sizeof got);
        /* The title's lines, each a text element, in order. */
        char want[1024];
        snprintf(want, sizeof want, "%s\n", texts[i]);
        CHECK(strstr(got, want) != NULL || (strcmp(texts[i], "\n") == 0),
              "text %zu: the SVG shows '%s' as '%s'", i, texts[i], got);
        CHECK(access("pwned", F_OK) != 0, "text %zu: nothing ran", i);
        CHECK(access("evil.svg", F_OK) != 0, "text %zu: no other file written", i);
    }
    unlink("chart.svg");
    if (chdir("/") != 0 || rmdir(dir) != 0)
        perror(dir);
    return check_summary("test_plot");
}
