#include "base/suggest.h"

#include <string.h>
#include <strings.h>

size_t suggest_distance(const char *a, const char *b)
{
    /* Optimal string alignment distance: insertions, deletions,
     * substitutions and transpositions of neighbours each cost one, so
     * "laod" is one edit from "load". */
    size_t la = strlen(a), lb = strlen(b);
    if (la > 64 || lb > 64)
        return 255;
    size_t d[65][65];
    for (size_t i = 0; i <= la; i++)
        d[i][0] = i;
    for (size_t j = 0; j <= lb; j++)
        d[0][j] = j;
    for (size_t i = 1; i <= la; i++)
        for (size_t j = 1; j <= lb; j++) {
            size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            size_t best = d[i - 1][j - 1] + cost;
            if (d[i - 1][j] + 1 < best)
                best = d[i - 1][j] + 1;
            if (d[i][j - 1] + 1 < best)
                best = d[i][j - 1] + 1;
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] &&
                d[i - 2][j - 2] + 1 < best)
                best = d[i - 2][j - 2] + 1;
            d[i][j] = best;
        }
    return d[la][lb];
}

const char *suggest_better(const char *word, const char *candidate, const char *best)
{
    /* Another case only ("ALL" for "all"): the best there can be. */
    if (strcmp(word, candidate) != 0 && strcasecmp(word, candidate) == 0)
        return candidate;
    if (best && strcmp(word, best) != 0 && strcasecmp(word, best) == 0)
        return best;
    size_t d = suggest_distance(word, candidate);
    size_t len = strlen(word);
    /* Close enough: at most a third of the word, and at most 3 edits. */
    size_t limit = len / 3 < 3 ? (len / 3 ? len / 3 : 1) : 3;
    if (d == 0 || d > limit)
        return best;
    if (best && suggest_distance(word, best) <= d)
        return best;
    return candidate;
}
