/* The search path's files: the trust rules (owner, mode, no links a user
 * does not own), the file an id names, scanning the directories, and the
 * names "did you mean" offers from them. */
#include "plugins/search.h"
#include "plugins/checks.h"

#include "base/suggest.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---- Files and directories ----------------------------------------------- */

const char *base_name(const char *path)
{
    const char *slash = strrchr(path, '/');
    return slash ? slash + 1 : path;
}

static const char *file_type(mode_t mode)
{
    return S_ISDIR(mode)    ? "a directory"
           : S_ISFIFO(mode) ? "a FIFO"
           : S_ISCHR(mode)  ? "a character device"
           : S_ISBLK(mode)  ? "a block device"
           : S_ISSOCK(mode) ? "a socket"
                            : "not a file";
}

/* Why st lets a user other than root or us replace what it is or holds (as
 * ssh distrusts such key files), into why; 0 when it does not.  A directory
 * with the sticky bit may be writable by others: they cannot replace files
 * they do not own. */
static int distrust(const struct stat *st, int dir, char *why, size_t len)
{
    uid_t me = geteuid();
    if (st->st_uid != 0 && st->st_uid != me) {
        snprintf(why, len, "owned by uid %ju, neither root nor the effective user (uid %ju)",
                 (uintmax_t)st->st_uid, (uintmax_t)me);
        return 1;
    }
    mode_t w = st->st_mode & (S_IWGRP | S_IWOTH);
    if (w && !(dir && (st->st_mode & S_ISVTX))) {
        snprintf(why, len, "writable by %s%s (mode %04o)",
                 w == (S_IWGRP | S_IWOTH) ? "group and others" : w == S_IWGRP ? "group" : "others",
                 dir ? " without the sticky bit" : "", (unsigned)(st->st_mode & 07777));
        return 1;
    }
    return 0;
}

/* A search directory: 0 to search it, 1 to pass it over silently (it does
 * not exist), -1 to pass it over with the reason in why. */
int check_dir(const char *dir, char *why, size_t len)
{
    struct stat st;
    char how[160];
    if (stat(dir, &st) != 0) {
        if (errno == ENOENT || errno == ENOTDIR)
            return 1;
        snprintf(why, len, "plugin directory '%s': %s", dir, strerror(errno));
        return -1;
    }
    if (!S_ISDIR(st.st_mode)) {
        snprintf(why, len, "plugin directory '%s' is not a directory", dir);
        return -1;
    }
    if (distrust(&st, 1, how, sizeof how)) {
        snprintf(why, len, "plugin directory '%s' is not trusted: %s", dir, how);
        return -1;
    }
    return 0;
}

/* The directory part of path ("." for none), into buf. */
static void dir_name(const char *path, char *buf, size_t len)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        snprintf(buf, len, ".");
    else if (slash == path)
        snprintf(buf, len, "/");
    else
        snprintf(buf, len, "%.*s", (int)(slash - path), path);
}

/* A directory that holds a plugin: 0 trusted, else -1 with why. */
static int check_parent(const char *path, const char *dir, char *why, size_t len)
{
    struct stat st;
    char how[160];
    if (stat(dir, &st) != 0) {
        snprintf(why, len, "cannot load '%s': its directory '%s': %s", path, dir,
                 strerror(errno));
        return -1;
    }
    if (distrust(&st, 1, how, sizeof how)) {
        snprintf(why, len, "'%s' is not trusted: its directory '%s' is %s", path, dir, how);
        return -1;
    }
    return 0;
}

/* A plugin file before it is opened: 0 when it is a regular file that no one
 * but root or us can replace (see loader.h), with its stat in *st; 1 when it
 * does not exist; -1 otherwise.  why says which in a message either way. */
int check_file(const char *path, struct stat *st, char *why, size_t len)
{
    char how[160], dir[4200];
    if (stat(path, st) != 0) {
        int e = errno;
        snprintf(why, len, "cannot load '%s': %s", path, strerror(e));
        return e == ENOENT || e == ENOTDIR ? 1 : -1;
    }
    /* Opening a FIFO blocks, a device may act on open: stat first. */
    if (!S_ISREG(st->st_mode)) {
        snprintf(why, len, "'%s' is not a regular file but %s", path, file_type(st->st_mode));
        return -1;
    }
    if (distrust(st, 0, how, sizeof how)) {
        snprintf(why, len, "'%s' is not trusted: it is %s", path, how);
        return -1;
    }
    dir_name(path, dir, sizeof dir);
    if (check_parent(path, dir, why, len) != 0)
        return -1;
    /* Through a symbolic link, the directory that really holds it. */
    char real[4096], real_dir[4200];
    if (!realpath(path, real)) {
        snprintf(why, len, "cannot load '%s': %s", path, strerror(errno));
        return -1;
    }
    dir_name(real, real_dir, sizeof real_dir);
    if (strcmp(real_dir, dir) != 0 && check_parent(path, real_dir, why, len) != 0)
        return -1;
    return 0;
}

/* ---- Finding a file ------------------------------------------------------ */

/* The file <dir>/<id><suffix> of the first search directory that has it:
 * 1 with its path when it is a trusted regular file; -1 with the reason
 * when it is not (not a regular file, or one that another user could have
 * replaced: the id is refused, never taken from a later directory, which
 * would run another plugin than the one the user's search path names); 0
 * when no directory has the file. */
int search_dirs(loader *ld, const char *id, const char *suffix, char *path, size_t len,
                char *err, size_t errlen)
{
    for (size_t i = 0; i < ld->n_dirs; i++) {
        char why[2048];
        struct stat st;
        snprintf(path, len, "%s/%s%s", ld->dirs[i], id, suffix);
        int rc = check_file(path, &st, why, sizeof why);
        if (rc == 0)
            return 1;
        if (rc < 0) {
            snprintf(err, errlen, "%s (it comes first in the search path for '%s': fix its "
                                  "permissions, or take its directory out of "
                                  "CHUTEPERF_PLUGIN_PATH)", why, id);
            return -1;
        }
    }
    return 0;
}

/* ---- Scanning the search directories ------------------------------------- */

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Calls fn(ctx, dir, id, path, why) for each <id>.so of the search
 * directories (each <id>.canopy.so when canopies), in order, sorted by name
 * within a directory: why NULL for a trusted regular file, else the reason
 * it is passed over.  A directory that is passed over is reported with id
 * NULL. */
void loader_walk_dirs(loader *ld, int canopies,
                      void (*fn)(void *, size_t, const char *, const char *, const char *),
                      void *ctx)
{
    const size_t sl = canopies ? strlen(CANOPY_SUFFIX) : 3;
    for (size_t i = 0; i < ld->n_dirs; i++) {
        char why[2048];
        int rc = check_dir(ld->dirs[i], why, sizeof why);
        if (rc > 0)
            continue;
        if (rc < 0) {
            fn(ctx, i, NULL, ld->dirs[i], why);
            continue;
        }
        DIR *dir = opendir(ld->dirs[i]);
        if (!dir) {
            snprintf(why, sizeof why, "plugin directory '%s': %s", ld->dirs[i], strerror(errno));
            fn(ctx, i, NULL, ld->dirs[i], why);
            continue;
        }
        char **names = NULL;
        size_t n = 0, cap = 0;
        struct dirent *de;
        while ((de = readdir(dir)) != NULL) {
            size_t len = strlen(de->d_name);
            if (len <= sl || len - sl >= 72 ||
                strcmp(de->d_name + len - sl, canopies ? CANOPY_SUFFIX : ".so") != 0)
                continue;
            if (!canopies && len > strlen(CANOPY_SUFFIX) &&
                strcmp(de->d_name + len - strlen(CANOPY_SUFFIX), CANOPY_SUFFIX) == 0)
                continue; /* a canopy module, not a method */
            char id[72];
            memcpy(id, de->d_name, len - sl);
            id[len - sl] = '\0';
            if (!loader_valid_id(id)) {
                /* Never a plugin (no chain can name it): said, not loaded. */
                char shown[160];
                snprintf(why, sizeof why, canopies
                                              ? "'%s/%s': its name is not <type>" CANOPY_SUFFIX
                                                " with a type of [a-z0-9_]+, so no [canopy] "
                                                "type can name it"
                                              : "'%s/%s': its name is not <id>.so with an id of "
                                                "[a-z0-9_]+, so no chain can name it",
                         ld->dirs[i], loader_show(shown, sizeof shown, de->d_name));
                fn(ctx, i, "", ld->dirs[i], why);
                continue;
            }
            if (n == cap) {
                size_t nc = cap ? 2 * cap : 16;
                char **nn = realloc(names, nc * sizeof *nn);
                if (!nn)
                    break;
                names = nn;
                cap = nc;
            }
            if (!(names[n] = strdup(de->d_name)))
                break;
            n++;
        }
        closedir(dir);
        if (n)
            qsort(names, n, sizeof *names, by_name);
        for (size_t k = 0; k < n; k++) {
            char path[4200], id[72];
            struct stat st;
            snprintf(path, sizeof path, "%s/%s", ld->dirs[i], names[k]);
            snprintf(id, sizeof id, "%.*s", (int)(strlen(names[k]) - sl), names[k]);
            int frc = check_file(path, &st, why, sizeof why);
            if (frc <= 0) /* > 0: gone since readdir */
                fn(ctx, i, id, path, frc == 0 ? NULL : why);
            free(names[k]);
        }
        free(names);
    }
}

struct suggest_ctx {
    const char *word;
    const char *best;
    char buf[72];
};

static void suggest_cb(void *c, size_t dir, const char *id, const char *path, const char *why)
{
    (void)dir;
    (void)path;
    struct suggest_ctx *s = c;
    if (!id || why)
        return;
    if (suggest_better(s->word, id, s->best) == id || strcmp(s->word, id) == 0) {
        snprintf(s->buf, sizeof s->buf, "%s", id);
        s->best = s->buf;
    }
}

/* The closest of the built-in names (name(i) for i < n) and the files of
 * the search directories (canopy modules when canopies) to id. */
const char *loader_suggest_from(loader *ld, const char *id, const char *(*name)(size_t),
                                size_t n, int canopies)
{
    struct suggest_ctx s = {id, NULL, ""};
    for (size_t i = 0; i < n; i++) {
        if (strcmp(name(i), id) == 0)
            return name(i);
        s.best = suggest_better(id, name(i), s.best);
    }
    if (s.best) {
        snprintf(s.buf, sizeof s.buf, "%s", s.best);
        s.best = s.buf;
    }
    loader_walk_dirs(ld, canopies, suggest_cb, &s);
    if (!s.best)
        return NULL;
    snprintf(ld->suggestion, sizeof ld->suggestion, "%s", s.best);
    return ld->suggestion;
}
