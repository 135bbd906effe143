/* The output module where a shell script cannot reach: a socket and a
 * terminal are written through in place; every catchable signal whose
 * default ends the process, arriving while a temporary file is open,
 * removes it before the process dies of the signal, leaving the destination
 * as it was; the outputs of one set are told apart by identity and
 * installed together; a link planted by another user in a sticky directory
 * is not followed (run as root, where the kernel's own rule would not stop
 * it). */
#include "check.h"

#include "output/output.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/resource.h>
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

/* One output alone in its set. */
static int open_one(output_set **s, output **o, const char *path, char *err, size_t errlen)
{
    *s = output_set_new(NULL, 0, 0);
    int rc = output_add(*s, "-o", path, o, err, errlen);
    if (rc != 0) {
        output_set_abort(*s);
        *s = NULL;
    }
    return rc;
}

static void test_signal(int sig, const char *name)
{
    char path[256];
    snprintf(path, sizeof path, "%s/result-%s.csv", dir, name);
    write_file(path, "previous\n");
    pid_t pid = fork();
    if (pid == 0) {
        output_set *set;
        output *o;
        char err[512];
        if (open_one(&set, &o, path, err, sizeof err) != 0)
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
        output_set *set;
        output *o;
        char err[512];
        if (open_one(&set, &o, path, err, sizeof err) != 0)
            _exit(10);
        fputs("all\n", output_stream(o));
        raise(SIGHUP);
        _exit(output_set_commit(set, err, sizeof err));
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
    output_set *set;
    output *o;
    char err[512];
    int rc = open_one(&set, &o, path, err, sizeof err);
    CHECK(rc == 0, "-o socket opened: %s", err);
    if (rc == 0) {
        fputs("through the socket\n", output_stream(o));
        CHECK(output_set_commit(set, err, sizeof err) == 0, "socket written: %s", err);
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
    output_set *set;
    output *o;
    char err[512];
    int rc = open_one(&set, &o, slave, err, sizeof err);
    CHECK(rc == 0, "-o terminal opened: %s", err);
    if (rc == 0) {
        fputs("on the terminal", output_stream(o));
        CHECK(output_set_commit(set, err, sizeof err) == 0, "terminal written: %s", err);
        char buf[64] = "";
        ssize_t n = read(m, buf, sizeof buf - 1);
        CHECK(n == 15 && strncmp(buf, "on the terminal", 15) == 0, "the terminal got the text");
    }
    struct stat st;
    CHECK(stat(slave, &st) == 0 && S_ISCHR(st.st_mode), "the terminal is still a device");
    close(m);
}

/* At most eight temporary files are open at once (the signal handler's
 * table): a ninth is refused, not given descriptor 0, and the set is left as
 * it was. */
static void test_too_many(void)
{
    output_set *set = output_set_new(NULL, 0, 0);
    output *o[9] = {0};
    char err[512], path[256];
    for (int i = 0; i < 9; i++) {
        snprintf(path, sizeof path, "%s/many-%d.csv", dir, i);
        int rc = output_add(set, "-o", path, &o[i], err, sizeof err);
        if (i < 8)
            CHECK(rc == 0, "output %d of 8 opened: %s", i + 1, err);
        else
            CHECK(rc == 3 && o[i] == NULL && strstr(err, "cannot create a temporary file"),
                  "a ninth output refused (status %d): %s", rc, err);
    }
    CHECK(temps_in_dir() == 8, "eight temporary files, one per output");
    output_set_abort(set);
    CHECK(temps_in_dir() == 0, "the eight temporary files removed");
}

/* Two outputs of one set that are one destination, whatever the names:
 * refused (2) before anything is written; the set keeps its first. */
static void test_same_destination(void)
{
    char a[256], sub[256];
    snprintf(a, sizeof a, "%s/same.csv", dir);
    snprintf(sub, sizeof sub, "%s/sub", dir);
    mkdir(sub, 0755);
    struct {
        const char *what, *first, *second;
        int exists;
    } cases[] = {
        {"one name twice, not yet there", "same.csv", "same.csv", 0},
        {"./x and x, not yet there", "same.csv", "./same.csv", 0},
        {"sub/../x and x, not yet there", "same.csv", "sub/../same.csv", 0},
        {"an absolute and a relative name", "same.csv", a, 0},
        {"one existing file twice", "same.csv", "./same.csv", 1},
        {"a link and its target", "same.csv", "same-link", 1},
        {"a hard link and its other name", "same.csv", "same-hard", 1},
        {"standard output twice", NULL, NULL, 0},
        {"standard output and /dev/stdout", NULL, "/dev/stdout", 0},
        {"/dev/fd/1 and /proc/self/fd/1", "/dev/fd/1", "/proc/self/fd/1", 0},
    };
    char cwd[4096];
    CHECK(getcwd(cwd, sizeof cwd) != NULL && chdir(dir) == 0, "into the scratch directory");
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        unlink("same.csv");
        unlink("same-link");
        unlink("same-hard");
        if (cases[i].exists) {
            write_file("same.csv", "previous\n");
            CHECK(symlink("same.csv", "same-link") == 0 && link("same.csv", "same-hard") == 0,
                  "%s: the names made", cases[i].what);
        }
        output_set *set = output_set_new(NULL, 0, 0);
        output *o1 = NULL, *o2 = NULL;
        char err[512] = "";
        int rc1 = output_add(set, "-o", cases[i].first, &o1, err, sizeof err);
        int rc2 = rc1 == 0 ? output_add(set, "--raw", cases[i].second, &o2, err, sizeof err) : -1;
        CHECK(rc1 == 0 && rc2 == 2 && o2 == NULL && strstr(err, "same destination"),
              "%s: refused with 2 (got %d, %d): %s", cases[i].what, rc1, rc2, err);
        output_set_abort(set);
        CHECK(temps_in_dir() == 0, "%s: no temporary file left", cases[i].what);
        CHECK(!cases[i].exists || file_is("same.csv", "previous\n"), "%s: the file as it was",
              cases[i].what);
    }
    /* different destinations are not confused: two new names, one
     * directory; /dev/null twice (a character device takes several) */
    output_set *set = output_set_new(NULL, 0, 0);
    output *o1, *o2, *o3, *o4;
    char err[512] = "";
    int ok = output_add(set, "-o", "one.csv", &o1, err, sizeof err) == 0 &&
             output_add(set, "--raw", "two.csv", &o2, err, sizeof err) == 0 &&
             output_add(set, "--history", "/dev/null", &o3, err, sizeof err) == 0 &&
             output_add(set, "--script", "/dev/null", &o4, err, sizeof err) == 0;
    CHECK(ok, "two new names and /dev/null twice: one set (%s)", err);
    if (ok) {
        fputs("1\n", output_stream(o1));
        fputs("2\n", output_stream(o2));
        CHECK(!file_is("one.csv", "1\n") && !file_is("two.csv", "2\n"),
              "nothing installed before the commit");
        CHECK(output_set_commit(set, err, sizeof err) == 0 && file_is("one.csv", "1\n") &&
                  file_is("two.csv", "2\n"),
              "both installed at the commit: %s", err);
    } else {
        output_set_abort(set);
    }
    unlink("one.csv");
    unlink("two.csv");
    CHECK(chdir(cwd) == 0, "back");
}

/* The outputs of a set are installed together or not at all: one that
 * cannot be finished (here a file past RLIMIT_FSIZE, SIGXFSZ ignored) leaves
 * the other's destination as it was too. */
static void test_together(void)
{
    char good[256], big[256];
    snprintf(good, sizeof good, "%s/together-good.csv", dir);
    snprintf(big, sizeof big, "%s/together-big.csv", dir);
    write_file(good, "previous good\n");
    write_file(big, "previous big\n");
    pid_t pid = fork();
    if (pid == 0) {
        signal(SIGXFSZ, SIG_IGN); /* the write fails with EFBIG instead */
        struct rlimit rl = {4096, 4096};
        setrlimit(RLIMIT_FSIZE, &rl);
        output_set *set = output_set_new(NULL, 0, 0);
        output *g, *b;
        char err[512];
        if (output_add(set, "-o", good, &g, err, sizeof err) != 0 ||
            output_add(set, "--raw", big, &b, err, sizeof err) != 0)
            _exit(10);
        fputs("new good\n", output_stream(g));
        for (int i = 0; i < 1000; i++)
            fputs("0123456789\n", output_stream(b));
        int rc = output_set_commit(set, err, sizeof err);
        _exit(rc == 3 && strstr(err, "together-big.csv") && strstr(err, "too large") ? 0 : 11);
    }
    int st = 0;
    waitpid(pid, &st, 0);
    CHECK(WIFEXITED(st) && WEXITSTATUS(st) == 0, "the commit failed with 3 naming the big file "
                                                 "(status %#x)", st);
    CHECK(file_is(good, "previous good\n") && file_is(big, "previous big\n"),
          "neither output replaced");
    CHECK(temps_in_dir() == 0, "no temporary file left");
}

/* A read-only file is refused (3) unless OUTPUT_FORCE, which keeps its
 * mode. */
static void test_read_only(void)
{
    char path[256];
    snprintf(path, sizeof path, "%s/read-only.csv", dir);
    write_file(path, "previous\n");
    chmod(path, 0444);
    output_set *set = output_set_new(NULL, 0, 0);
    output *o = NULL;
    char err[512] = "";
    int rc = output_add(set, "-o", path, &o, err, sizeof err);
    CHECK(rc == 3 && strstr(err, "read-only (mode 0444)") && strstr(err, "--force"),
          "0444 refused (%d): %s", rc, err);
    output_set_abort(set);
    CHECK(file_is(path, "previous\n"), "0444: as it was");
    set = output_set_new(NULL, 0, OUTPUT_FORCE);
    rc = output_add(set, "-o", path, &o, err, sizeof err);
    if (rc == 0)
        fputs("forced\n", output_stream(o));
    rc = rc == 0 ? output_set_commit(set, err, sizeof err) : (output_set_abort(set), rc);
    struct stat st;
    CHECK(rc == 0 && file_is(path, "forced\n") && stat(path, &st) == 0 &&
              (st.st_mode & 07777) == 0444,
          "0444 with OUTPUT_FORCE: replaced, still 0444 (%d): %s", rc, err);
}

/* Links: a dangling one is refused; in a sticky world-writable directory,
 * one owned by another user than the caller and the directory's owner is
 * not followed (as root, where nothing else would stop it), wherever it is
 * on the path; the caller's own is. */
static void test_links(void)
{
    char sticky[256], priv[256], path[512], err[512];
    snprintf(sticky, sizeof sticky, "%s/sticky", dir);
    snprintf(priv, sizeof priv, "%s/private", dir);
    mkdir(sticky, 0755);
    chmod(sticky, 01777);
    mkdir(priv, 0700);
    char target[300];
    snprintf(target, sizeof target, "%s/secret", priv);
    write_file(target, "secret\n");

    snprintf(path, sizeof path, "%s/dangling", dir);
    char missing[300];
    snprintf(missing, sizeof missing, "%s/not-there", priv);
    CHECK(symlink(missing, path) == 0, "a dangling link");
    output_set *set = output_set_new(NULL, 0, 0);
    output *o;
    int rc = output_add(set, "-o", path, &o, err, sizeof err);
    CHECK(rc == 3 && strstr(err, "does not exist"), "a dangling link refused (%d): %s", rc, err);
    output_set_abort(set);
    CHECK(access(missing, F_OK) != 0, "its target not created");

    /* the caller's own link in the sticky directory: followed */
    snprintf(path, sizeof path, "%s/mine", sticky);
    CHECK(symlink(target, path) == 0, "the caller's link");
    set = output_set_new(NULL, 0, 0);
    rc = output_add(set, "-o", path, &o, err, sizeof err);
    if (rc == 0)
        fputs("mine\n", output_stream(o));
    rc = rc == 0 ? output_set_commit(set, err, sizeof err) : (output_set_abort(set), rc);
    CHECK(rc == 0 && file_is(target, "mine\n"), "the caller's own link followed: %s", err);
    write_file(target, "secret\n");
    if (geteuid() != 0) {
        printf("skip: links of another user (needs root to make one)\n");
        return;
    }
    /* another user's: as the final name, and as a directory on the way */
    snprintf(path, sizeof path, "%s/theirs", sticky);
    CHECK(symlink(target, path) == 0 && lchown(path, 65534, 65534) == 0, "another user's link");
    char dlink[300], via[400];
    snprintf(dlink, sizeof dlink, "%s/theirdir", sticky);
    snprintf(via, sizeof via, "%s/secret", dlink);
    CHECK(symlink(priv, dlink) == 0 && lchown(dlink, 65534, 65534) == 0,
          "another user's link to a directory");
    const char *paths[] = {path, via};
    for (int i = 0; i < 2; i++) {
        set = output_set_new(NULL, 0, 0);
        rc = output_add(set, "-o", paths[i], &o, err, sizeof err);
        CHECK(rc == 3 && strstr(err, "not followed") && strstr(err, "uid 65534"),
              "%s: another user's link not followed (%d): %s", paths[i], rc, err);
        output_set_abort(set);
    }
    CHECK(file_is(target, "secret\n"), "the private file as it was");
    /* the directory's owner's link is followed */
    CHECK(chown(sticky, 65534, 65534) == 0, "the sticky directory given to that user");
    set = output_set_new(NULL, 0, 0);
    rc = output_add(set, "-o", path, &o, err, sizeof err);
    if (rc == 0)
        fputs("owner's\n", output_stream(o));
    rc = rc == 0 ? output_set_commit(set, err, sizeof err) : (output_set_abort(set), rc);
    CHECK(rc == 0 && file_is(target, "owner's\n"), "the directory owner's link followed: %s",
          err);
    /* not sticky: followed (the directory's writers could replace it anyway) */
    CHECK(chown(sticky, 0, 0) == 0 && chmod(sticky, 0777) == 0, "not sticky");
    set = output_set_new(NULL, 0, 0);
    rc = output_add(set, "-o", path, &o, err, sizeof err);
    CHECK(rc == 0, "a link in a directory without the sticky bit: followed: %s", err);
    output_set_abort(set);
}

/* A hard-linked destination gets the output copied into it, whatever its
 * length: every size around the copy's 64 KiB chunks (one byte past a
 * chunk, one short of it, whole ones), each byte where it was written. */
static void test_linked_sizes(void)
{
    static const size_t sizes[] = {1, 2, 65535, 65536, 65537, 131071, 131072, 131073};
    for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        char path[256], twin[256], err[512];
        snprintf(path, sizeof path, "%s/linked-%zu.csv", dir, sizes[k]);
        snprintf(twin, sizeof twin, "%s/linked-%zu.twin", dir, sizes[k]);
        write_file(path, "previous\n");
        unlink(twin);
        CHECK(link(path, twin) == 0, "link %s", twin);
        output_set *set;
        output *o;
        if (open_one(&set, &o, path, err, sizeof err) != 0) {
            CHECK(0, "linked output %zu: %s", sizes[k], err);
            continue;
        }
        FILE *f = output_stream(o);
        for (size_t i = 0; i < sizes[k]; i++)
            fputc('a' + (int)(i % 26), f);
        CHECK(output_set_commit(set, err, sizeof err) == 0, "commit %zu: %s", sizes[k], err);
        struct stat st;
        CHECK(stat(twin, &st) == 0 && (size_t)st.st_size == sizes[k] && st.st_nlink == 2,
              "the hard link holds all %zu bytes (has %lld, %lu links)", sizes[k],
              (long long)st.st_size, (unsigned long)st.st_nlink);
        FILE *g = fopen(twin, "rb");
        int same = g != NULL;
        for (size_t i = 0; same && i < sizes[k]; i++)
            same = fgetc(g) == 'a' + (int)(i % 26);
        same = same && g && fgetc(g) == EOF;
        if (g)
            fclose(g);
        CHECK(same, "the hard link's %zu bytes are the output's", sizes[k]);
    }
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
    test_signal(SIGQUIT, "SIGQUIT");
    test_signal(SIGPIPE, "SIGPIPE");
    test_signal(SIGXFSZ, "SIGXFSZ");
    test_signal(SIGXCPU, "SIGXCPU");
    test_signal(SIGABRT, "SIGABRT");
    test_signal(SIGALRM, "SIGALRM");
    test_signal(SIGUSR1, "SIGUSR1");
    test_signal(SIGUSR2, "SIGUSR2");
    test_signal(SIGPROF, "SIGPROF");
    test_signal(SIGVTALRM, "SIGVTALRM");
    test_signal(SIGRTMIN + 1, "SIGRTMIN+1");
    test_ignored_hup();
    test_socket();
    test_terminal();
    test_too_many();
    test_same_destination();
    test_together();
    test_read_only();
    test_links();
    test_linked_sizes();
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", dir);
    return check_summary("test_output");
}
