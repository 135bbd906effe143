/* Where results go: standard output, or the file of -o.  Every command that
 * writes a file goes through here, so one set of rules holds for all:
 *   - a regular file (new, or existing) is written through a temporary file
 *     beside it (.chuteperf-XXXXXX) and renamed over it only when
 *     everything was written; an
 *     existing file keeps its mode and, where the process may, its owner;
 *   - a regular file with several hard links is rewritten in place once the
 *     output is complete (in the temporary file), so every link sees it:
 *     its space reserved first, signals held until the copy is whole;
 *   - a symbolic link is followed: its target is replaced, the link kept;
 *   - anything else (a character or block device, a FIFO, a socket, a
 *     terminal) is written through in place, and one of the process's own
 *     descriptors (/dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N)
 *     through a copy of it, with the mode and offset the shell gave it;
 *   - a destination that is one of the input files is refused before
 *     anything is written;
 *   - SIGINT, SIGTERM and SIGHUP remove the temporary file before the
 *     process dies of the signal. */
#ifndef CHUTEPERF_OUTPUT_H
#define CHUTEPERF_OUTPUT_H

#include <stddef.h>
#include <stdio.h>

typedef struct output output;

/* Open the destination `path` (NULL: standard output).  `inputs` are the
 * files the command reads (n_inputs of them).  Returns 0, 2 (the destination
 * is an input file) or 3 (it cannot be written: a missing directory, a
 * directory, no permission), with the message in err ("'path': ..."). */
int output_open(output **out, const char *path, char *const *inputs, size_t n_inputs,
                char *err, size_t errlen);

/* The stream to write the results into. */
FILE *output_stream(output *o);

/* Flush and install the output: rename the temporary file over the
 * destination (or copy it into a hard-linked file).  Returns 0, or 3 with
 * the message in err; the destination is then left as it was (a device or
 * FIFO may have received part of the output).  Frees o either way. */
int output_commit(output *o, char *err, size_t errlen);

/* Give up: remove the temporary file, leave the destination as it was.
 * Frees o.  NULL is allowed. */
void output_abort(output *o);

#endif
