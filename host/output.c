#include "output.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#ifndef PATH_MAX
#define PATH_MAX 4096
#endif

/* The temporary file's name in the destination's directory. */
#define OUTPUT_TEMP_PREFIX ".chuteperf-"

struct output {
    FILE *f;
    int to_stdout;
    const char *name;  /* as the user gave it, for messages */
    char *dest;        /* the destination, symbolic links resolved */
    int slot;          /* of the temporary file in the signal table, or -1 */
    int rewrite_links; /* a hard-linked file: copy into it at commit */
};

/* ---- Temporary files removed on SIGINT, SIGTERM, SIGHUP -------------------
 * The paths live in static storage so that the handler touches nothing but
 * them; it calls only unlink() and raise(), both async-signal-safe. */

enum { MAX_TEMPS = 4 };
static char temp_path[MAX_TEMPS][PATH_MAX];
static volatile sig_atomic_t temp_used[MAX_TEMPS];
static int handlers_installed;

static void remove_temps_and_die(int sig)
{
    for (int i = 0; i < MAX_TEMPS; i++)
        if (temp_used[i])
            unlink(temp_path[i]);
    /* SA_RESETHAND restored the default action: the signal, blocked while
     * the handler runs, then ends the process as it would have. */
    raise(sig);
}

static void install_handlers(void)
{
    if (handlers_installed)
        return;
    handlers_installed = 1;
    static const int sigs[] = {SIGINT, SIGTERM, SIGHUP};
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
        struct sigaction old;
        if (sigaction(sigs[i], NULL, &old) != 0 || old.sa_handler == SIG_IGN)
            continue; /* nohup's SIGHUP stays ignored */
        struct sigaction sa;
        memset(&sa, 0, sizeof sa); /* mutate: '0' -> '1' is the same program: every field that matters is set below; glibc sets sa_restorer */
        sa.sa_handler = remove_temps_and_die;
        sigemptyset(&sa.sa_mask);
        sa.sa_flags = SA_RESETHAND;
        sigaction(sigs[i], &sa, NULL);
    }
}

static void block_signals(sigset_t *old)
{
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGHUP);
    sigprocmask(SIG_BLOCK, &set, old);
}

/* mkstemp "DIR/.chuteperf-XXXXXX" in the destination's directory (a name of
 * its own length, so a destination whose name is as long as the file system
 * allows still gets one) into a free slot, registered before any signal can
 * see it half made.  Returns the fd, or -1 with errno. */
static int temp_create(const char *dest, int *slot)
{
    install_handlers();
    sigset_t old;
    block_signals(&old);
    int fd = -1, s = 0;
    const char *slash = strrchr(dest, '/');
    int dir_len = slash ? (int)(slash - dest) + 1 : 0;
    while (s < MAX_TEMPS && temp_used[s])
        s++;
    if (s == MAX_TEMPS) {
        errno = EMFILE;
    } else if ((size_t)snprintf(temp_path[s], PATH_MAX, "%.*s" OUTPUT_TEMP_PREFIX "XXXXXX",
                                dir_len, dest) >= PATH_MAX) {
        errno = ENAMETOOLONG;
    } else if ((fd = mkstemp(temp_path[s])) >= 0) {
        temp_used[s] = 1;
        *slot = s;
    }
    int saved = errno;
    sigprocmask(SIG_SETMASK, &old, NULL);
    errno = saved;
    return fd;
}

static void temp_remove(int slot)
{
    if (slot < 0)
        return;
    sigset_t old;
    block_signals(&old);
    unlink(temp_path[slot]);
    temp_used[slot] = 0;
    sigprocmask(SIG_SETMASK, &old, NULL);
}

/* The temporary file becomes the destination (the rename is atomic). */
static int temp_install(int slot, const char *dest)
{
    sigset_t old;
    block_signals(&old);
    int rc = rename(temp_path[slot], dest);
    int saved = errno;
    if (rc == 0)
        temp_used[slot] = 0;
    sigprocmask(SIG_SETMASK, &old, NULL);
    errno = saved;
    return rc;
}

/* ---- The destination ---------------------------------------------------- */

/* Follow symbolic links to the file they name (which need not exist yet).
 * Returns a malloc'd path, or NULL with errno. */
static char *resolve_links(const char *path)
{
    char *cur = strdup(path);
    for (int hops = 0; cur && hops < 40; hops++) {
        struct stat st;
        if (lstat(cur, &st) != 0)
            return errno == ENOENT ? cur : (free(cur), NULL);
        if (!S_ISLNK(st.st_mode))
            return cur;
        char link[PATH_MAX];
        ssize_t n = readlink(cur, link, sizeof link - 1);
        if (n < 0) {
            free(cur);
            return NULL;
        }
        link[n] = '\0';
        char *next;
        const char *slash = strrchr(cur, '/');
        if (link[0] == '/' || !slash) {
            next = strdup(link);
        } else {
            size_t dir = (size_t)(slash - cur) + 1;
            next = malloc(dir + (size_t)n + 1);
            if (next) {
                memcpy(next, cur, dir);
                memcpy(next + dir, link, (size_t)n + 1);
            }
        }
        free(cur);
        cur = next;
    }
    if (cur) {
        free(cur);
        errno = ELOOP;
    }
    return NULL;
}

/* A socket is written through by connecting to it. */
static int connect_socket(const char *path)
{
    struct sockaddr_un sa;
    memset(&sa, 0, sizeof sa); /* mutate: '0' -> '1' is the same program: the path is copied with its terminator; bytes after it are not read */
    sa.sun_family = AF_UNIX;
    if (strlen(path) >= sizeof sa.sun_path) {
        errno = ENAMETOOLONG;
        return -1;
    }
    memcpy(sa.sun_path, path, strlen(path) + 1);
    int fd = socket(AF_UNIX, SOCK_STREAM, 0);
    if (fd < 0)
        return -1;
    if (connect(fd, (struct sockaddr *)&sa, sizeof sa) != 0) {
        int saved = errno;
        close(fd);
        errno = saved;
        return -1;
    }
    return fd;
}

static int fail(output *o, int status, char *err, size_t errlen, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));

#include <stdarg.h>
static int fail(output *o, int status, char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
    output_abort(o);
    return status;
}

/* The descriptor a path names when it is one of the process's own:
 * /dev/stdout, /dev/stderr, /dev/stdin, /dev/fd/N, /proc/self/fd/N; or -1. */
static int own_descriptor(const char *path)
{
    if (strcmp(path, "/dev/stdin") == 0)
        return 0;
    if (strcmp(path, "/dev/stdout") == 0)
        return 1;
    if (strcmp(path, "/dev/stderr") == 0)
        return 2;
    const char *n = strncmp(path, "/dev/fd/", 8) == 0          ? path + 8
                    : strncmp(path, "/proc/self/fd/", 14) == 0 ? path + 14
                                                               : NULL;
    if (!n || !*n)
        return -1;
    long fd = 0;
    for (; *n; n++) {
        if (*n < '0' || *n > '9')
            return -1;
        fd = fd * 10 + (*n - '0');
        if (fd > INT_MAX) /* no such descriptor: a path */
            return -1;
    }
    return (int)fd;
}

/* 1 if st is the regular file of one of the inputs. */
static const char *input_at(const struct stat *st, char *const *inputs, size_t n_inputs)
{
    if (!S_ISREG(st->st_mode))
        return NULL;
    for (size_t i = 0; i < n_inputs; i++) {
        struct stat in;
        if (inputs[i] && stat(inputs[i], &in) == 0 && S_ISREG(in.st_mode) &&
            in.st_dev == st->st_dev && in.st_ino == st->st_ino)
            return inputs[i];
    }
    return NULL;
}

static int refuse_input(output *o, const char *path, const char *input, char *err,
                        size_t errlen)
{
    if (strcmp(input, "/proc/self/exe") == 0)
        input = "the program itself";
    return fail(o, 2, err, errlen,
                "'%s' is the input file '%s': refusing to write the results over it", path,
                input);
}

int output_open(output **out, const char *path, char *const *inputs, size_t n_inputs,
                char *err, size_t errlen)
{
    *out = NULL;
    output *o = calloc(1, sizeof *o);
    if (!o) {
        snprintf(err, errlen, "out of memory");
        return 3;
    }
    o->slot = -1;
    if (!path) {
        o->to_stdout = 1;
        o->f = stdout;
        *out = o;
        return 0;
    }
    o->name = path;
    struct stat st;
    /* One of the process's own descriptors (-o /dev/stdout, whatever it is
     * connected to: a pipe, a terminal, a file opened for appending) is
     * written through that descriptor, as the shell set it up. */
    int own = own_descriptor(path);
    if (own >= 0) {
        if (fstat(own, &st) != 0)
            return fail(o, 3, err, errlen, "'%s': descriptor %d is not open", path, own);
        const char *input = input_at(&st, inputs, n_inputs);
        if (input)
            return refuse_input(o, path, input, err, errlen);
        int fd = dup(own);
        if (fd < 0 || !(o->f = fdopen(fd, "w"))) {
            int saved = errno;
            if (fd >= 0)
                close(fd);
            return fail(o, 3, err, errlen, "'%s': %s", path, strerror(saved));
        }
        *out = o;
        return 0;
    }
    size_t len = strlen(path);
    if (len == 0 || path[len - 1] == '/')
        return fail(o, 3, err, errlen, "'%s': not a file name (it ends in '/')", path);
    int exists = stat(path, &st) == 0;
    if (!exists && errno != ENOENT)
        return fail(o, 3, err, errlen, "'%s': %s", path, strerror(errno));
    if (exists && S_ISDIR(st.st_mode))
        return fail(o, 3, err, errlen, "'%s': is a directory; give a file name", path);
    if (exists && !S_ISREG(st.st_mode)) {
        /* A device, FIFO, socket or terminal: written through in place (a
         * rename would put a regular file where the device was). */
        int fd = S_ISSOCK(st.st_mode) ? connect_socket(path)
                                      : open(path, O_WRONLY | O_NOCTTY | O_CLOEXEC);
        if (fd < 0 || !(o->f = fdopen(fd, "w"))) {
            int saved = errno;
            if (fd >= 0)
                close(fd);
            return fail(o, 3, err, errlen, "'%s': cannot open it for writing: %s", path,
                        strerror(saved));
        }
        *out = o;
        return 0;
    }
    if (exists) {
        const char *input = input_at(&st, inputs, n_inputs);
        if (input)
            return refuse_input(o, path, input, err, errlen);
    }
    /* A regular file, or none yet (perhaps through a dangling link): the
     * link's target is what is replaced, through a temporary file in its
     * directory, so that the rename is atomic and never crosses a file
     * system. */
    o->dest = resolve_links(path);
    if (!o->dest)
        return fail(o, 3, err, errlen, "'%s': %s", path, strerror(errno));
    int fd = temp_create(o->dest, &o->slot);
    if (fd < 0)
        return fail(o, 3, err, errlen, "'%s': cannot create a temporary file beside it: %s",
                    path, strerror(errno));
    if (exists) {
        /* Keep the file's owner (where we may: root, or our own group) and
         * mode; chown first, as it may clear the set-id bits. */
        if (fchown(fd, st.st_uid, st.st_gid) != 0 && errno != EPERM) {
            int saved = errno;
            close(fd);
            return fail(o, 3, err, errlen, "'%s': cannot keep its owner: %s", path,
                        strerror(saved));
        }
        if (fchmod(fd, st.st_mode & 07777) != 0) {
            int saved = errno;
            close(fd);
            return fail(o, 3, err, errlen, "'%s': cannot keep its mode: %s", path,
                        strerror(saved));
        }
        o->rewrite_links = st.st_nlink > 1;
    } else {
        /* A new file gets the mode the umask gives (mkstemp's is 0600). */
        mode_t mask = umask(0);
        umask(mask);
        if (fchmod(fd, 0666 & ~mask) != 0) {
            int saved = errno;
            close(fd);
            return fail(o, 3, err, errlen, "'%s': %s", path, strerror(saved));
        }
    }
    o->f = fdopen(fd, "w");
    if (!o->f) {
        int saved = errno;
        close(fd);
        return fail(o, 3, err, errlen, "'%s': %s", path, strerror(saved));
    }
    *out = o;
    return 0;
}

FILE *output_stream(output *o)
{
    return o->f;
}

/* Copy the finished temporary file into the hard-linked destination, in
 * place (every link then sees it).  The space is reserved first, so that a
 * full disk fails before a byte of the old content is touched, and the
 * signals that would end the process wait until the copy is whole. */
static int copy_into(const char *from, const char *to)
{
    int in = open(from, O_RDONLY | O_CLOEXEC);
    if (in < 0)
        return -1;
    struct stat st;
    int outfd = fstat(in, &st) == 0 ? open(to, O_WRONLY | O_CLOEXEC) : -1;
    if (outfd < 0) {
        int saved = errno;
        close(in);
        errno = saved;
        return -1;
    }
    int rc = 0, saved = 0;
    int fa = st.st_size > 0 ? posix_fallocate(outfd, 0, st.st_size) : 0;
    if (fa != 0 && fa != EOPNOTSUPP && fa != EINVAL) {
        rc = -1; /* ENOSPC, EFBIG, EIO: nothing written yet */
        saved = fa;
    }
    sigset_t old;
    block_signals(&old);
    char buf[65536];
    ssize_t n = 0;
    off_t at = 0;
    while (rc == 0 && (n = read(in, buf, sizeof buf)) > 0) {
        for (ssize_t done = 0; done < n;) {
            ssize_t w = pwrite(outfd, buf + done, (size_t)(n - done), at);
            if (w < 0) {
                if (errno == EINTR)
                    continue;
                rc = -1;
                saved = errno;
                break;
            }
            done += w;
            at += w;
        }
    }
    if (rc == 0 && n < 0) {
        rc = -1;
        saved = errno;
    }
    if (rc == 0 && ftruncate(outfd, st.st_size) != 0) {
        rc = -1;
        saved = errno;
    }
    if (rc == 0 && fsync(outfd) != 0) {
        rc = -1;
        saved = errno;
    }
    close(in);
    if (close(outfd) != 0 && rc == 0) {
        rc = -1;
        saved = errno;
    }
    sigprocmask(SIG_SETMASK, &old, NULL);
    errno = saved;
    return rc;
}

int output_commit(output *o, char *err, size_t errlen)
{
    if (o->to_stdout) {
        int ok = fflush(stdout) == 0 && !ferror(stdout);
        int saved = errno;
        free(o);
        if (!ok) {
            snprintf(err, errlen, "cannot write the results: %s", strerror(saved));
            return 3;
        }
        return 0;
    }
    int ok = fflush(o->f) == 0 && !ferror(o->f);
    int saved = errno;
    if (ok && o->slot >= 0 && fsync(fileno(o->f)) != 0) {
        ok = 0;
        saved = errno;
    }
    if (fclose(o->f) != 0 && ok) {
        ok = 0;
        saved = errno;
    }
    o->f = NULL;
    if (ok && o->slot >= 0) {
        if (o->rewrite_links) {
            ok = copy_into(temp_path[o->slot], o->dest) == 0;
            saved = errno;
        } else if (temp_install(o->slot, o->dest) == 0) {
            o->slot = -1;
        } else {
            ok = 0;
            saved = errno;
        }
    }
    if (!ok) {
        snprintf(err, errlen, "'%s': cannot write the results: %s", o->name, strerror(saved));
        output_abort(o);
        return 3;
    }
    output_abort(o); /* removes what is left: the copied-from temporary file */
    return 0;
}

void output_abort(output *o)
{
    if (!o)
        return;
    if (o->f && !o->to_stdout)
        fclose(o->f);
    temp_remove(o->slot);
    free(o->dest);
    free(o);
}
