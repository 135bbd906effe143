/* The output module where a shell script cannot reach: a socket and a
 * terminal are written through in place, and SIGINT, SIGTERM and SIGHUP
 * arriving while a temporary file is open remove it before the process dies
 * of the signal, leaving the destination as it was. */
#include "check.h"

#include "output.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

static char dir[] = "/tmp/chuteperf-output-XXXXXX";

static int temps_in_dir(void)
{
    DIR *d = opendir(dir);
    int n = 0;
    struct dirent *e;
    while (d && (e = readdir(d)))
        n += strncmp(e->d_name, ".chuteperf-", 11) == 0;
    if (d)
        closedir(d);
    return n;
}

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    fputs(text, f);
    fclose(f);
}

static int file_is(const char *path, const char *text)
{
    char buf[256] = "";
    FILE *f = fopen(path, "r");
    if (!f)
        return 0;
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = '\0';
    fclose(f);
    return strcmp(buf, text) == 0;
}

static void test_signal(int sig, const char *name)
{
    char path[256];
    snprintf(path, sizeof path, "%s/result-%s.csv", dir, name);
    write_file(path, "previous\n");
    pid_t pid = fork();
    if (pid == 0) {
        output *o;
        char err[512];
        if (output_open(&o, path, NULL, 0, err, sizeof err) != 0)
            _exit(10);
        fputs("half of the results\n", output_stream(o));
        fflush(output_stream(o));
        if (temps_in_dir() != 1)
            _exit(11); /* the temporary file must exist before the signal */
        raise(sig);
        _exit(12); /* not reached: the signal ends the process */
    }
    int st = 0;
    waitpid(pid, &st, 0);
    CHECK(WIFSIGNALED(st) && WTERMSIG(st) == sig, "%s: the child died of the signal (status %#x)",
          name, st);
    CHECK(temps_in_dir() == 0, "%s: the temporary file was removed", name);
    CHECK(file_is(path, "previous\n"), "%s: the destination is as it was", name);
}

/* SIGHUP ignored (nohup) stays ignored: the output is written. */
static void test_ignored_hup(void)
{
    char path[256];
    snprintf(path, sizeof path, "%s/nohup.csv", dir);
    pid_t pid = fork();
    if (pid == 0) {
        signal(SIGHUP, SIG_IGN);
        output *o;
        char err[512];
        if (output_open(&o, path, NULL, 0, err, sizeof err) != 0)
            _exit(10);
        fputs("all\n", output_stream(o));
        raise(SIGHUP);
        _exit(output_commit(o, err, sizeof err));
    }
    int st = 0;
    waitpid(pid, &st, 0);
    CHECK(WIFEXITED(st) && WEXITSTATUS(st) == 0, "ignored SIGHUP: exit 0 (status %#x)", st);
    CHECK(file_is(path, "all\n"), "ignored SIGHUP: the output is written");
}

static void test_socket(void)
{
    char path[64];
    snprintf(path, sizeof path, "%s/sock", dir);
    int s = socket(AF_UNIX, SOCK_STREAM, 0);
    struct sockaddr_un sa = {0};
    sa.sun_family = AF_UNIX;
    snprintf(sa.sun_path, sizeof sa.sun_path, "%s", path);
    CHECK(s >= 0 && bind(s, (struct sockaddr *)&sa, sizeof sa) == 0 && listen(s, 1) == 0,
          "a listening socket");
    output *o;
    char err[512];
    int rc = output_open(&o, path, NULL, 0, err, sizeof err);
    CHECK(rc == 0, "-o socket opened: %s", err);
    if (rc == 0) {
        fputs("through the socket\n", output_stream(o));
        CHECK(output_commit(o, err, sizeof err) == 0, "socket written: %s", err);
        int c = accept(s, NULL, NULL);
        char buf[64] = "";
        ssize_t n = c >= 0 ? read(c, buf, sizeof buf - 1) : -1;
        CHECK(n == 19 && strncmp(buf, "through the socket\n", 19) == 0, "the socket got the text");
        if (c >= 0)
            close(c);
    }
    struct stat st;
    CHECK(stat(path, &st) == 0 && S_ISSOCK(st.st_mode), "the socket is still a socket");
    close(s);
}

static void test_terminal(void)
{
    int m = posix_openpt(O_RDWR | O_NOCTTY);
    CHECK(m >= 0 && grantpt(m) == 0 && unlockpt(m) == 0, "a pseudo-terminal");
    if (m < 0)
        return;
    const char *slave = ptsname(m);
    output *o;
    char err[512];
    int rc = output_open(&o, slave, NULL, 0, err, sizeof err);
    CHECK(rc == 0, "-o terminal opened: %s", err);
    if (rc == 0) {
        fputs("on the terminal", output_stream(o));
        CHECK(output_commit(o, err, sizeof err) == 0, "terminal written: %s", err);
        char buf[64] = "";
        ssize_t n = read(m, buf, sizeof buf - 1);
        CHECK(n == 15 && strncmp(buf, "on the terminal", 15) == 0, "the terminal got the text");
    }
    struct stat st;
    CHECK(stat(slave, &st) == 0 && S_ISCHR(st.st_mode), "the terminal is still a device");
    close(m);
}

/* At most four outputs are open at once (the signal handler's table): a
 * fifth is refused, not given descriptor 0. */
static void test_too_many(void)
{
    output *o[5] = {0};
    char err[512], path[256];
    for (int i = 0; i < 5; i++) {
        snprintf(path, sizeof path, "%s/many-%d.csv", dir, i);
        int rc = output_open(&o[i], path, NULL, 0, err, sizeof err);
        if (i < 4)
            CHECK(rc == 0, "output %d of 4 opened: %s", i + 1, err);
        else
            CHECK(rc == 3 && o[i] == NULL && strstr(err, "cannot create a temporary file"),
                  "a fifth output refused (status %d): %s", rc, err);
    }
    for (int i = 0; i < 5; i++)
        output_abort(o[i]);
    CHECK(temps_in_dir() == 0, "the four temporary files removed");
}

int main(void)
{
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 2;
    }
    test_signal(SIGINT, "SIGINT");
    test_signal(SIGTERM, "SIGTERM");
    test_signal(SIGHUP, "SIGHUP");
    test_ignored_hup();
    test_socket();
    test_terminal();
    test_too_many();
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", dir);
    return check_summary("test_output");
}
