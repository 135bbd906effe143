#include "output/charts.h"

#include "base/text.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- gnuplot ------------------------------------------------------------- */

/* gnuplot substitutes backquotes (a shell command) and @macros, and reads
 * backslash escapes, inside double-quoted strings; a single-quoted string is
 * taken literally.  Its own escape for a quote, two quotes, fails when two
 * such pairs follow each other (gnuplot 5.4 ends the string there), and a
 * line break cannot stand in one at all; so each quote and line break is
 * joined in as a double-quoted string of that one character, "'" or "\n",
 * with gnuplot's string concatenation '.': 'it'."'".'s'.  Other control
 * characters never reach here (system files are checked); they are
 * replaced, to be safe.  Terminals are noenhanced, so _ ^ @ & { } print as
 * themselves. */
void report_gnuplot_string(FILE *out, const char *s)
{
    fputc('\'', out);
    for (; *s; s++) {
        unsigned char ch = (unsigned char)*s;
        if (ch == '\'')
            fputs("'.\"'\".'", out);
        else if (ch == '\n')
            fputs("'.\"\\n\".'", out);
        else if (ch < 0x20 || ch == 0x7F)
            fputc('?', out);
        else
            fputc(ch, out);
    }
    fputc('\'', out);
}

/* A chart's canvas: its size in pixels and its font, whose size follows the
 * canvas's width (an em of a 62nd of it, 16 to 22 px: 12 pt on 1000 px),
 * so that the chart shown at any width reads as one of 1000 px does.
 * pngcairo reads a font's size in points (4/3 px each), svg in pixels: the
 * same em on either.  The canvas grows by the legend's rows below the chart
 * and the lines above it, so that the plot area keeps its size; its
 * terminal is written last (gp_emit_terminal), when those are known. */
typedef struct gp_canvas {
    int png, w, h;      /* h: before the legend's rows and the lines above */
    double em;          /* px */
    double hchar, vchar; /* gnuplot's character width and line height, px */
    int font;           /* the terminal's font size: pt (png) or px (svg) */
    int small;          /* the small labels' (the pairs' altitudes, the events) */
    int key;            /* GP_KEY_BELOW or GP_KEY_ABOVE */
    int key_rows, key_cols; /* the legend's rows and columns (below the chart) */
    int bottom_lines;   /* the margin below the chart, in lines */
    int title_lines;    /* the title's lines (gp_title) */
    double extra_lines; /* lines above the chart beyond the title's first */
} gp_canvas;

enum { GP_KEY_BELOW, GP_KEY_ABOVE };

static gp_canvas gp_canvas_of(int png, int w, int h, int key)
{
    double em = w / 62.0;
    em = em < 16.0 ? 16.0 : em > 22.0 ? 22.0 : em;
    /* gnuplot's own character cell (GPVAL_TERM_HCHAR, _VCHAR of 5.4) */
    gp_canvas cv = {.png = png, .w = w, .h = h, .em = em, .hchar = (png ? 0.64 : 0.72) * em,
                    .vchar = (png ? 1.2 : 1.55) * em, .key = key, .bottom_lines = 4,
                    .title_lines = 1};
    cv.font = (int)lround(png ? 0.75 * em : em);
    cv.small = (int)lround(0.8 * cv.font);
    return cv;
}

/* The characters (not bytes) of a UTF-8 text. */
static size_t gp_chars(const char *s)
{
    size_t n = 0;
    for (; *s; s++)
        n += ((unsigned char)*s & 0xC0) != 0x80;
    return n;
}

/* The width in pixels of a text of n characters, as gnuplot estimates it. */
static double gp_text_px(const gp_canvas *cv, size_t n)
{
    return cv->hchar * (double)n;
}

/* The width of the chart's plot area, px (the canvas less the margins of
 * the y axis' tics and label). */
static double gp_plot_px(const gp_canvas *cv)
{
    return cv->w - 12.0 * cv->hchar;
}

/* The legend below the chart: `entries` entries, the longest `longest`
 * characters, in as many columns as the plot's width holds (a column: the
 * text, the sample and the gaps, a little wider than gnuplot's own: it
 * is given these columns as its most, and so makes these rows). */
static void gp_key_below(gp_canvas *cv, size_t entries, size_t longest)
{
    double col = gp_text_px(cv, longest + 8);
    int cols = (int)((cv->w - 4.0 * cv->hchar) / col);
    cols = cols < 1 ? 1 : cols;
    cv->key_cols = cols;
    cv->key_rows = (int)((entries + (size_t)cols - 1) / (size_t)cols);
    cv->bottom_lines = 5 + cv->key_rows;
}

/* The terminal of the chart and its legend: below the chart (the canvas
 * taller by its rows and the bottom margin deeper: the legend at the
 * canvas's foot, under the x axis' label), or above each panel (the panels
 * of a multiplot, under the title): off the data and off the title either
 * way.  The lines above the chart make the canvas taller too. */
static void gp_emit_terminal(FILE *out, const gp_canvas *cv)
{
    int h = cv->h + (int)lround(cv->vchar * ((double)cv->bottom_lines - 4.0 + cv->extra_lines));
    /* No `set output`: the chart goes to gnuplot's standard output, which
     * the host reads; gnuplot is given no file name at all. */
    fprintf(out, "set terminal %s size %d,%d font 'DejaVu Sans,%d' noenhanced\n",
            cv->png ? "pngcairo" : "svg", cv->w, h, cv->font);
    fputs("set grid\n", out);
    if (cv->key == GP_KEY_ABOVE)
        fputs("set key outside top center horizontal box noopaque\n", out);
    else
        fprintf(out, "set key at screen 0.5, screen %.4f center bottom horizontal box "
                     "noopaque maxcols %d\nset bmargin %d\n",
                0.4 * cv->vchar / h, cv->key_cols > 0 ? cv->key_cols : 1, cv->bottom_lines);
}

static void gp_set(FILE *out, const char *what, const char *text)
{
    fprintf(out, "set %s ", what);
    report_gnuplot_string(out, text);
    fputc('\n', out);
}

/* The x axis' label: `text`, then `more` (a text that starts with "; ") on
 * the same line where it fits under the chart, on a second line where it
 * does not (the bottom margin a line deeper). */
static void gp_xlabel(FILE *out, gp_canvas *cv, const char *text, const char *more)
{
    char line[480]; /* text (a label under 400) and more (under 80) */
    if (gp_text_px(cv, gp_chars(text) + gp_chars(more)) > gp_plot_px(cv)) {
        snprintf(line, sizeof line, "%s\n%s", text, more + strspn(more, "; "));
        cv->bottom_lines++;
    } else {
        snprintf(line, sizeof line, "%s%s", text, more);
    }
    gp_set(out, "xlabel", line);
}

/* A title that starts with the system's name: the name joined whole (it may
 * be as long as a line of the file) to the rest, and then `more` (NULL, or
 * a text that starts with a space) on the same line where the line fits
 * over the chart, on a second line of its own where it does not: a title
 * never runs off the canvas where it can be helped. */
static void gp_title(FILE *out, gp_canvas *cv, const char *name, const char *rest,
                     const char *more)
{
    fputs("set title ", out);
    report_gnuplot_string(out, name);
    fputc('.', out);
    report_gnuplot_string(out, rest);
    if (more && *more) {
        size_t n = gp_chars(name) + gp_chars(rest) + gp_chars(more);
        fputc('.', out);
        if (gp_text_px(cv, n) > gp_plot_px(cv)) {
            char line[400];
            snprintf(line, sizeof line, "\n%s", more + (*more == ' '));
            report_gnuplot_string(out, line);
            cv->title_lines = 2;
            cv->extra_lines += 1.0;
        } else {
            report_gnuplot_string(out, more);
        }
    }
    fputc('\n', out);
}

/* The charts' styles, readable in greyscale and by colour-blind readers:
 * the Okabe-Ito colours, each curve with its own dash pattern and point
 * shape as well (F_o solid-ish and filled points, F_s dotted and open). */
static const char *const gp_colours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                         "#E69F00", "#56B4E9", "#000000"};
static const char *const gp_dash_fo[] = {"1", "(16,5)", "(16,4,4,4)", "(8,4,2,4,2,4)",
                                         "(24,6)"};
static const char *const gp_dash_fs[] = {"(4,4)", "(2,3)", "(6,3,1,3)", "(1,2)", "(10,3,1,3,1,3)"};
static const int gp_point_fo[] = {7, 5, 9, 11, 13};
static const int gp_point_fs[] = {6, 4, 8, 10, 12};
#define GP_N(a) (sizeof a / sizeof a[0])

/* A reference force (a strength, or a strength over the design factor). */
typedef struct gp_ref {
    double value; /* in the output's units */
    int dashed;
    char text[200];
} gp_ref;

/* The y range [0, top], top 15 % above the largest of the data (so that the
 * data fill the chart), and the references: each inside the range a
 * labelled line across it; each above it, and each whose label finds no
 * free place by its line, a label in the margin above the chart (with an
 * arrow up for those above), the value said, under the title (the top
 * margin and the canvas made for the title's lines and these).  A line's
 * label goes just above it at the left, where the forces are low; where
 * another reference's line would strike it or another label is there, at
 * the right, then just below the line (left, right).  No data: gnuplot's
 * own range. */
static void gp_range_and_refs(FILE *out, gp_canvas *cv, double ymax, const gp_ref *refs,
                              size_t n)
{
    double top = ymax > 0.0 && isfinite(ymax) ? 1.15 * ymax : NAN;
    if (isnan(top))
        fputs("set yrange [0:*]\n", out);
    else
        fprintf(out, "set yrange [0:%.6g]\n", top);
    /* a label's height in the data's units: the plot area's height (the
     * canvas grows by the lines above and below it, the plot keeps it) */
    double plot_h = cv->h - cv->vchar * 9.0;
    double band = isnan(top) || !(plot_h > 0.0) ? 0.0 : 1.5 * cv->em / plot_h * top;
    double plot_w = gp_plot_px(cv);
    enum { MAX_REFS = 64 };
    /* where each goes: -1 none, 0..3 by its line (left above, right above,
     * left below, right below), 4 in the margin above the chart */
    int where[MAX_REFS];
    struct { double lo, hi, px; int right; } placed[MAX_REFS];
    size_t n_placed = 0, n_margin = 0;
    n = n > MAX_REFS ? MAX_REFS : n;
    for (size_t i = 0; i < n; i++) {
        const gp_ref *r = &refs[i];
        where[i] = -1;
        if (!(r->value > 0.0))
            continue;
        if (!isnan(top) && r->value > top) {
            where[i] = 4;
            n_margin++;
            continue;
        }
        double px = gp_text_px(cv, gp_chars(r->text));
        for (int c = 0; c < 4 && where[i] < 0; c++) {
            int right = c & 1, below = c >= 2;
            double lo = below ? r->value - band : r->value, hi = below ? r->value : r->value + band;
            int clash = below && lo < 0.0; /* below the axis */
            for (size_t j = 0; j < n && !clash; j++)
                clash = j != i && refs[j].value > lo && refs[j].value < hi;
            for (size_t j = 0; j < n_placed && !clash; j++)
                clash = placed[j].lo < hi && lo < placed[j].hi &&
                        (placed[j].right == right || placed[j].px + px > plot_w - 2.0 * cv->em);
            if (!clash) {
                where[i] = c;
                placed[n_placed].lo = lo;
                placed[n_placed].hi = hi;
                placed[n_placed].px = px;
                placed[n_placed++].right = right;
            }
        }
        if (where[i] < 0) { /* no free place: said above the chart */
            where[i] = band > 0.0 ? 4 : 0;
            n_margin += band > 0.0;
        }
    }
    if (n_margin) { /* the title at the top, then a line per reference above the chart */
        fprintf(out, "set tmargin %.1f\nset title offset 0,%.1f\n",
                3.0 + (double)cv->title_lines + 1.3 * (double)n_margin, 1.3 * (double)n_margin);
        cv->extra_lines += 1.3 * (double)n_margin;
    }
    size_t above = 0;
    for (size_t i = 0; i < n; i++) {
        const gp_ref *r = &refs[i];
        if (where[i] < 0)
            continue;
        if (where[i] < 4 || r->value <= top)
            fprintf(out, "set arrow from graph 0, first %.8g to graph 1, first %.8g nohead front "
                         "lw %s lc rgb '#000000' dt %s\n",
                    r->value, r->value, r->dashed ? "1.5" : "2", r->dashed ? "(8,4)" : "1");
        if (where[i] < 4) {
            int right = where[i] & 1, below = where[i] >= 2;
            fputs("set label ", out);
            report_gnuplot_string(out, r->text);
            fprintf(out, " at graph %s, first %.8g offset 0,%s %s front\n",
                    right ? "0.99" : "0.01", r->value, below ? "-0.8" : "0.7",
                    right ? "right" : "left");
        } else {
            /* in the margin over the chart: with an arrow up where it is
             * above the chart, said to be a line in it where it is not */
            char text[260];
            if (r->value > top)
                snprintf(text, sizeof text, "\xe2\x86\x91 %s (above the chart)", r->text);
            else
                snprintf(text, sizeof text, "\xe2\x80\x94 %s (a line in the chart)", r->text);
            fputs("set label ", out);
            report_gnuplot_string(out, text);
            fprintf(out, " at graph 0, graph 1 offset 0,%.1f left front\n",
                    1.0 + 1.3 * (double)(n_margin - 1 - above++));
        }
    }
}

/* The strength references of a system: Z P' and Z P' / design factor, the
 * risers' and the extraction line's strengths where given, into refs (at
 * most 4), named with the system where several are drawn. */
static size_t gp_strength_refs(const config_system *cs, units_system us, int named, gp_ref *refs)
{
    double ff = units_out_factor(us, CHUTE_DIM_FORCE);
    const char *uf = units_out_symbol(us, CHUTE_DIM_FORCE);
    double strength = cs->system.line_count * cs->system.line_strength_n * ff;
    char who[120] = "";
    if (named)
        snprintf(who, sizeof who, "%.100s: ", cs->name);
    size_t n = 0;
    refs[n] = (gp_ref){.value = strength};
    snprintf(refs[n++].text, sizeof refs[0].text, "%sline strength Z P' = %.0f %s", who, strength,
             uf);
    if (!isnan(cs->design_factor)) {
        refs[n] = (gp_ref){.value = strength / cs->design_factor, .dashed = 1};
        snprintf(refs[n++].text, sizeof refs[0].text, "%sZ P' / design factor %g = %.0f %s", who,
                 cs->design_factor, strength / cs->design_factor, uf);
    }
    /* the other members the margins are taken on, where the file gives them */
    const double members[2] = {cs->riser_strength_n, cs->extraction_line_strength_n};
    static const char *const names[2] = {"riser strength", "extraction line strength"};
    for (int m = 0; m < 2; m++)
        if (members[m] > 0.0 && isfinite(members[m])) {
            refs[n] = (gp_ref){.value = members[m] * ff};
            snprintf(refs[n++].text, sizeof refs[0].text, "%s%s = %.0f %s", who, names[m],
                     members[m] * ff, uf);
        }
    return n;
}

/* One curve's style: colour, dash and point by its index k. */
static void gp_style(FILE *out, size_t k, int fs, int points)
{
    const char *c = gp_colours[k % GP_N(gp_colours)];
    if (points)
        fprintf(out, "pt %d ps 1.3 lc rgb '%s'", fs ? gp_point_fs[k % GP_N(gp_point_fs)]
                                                   : gp_point_fo[k % GP_N(gp_point_fo)], c);
    else
        fprintf(out, "lw %s lc rgb '%s' dt %s", fs ? "1.5" : "2.5", c,
                fs ? gp_dash_fs[k % GP_N(gp_dash_fs)] : gp_dash_fo[k % GP_N(gp_dash_fo)]);
}

static void gp_key_entry(FILE *out, size_t k, int fs, int points_only, const char *title)
{
    int pt = fs ? gp_point_fs[k % GP_N(gp_point_fs)] : gp_point_fo[k % GP_N(gp_point_fo)];
    fputs(", keyentry with ", out);
    if (points_only) {
        fprintf(out, "points pt %d ps 1.3 lc rgb '%s'", pt, gp_colours[k % GP_N(gp_colours)]);
    } else {
        fputs("linespoints ", out);
        gp_style(out, k, fs, 0);
        fprintf(out, " pt %d ps 1.3", pt);
    }
    fputs(" title ", out);
    report_gnuplot_string(out, title);
}

/* The forces chart's series in the output's units, and which of them
 * draw F_s (fs_of) and curves. */
typedef struct gp_forces {
    const report_series *series;
    size_t n_series;
    double fl, ff, f0; /* length, force, speed: out of SI */
    const char *ul, *uf, *u0;
    int fs_of[64];     /* each system's F_s where any of its points has one */
    int curves;        /* some system has curves (not only pairs) */
    double ymax, xmin, xmax; /* the data's extent */
} gp_forces;

/* Which systems draw F_s, and whether any draws curves. */
static void forces_fs_of(gp_forces *g)
{
    for (size_t si = 0; si < g->n_series; si++) {
        const report_series *sr = &g->series[si];
        g->curves |= sr->curve != NULL;
        for (size_t k = 0; sr->curve && k < sr->n_alt * sr->n_speed; k++)
            g->fs_of[si % 64] |= !isnan(sr->curve[k].f_s_n);
        for (size_t k = 0; k < sr->n_cases; k++)
            g->fs_of[si % 64] |= !isnan(sr->cases[k].f_s_n);
    }
}

/* The legend's entries and the longest of them, in characters. */
static void forces_key_size(const gp_forces *g, size_t *entries, size_t *longest)
{
    const report_series *series = g->series;
    size_t n_series = g->n_series;
    *entries = 0;
    *longest = 0;
    for (size_t si = 0; si < n_series; si++) {
        *entries += (size_t)(1 + g->fs_of[si % 64]) * (series[si].curve ? series[si].n_alt : 1);
        /* "F_o, NAME, 20000 ft" (the name cut at 120 bytes), "F_o, the file's pairs" */
        size_t name = n_series > 1 ? gp_chars(series[si].cs->name) : 0;
        size_t len = 5 + (name > 120 ? 120 : name) + 2 + (series[si].curve ? 9 : 16) +
                     (n_series > 1 ? 0 : strlen("release at "));
        *longest = len > *longest ? len : *longest;
    }
}

/* The title and the axes' labels. */
static void forces_labels(FILE *out, gp_canvas *cv, const gp_forces *g)
{
    char text[400];
    if (g->n_series == 1)
        gp_title(out, cv, g->series[0].cs->name, ": opening and snatch forces", NULL);
    else {
        snprintf(text, sizeof text, "opening and snatch forces of %zu systems", g->n_series);
        gp_set(out, "title", text);
    }
    snprintf(text, sizeof text, "launch speed V_o (%s, true airspeed)", g->u0);
    gp_xlabel(out, cv, text,
              g->curves ? "; lines: the method between the cases, points: the file's cases"
                        : "; points: the file's cases");
    snprintf(text, sizeof text, "force (%s)", g->uf);
    gp_set(out, "ylabel", text);
}

/* The data: per system, one block per release altitude of the curves
 * (speed, F_o, F_s; NaN a gap) and one of the file's cases (speed,
 * F_o, F_s, altitude); their extent into g. */
static void forces_data(FILE *out, gp_forces *g)
{
    double fl = g->fl, ff = g->ff, f0 = g->f0;
    g->ymax = 0.0;
    g->xmin = INFINITY;
    g->xmax = -INFINITY;
    for (size_t si = 0; si < g->n_series; si++) {
        const report_series *sr = &g->series[si];
        for (size_t a = 0; sr->curve && a < sr->n_alt; a++) {
            fprintf(out, "$s%zua%zu << EOD\n", si, a);
            for (size_t k = 0; k < sr->n_speed; k++) {
                const report_point *p = &sr->curve[a * sr->n_speed + k];
                g->ymax = fmax(g->ymax, fmax(isnan(p->f_o_n) ? 0.0 : p->f_o_n * ff,
                                             isnan(p->f_s_n) ? 0.0 : p->f_s_n * ff));
                fprintf(out, "%.8g %.8g %.8g\n", p->v0_ms * f0, p->f_o_n * ff, p->f_s_n * ff);
            }
            fputs("EOD\n", out);
        }
        for (size_t a = 0; a < (sr->curve ? sr->n_alt : 1); a++) {
            fprintf(out, "$s%zuc%zu << EOD\n", si, a);
            for (size_t k = 0; k < sr->n_cases; k++) {
                const report_point *p = &sr->cases[k];
                if (sr->curve && p->release_altitude_m != sr->curve[a * sr->n_speed].release_altitude_m)
                    continue;
                g->ymax = fmax(g->ymax, fmax(isnan(p->f_o_n) ? 0.0 : p->f_o_n * ff,
                                             isnan(p->f_s_n) ? 0.0 : p->f_s_n * ff));
                fprintf(out, "%.8g %.8g %.8g %.0f\n", p->v0_ms * f0, p->f_o_n * ff,
                        p->f_s_n * ff, p->release_altitude_m * fl);
                if (isfinite(p->v0_ms)) {
                    g->xmin = fmin(g->xmin, p->v0_ms * f0);
                    g->xmax = fmax(g->xmax, p->v0_ms * f0);
                }
            }
            fputs("EOD\n", out);
        }
    }
}

/* The y range, the references (each system's, the same values once) and
 * the x range. */
static void forces_ranges(FILE *out, gp_canvas *cv, const gp_forces *g, units_system us)
{
    /* The references: each system's, the same values once. */
    gp_ref refs[4 * 8];
    size_t n_refs = 0;
    for (size_t si = 0; si < g->n_series && n_refs + 4 <= GP_N(refs); si++) {
        gp_ref mine[4];
        size_t m = gp_strength_refs(g->series[si].cs, us, g->n_series > 1, mine);
        for (size_t k = 0; k < m; k++) {
            int dup = 0;
            for (size_t j = 0; j < n_refs; j++)
                dup |= fabs(refs[j].value - mine[k].value) <= 1e-9 * mine[k].value;
            if (!dup)
                refs[n_refs++] = mine[k];
        }
    }
    gp_range_and_refs(out, cv, g->ymax, refs, n_refs);
    if (g->xmin == g->xmax) /* one speed: a range around it (gnuplot's own would be empty) */
        fprintf(out, "set xrange [%.8g:%.8g]\n", 0.9 * g->xmin, 1.1 * g->xmax);
    else if (!g->curves) /* pairs only: room at the sides for the labels of the outer points */
        fputs("set offsets graph 0.04, graph 0.04, 0, 0\n", out);
}

/* A paired file's plot: its pairs only, each labelled with its altitude,
 * in style k. */
static void forces_plot_pairs(FILE *out, const gp_canvas *cv, const gp_forces *g, size_t si,
                              size_t k, const char *who, int *first)
{
    char text[400];
    for (int fs = 0; fs <= g->fs_of[si % 64]; fs++) {
        fprintf(out, "%s$s%zuc0 using 1:%d with points ", *first ? "" : ", ", si, 2 + fs);
        *first = 0;
        gp_style(out, k, fs, 1);
        fputs(" notitle", out);
        fprintf(out, ", $s%zuc0 using 1:%d:(sprintf('%%.0f %s', $4)) with labels offset "
                     "char 0,1 font ',%d' notitle", si, 2 + fs, g->ul, cv->small);
        snprintf(text, sizeof text, "%s, %sthe file's pairs", fs ? "F_s" : "F_o", who);
        gp_key_entry(out, k, fs, 1, text);
    }
}

/* A system's curves, one per release altitude (styles from *k on), with its
 * cases as points. */
static void forces_plot_curves(FILE *out, const gp_forces *g, size_t si, size_t *k,
                               const char *who, int *first)
{
    const report_series *sr = &g->series[si];
    char text[400];
    for (size_t a = 0; a < sr->n_alt; a++, (*k)++) {
        double alt = sr->curve[a * sr->n_speed].release_altitude_m * g->fl;
        for (int fs = 0; fs <= g->fs_of[si % 64]; fs++) {
            fprintf(out, "%s$s%zua%zu using 1:%d with lines ", *first ? "" : ", ", si, a,
                    2 + fs);
            *first = 0;
            gp_style(out, *k, fs, 0);
            fputs(" notitle", out);
            fprintf(out, ", $s%zuc%zu using 1:%d with points ", si, a, 2 + fs);
            gp_style(out, *k, fs, 1);
            fputs(" notitle", out);
            snprintf(text, sizeof text, "%s, %s%.0f %s", fs ? "F_s" : "F_o",
                     g->n_series > 1 ? who : "release at ", alt, g->ul);
            gp_key_entry(out, *k, fs, 0, text);
        }
    }
}

void report_gnuplot_forces(FILE *out, int png, units_system us, const report_series *series,
                           size_t n_series)
{
    gp_forces g = {.series = series, .n_series = n_series,
                   .fl = units_out_factor(us, CHUTE_DIM_LENGTH),
                   .ff = units_out_factor(us, CHUTE_DIM_FORCE),
                   .ul = units_out_symbol(us, CHUTE_DIM_LENGTH),
                   .uf = units_out_symbol(us, CHUTE_DIM_FORCE),
                   .f0 = us == UNITS_SI ? 1.0 : units_knots_per_ms(),
                   .u0 = us == UNITS_SI ? "m/s" : "kt"};
    /* the legend's entries: beside a chart of one system, below one of several */
    forces_fs_of(&g);
    size_t entries, longest;
    forces_key_size(&g, &entries, &longest);
    /* the legend below the chart, in as many columns as the width holds:
     * the chart keeps the canvas's width, its axis' label too */
    int w = n_series == 1 ? 1100 : 1200;
    gp_canvas cv = gp_canvas_of(png, w, 700, GP_KEY_BELOW);
    gp_key_below(&cv, entries, longest);
    forces_labels(out, &cv, &g);
    forces_data(out, &g);
    forces_ranges(out, &cv, &g, us);
    gp_emit_terminal(out, &cv);
    fputs("plot ", out);
    int first = 1;
    size_t k = 0; /* the curve's index: its style */
    for (size_t si = 0; si < n_series; si++) {
        char who[160] = "";
        if (n_series > 1)
            snprintf(who, sizeof who, "%.120s, ", series[si].cs->name);
        if (!series[si].curve)
            forces_plot_pairs(out, &cv, &g, si, k++, who, &first);
        else
            forces_plot_curves(out, &g, si, &k, who, &first);
    }
    fputs("\n", out);
}

void report_gnuplot_sweep(FILE *out, int png, units_system us, const config_system *cs,
                          const char *x_label, const double *x, size_t n_x, const double *f_o,
                          const double *f_s, const char *const *titles, size_t n_curves)
{
    double ff = units_out_factor(us, CHUTE_DIM_FORCE);
    const char *uf = units_out_symbol(us, CHUTE_DIM_FORCE);
    int any_fs = 0;
    for (size_t k = 0; k < n_curves * n_x; k++)
        any_fs |= !isnan(f_s[k]);
    size_t longest = 0;
    for (size_t c = 0; c < n_curves; c++)
        longest = 5 + gp_chars(titles[c]) > longest ? 5 + gp_chars(titles[c]) : longest;
    gp_canvas cv = gp_canvas_of(png, 1000, 700, GP_KEY_BELOW);
    gp_key_below(&cv, n_curves * (size_t)(1 + any_fs), longest);
    char text[200];
    gp_title(out, &cv, cs->name, ": opening and snatch forces against a varied key", NULL);
    gp_set(out, "xlabel", x_label);
    snprintf(text, sizeof text, "force (%s)", uf);
    gp_set(out, "ylabel", text);
    double ymax = 0.0;
    for (size_t c = 0; c < n_curves; c++) {
        fprintf(out, "$curve%zu << EOD\n", c);
        for (size_t k = 0; k < n_x; k++) {
            double fo = f_o[c * n_x + k], fs = f_s[c * n_x + k];
            ymax = fmax(ymax, fmax(isnan(fo) ? 0.0 : fo * ff, isnan(fs) ? 0.0 : fs * ff));
            fprintf(out, "%.8g %.8g %.8g\n", x[k], fo * ff, fs * ff);
        }
        fputs("EOD\n", out);
    }
    /* the strengths as references, as the forces chart has them (the
     * nominal system's: a varied key may change them) */
    gp_ref refs[4];
    size_t n_refs = gp_strength_refs(cs, us, 0, refs);
    for (size_t i = 0; i < n_refs; i++) {
        size_t len = strlen(refs[i].text);
        snprintf(refs[i].text + len, sizeof refs[i].text - len, " (nominal)");
    }
    gp_range_and_refs(out, &cv, ymax, refs, n_refs);
    gp_emit_terminal(out, &cv);
    fputs("plot ", out);
    for (size_t c = 0; c < n_curves; c++) {
        for (int fs = 0; fs <= any_fs; fs++) {
            fprintf(out, "%s$curve%zu using 1:%d with linespoints ", c || fs ? ", " : "", c, 2 + fs);
            gp_style(out, c, fs, 0);
            fprintf(out, " pt %d ps 1.3 title ",
                    fs ? gp_point_fs[c % GP_N(gp_point_fs)] : gp_point_fo[c % GP_N(gp_point_fo)]);
            report_gnuplot_string(out, fs ? "F_s, " : "F_o, ");
            fputc('.', out);
            report_gnuplot_string(out, titles[c]);
        }
    }
    fputs("\n", out);
}

void report_gnuplot_opening(FILE *out, int png, const config_system *cs,
                            const report_opening_point *p, size_t n, report_ck_curves curves)
{
    static const char *const titles[CHUTE_OPENING_METHOD_COUNT_] = {
        "haak (Eqn 4: x K)", "infinite_mass (M1: C_x)", "pflanz (M2: C_x X_1)",
        "ludtke (M3)", "momentum_impulse (M4)"};
    const double j = cs->canopy.growth_exponent.value, cx = cs->canopy.cx.value;
    double lo = INFINITY, hi = 0.0;
    for (size_t i = 0; i < n; i++)
        if (p[i].a > 0.0) {
            lo = p[i].a < lo ? p[i].a : lo;
            hi = p[i].a > hi ? p[i].a : hi;
        }
    if (!(hi > 0.0))
        lo = 0.01, hi = 100.0;
    lo = fmax(lo / 10.0, 1e-3);
    hi = fmin(fmax(hi * 10.0, 100.0), 1e3); /* on to where the methods meet C_x */
    /* the legend's entries: the curves, then each method's cases */
    size_t entries = isnan(cx) ? 0 : isnan(j) ? 1 : 3;
    for (int m = 0; m < CHUTE_OPENING_METHOD_COUNT_; m++) {
        int any = 0;
        for (size_t i = 0; i < n; i++)
            any |= !isnan(p[i].ck[m]);
        entries += (size_t)any;
    }
    gp_canvas cv = gp_canvas_of(png, 1000, 700, GP_KEY_BELOW);
    gp_key_below(&cv, entries, strlen("momentum_impulse (M4), the file's cases"));
    char text[200];
    snprintf(text, sizeof text, " (canopy type %s, j = %g, C_x = %g)", cs->canopy.id, j, cx);
    gp_title(out, &cv, cs->name, ": opening-shock factor by method", text);
    gp_set(out, "xlabel", "Pflanz's ballistic parameter A = 2 m / (rho (C_D S)_0 V_s t_f)");
    gp_set(out, "ylabel", "C_k = F_o / (q_s (C_D S)_0)");
    double top = isnan(cx) ? 0.0 : cx;
    for (size_t i = 0; i < n; i++)
        for (int m = 0; m < CHUTE_OPENING_METHOD_COUNT_; m++)
            top = p[i].ck[m] > top ? p[i].ck[m] : top;
    fprintf(out, "set logscale x\nset xrange [%.8g:%.8g]\nset yrange [0:%.8g]\n", lo, hi,
            top > 0.0 ? 1.15 * top : 1.0); /* the key below the chart: the data fill it */
    /* The curves of the closed forms for the type's constants (where given). */
    enum { CURVE = 200 };
    fputs("$curves << EOD\n", out);
    for (int k = 0; k <= CURVE; k++) {
        double a = lo * pow(hi / lo, (double)k / CURVE), ck[3];
        curves(j, cx, a, ck);
        fprintf(out, "%.8g %.8g %.8g %.8g\n", a, ck[0], ck[1], ck[2]);
    }
    fputs("EOD\n$cases << EOD\n", out);
    for (size_t i = 0; i < n; i++) {
        fprintf(out, "%.8g", p[i].a);
        for (int m = 0; m < CHUTE_OPENING_METHOD_COUNT_; m++)
            fprintf(out, " %.8g", p[i].ck[m]);
        fputc('\n', out);
    }
    fputs("EOD\n", out);
    gp_emit_terminal(out, &cv);
    fputs("plot ", out);
    int first = 1;
    for (int m = 1; m <= 3 && !isnan(cx); m++) {
        if (m > 1 && isnan(j))
            break;
        fprintf(out, "%s$curves using 1:%d with lines lw 2 lc %d title ", first ? "" : ", ",
                m + 1, m + 1);
        snprintf(text, sizeof text, "%s", titles[m]);
        report_gnuplot_string(out, text);
        first = 0;
    }
    for (int m = 0; m < CHUTE_OPENING_METHOD_COUNT_; m++) {
        int any = 0;
        for (size_t i = 0; i < n; i++)
            any |= !isnan(p[i].ck[m]);
        if (!any)
            continue;
        fprintf(out, "%s$cases using 1:%d with points pt %d ps 1.5 lc %d title ", first ? "" : ", ",
                m + 2, m + 4, m + 1);
        snprintf(text, sizeof text, "%s, the file's cases", titles[m]);
        report_gnuplot_string(out, text);
        first = 0;
    }
    fputs("\n", out);
}

/* The terminal, title and axes of a chart of the speeds of load and canopy
 * against time for case c (`how`: "", or "simulated, "). */
static gp_canvas gp_speeds_chart(FILE *out, int png, units_system us, const config_system *cs,
                                 const report_case *c, const char *how)
{
    gp_canvas cv = gp_canvas_of(png, 1000, 700, GP_KEY_BELOW);
    gp_key_below(&cv, 2, strlen("load (primary body), at the events the method models"));
    char name[96], text[200];
    report_case_name(name, sizeof name, us, c);
    snprintf(text, sizeof text, ", %scase %s", how, name);
    gp_title(out, &cv, cs->name, ": speeds of load and canopy", text);
    gp_set(out, "xlabel", "time since release (s)");
    snprintf(text, sizeof text, "speed (%s)", units_out_symbol(us, CHUTE_DIM_SPEED));
    gp_set(out, "ylabel", text);
    fputs("set yrange [0:*]\n", out);
    return cv;
}

void report_gnuplot_timeline(FILE *out, int png, units_system us, const config_system *cs,
                             const report_case *c)
{
    double fv = units_out_factor(us, CHUTE_DIM_SPEED);
    gp_canvas cv = gp_speeds_chart(out, png, us, cs, c, "");
    /* The events where the method gives the speeds; a marker at each. */
    fputs("$events << EOD\n", out);
    size_t n_events = 0;
    const chute_event *events = c->events ? c->events : c->ch ? chain_events(c->ch, &n_events) : NULL;
    if (c->events)
        n_events = c->n_events;
    for (size_t i = 0; i < n_events; i++) {
        const chute_event *e = &events[i];
        fprintf(out, "%.8g %.8g %.8g\n", e->t_s, e->v_load_ms * fv, e->v_canopy_ms * fv);
    }
    fputs("EOD\nset datafile missing 'NaN'\n", out);
    /* points only: between two events the closed form models nothing (the
     * descent's speed is not a straight line from full open to touchdown):
     * plot --timeline --simulate draws the history */
    gp_emit_terminal(out, &cv);
    fputs("plot $events using 1:2 with points pt 7 ps 1.2 title 'load (primary body), at "
          "the events the method models', "
          "$events using 1:3 with points pt 5 ps 1.2 title 'pack and canopy'\n", out);
}

void report_gnuplot_history(FILE *out, int png, units_system us, const config_system *cs,
                            const report_case *c, const char *rows)
{
    double fv = units_out_factor(us, CHUTE_DIM_SPEED), ff = units_out_factor(us, CHUTE_DIM_FORCE);
    /* two panels on one time axis: the line tension above, with each event
     * named where it falls and the tension's peaks marked; the speeds of
     * load and canopy below */
    gp_canvas cv = gp_canvas_of(png, 1100, 900, GP_KEY_ABOVE);
    gp_emit_terminal(out, &cv);
    fputs("$history << EOD\n", out);
    /* The history's rows are numbers; anything else (none is written) would
     * be gnuplot's to read, so only a number's characters pass. */
    for (const char *p = rows; *p; p++)
        fputc(*p == ',' ? ' ' : strchr("0123456789.eE+-\n", *p) ? *p : '?', out);
    /* the stage's events (speeds given) and the tension's peaks (a force
     * alone), apart */
    fputs("EOD\n$events << EOD\n", out);
    for (size_t i = 0; c->events && i < c->n_events; i++)
        if (isfinite(c->events[i].v_load_ms))
            fprintf(out, "%.8g %.8g %.8g\n", c->events[i].t_s, c->events[i].v_load_ms * fv,
                    c->events[i].v_canopy_ms * fv);
    fputs("EOD\n$peaks << EOD\n", out);
    for (size_t i = 0; c->events && i < c->n_events; i++)
        if (!isfinite(c->events[i].v_load_ms) && isfinite(c->events[i].force_n))
            fprintf(out, "%.8g %.8g\n", c->events[i].t_s, c->events[i].force_n * ff);
    fputs("EOD\nset datafile missing 'NaN'\n", out);
    /* the time axis to the opening (and a little after): the descent that
     * follows is steady, and its end is said in the axis' label */
    double t_end = 0.0, t_open = (c->st.have & CHUTE_HAVE_T_O) ? c->st.t_o_s : NAN;
    for (size_t i = 0; c->events && i < c->n_events; i++)
        if (isfinite(c->events[i].t_s) && c->events[i].t_s > t_end)
            t_end = c->events[i].t_s;
    double t_max = isfinite(t_open) ? t_open + fmax(2.0, 0.5 * t_open) : t_end;
    if (!(t_max < t_end))
        t_max = t_end;
    char name[96], text[200];
    report_case_name(name, sizeof name, us, c);
    fputs("set multiplot layout 2,1 title ", out);
    report_gnuplot_string(out, cs->name);
    fputc('.', out);
    snprintf(text, sizeof text, ": simulated, case %s", name);
    report_gnuplot_string(out, text);
    fprintf(out, " font ',%d'\n", (int)lround(1.15 * cv.font));
    /* the tension: each event a dotted line with its name (the first 40,
     * where there are more), the peaks (force, no speeds) as points */
    if (t_max < t_end)
        snprintf(text, sizeof text, "time since release (s); to the ground at %.1f s", t_end);
    else
        snprintf(text, sizeof text, "time since release (s)");
    gp_set(out, "xlabel", text);
    fprintf(out, "set xrange [0:%.8g]\n", t_max > 0.0 ? t_max : 1.0);
    snprintf(text, sizeof text, "line tension (%s)", units_out_symbol(us, CHUTE_DIM_FORCE));
    gp_set(out, "ylabel", text);
    fputs("set yrange [0:*]\nset offsets 0, 0, graph 0.6, 0\n", out);
    /* named: the stages' events and the peaks that are F_s, F_o or f_max
     * (the others are points alone), within the axis */
    for (size_t i = 0; c->events && i < c->n_events && i < 60; i++) {
        const chute_event *e = &c->events[i];
        const char *w = e->what ? e->what : "";
        int named = isfinite(e->v_load_ms) || strstr(w, "F_s") || strstr(w, "F_o") ||
                    strstr(w, "f_max");
        if (!isfinite(e->t_s) || !named || e->t_s > t_max)
            continue;
        fprintf(out, "set arrow %zu from first %.8g, graph 0 to first %.8g, graph 1 nohead dt 3 "
                     "lc rgb '#999999'\n",
                i + 1, e->t_s, e->t_s);
        fprintf(out, "set label %zu ", i + 1);
        report_gnuplot_string(out, e->what ? e->what : "");
        fprintf(out, " at first %.8g, graph 0.99 rotate by 90 right font ',%d' front\n", e->t_s,
                (int)lround(0.65 * cv.font));
    }
    fputs("plot $history using 1:8 with lines lw 2 lc rgb '#0072B2' title 'line tension', "
          "$peaks using 1:2 with points pt 7 ps 1.3 lc rgb '#D55E00' "
          "title 'its peaks (F_s, F_o, f_max among them)'\n",
          out);
    fputs("unset arrow\nunset label\nset offsets 0, 0, 0, 0\n", out);
    snprintf(text, sizeof text, "speed (%s)", units_out_symbol(us, CHUTE_DIM_SPEED));
    gp_set(out, "ylabel", text);
    fputs("set yrange [0:*]\n", out);
    fputs("plot $history using 1:4 with lines lw 2 title 'load (primary body)', "
          "$history using 1:7 with lines lw 2 dt 2 title 'pack and canopy', "
          "$events using 1:2 with points pt 7 title 'events'\n", out);
    fputs("unset multiplot\n", out);
}
