/* restate FILE: rewrite a Monte Carlo state's end line with the checksum of
 * its bytes as they now are (FNV-1a 64, as montecarlo.c), so that a test
 * can edit a state and reach the checks behind the checksum, as someone who
 * edits a state on purpose would: the checksum detects damage, not
 * tampering. */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(int argc, char **argv)
{
    if (argc != 2) {
        fputs("usage: restate FILE\n", stderr);
        return 2;
    }
    FILE *f = fopen(argv[1], "rb");
    if (!f) {
        perror(argv[1]);
        return 2;
    }
    char *text = NULL;
    size_t len = 0;
    FILE *m = open_memstream(&text, &len);
    char *line = NULL;
    size_t cap = 0;
    ssize_t n;
    uint64_t h = 1469598103934665603ull;
    while ((n = getline(&line, &cap, f)) > 0) {
        if (n == 21 && strncmp(line, "end ", 4) == 0)
            continue;
        fwrite(line, 1, (size_t)n, m);
        for (ssize_t i = 0; i < n; i++)
            h = (h ^ (unsigned char)line[i]) * 1099511628211ull;
    }
    fclose(f);
    fclose(m);
    free(line);
    f = fopen(argv[1], "wb");
    if (!f || fwrite(text, 1, len, f) != len || fprintf(f, "end %016" PRIx64 "\n", h) < 0 ||
        fclose(f) != 0) {
        perror(argv[1]);
        return 2;
    }
    free(text);
    return 0;
}
