/* Warnings counted by kind (host/engine/warn_tally.c): a kind is a text
 * without its numbers, signs and decimal points, so the same warning of
 * two cases is one kind and two warnings are two; the tally keeps the
 * first of each kind (lowest key), counts each, and bounds the kinds it
 * tells apart; "X m (Y ft)" pairs are put in the output's units first. */
#include "check.h"

#include "engine/warn_tally.h"

#include <stdio.h>

static void kinds(void)
{
    CHECK(warn_kind_of("case 6500 ft: lost 118 m") == warn_kind_of("case 11500 ft: lost 97.5 m"),
          "numbers do not make a kind");
    CHECK(warn_kind_of("a -1.5 b") == warn_kind_of("a +2 b"), "signs and points neither");
    CHECK(warn_kind_of("case 6500 ft: lost 118 m") != warn_kind_of("case 6500 ft: gained 118 m"),
          "the words do");
    CHECK(warn_kind_of("the lines go slack") != warn_kind_of("the lines went slack"),
          "one letter does");
    CHECK(warn_kind_of("x.y") != warn_kind_of("x,y"), "a point is left out, a comma is not");
    CHECK(warn_kind_of("") != warn_kind_of("a"), "the empty text is a kind of its own");
}

static void tally(void)
{
    warn_tally t = {0};
    CHECK(warn_tally_add(&t, "case 2: slack 3 s", 20) == 1, "the first of a kind");
    CHECK(warn_tally_add(&t, "case 1: slack 4 s", 10) == 2, "the second of it");
    CHECK(warn_tally_add(&t, "case 5: F_o below the weight", 5) == 1, "another kind");
    CHECK(t.n_kinds == 2 && t.kinds[0].n == 2 && t.kinds[1].n == 1, "two kinds, %zu", t.n_kinds);
    CHECK(strcmp(t.kinds[0].text, "case 1: slack 4 s") == 0 && t.kinds[0].first == 10,
          "a kind keeps its lowest key's text: '%s'", t.kinds[0].text);
    char text[64];
    for (int k = 0; k < WARN_KINDS + 5; k++) {
        snprintf(text, sizeof text, "kind %c%c", 'a' + k % 26, 'a' + k / 26);
        warn_tally_add(&t, text, (uint64_t)k);
    }
    CHECK(t.n_kinds == WARN_KINDS, "at most %d kinds told apart, %zu", WARN_KINDS, t.n_kinds);
    CHECK(t.others == 7, "the rest counted together: %llu", (unsigned long long)t.others);
    CHECK(warn_tally_add(&t, "kind zz", 99) == 0, "a kind past the bound: 0");
}

static void units_first(void)
{
    char a[200] = "lost 118 m (387.1 ft) to full open";
    warn_units_first(a, sizeof a, UNITS_IMPERIAL);
    CHECK(strcmp(a, "lost 387.1 ft (118 m) to full open") == 0, "imperial first: '%s'", a);
    char b[200] = "lost 387.1 ft (118 m) to full open";
    warn_units_first(b, sizeof b, UNITS_SI);
    CHECK(strcmp(b, "lost 118 m (387.1 ft) to full open") == 0, "SI first: '%s'", b);
    char c[200] = "lost 118 m (387.1 ft)";
    warn_units_first(c, sizeof c, UNITS_SI);
    CHECK(strcmp(c, "lost 118 m (387.1 ft)") == 0, "SI already first: '%s'", c);
}

int main(void)
{
    kinds();
    tally();
    units_first();
    return check_summary("warn_tally");
}
