/* "did you mean" for keys, sections and method ids. */
#ifndef CHUTEPERF_SUGGEST_H
#define CHUTEPERF_SUGGEST_H

#include <stddef.h>

/* Edit distance between a and b, capped at 255. */
size_t suggest_distance(const char *a, const char *b);

/* Returns candidate if it is close enough to `word` to suggest, else NULL:
 * keep the best over several calls by passing the previous best. */
const char *suggest_better(const char *word, const char *candidate, const char *best);

#endif
