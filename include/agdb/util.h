/*
 * agdb/util.h - small shared helpers: error messages, whole-file reads, atomic
 * file writes, content hashes.
 *
 * Owns: nothing stateful. Library code never prints or exits: it fills an
 * agdb_err and returns -1 (or false/NULL); the front end prints the message.
 */
#ifndef AGDB_UTIL_H
#define AGDB_UTIL_H

#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

typedef struct agdb_err {
    char msg[1024];
} agdb_err;

/* Fills e (if not NULL) and returns -1, so callers can `return agdb_fail(e, ...)`. */
int agdb_fail(agdb_err *e, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
int agdb_vfail(agdb_err *e, const char *fmt, va_list ap);

/* Reads a whole file. On success *data is malloc'ed (NUL-terminated for text use,
 * the terminator not counted in *size). Errors name the path and the reason.
 * Anything longer than AGDB_READ_FILE_MAX is refused (a device such as /dev/zero
 * would otherwise be read until memory runs out); pipes and FIFOs are fine. */
#define AGDB_READ_FILE_MAX ((size_t)256 << 20)
int agdb_read_file(const char *path, uint8_t **data, size_t *size, agdb_err *e);

/* Atomic write: the data goes to PATH.tmp.<pid>, is flushed and fsync'ed, then
 * renamed over PATH. On any failure PATH is untouched and the temp file removed. */
int agdb_write_file_atomic(const char *path, const void *data, size_t size, agdb_err *e);

/* Streaming form of the same: open, write with fwrite/fprintf, then commit or abort. */
typedef struct agdb_atomic_file {
    FILE *f;
    char path[4096];
    char tmp[4200];
} agdb_atomic_file;
int agdb_atomic_open(agdb_atomic_file *af, const char *path, agdb_err *e);
int agdb_atomic_commit(agdb_atomic_file *af, agdb_err *e); /* closes; renames into place */
void agdb_atomic_abort(agdb_atomic_file *af);              /* closes; removes the temp */

/* Levenshtein distance of two short strings (99 when either exceeds 40
 * characters), for "did you mean" suggestions. */
size_t agdb_edit_distance(const char *a, const char *b);

/* 64-bit FNV-1a content hash (identity of ropes and data files in snapshots). */
uint64_t agdb_hash64(const void *data, size_t size);
uint64_t agdb_hash64_more(uint64_t h, const void *data, size_t size);

#endif
