/* util.c - error messages, whole-file reads, atomic writes, hashes (see agdb/util.h). */
#include "agdb/util.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int agdb_vfail(agdb_err *e, const char *fmt, va_list ap)
{
    if (e)
        vsnprintf(e->msg, sizeof e->msg, fmt, ap);
    return -1;
}

int agdb_fail(agdb_err *e, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    agdb_vfail(e, fmt, ap);
    va_end(ap);
    return -1;
}

int agdb_read_file(const char *path, uint8_t **data, size_t *size, agdb_err *e)
{
    *data = NULL;
    *size = 0;
    FILE *f = fopen(path, "rb");
    if (!f)
        return agdb_fail(e, "%s: cannot open: %s", path, strerror(errno));
    size_t cap = 65536, n = 0;
    uint8_t *buf = malloc(cap + 1);
    if (!buf) {
        fclose(f);
        return agdb_fail(e, "%s: out of memory", path);
    }
    for (;;) {
        if (n == cap) {
            if (cap >= AGDB_READ_FILE_MAX) {
                /* every input agdb reads is far smaller; this is /dev/zero or a mistake */
                free(buf);
                fclose(f);
                return agdb_fail(e, "%s: more than %u MiB: not an agdb input file", path,
                                 (unsigned)(AGDB_READ_FILE_MAX >> 20));
            }
            cap *= 2;
            uint8_t *nb = realloc(buf, cap + 1);
            if (!nb) {
                free(buf);
                fclose(f);
                return agdb_fail(e, "%s: out of memory", path);
            }
            buf = nb;
        }
        size_t got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (got == 0)
            break;
    }
    if (ferror(f)) {
        int err = errno;
        free(buf);
        fclose(f);
        return agdb_fail(e, "%s: read error: %s", path, strerror(err));
    }
    fclose(f);
    buf[n] = 0;
    *data = buf;
    *size = n;
    return 0;
}

int agdb_atomic_open(agdb_atomic_file *af, const char *path, agdb_err *e)
{
    memset(af, 0, sizeof *af);
    if (strlen(path) >= sizeof af->path)
        return agdb_fail(e, "%s: path too long", path);
    strcpy(af->path, path);
    snprintf(af->tmp, sizeof af->tmp, "%s.tmp.%ld", path, (long)getpid());
    af->f = fopen(af->tmp, "wb");
    if (!af->f)
        return agdb_fail(e, "%s: cannot create %s: %s", path, af->tmp, strerror(errno));
    return 0;
}

void agdb_atomic_abort(agdb_atomic_file *af)
{
    if (af->f) {
        fclose(af->f);
        af->f = NULL;
    }
    if (af->tmp[0])
        remove(af->tmp);
    af->tmp[0] = 0;
}

int agdb_atomic_commit(agdb_atomic_file *af, agdb_err *e)
{
    if (!af->f)
        return agdb_fail(e, "%s: not open", af->path);
    int bad = ferror(af->f);
    if (fflush(af->f) != 0)
        bad = 1;
    if (!bad && fsync(fileno(af->f)) != 0)
        bad = 1;
    int err = errno;
    if (fclose(af->f) != 0)
        bad = 1;
    af->f = NULL;
    if (bad) {
        agdb_atomic_abort(af);
        return agdb_fail(e, "%s: write failed: %s (nothing was replaced)", af->path, strerror(err));
    }
    if (rename(af->tmp, af->path) != 0) {
        err = errno;
        agdb_atomic_abort(af);
        return agdb_fail(e, "%s: cannot rename into place: %s", af->path, strerror(err));
    }
    af->tmp[0] = 0;
    return 0;
}

int agdb_write_file_atomic(const char *path, const void *data, size_t size, agdb_err *e)
{
    agdb_atomic_file af;
    if (agdb_atomic_open(&af, path, e) < 0)
        return -1;
    if (size && fwrite(data, 1, size, af.f) != size) {
        int err = errno;
        agdb_atomic_abort(&af);
        return agdb_fail(e, "%s: write failed: %s (nothing was replaced)", path, strerror(err));
    }
    return agdb_atomic_commit(&af, e);
}

uint64_t agdb_hash64_more(uint64_t h, const void *data, size_t size)
{
    const uint8_t *p = data;
    for (size_t i = 0; i < size; i++) {
        h ^= p[i];
        h *= 0x100000001b3ull;
    }
    return h;
}

uint64_t agdb_hash64(const void *data, size_t size)
{
    return agdb_hash64_more(0xcbf29ce484222325ull, data, size);
}

size_t agdb_edit_distance(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    if (la > 40 || lb > 40)
        return 99;
    size_t d[41][41];
    for (size_t i = 0; i <= la; i++)
        d[i][0] = i;
    for (size_t j = 0; j <= lb; j++)
        d[0][j] = j;
    for (size_t i = 1; i <= la; i++)
        for (size_t j = 1; j <= lb; j++) {
            size_t sub = d[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
            size_t del = d[i - 1][j] + 1, ins = d[i][j - 1] + 1;
            d[i][j] = sub < del ? (sub < ins ? sub : ins) : (del < ins ? del : ins);
        }
    return d[la][lb];
}
