/* The chuteperf command line.  main.c only calls cli_main, so the tests can
 * drive every command in-process. */
#ifndef CHUTEPERF_CLI_H
#define CHUTEPERF_CLI_H

/* Exit statuses. */
enum {
    CLI_OK = 0,          /* every case computed */
    CLI_CASE_FAILED = 1, /* the input was valid but at least one case failed */
    CLI_BAD_INPUT = 2,   /* usage, system file or plugin error: nothing computed */
    CLI_IO_ERROR = 3,    /* the results could not be written */
    CLI_MARGIN = 4       /* run --fail-on-negative-margin, --require-margin M: every case
                            computed and printed, and some margin below the bound */
};

int cli_main(int argc, char **argv);

#endif
