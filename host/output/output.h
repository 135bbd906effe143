/* Where results go: standard output, or the files a command writes (-o,
 * montecarlo's --raw, simulate's --history, plot's --script).  Every command
 * that writes a file goes through here, so one set of rules holds for all:
 *   - all the outputs of one command form one set: each is checked against
 *     the others and against the inputs by identity (whatever name reaches
 *     it, a link, or a path that does not exist yet) before anything is
 *     written, and refused (exit 2) when two are the same;
 *   - a regular file (new, or existing) is written through a temporary file
 *     beside it (.chuteperf-XXXXXX), and the set's temporary files are
 *     renamed into place only when every output of the set is complete; an
 *     existing file keeps its mode and, where the process may, its owner;
 *   - a regular file with several hard links is rewritten in place once the
 *     set is complete (its space reserved first, signals held until the copy
 *     is whole), so every link sees it;
 *   - a read-only file (no write permission for the caller, or no write bit
 *     at all, as root) is refused unless OUTPUT_FORCE;
 *   - the path is walked one component at a time, through descriptors: a
 *     symbolic link is followed only where fs.protected_symlinks would follow
 *     it (outside a sticky group- or world-writable directory, or owned by
 *     the caller or by the directory's owner), its target replaced and the
 *     link kept; a link whose target does not exist is refused;
 *   - anything else (a character or block device, a FIFO, a socket, a
 *     terminal) is written through in place, and one of the process's own
 *     descriptors (/dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N)
 *     through a copy of it, with the mode and offset the shell gave it;
 *   - every catchable signal whose default ends the process (INT, TERM, HUP,
 *     QUIT, PIPE, XFSZ, XCPU, ABRT, ALRM, USR1, USR2, ...) removes the
 *     temporary files before the process dies of it. */
#ifndef CHUTEPERF_OUTPUT_H
#define CHUTEPERF_OUTPUT_H

#include <stddef.h>
#include <stdio.h>

typedef struct output output;
typedef struct output_set output_set;

/* Replace a read-only destination (--force). */
#define OUTPUT_FORCE 1u

/* A set of outputs for a command that reads `inputs` (n_inputs of them; the
 * array and its strings must outlive the set).  NULL: out of memory. */
output_set *output_set_new(char *const *inputs, size_t n_inputs, unsigned flags);

/* Open the destination `path` (NULL: standard output) of the option named
 * `option` ("-o", "--raw", ...; for messages) as one more output of the set.
 * Returns 0, 2 (the destination is an input file or another output of the
 * set) or 3 (it cannot or may not be written: a missing directory, a
 * directory, no permission, read-only, a link not followed), with the
 * message in err.  The set is left as it was on failure. */
int output_add(output_set *s, const char *option, const char *path, output **out, char *err,
               size_t errlen);

/* The stream to write one output into. */
FILE *output_stream(output *o);

/* Give up one output of its set: its destination is left as it was. */
void output_drop(output *o);

/* Finish every output of the set (flush, sync), then install them all:
 * copies into hard-linked files first, then the renames.  Returns 0, or 3
 * with the message in err; when an output cannot be finished, no file of the
 * set is replaced (a device or FIFO may have received part of its output).
 * Frees the set and its outputs either way. */
int output_set_commit(output_set *s, char *err, size_t errlen);

/* Give up: remove the temporary files, leave every destination as it was.
 * Frees the set and its outputs.  NULL is allowed. */
void output_set_abort(output_set *s);

#endif
