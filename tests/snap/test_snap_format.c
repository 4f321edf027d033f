/*
 * tests/snap/test_snap_format.c - the snapshot file format with synthetic sims:
 * round trips (compressed and not, memory and file), the hooks surviving a load,
 * identity checks, and every kind of bad input refused with the live sim
 * untouched.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <cmocka.h>

#include "agdb/snap.h"
#include "fake_machine.h"

static char tmpdir[256];

static const char *tmp_path(const char *name)
{
    static char buf[512];
    snprintf(buf, sizeof buf, "%s/%s", tmpdir, name);
    return buf;
}

static int marker;
static void dummy_written(void *ctx, unsigned ch, uint16_t o, uint16_t n, agc_mct w) {}

static void set_hooks(agdb_sim *s)
{
    s->cpu.io.ctx = &marker;
    s->cpu.io.channel_written = dummy_written;
}

static void test_roundtrip_memory(void **state)
{
    for (unsigned flags = 0; flags <= AGDB_SNAP_UNCOMPRESSED; flags += AGDB_SNAP_UNCOMPRESSED) {
        agdb_sim *a = fake_sim(1), *b = fake_sim(2);
        set_hooks(b);
        agdb_snap_buf buf;
        agdb_err e;
        assert_int_equal(agdb_snap_capture(a, NULL, flags, &buf, &e), 0);
        assert_int_not_equal(agdb_snap_state_hash(a), agdb_snap_state_hash(b));
        assert_int_equal(agdb_snap_restore(b, NULL, buf.data, buf.size, &e), 0);
        assert_int_equal(agdb_snap_state_hash(a), agdb_snap_state_hash(b));
        assert_ptr_equal(b->cpu.io.ctx, &marker); /* hooks survive */
        assert_ptr_equal(b->cpu.io.channel_written, dummy_written);
        assert_memory_equal(a->cpu.erasable, b->cpu.erasable, sizeof a->cpu.erasable);
        assert_memory_equal(a->cpu.fixed, b->cpu.fixed, sizeof a->cpu.fixed);
        assert_int_equal(a->seed, b->seed);
        if (!flags)
            assert_true(buf.size < sizeof(agdb_sim) / 4); /* compression does something */
        agdb_snap_buf_free(&buf);
        free(a);
        free(b);
    }
}

static void test_hash_ignores_hooks_and_sees_state(void **state)
{
    agdb_sim *a = fake_sim(1);
    uint64_t h = agdb_snap_state_hash(a);
    set_hooks(a);
    a->cpu.stop_requested = 1;
    assert_int_equal(agdb_snap_state_hash(a), h);
    a->cpu.erasable[0777] ^= 1;
    assert_int_not_equal(agdb_snap_state_hash(a), h);
    a->cpu.erasable[0777] ^= 1;
    a->seed++;
    assert_int_not_equal(agdb_snap_state_hash(a), h);
    uint64_t d = agdb_snap_dynamic_hash(a);
    a->cpu.fixed[3] ^= 1; /* fixed memory is not in the rewound part */
    assert_int_equal(agdb_snap_dynamic_hash(a), d);
    a->cpu.erasable[3] ^= 1;
    assert_int_not_equal(agdb_snap_dynamic_hash(a), d);
    free(a);
}

/* Attachments (env.rows: the front end's truth buffer) survive a restore and
 * stay out of hashes; padding inside records does not reach a hash. */
static void test_attachments_and_padding(void **state)
{
#ifdef AGDB_SNAP_SIM_HAS_ENV
    agdb_sim *a = fake_sim(1), *b = fake_sim(2);
    static int rows_a, rows_b;
    a->env.rows = (agdb_truth_rows *)&rows_a;
    b->env.rows = (agdb_truth_rows *)&rows_b;
    a->env.con.n = 1;
    a->env.con.rec[0].when = 5;
    a->env.con.rec[0].kind = 2;
    a->env.con.rec[0].value = 1.5;
    uint64_t h = agdb_snap_state_hash(a);
    memset((uint8_t *)&a->env.con.rec[0] + offsetof(agdb_constraint, kind) + 1, 0xAA,
           offsetof(agdb_constraint, value) - offsetof(agdb_constraint, kind) - 1);
    memset(&a->env.con.rec[1], 0x55, sizeof a->env.con.rec[1]); /* unused record */
    a->env.rows = NULL;
    assert_int_equal(agdb_snap_state_hash(a), h);
    a->env.rows = (agdb_truth_rows *)&rows_a;
    agdb_snap_buf buf;
    agdb_err e;
    assert_int_equal(agdb_snap_capture(a, NULL, 0, &buf, &e), 0);
    assert_int_equal(agdb_snap_restore(b, NULL, buf.data, buf.size, &e), 0);
    assert_ptr_equal(b->env.rows, &rows_b);
    assert_int_equal(agdb_snap_state_hash(b), h);
    assert_true(b->env.con.rec[0].value == 1.5);
    agdb_snap_buf_free(&buf);
    free(a);
    free(b);
#else
    skip();
#endif
}

static agdb_snap_identity ident(uint64_t rope, uint64_t data)
{
    agdb_snap_identity id;
    memset(&id, 0, sizeof id);
    snprintf(id.rope_name, sizeof id.rope_name, "Test.bin");
    id.rope_hash = rope;
    agdb_snap_identity_add(&id, "vehicle.yaml", data, NULL);
    return id;
}

static void test_file_roundtrip_and_identity(void **state)
{
    agdb_sim *a = fake_sim(1), *b = fake_sim(2);
    set_hooks(b);
    agdb_snap_identity id = ident(0x1111, 0x2222);
    agdb_err e;
    const char *p = tmp_path("a.snap");
    assert_int_equal(agdb_snap_save(a, &id, p, &e), 0);
    uint64_t hb = agdb_snap_state_hash(b);

    agdb_snap_identity other = ident(0x1112, 0x2222);
    assert_int_equal(agdb_snap_load(b, &other, p, &e), -1);
    assert_non_null(strstr(e.msg, "rope mismatch"));
    assert_non_null(strstr(e.msg, "a.snap"));
    assert_int_equal(agdb_snap_state_hash(b), hb);

    other = ident(0x1111, 0x2223);
    assert_int_equal(agdb_snap_load(b, &other, p, &e), -1);
    assert_non_null(strstr(e.msg, "vehicle.yaml"));
    assert_int_equal(agdb_snap_state_hash(b), hb);

    agdb_snap_identity extra = ident(0x1111, 0x2222);
    agdb_snap_identity_add(&extra, "dps.yaml", 9, NULL);
    assert_int_equal(agdb_snap_load(b, &extra, p, &e), -1);
    assert_non_null(strstr(e.msg, "dps.yaml"));

    /* the sim's own rope hash is checked too */
    b->rope_hash = 77;
    assert_int_equal(agdb_snap_load(b, &id, p, &e), -1);
    assert_non_null(strstr(e.msg, "rope mismatch"));
    b->rope_hash = 0;

    assert_int_equal(agdb_snap_load(b, &id, p, &e), 0);
    assert_int_equal(agdb_snap_state_hash(a), agdb_snap_state_hash(b));
    assert_ptr_equal(b->cpu.io.ctx, &marker);

    agdb_sim *c = calloc(1, sizeof *c);
    agdb_snap_identity found;
    assert_int_equal(agdb_snap_read(c, &found, p, &e), 0);
    assert_int_equal(found.rope_hash, 0x1111);
    assert_int_equal(agdb_snap_state_hash(a), agdb_snap_state_hash(c));
    FILE *devnull = fopen("/dev/null", "w");
    assert_int_equal(agdb_snap_describe(p, devnull, &e), 0);
    fclose(devnull);
    free(a);
    free(b);
    free(c);
}

/* ---- bad input --------------------------------------------------------------- */

static void put64(uint8_t *p, uint64_t v) { memcpy(p, &v, 8); }
static uint64_t get64(const uint8_t *p) { uint64_t v; memcpy(&v, p, 8); return v; }

/* Recomputes the header's checksums after a test edited the stored bytes, so
 * the check under test is the one that fires. Uncompressed files only. */
static void refresh(uint8_t *d, size_t size)
{
    put64(d + 16, size - 56);
    put64(d + 24, size - 56);
    put64(d + 32, agdb_snap_checksum(d + 56, size - 56));
    put64(d + 40, agdb_snap_checksum(d + 56, size - 56));
    put64(d + 48, agdb_snap_checksum(d, 48));
}

/* Refuses data with a message containing `want`, leaving the live sim as it was. */
static void expect_refused(const uint8_t *d, size_t size, const char *want)
{
    agdb_sim *live = fake_sim(9);
    set_hooks(live);
    agdb_sim *copy = malloc(sizeof *copy);
    memcpy(copy, live, sizeof *copy);
    uint64_t h = agdb_snap_state_hash(live);
    agdb_err e;
    memset(&e, 0, sizeof e);
    int rc = agdb_snap_restore(live, NULL, d, size, &e);
    if (rc == 0 || !strstr(e.msg, want))
        fail_msg("expected refusal with '%s', got rc %d: '%s'", want, rc, e.msg);
    assert_int_equal(agdb_snap_state_hash(live), h);
    assert_memory_equal(live, copy, sizeof *copy);
    free(live);
    free(copy);
}

static agdb_snap_buf good_file(unsigned flags)
{
    agdb_sim *a = fake_sim(1);
    agdb_snap_buf b;
    agdb_snap_capture(a, NULL, flags, &b, NULL);
    free(a);
    return b;
}

static void test_truncated(void **state)
{
    for (unsigned flags = 0; flags <= 1; flags++) {
        agdb_snap_buf b = good_file(flags);
        expect_refused(b.data, 0, "truncated");
        expect_refused(b.data, 10, "truncated");
        expect_refused(b.data, 56, "truncated");
        expect_refused(b.data, b.size / 2, "truncated");
        expect_refused(b.data, b.size - 1, "truncated");
        agdb_snap_buf_free(&b);
    }
    /* a truncated section inside a well-formed file */
    agdb_snap_buf b = good_file(AGDB_SNAP_UNCOMPRESSED);
    size_t cut = b.size - 100;
    refresh(b.data, cut);
    expect_refused(b.data, cut, "section 'identity': truncated");
    agdb_snap_buf_free(&b);
}

static void test_corrupted(void **state)
{
    for (unsigned flags = 0; flags <= 1; flags++) {
        agdb_snap_buf b = good_file(flags);
        size_t at[] = { 60, b.size / 3, b.size / 2, b.size - 1 };
        for (size_t i = 0; i < 4; i++) {
            b.data[at[i]] ^= 0x10;
            expect_refused(b.data, b.size, "whole-file checksum");
            b.data[at[i]] ^= 0x10;
        }
        b.data[20] ^= 1; /* header field */
        expect_refused(b.data, b.size, "header checksum");
        b.data[20] ^= 1;
        agdb_snap_buf_free(&b);
    }
    /* a section's own checksum (whole-file checks recomputed over the damage) */
    agdb_snap_buf b = good_file(AGDB_SNAP_UNCOMPRESSED);
    b.data[56 + 48 + 5000] ^= 0x55; /* inside the cpu section's data */
    refresh(b.data, b.size);
    expect_refused(b.data, b.size, "section 'cpu': checksum mismatch");
    agdb_snap_buf_free(&b);
}

static void test_wrong_version(void **state)
{
    agdb_snap_buf b = good_file(0);
    uint32_t v = AGDB_SNAP_FORMAT_VERSION + 1;
    memcpy(b.data + 8, &v, 4);
    put64(b.data + 48, agdb_snap_checksum(b.data, 48));
    expect_refused(b.data, b.size, "format version 2");
    agdb_snap_buf_free(&b);

    /* a section layout version this build does not read */
    b = good_file(AGDB_SNAP_UNCOMPRESSED);
    uint32_t sv = 99;
    memcpy(b.data + 56 + 16, &sv, 4); /* the first section's version */
    refresh(b.data, b.size);
    expect_refused(b.data, b.size, "section 'cpu': version 99");
    agdb_snap_buf_free(&b);
}

static void test_foreign(void **state)
{
    const char *text = "This is a text file, certainly not a snapshot. It is long enough "
                       "to hold a header and more.\n";
    expect_refused((const uint8_t *)text, strlen(text), "not an agdb snapshot");
    uint8_t zeros[4096] = { 0 };
    expect_refused(zeros, sizeof zeros, "bad magic");
    /* a real file from disk: this test's own source */
    agdb_err e;
    agdb_sim *s = fake_sim(3);
    char path[600];
    snprintf(path, sizeof path, "%s/tests/snap/test_snap_format.c",
             getenv("AGDB_SOURCE_DIR") ? getenv("AGDB_SOURCE_DIR") : "..");
    if (access(path, R_OK) == 0) {
        assert_int_equal(agdb_snap_load(s, NULL, path, &e), -1);
        assert_non_null(strstr(e.msg, "bad magic"));
    }
    assert_int_equal(agdb_snap_load(s, NULL, tmp_path("does-not-exist.snap"), &e), -1);
    free(s);
}

/* Walks the sections of an uncompressed file's body. */
/* A section record: 48-byte header, data padded to a multiple of 16. */
static size_t record_size(uint64_t n) { return 48 + (size_t)((n + 15) & ~(uint64_t)15); }

static size_t find_section(const uint8_t *d, size_t size, const char *name, size_t *len)
{
    size_t off = 56;
    while (off + 48 <= size) {
        uint64_t n = get64(d + off + 24);
        if (strncmp((const char *)d + off, name, 16) == 0) {
            *len = record_size(n);
            return off;
        }
        off += record_size(n);
    }
    return 0;
}

static void test_missing_and_unknown_sections(void **state)
{
    const char *const *names = agdb_snap_section_names();
    for (size_t k = 0; names[k]; k++) {
        agdb_snap_buf b = good_file(AGDB_SNAP_UNCOMPRESSED);
        size_t len = 0, off = find_section(b.data, b.size, names[k], &len);
        assert_true(off > 0);
        memmove(b.data + off, b.data + off + len, b.size - off - len);
        size_t size = b.size - len;
        refresh(b.data, size);
        char want[64];
        snprintf(want, sizeof want, "section '%s' missing", names[k]);
        expect_refused(b.data, size, want);
        agdb_snap_buf_free(&b);
    }
    /* an unknown section (from a newer agdb) is skipped */
    agdb_snap_buf b = good_file(AGDB_SNAP_UNCOMPRESSED);
    const size_t extra = 48 + 16; /* header + 8 bytes of data padded to 16 */
    uint8_t *d = malloc(b.size + extra);
    memcpy(d, b.data, b.size);
    uint8_t *s = d + b.size;
    memset(s, 0, extra);
    memcpy(s, "future", 6);
    put64(s + 24, 8);
    put64(s + 48, 0x0123456789abcdefull);
    put64(s + 32, agdb_snap_checksum(s + 48, 8));
    refresh(d, b.size + extra);
    agdb_sim *live = fake_sim(9);
    agdb_err e;
    assert_int_equal(agdb_snap_restore(live, NULL, d, b.size + extra, &e), 0);
    agdb_sim *ref = fake_sim(1);
    assert_int_equal(agdb_snap_state_hash(live), agdb_snap_state_hash(ref));
    free(ref);
    /* and `info snapshot` names it */
    assert_int_equal(agdb_write_file_atomic(tmp_path("future.snap"), d, b.size + extra, &e), 0);
    char *txt = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&txt, &len);
    assert_int_equal(agdb_snap_describe(tmp_path("future.snap"), f, &e), 0);
    fclose(f);
    assert_non_null(strstr(txt, "future [unknown: skipped]"));
    assert_non_null(strstr(txt, "cpu ("));
    free(txt);
    free(live);
    free(d);
    agdb_snap_buf_free(&b);
}

/* ---- well-framed files whose state no simulation can hold ------------------ */

/* The data of section `name` in an uncompressed file, or NULL. */
static uint8_t *section_data(uint8_t *d, size_t size, const char *name, size_t *len)
{
    size_t off = 56;
    while (off + 48 <= size) {
        uint64_t sz = get64(d + off + 24);
        if (strncmp((const char *)d + off, name, 16) == 0) {
            *len = sz;
            return d + off + 48;
        }
        off += 48 + ((sz + 15) & ~(uint64_t)15);
    }
    return NULL;
}

/* Writes `size` bytes of v at byte `at` of section `name`, then fixes every
 * checksum: only the content check can refuse the file. */
static void poke_section(agdb_snap_buf *b, const char *name, size_t at, const void *v,
                         size_t size)
{
    size_t len = 0;
    uint8_t *data = section_data(b->data, b->size, name, &len);
    assert_non_null(data);
    assert_true(at + size <= len);
    memcpy(data + at, v, size);
    put64(data - 48 + 32, agdb_snap_checksum(data, len));
    refresh(b->data, b->size);
}

/* Found by mutation fuzzing (checksums repaired after each mutation): these
 * loaded, and the first instruction or environment update after the restore
 * then indexed outside the sim or loaded an invalid bool (UBSan). */
static void test_bad_content(void **state)
{
    unsigned u = 1000;
    agdb_snap_buf b = good_file(AGDB_SNAP_UNCOMPRESSED);
    poke_section(&b, "cpu", offsetof(agc_cpu, n_events), &u, sizeof u);
    expect_refused(b.data, b.size, "section 'cpu': n_events is 1000, outside 0..64");
    agdb_snap_buf_free(&b);

    uint8_t two = 2;
    b = good_file(AGDB_SNAP_UNCOMPRESSED);
    poke_section(&b, "powered", 0, &two, 1);
    expect_refused(b.data, b.size, "'powered': powered is 2, not a boolean");
    agdb_snap_buf_free(&b);

    b = good_file(AGDB_SNAP_UNCOMPRESSED);
    poke_section(&b, "cpu", offsetof(agc_cpu, inhibit), &two, 1);
    expect_refused(b.data, b.size, "section 'cpu': inhibit is 2");
    agdb_snap_buf_free(&b);

    /* a bank base that does not follow from EB (bits 9-11: E3 at 01400 is phys 03400) */
    int32_t base = 0x7fffff;
    b = good_file(AGDB_SNAP_UNCOMPRESSED);
    poke_section(&b, "cpu", offsetof(agc_cpu, page_base) + 3 * sizeof base, &base, sizeof base);
    expect_refused(b.data, b.size, "section 'cpu': page_base[3]");
    agdb_snap_buf_free(&b);

    uint16_t z = 0100000; /* a 16th bit: a store into Z keeps 15 (agc_oc) */
    b = good_file(AGDB_SNAP_UNCOMPRESSED);
    poke_section(&b, "cpu", offsetof(agc_cpu, z), &z, sizeof z);
    expect_refused(b.data, b.size, "section 'cpu': Z is 32768, outside 0..32767");
    agdb_snap_buf_free(&b);

    u = AGDB_MAX_POINTS + 1;
    b = good_file(AGDB_SNAP_UNCOMPRESSED);
    poke_section(&b, "diag", offsetof(agdb_diag, n_points), &u, sizeof u);
    expect_refused(b.data, b.size, "section 'diag': n_points");
    agdb_snap_buf_free(&b);
#ifdef AGDB_SNAP_SIM_HAS_COMM
    u = AGDB_CMD_MAX + 1;
    b = good_file(AGDB_SNAP_UNCOMPRESSED);
    poke_section(&b, "comm", offsetof(agdb_comm, n_cmd), &u, sizeof u);
    expect_refused(b.data, b.size, "section 'comm': n_cmd");
    agdb_snap_buf_free(&b);
#endif
#ifdef AGDB_SNAP_SIM_HAS_ENV
    int n = -1;
    b = good_file(AGDB_SNAP_UNCOMPRESSED);
    poke_section(&b, "env", offsetof(agdb_env, vehicle) + offsetof(agdb_vehicle, s) +
                                offsetof(agdb_vehicle_state, n_ev), &n, sizeof n);
    expect_refused(b.data, b.size, "section 'env': vehicle.s.n_ev is -1");
    agdb_snap_buf_free(&b);
#endif
}

static void test_atomic_save_keeps_old_file(void **state)
{
    agdb_sim *a = fake_sim(1);
    agdb_err e;
    const char *p = tmp_path("keep.snap");
    assert_int_equal(agdb_snap_save(a, NULL, p, &e), 0);
    /* saving into a missing directory fails and leaves nothing half-written */
    char bad[600];
    snprintf(bad, sizeof bad, "%s/no/such/dir/x.snap", tmpdir);
    assert_int_equal(agdb_snap_save(a, NULL, bad, &e), -1);
    agdb_sim *b = calloc(1, sizeof *b);
    assert_int_equal(agdb_snap_read(b, NULL, p, &e), 0);
    assert_int_equal(agdb_snap_state_hash(a), agdb_snap_state_hash(b));
    free(a);
    free(b);
}

static int setup(void **state)
{
    snprintf(tmpdir, sizeof tmpdir, "/tmp/agdb-snap-test-XXXXXX");
    return mkdtemp(tmpdir) ? 0 : -1;
}

static int teardown(void **state)
{
    char cmd[400];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
    return system(cmd) == 0 ? 0 : -1;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_roundtrip_memory),
        cmocka_unit_test(test_hash_ignores_hooks_and_sees_state),
        cmocka_unit_test(test_attachments_and_padding),
        cmocka_unit_test(test_file_roundtrip_and_identity),
        cmocka_unit_test(test_truncated),
        cmocka_unit_test(test_corrupted),
        cmocka_unit_test(test_wrong_version),
        cmocka_unit_test(test_foreign),
        cmocka_unit_test(test_missing_and_unknown_sections),
        cmocka_unit_test(test_bad_content),
        cmocka_unit_test(test_atomic_save_keeps_old_file),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
