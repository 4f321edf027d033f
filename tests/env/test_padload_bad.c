/*
 * tests/env/test_padload_bad.c - bad pad-load files (agdb/padload.h): each gets
 * one message naming FILE:LINE and what is wrong, and a refused file loads
 * nothing (the words parsed before the bad line are dropped too). Ends with a
 * deterministic mutation smoke test over a good file.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "agdb/padload.h"

/* A tiny symbol table: A at 0100, B at E3,1400 (phys 3 * 0400). */
static bool lookup(void *arg, const char *name, uint32_t *phys)
{
    (void)arg;
    if (strcmp(name, "A") == 0) {
        *phys = 0100;
        return true;
    }
    if (strcmp(name, "B") == 0) {
        *phys = 3u * 0400u;
        return true;
    }
    return false;
}

static const char good[] =
    "# a good pad load\n"
    "A = 012345, -1, 5\n"
    "A+3 = DEC .5 B-1\n"
    "B = 2DEC -.25\n"
    "E3,1402 = 077777\n"
    "0067 = 0\n";

/* Parses text into a load that already holds one word: on refusal it must
 * still hold exactly that word, and the message must contain want. */
static void expect_refused(const char *text, const char *want)
{
    static agdb_padload p;
    memset(&p, 0, sizeof p);
    agdb_err e;
    assert_int_equal(agdb_padload_parse(&p, "x.pad", "0100 = 1\n", lookup, NULL, &e), 0);
    assert_int_equal(p.n, 1);
    memset(&e, 0, sizeof e);
    int rc = agdb_padload_parse(&p, "bad.pad", text, lookup, NULL, &e);
    if (rc != -1 || !strstr(e.msg, want))
        fail_msg("expected refusal with '%s', got rc %d: '%s'", want, rc, e.msg);
    assert_int_equal(p.n, 1);
    assert_int_equal(p.w[0].value, 1);
}

static void test_good_file_loads(void **state)
{
    (void)state;
    static agdb_padload p;
    memset(&p, 0, sizeof p);
    agdb_err e;
    assert_int_equal(agdb_padload_parse(&p, "good.pad", good, lookup, NULL, &e), 0);
    assert_int_equal(p.n, 8);
    assert_int_equal(p.w[1].value, 077776); /* -1 in ones' complement */
    assert_int_equal(p.w[3].phys, 0103);
    assert_int_equal(p.w[3].value, 010000); /* .5 B-1 = .25 = 2^12 of 2^14 */
}

static void test_bad_values_name_line_and_field(void **state)
{
    (void)state;
    expect_refused("A = 1\nA = DEC nan\n", "bad.pad:2:");
    expect_refused("A = DEC inf\n", "not a fraction inside (-1, 1)");
    expect_refused("A = 2DEC 1e400\n", "not a fraction inside (-1, 1)");
    expect_refused("A = DEC .5 B99999999999999999999\n", "out of range");
    expect_refused("A = 0777777777777777777777777\n", "does not fit a 15-bit word");
    expect_refused("A = 99999\n", "does not fit a 15-bit word");
    expect_refused("A = 08\n", "'08' is not a value");
    expect_refused("A = +-5\n", "'+-5' is not a value");
    expect_refused("A = 1,,2\n", ":1: empty value");
    expect_refused("E9,1400 = 1\n", "not an erasable bank and address");
    expect_refused("1400 = 1\n", "not an unswitched erasable address");
    expect_refused("A+99999999999999999999 = 1\n", "offset");
    expect_refused("C = 1\n", "'C' is not an erasable symbol");
    expect_refused("A 1\n", ":1: expected 'ADDRESS = VALUE, ...'");
    /* past the end of erasable: E7,1777 is the last word */
    expect_refused("E7,1777 = 1, 2\n", "past the end of erasable");
    /* a line longer than the reader's buffer */
    char *big = malloc(5000);
    memset(big, '1', 4999);
    memcpy(big, "A = ", 4);
    big[4999] = 0;
    expect_refused(big, ":1: line too long");
    free(big);
}

/* Found by fuzzing: a NUL byte was refused without naming the line. */
static void test_nul_byte_names_the_line(void **state)
{
    (void)state;
    char path[] = "/tmp/agdb-pad-XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    static const char text[] = "A = 1\nA = 2\nA\0 = 3\n";
    assert_int_equal(write(fd, text, sizeof text - 1), (ssize_t)(sizeof text - 1));
    close(fd);
    static agdb_padload p;
    memset(&p, 0, sizeof p);
    agdb_err e;
    assert_int_equal(agdb_padload_load(&p, path, lookup, NULL, &e), -1);
    char want[64];
    snprintf(want, sizeof want, "%s:3: not a text file (NUL byte", path);
    if (!strstr(e.msg, want))
        fail_msg("message '%s' lacks '%s'", e.msg, want);
    assert_int_equal(p.n, 0);
    unlink(path);
}

/* A few hundred mutations of the good file (fixed seed): each parse returns 0,
 * or -1 with a message naming the file and leaving the load as it was. */
static void test_mutation_smoke(void **state)
{
    (void)state;
    static agdb_padload p;
    uint64_t s = 0x5eed;
    char text[512];
    static const char *junk[] = { "=", ",", "+", "-", "#", "DEC", "2DEC", "B", "E", "nan",
                                  "99999999999999999999", "\r", "\xff", " " };
    for (int k = 0; k < 400; k++) {
        strcpy(text, good);
        size_t n = strlen(text);
        for (int m = 0; m < 3; m++) {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            size_t at = (size_t)(s % n);
            const char *j = junk[(s >> 32) % (sizeof junk / sizeof junk[0])];
            size_t jl = strlen(j);
            if ((s >> 20) & 1) {
                memmove(text + at + jl, text + at, n - at + 1); /* insert */
                memcpy(text + at, j, jl);
                n += jl;
            } else {
                memmove(text + at, text + at + 1, n - at); /* delete one byte */
                n--;
            }
        }
        memset(&p, 0, sizeof p);
        agdb_err e;
        memset(&e, 0, sizeof e);
        int rc = agdb_padload_parse(&p, "m.pad", text, lookup, NULL, &e);
        if (rc == 0)
            continue;
        assert_int_equal(rc, -1);
        if (strncmp(e.msg, "m.pad:", 6) != 0)
            fail_msg("case %d: message '%s' does not name the file and line", k, e.msg);
        assert_int_equal(p.n, 0);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_good_file_loads),
        cmocka_unit_test(test_bad_values_name_line_and_field),
        cmocka_unit_test(test_nul_byte_names_the_line),
        cmocka_unit_test(test_mutation_smoke),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
