#include "suggest.h"

#include <string.h>

size_t suggest_distance(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    if (la > 64 || lb > 64)
        return 255;
    size_t row[65];
    for (size_t j = 0; j <= lb; j++)
        row[j] = j;
    for (size_t i = 1; i <= la; i++) {
        size_t diag = row[0];
        row[0] = i;
        for (size_t j = 1; j <= lb; j++) {
            size_t up = row[j];
            size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            size_t best = diag + cost;
            if (row[j - 1] + 1 < best)
                best = row[j - 1] + 1;
            if (up + 1 < best)
                best = up + 1;
            row[j] = best;
            diag = up;
        }
    }
    return row[lb];
}

const char *suggest_better(const char *word, const char *candidate, const char *best)
{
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
