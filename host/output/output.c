#define _GNU_SOURCE /* O_PATH */
#include "output/output.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/random.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <time.h>
#include <unistd.h>

#ifndef PATH_MAX
#define PATH_MAX 4096
#endif
#ifndef NAME_MAX
#define NAME_MAX 255
#endif

/* The temporary file's name in the destination's directory. */
#define OUTPUT_TEMP_PREFIX ".chuteperf-"
#define OUTPUT_TEMP_LEN (sizeof OUTPUT_TEMP_PREFIX - 1 + 6)

struct output {
    output_set *set;
    output *next;
    FILE *f;
    int to_stdout;
    const char *option;  /* "-o", "--raw", ... */
    const char *name;    /* the path as the user gave it, for messages */
    int dir;             /* the destination's directory (O_PATH), or -1 */
    char *leaf;          /* the destination's name in it */
    int slot;            /* of the temporary file in the signal table, or -1 */
    int rewrite_links;   /* a hard-linked file: copy into it at commit */
    /* identity, against the set's other outputs */
    int fd_no;           /* the own descriptor written through (stdout: 1), or -1 */
    int have_id;         /* dev/ino of the object written (not a character device) */
    dev_t dev;
    ino_t ino;
    int is_new;          /* a file not yet there: its directory and name */
};

struct output_set {
    char *const *inputs;
    size_t n_inputs;
    unsigned flags;
    output *head;
};

/* ---- Temporary files removed by the signals that end the process --------
 * Each lives in static storage (its directory's descriptor and its name) so
 * that the handler touches nothing but them; it calls only unlinkat() and
 * raise(), both async-signal-safe. */

enum { MAX_TEMPS = 8 };
static int temp_dir[MAX_TEMPS];
static char temp_name[MAX_TEMPS][OUTPUT_TEMP_LEN + 1];
static volatile sig_atomic_t temp_used[MAX_TEMPS];
static int handlers_installed;

static void remove_temps_and_die(int sig)
{
    for (int i = 0; i < MAX_TEMPS; i++)
        if (temp_used[i])
            unlinkat(temp_dir[i], temp_name[i], 0);
    /* SA_RESETHAND restored the default action: the signal, blocked while
     * the handler runs, then ends the process as it would have (a fault
     * recurs on return and ends it the same way). */
    raise(sig);
}

/* The signals whose default action ends the process and that a handler
 * may catch: the asynchronous ones (blocked while the table changes) and
 * the faults (never blocked: a fault while blocked would kill at once). */
static const int async_signals[] = {SIGHUP,  SIGINT,    SIGQUIT, SIGTERM, SIGPIPE, SIGALRM,
                                    SIGUSR1, SIGUSR2,   SIGXCPU, SIGXFSZ, SIGVTALRM, SIGPROF,
#ifdef SIGPOLL
                                    SIGPOLL,
#endif
#ifdef SIGPWR
                                    SIGPWR,
#endif
#ifdef SIGSTKFLT
                                    SIGSTKFLT,
#endif
                                    SIGABRT};
static const int fault_signals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGTRAP, SIGSYS};

static void catch_signal(int sig)
{
    struct sigaction old;
    /* Only a default action is replaced: an ignored signal (nohup's SIGHUP)
     * stays ignored, and a handler someone else set (a sanitizer's) stays. */
    if (sigaction(sig, NULL, &old) != 0 || (old.sa_flags & SA_SIGINFO) ||
        old.sa_handler != SIG_DFL)
        return;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa); /* mutate: '0' -> '1' is the same program: every field that matters is set below; glibc sets sa_restorer */
    sa.sa_handler = remove_temps_and_die;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    sigaction(sig, &sa, NULL);
}

static void install_handlers(void)
{
    if (handlers_installed)
        return;
    handlers_installed = 1;
    for (size_t i = 0; i < sizeof async_signals / sizeof async_signals[0]; i++)
        catch_signal(async_signals[i]);
    for (size_t i = 0; i < sizeof fault_signals / sizeof fault_signals[0]; i++)
        catch_signal(fault_signals[i]);
#ifdef SIGRTMIN
    for (int s = SIGRTMIN; s <= SIGRTMAX; s++)
        catch_signal(s);
#endif
}

static void block_signals(sigset_t *old)
{
    sigset_t set;
    sigfillset(&set);
    for (size_t i = 0; i < sizeof fault_signals / sizeof fault_signals[0]; i++)
        sigdelset(&set, fault_signals[i]);
    sigprocmask(SIG_BLOCK, &set, old);
}

/* A name ".chuteperf-XXXXXX" not yet in dir, created there (mode 0600) into
 * a free slot, registered before any signal can see it half made.  Returns
 * the fd, or -1 with errno. */
static int temp_create(int dir, int *slot)
{
    static const char letters[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    install_handlers();
    sigset_t old;
    block_signals(&old);
    int fd = -1, s = 0;
    while (s < MAX_TEMPS && temp_used[s])
        s++;
    if (s == MAX_TEMPS)
        errno = EMFILE;
    for (int tries = 0; s < MAX_TEMPS && fd < 0 && tries < 100; tries++) {
        unsigned char r[6];
        if (getrandom(r, sizeof r, GRND_NONBLOCK) != (ssize_t)sizeof r) {
            uint64_t x = (uint64_t)time(NULL) * 0x9e3779b97f4a7c15u ^ (uint64_t)getpid() ^
                         (uint64_t)tries << 32 ^ (uint64_t)(uintptr_t)&old;
            for (size_t i = 0; i < sizeof r; i++, x >>= 8)
                r[i] = (unsigned char)x;
        }
        memcpy(temp_name[s], OUTPUT_TEMP_PREFIX, sizeof OUTPUT_TEMP_PREFIX - 1);
        for (size_t i = 0; i < 6; i++)
            temp_name[s][sizeof OUTPUT_TEMP_PREFIX - 1 + i] = letters[r[i] % (sizeof letters - 1)];
        temp_name[s][OUTPUT_TEMP_LEN] = '\0';
        fd = openat(dir, temp_name[s], O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
        if (fd >= 0) {
            temp_dir[s] = dir;
            temp_used[s] = 1;
            *slot = s;
        } else if (errno != EEXIST) {
            break;
        }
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
    unlinkat(temp_dir[slot], temp_name[slot], 0);
    temp_used[slot] = 0;
    sigprocmask(SIG_SETMASK, &old, NULL);
}

/* The temporary file becomes the destination (the rename is atomic). */
static int temp_install(int slot, int dir, const char *leaf)
{
    sigset_t old;
    block_signals(&old);
    int rc = renameat(temp_dir[slot], temp_name[slot], dir, leaf);
    int saved = errno;
    if (rc == 0)
        temp_used[slot] = 0;
    sigprocmask(SIG_SETMASK, &old, NULL);
    errno = saved;
    return rc;
}

/* ---- The destination ---------------------------------------------------- */

static int fail(char *err, size_t errlen, int status, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

static int fail(char *err, size_t errlen, int status, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
    return status;
}

/* Where a destination is: its directory, open (O_PATH), and its name there;
 * whether it exists, and what it is (lstat: never a link). */
typedef struct place {
    int dir;
    char leaf[NAME_MAX + 1];
    int exists;
    struct stat st;
} place;

/* A link in a sticky directory that group or others may write is followed
 * only when its owner is the caller or the directory's owner (the rule of
 * fs.protected_symlinks, applied whatever the kernel's setting). */
static int link_trusted(int dir, const struct stat *link)
{
    struct stat ds;
    if (fstat(dir, &ds) != 0)
        return 0;
    if (!(ds.st_mode & S_ISVTX) || !(ds.st_mode & (S_IWGRP | S_IWOTH)))
        return 1;
    return link->st_uid == geteuid() || link->st_uid == ds.st_uid;
}

/* A walk under way: the path walked, what is left to walk (rest, a link's
 * text spliced in front; 2 * cap + 2 bytes), the text of the last link
 * read (link, PATH_MAX bytes), the links followed (hops), whether the last
 * component was a link (final_link), and where a failure is said. */
typedef struct walk_state {
    const char *path;
    char *rest, *link;
    size_t cap;
    int hops, final_link;
    char *err;
    size_t errlen;
} walk_state;

/* walk_step's "go on with what is left": not a status. */
enum { WALK_ON = -1 };

/* The last component comp (n bytes; last: nothing after it) does not stat:
 * a new file (0, its name in p->leaf), or 3 with the message. */
static int walk_missing(const walk_state *w, place *p, const char *comp, size_t n, int last)
{
    const char *path = w->path;
    if (errno == ENOENT && last && w->final_link) {
        return fail(w->err, w->errlen, 3,
                    "'%s': a symbolic link to '%s', which does not exist: give the "
                    "file itself (a dangling link is not followed)",
                    path, w->link);
    } else if (errno == ENOENT && last) {
        memcpy(p->leaf, comp, n + 1);
        p->exists = 0; /* a new file */
        return 0;
    } else if (errno == ENOENT) {
        return fail(w->err, w->errlen, 3, "'%s': its directory '%s' does not exist", path,
                    comp);
    } else {
        return fail(w->err, w->errlen, 3, "'%s': %s", path, strerror(errno));
    }
}

/* The component comp of p->dir is a symbolic link (st its lstat; q what
 * follows it): followed under link_trusted(), its text spliced in front of
 * q in rest (from "/" again where it is absolute).  WALK_ON, or 3 with the
 * message. */
static int walk_link(walk_state *w, place *p, const char *comp, const struct stat *st,
                     const char *q, int last)
{
    const char *path = w->path;
    char *rest = w->rest, *link = w->link;
    if (!link_trusted(p->dir, st)) {
        return fail(w->err, w->errlen, 3,
                    "'%s': the symbolic link '%s' is in a sticky directory others "
                    "may write, and its owner (uid %lu) is neither you nor the "
                    "directory's: not followed (the rule of fs.protected_symlinks)",
                    path, comp, (unsigned long)st->st_uid);
    }
    ssize_t len = readlinkat(p->dir, comp, link, PATH_MAX);
    if (len < 0 || len >= PATH_MAX || ++w->hops > 40) {
        return fail(w->err, w->errlen, 3, "'%s': %s", path,
                    strerror(len < 0 ? errno : len >= PATH_MAX ? ENAMETOOLONG : ELOOP));
    }
    link[len] = '\0';
    if (len == 0)
        return fail(w->err, w->errlen, 3, "'%s': %s", path, strerror(ENOENT));
    w->final_link = last;
    size_t tail = strlen(q);
    if ((size_t)len + 1 + tail + 1 > 2 * w->cap + 2)
        return fail(w->err, w->errlen, 3, "'%s': %s", path, strerror(ENAMETOOLONG));
    /* rest = link "/" q (q may be empty) */
    memmove(rest + len + 1, q, tail + 1);
    memcpy(rest, link, (size_t)len);
    rest[len] = tail ? '/' : '\0';
    if (link[0] == '/') {
        int root = open("/", O_PATH | O_DIRECTORY | O_CLOEXEC);
        if (root < 0)
            return fail(w->err, w->errlen, 3, "'%s': %s", path, strerror(errno));
        close(p->dir);
        p->dir = root;
    }
    return WALK_ON;
}

/* The component comp of p->dir is a directory (q what follows it): p->dir
 * becomes it (O_NOFOLLOW).  WALK_ON, or 3 with the message (the last
 * component may not be one). */
static int walk_dir(walk_state *w, place *p, const char *comp, const char *q, int last)
{
    const char *path = w->path;
    if (last)
        return fail(w->err, w->errlen, 3, "'%s': is a directory; give a file name", path);
    int next = openat(p->dir, comp, O_PATH | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (next < 0)
        return fail(w->err, w->errlen, 3, "'%s': %s", path, strerror(errno));
    close(p->dir);
    p->dir = next;
    memmove(w->rest, q, strlen(q) + 1);
    return WALK_ON;
}

/* One component of what is left to walk: WALK_ON, or the walk's end (0:
 * the destination in p; 3 with the message). */
static int walk_step(walk_state *w, place *p)
{
    const char *path = w->path;
    char *s = w->rest;
    while (*s == '/')
        s++;
    size_t n = strcspn(s, "/");
    char *q = s + n;
    while (*q == '/')
        q++;
    int last = *q == '\0', trailing = last && s[n] == '/';
    if (n == 0 || (last && (trailing || (n == 1 && s[0] == '.') ||
                            (n == 2 && s[0] == '.' && s[1] == '.'))))
        return fail(w->err, w->errlen, 3, "'%s': is a directory; give a file name", path);
    if (n > NAME_MAX)
        return fail(w->err, w->errlen, 3, "'%s': %s", path, strerror(ENAMETOOLONG));
    char comp[NAME_MAX + 1];
    memcpy(comp, s, n);
    comp[n] = '\0';
    struct stat st;
    if (strcmp(comp, ".") == 0) {
        memmove(w->rest, q, strlen(q) + 1);
        return WALK_ON;
    }
    if (fstatat(p->dir, comp, &st, AT_SYMLINK_NOFOLLOW) != 0)
        return walk_missing(w, p, comp, n, last);
    if (S_ISLNK(st.st_mode))
        return walk_link(w, p, comp, &st, q, last);
    if (S_ISDIR(st.st_mode))
        return walk_dir(w, p, comp, q, last);
    if (!last)
        return fail(w->err, w->errlen, 3, "'%s': %s", path, strerror(ENOTDIR));
    memcpy(p->leaf, comp, n + 1);
    p->exists = 1;
    p->st = st;
    return 0;
}

/* Walk path one component at a time from "/" or ".", through O_PATH
 * descriptors and fstatat(AT_SYMLINK_NOFOLLOW), following each symbolic
 * link under link_trusted(), to the directory and name of the destination.
 * Returns 0, or 3 with the message in err. */
static int walk(const char *path, place *p, char *err, size_t errlen)
{
    p->dir = open(path[0] == '/' ? "/" : ".", O_PATH | O_DIRECTORY | O_CLOEXEC);
    if (p->dir < 0)
        return fail(err, errlen, 3, "'%s': %s", path, strerror(errno));
    /* rest: what is left to walk, a link's text spliced in front */
    size_t cap = strlen(path) + 1 > PATH_MAX ? strlen(path) + 1 : PATH_MAX;
    walk_state w = {path, malloc(2 * cap + 2), malloc(PATH_MAX), cap, 0, 0, err, errlen};
    int status = 0;
    if (!w.rest || !w.link) {
        status = fail(err, errlen, 3, "out of memory");
        goto done;
    }
    strcpy(w.rest, path);
    while ((status = walk_step(&w, p)) == WALK_ON)
        ;
done:
    free(w.rest);
    free(w.link);
    if (status != 0) {
        close(p->dir);
        p->dir = -1;
    }
    return status;
}

/* A socket is written through by connecting to it, by its directory's
 * descriptor (/proc/self/fd/N/name) where that name fits, so that the walk's
 * checks hold; else by the name the user gave. */
static int connect_socket(int dir, const char *leaf, const char *path)
{
    struct sockaddr_un sa;
    memset(&sa, 0, sizeof sa); /* mutate: '0' -> '1' is the same program: the path is copied with its terminator; bytes after it are not read */
    sa.sun_family = AF_UNIX;
    int n = snprintf(sa.sun_path, sizeof sa.sun_path, "/proc/self/fd/%d/%s", dir, leaf);
    if (n < 0 || (size_t)n >= sizeof sa.sun_path) {
        if (strlen(path) >= sizeof sa.sun_path) {
            errno = ENAMETOOLONG;
            return -1;
        }
        memcpy(sa.sun_path, path, strlen(path) + 1);
    }
    int fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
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

/* The input whose regular file st is, or NULL. */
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

static int refuse_input(char *err, size_t errlen, const char *path, const char *input)
{
    if (strcmp(input, "/proc/self/exe") == 0)
        input = "the program itself";
    return fail(err, errlen, 2,
                "'%s' is the input file '%s': refusing to write the results over it", path,
                input);
}

/* What the output is, for the comparison with the set's others. */
static void identify(output *o, const struct stat *st)
{
    if (st && !S_ISCHR(st->st_mode)) {
        o->have_id = 1;
        o->dev = st->st_dev;
        o->ino = st->st_ino;
    }
}

/* 1 if a and b would write into the same thing: the same descriptor, the
 * same file (a character device such as /dev/null may take several), or the
 * same new name in the same directory. */
static int same_destination(const output *a, const output *b)
{
    if (a->fd_no >= 0 && a->fd_no == b->fd_no)
        return 1;
    if (a->have_id && b->have_id && a->dev == b->dev && a->ino == b->ino)
        return 1;
    return a->is_new && b->is_new && a->dev == b->dev && a->ino == b->ino &&
           strcmp(a->leaf, b->leaf) == 0;
}

output_set *output_set_new(char *const *inputs, size_t n_inputs, unsigned flags)
{
    output_set *s = calloc(1, sizeof *s);
    if (s) {
        s->inputs = inputs;
        s->n_inputs = n_inputs;
        s->flags = flags;
    }
    return s;
}

static void output_free(output *o)
{
    if (o->f && !o->to_stdout)
        fclose(o->f);
    temp_remove(o->slot);
    if (o->dir >= 0)
        close(o->dir);
    free(o->leaf);
    free(o);
}

/* Open o's destination (o->name; not stdout).  0, 2 or 3. */
static int open_destination(output_set *s, output *o, struct stat *out_st, char *err,
                            size_t errlen)
{
    const char *path = o->name;
    struct stat st;
    /* One of the process's own descriptors (-o /dev/stdout, whatever it is
     * connected to: a pipe, a terminal, a file opened for appending) is
     * written through that descriptor, as the shell set it up. */
    int own = own_descriptor(path);
    if (own >= 0) {
        if (fstat(own, &st) != 0)
            return fail(err, errlen, 3, "'%s': descriptor %d is not open", path, own);
        const char *input = input_at(&st, s->inputs, s->n_inputs);
        if (input)
            return refuse_input(err, errlen, path, input);
        o->fd_no = own;
        identify(o, &st);
        return 0;
    }
    size_t len = strlen(path);
    if (len == 0 || path[len - 1] == '/')
        return fail(err, errlen, 3, "'%s': not a file name (it ends in '/')", path);
    place p;
    int rc = walk(path, &p, err, errlen);
    if (rc != 0)
        return rc;
    o->dir = p.dir;
    if (!(o->leaf = strdup(p.leaf)))
        return fail(err, errlen, 3, "out of memory");
    if (!p.exists) {
        struct stat ds;
        if (fstat(p.dir, &ds) != 0)
            return fail(err, errlen, 3, "'%s': %s", path, strerror(errno));
        o->is_new = 1;
        o->dev = ds.st_dev;
        o->ino = ds.st_ino;
        return 0;
    }
    if (S_ISREG(p.st.st_mode)) {
        const char *input = input_at(&p.st, s->inputs, s->n_inputs);
        if (input)
            return refuse_input(err, errlen, path, input);
        if (!(s->flags & OUTPUT_FORCE) &&
            ((p.st.st_mode & 0222) == 0 || faccessat(p.dir, p.leaf, W_OK, AT_EACCESS) != 0))
            return fail(err, errlen, 3,
                        "'%s' is read-only (mode %04o): not replaced (--force replaces it)", path,
                        (unsigned)(p.st.st_mode & 07777));
    }
    identify(o, &p.st);
    o->dev = p.st.st_dev;
    o->ino = p.st.st_ino;
    *out_st = p.st;
    return 0;
}

/* Start writing o: the descriptor, device or temporary file.  0 or 3. */
static int start_writing(output *o, const struct stat *st, char *err, size_t errlen)
{
    const char *path = o->name;
    int fd = -1;
    if (o->fd_no >= 0) {
        fd = dup(o->fd_no);
    } else if (!o->is_new && !S_ISREG(st->st_mode)) {
        /* A device, FIFO, socket or terminal: written through in place (a
         * rename would put a regular file where the device was). */
        fd = S_ISSOCK(st->st_mode)
                 ? connect_socket(o->dir, o->leaf, path)
                 : openat(o->dir, o->leaf, O_WRONLY | O_NOCTTY | O_NOFOLLOW | O_CLOEXEC);
        if (fd < 0)
            return fail(err, errlen, 3, "'%s': cannot open it for writing: %s", path,
                        strerror(errno));
    } else {
        /* A regular file, or none yet: written through a temporary file in
         * its directory, so that the rename is atomic and never crosses a
         * file system. */
        fd = temp_create(o->dir, &o->slot);
        if (fd < 0)
            return fail(err, errlen, 3, "'%s': cannot create a temporary file beside it: %s",
                        path, strerror(errno));
        if (!o->is_new) {
            /* Keep the file's owner (where we may: root, or our own group)
             * and mode; chown first, as it may clear the set-id bits. */
            if (fchown(fd, st->st_uid, st->st_gid) != 0 && errno != EPERM) {
                int saved = errno;
                close(fd);
                return fail(err, errlen, 3, "'%s': cannot keep its owner: %s", path,
                            strerror(saved));
            }
            if (fchmod(fd, st->st_mode & 07777) != 0) {
                int saved = errno;
                close(fd);
                return fail(err, errlen, 3, "'%s': cannot keep its mode: %s", path,
                            strerror(saved));
            }
            o->rewrite_links = st->st_nlink > 1;
        } else {
            /* A new file gets the mode the umask gives (ours is 0600). */
            mode_t mask = umask(0);
            umask(mask);
            if (fchmod(fd, 0666 & ~mask) != 0) {
                int saved = errno;
                close(fd);
                return fail(err, errlen, 3, "'%s': %s", path, strerror(saved));
            }
        }
    }
    if (fd < 0 || !(o->f = fdopen(fd, "w"))) {
        int saved = errno;
        if (fd >= 0)
            close(fd);
        return fail(err, errlen, 3, "'%s': %s", path, strerror(saved));
    }
    return 0;
}

int output_add(output_set *s, const char *option, const char *path, output **out, char *err,
               size_t errlen)
{
    *out = NULL;
    output *o = calloc(1, sizeof *o);
    if (!o)
        return fail(err, errlen, 3, "out of memory");
    o->set = s;
    o->slot = -1;
    o->dir = -1;
    o->fd_no = -1;
    o->option = option ? option : "-o";
    o->name = path;
    int rc = 0;
    struct stat st;
    memset(&st, 0, sizeof st);
    if (!path) {
        o->to_stdout = 1;
        o->fd_no = 1;
        if (fstat(1, &st) == 0)
            identify(o, &st);
    } else {
        rc = open_destination(s, o, &st, err, errlen);
    }
    for (output *other = s->head; rc == 0 && other; other = other->next)
        if (same_destination(o, other))
            rc = fail(err, errlen, 2,
                      "%s '%s' and %s '%s' are the same destination: give each output its own",
                      other->option, other->name ? other->name : "-", o->option,
                      path ? path : "-");
    if (rc == 0 && o->to_stdout)
        o->f = stdout;
    else if (rc == 0)
        rc = start_writing(o, &st, err, errlen);
    if (rc != 0) {
        output_free(o);
        return rc;
    }
    o->next = s->head;
    s->head = o;
    *out = o;
    return 0;
}

FILE *output_stream(output *o)
{
    return o->f;
}

void output_drop(output *o)
{
    if (!o)
        return;
    for (output **p = &o->set->head; *p; p = &(*p)->next)
        if (*p == o) {
            *p = o->next;
            break;
        }
    output_free(o);
}

/* Copy o's finished temporary file into its hard-linked destination, in
 * place (every link then sees it).  The space is reserved first, so that a
 * full disk fails before a byte of the old content is touched, and the
 * signals that would end the process wait until the copy is whole. */
static int copy_into(output *o)
{
    int in = openat(temp_dir[o->slot], temp_name[o->slot], O_RDONLY | O_CLOEXEC);
    if (in < 0)
        return -1;
    struct stat st, dst;
    int outfd = fstat(in, &st) == 0
                    ? openat(o->dir, o->leaf, O_WRONLY | O_NOFOLLOW | O_CLOEXEC)
                    : -1;
    if (outfd >= 0 && (fstat(outfd, &dst) != 0 || dst.st_dev != o->dev || dst.st_ino != o->ino)) {
        close(outfd); /* replaced while we wrote: not the file we checked */
        outfd = -1;
        errno = ESTALE;
    }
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

/* Flush and close o's stream (standard output: flushed only).  0 or -1
 * with errno. */
static int finish(output *o)
{
    if (o->to_stdout)
        return fflush(stdout) == 0 && !ferror(stdout) ? 0 : -1;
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
    errno = saved;
    return ok ? 0 : -1;
}

static int commit_failed(output_set *s, output *o, char *err, size_t errlen)
{
    int saved = errno;
    if (o->to_stdout)
        snprintf(err, errlen, "cannot write the results: %s", strerror(saved));
    else
        snprintf(err, errlen, "'%s': cannot write the results: %s", o->name, strerror(saved));
    output_set_abort(s);
    return 3;
}

int output_set_commit(output_set *s, char *err, size_t errlen)
{
    /* The outputs in the order they were added (the list is newest first). */
    output *rev = NULL;
    while (s->head) {
        output *o = s->head;
        s->head = o->next;
        o->next = rev;
        rev = o;
    }
    s->head = rev;
    for (output *o = s->head; o; o = o->next)
        if (finish(o) != 0)
            return commit_failed(s, o, err, errlen);
    /* every output is complete: the copies (which may find a full disk)
     * before the renames (which do not) */
    for (output *o = s->head; o; o = o->next)
        if (o->slot >= 0 && o->rewrite_links && copy_into(o) != 0)
            return commit_failed(s, o, err, errlen);
    for (output *o = s->head; o; o = o->next)
        if (o->slot >= 0 && !o->rewrite_links) {
            if (temp_install(o->slot, o->dir, o->leaf) != 0)
                return commit_failed(s, o, err, errlen);
            o->slot = -1;
        }
    output_set_abort(s); /* removes what is left: the copied-from temporary files */
    return 0;
}

void output_set_abort(output_set *s)
{
    if (!s)
        return;
    while (s->head) {
        output *o = s->head;
        s->head = o->next;
        output_free(o);
    }
    free(s);
}
