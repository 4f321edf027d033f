/*
 * tests/cpu/test_rope.c - rope loading and writing (suite 'unit'): the .bin
 * and .hex formats, bank checksums, and one clear message for each kind of bad
 * input (truncated, oversize, wrong format, bad record). Also run under ASan.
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

#include "agdb/rope.h"

static uint16_t fixed[AGC_FIXED_WORDS];
static uint8_t parity[AGC_FIXED_WORDS];
static agc_cpu cpu;

/* Makes bank b sum to +b: word 0 = b, rest 0 (a trivially valid bank). */
static void make_banks(uint16_t *f, unsigned banks)
{
    memset(f, 0, AGC_FIXED_WORDS * sizeof *f);
    for (unsigned b = 0; b < banks; b++) {
        f[b * 1024 + 0] = 012345;
        f[b * 1024 + 1] = 030000;
        /* bugger word: b - (012345 + 030000) in ones' complement, done by hand
         * with the helper below */
    }
}

static void fix_bugger(uint16_t *f, unsigned b)
{
    /* Choose word 2 so that the bank sums to +b: sum(0..1) + w = b. */
    f[b * 1024 + 2] = 0;
    uint16_t s = agc_rope_bank_sum(f + b * 1024);
    int32_t sv = (s & 040000) ? -(int32_t)(~s & 037777) : (int32_t)s;
    int32_t w = (int32_t)b - sv;
    f[b * 1024 + 2] = w >= 0 ? (uint16_t)w : (uint16_t)(~(uint32_t)(-w) & 077777);
}

static void test_bank_sum_by_hand(void **s)
{
    (void)s;
    /* 037777 + 1 overflows 14 bits: yaYUL's rule drops 2^14 and adds the
     * end-around carry: 037777 + 1 -> 1. */
    uint16_t bank[1024] = { 037777, 1 };
    assert_int_equal(agc_rope_bank_sum(bank), 1);
    /* -5 + 3 = -2 -> 077775 */
    uint16_t bank2[1024] = { 077772, 3 };
    assert_int_equal(agc_rope_bank_sum(bank2), 077775);
}

static void test_bin_roundtrip(void **s)
{
    (void)s;
    static uint16_t f2[AGC_FIXED_WORDS];
    make_banks(fixed, 36);
    for (unsigned b = 0; b < 36; b++)
        fix_bugger(fixed, b);
    fixed[5 * 1024 + 7] = 076543;
    char path[] = "/tmp/agdb_rope_XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    agdb_err e;
    assert_int_equal(agc_rope_write_bin(fixed, 36, path, &e), 0);
    /* the file order is 2, 3, 0, 1, 4...: the first word is bank 2's word 0,
     * shifted left one bit */
    FILE *fp = fopen(path, "rb");
    unsigned char hdr[2];
    assert_int_equal(fread(hdr, 1, 2, fp), 2);
    fclose(fp);
    assert_int_equal((hdr[0] << 8 | hdr[1]) >> 1, 012345);
    agc_rope_info info;
    uint8_t *data; size_t size;
    assert_int_equal(agdb_read_file(path, &data, &size, &e), 0);
    assert_int_equal(size, 36 * 2048);
    assert_int_equal(agc_rope_parse(data, size, path, f2, parity, &info, &e), 0);
    free(data);
    assert_memory_equal(fixed, f2, sizeof fixed);
    assert_int_equal(info.banks, 36);
    /* bank 5 was changed after its bugger word: one warning naming it */
    assert_int_equal(info.n_bad_checksum, 1);
    assert_int_equal(info.bad_checksum[0], 5);
    assert_non_null(strstr(info.warnings, "bank 05"));
    assert_int_equal(agc_rope_load(&cpu, path, &info, &e), 0);
    assert_int_equal(cpu.fixed[5 * 1024 + 7], 076543);
    unlink(path);
}

static void test_bad_checksum_warning(void **s)
{
    (void)s;
    make_banks(fixed, 4);
    for (unsigned b = 0; b < 4; b++)
        fix_bugger(fixed, b);
    fixed[3 * 1024 + 9] = 1;          /* bank 3 now sums to 4 */
    agc_rope_info info;
    agc_rope_check_banks(fixed, 4, &info);
    assert_int_equal(info.n_bad_checksum, 1);
    assert_int_equal(info.bad_checksum[0], 3);
}

static int parse_text(const char *text, agdb_err *e)
{
    agc_rope_info info;
    return agc_rope_parse((const uint8_t *)text, strlen(text), "t.hex", fixed, parity, &info, e);
}

static void test_bad_inputs(void **s)
{
    (void)s;
    agdb_err e;
    agc_rope_info info;
    static uint8_t buf[37 * 2048 + 10];
    memset(buf, 0, sizeof buf);
    /* truncated .bin: not a whole number of banks */
    assert_int_equal(agc_rope_parse(buf, 2048 * 4 + 3, "a.bin", fixed, parity, &info, &e), -1);
    assert_non_null(strstr(e.msg, "a.bin"));
    assert_non_null(strstr(e.msg, "truncated"));
    /* oversize .bin: 37 banks */
    assert_int_equal(agc_rope_parse(buf, 2048 * 37, "b.bin", fixed, parity, &info, &e), -1);
    assert_non_null(strstr(e.msg, "oversize"));
    /* empty */
    assert_int_equal(agc_rope_parse(buf, 0, "c.bin", fixed, parity, &info, &e), -1);
    /* too few banks for the fixed-fixed memory */
    assert_int_equal(agc_rope_parse(buf, 2048 * 2, "d.bin", fixed, parity, &info, &e), -1);
    /* wrong format: text */
    assert_int_equal(parse_text("# not a rope\n", &e), -1);
    assert_non_null(strstr(e.msg, "not a rope"));
    /* wrong format: a text file the size of 4 banks (e.g. a Verilog ROM dump) */
    {
        static char txt[4 * 2048 + 1];
        memset(txt, 'x', sizeof txt - 1);
        for (size_t i = 80; i < sizeof txt - 1; i += 81)
            txt[i] = '\n';
        assert_int_equal(agc_rope_parse((const uint8_t *)txt, 4 * 2048, "r.v", fixed, parity, &info, &e), -1);
        assert_non_null(strstr(e.msg, "r.v: not a rope image"));
    }
    /* .hex with a bad record checksum, line 2 */
    assert_int_equal(parse_text(":020000040000FA\n:10000000000000000000000000000000000000000F\n", &e), -1);
    assert_non_null(strstr(e.msg, "t.hex:2:"));
    assert_non_null(strstr(e.msg, "checksum"));
    /* .hex without an end record */
    assert_int_equal(parse_text(":020000040000FA\n", &e), -1);
    assert_non_null(strstr(e.msg, "truncated"));
    /* .hex ending in the middle of a bank */
    assert_int_equal(parse_text(":1000000000000000000000000000000000000000F0\n:00000001FF\n", &e), -1);
    assert_non_null(strstr(e.msg, "inside bank"));
    /* .hex past bank 043 */
    assert_int_equal(parse_text(":020000040002F8\n:022000000000DE\n:00000001FF\n", &e), -1);
    assert_non_null(strstr(e.msg, "oversize"));
    /* garbage line in a .hex */
    assert_int_equal(parse_text(":020000040000FA\nhello\n", &e), -1);
    assert_non_null(strstr(e.msg, "t.hex:2:"));
    /* missing file */
    assert_int_equal(agc_rope_load(&cpu, "/nonexistent/x.bin", &info, &e), -1);
    assert_non_null(strstr(e.msg, "/nonexistent/x.bin"));
    /* bad bank count for the writer */
    assert_int_equal(agc_rope_write_bin(fixed, 40, "/tmp/x.bin", &e), -1);
}

/* A deterministic mutation smoke test (fixed seed): a few hundred edits of a
 * 4-bank .hex and .bin (bit flips, inserted and deleted bytes, truncation)
 * either load or are refused with a message naming the file; never a crash
 * (run under ASan+UBSan in CI). The fuzzing behind it found no bug here. */
static void test_mutation_smoke(void **s)
{
    (void)s;
    size_t cap = 4 * 2048 / 16 * 50 + 200;
    char *good = malloc(cap), *t = malloc(cap + 64);
    size_t n = 0;
    for (unsigned addr = 0; addr < 4 * 2048; addr += 16) {
        unsigned sum = 16 + (addr >> 8) + (addr & 0xff);
        n += (size_t)sprintf(good + n, ":10%04X00", addr);
        for (int i = 0; i < 16; i++) {
            unsigned b = (addr + (unsigned)i) * 37u & 0xffu;
            n += (size_t)sprintf(good + n, "%02X", b);
            sum += b;
        }
        n += (size_t)sprintf(good + n, "%02X\r\n", (0x100 - (sum & 0xff)) & 0xff);
    }
    n += (size_t)sprintf(good + n, ":00000001FF\n");
    agdb_err e;
    agc_rope_info info;
    assert_int_equal(agc_rope_parse((uint8_t *)good, n, "x.hex", fixed, parity, &info, &e), 0);
    uint64_t r = 0x2bad5eed;
    for (int k = 0; k < 300; k++) {
        memcpy(t, good, n);
        size_t len = n;
        for (int m = 0; m < 2; m++) {
            r ^= r << 13;
            r ^= r >> 7;
            r ^= r << 17;
            size_t at = (size_t)(r % len);
            switch ((r >> 40) % 4) {
            case 0: t[at] ^= (char)(1u << ((r >> 20) % 8)); break;
            case 1: memmove(t + at + 1, t + at, len - at); t[at] = (char)(r >> 24); len++; break;
            case 2: memmove(t + at, t + at + 1, len - at - 1); len--; break;
            default: len = at; break;
            }
        }
        memset(&e, 0, sizeof e);
        int rc = agc_rope_parse((uint8_t *)t, len, "x.hex", fixed, parity, &info, &e);
        if (rc != 0 && (rc != -1 || strncmp(e.msg, "x.hex", 5) != 0))
            fail_msg("case %d: rc %d, message '%s'", k, rc, e.msg);
    }
    free(good);
    free(t);
    /* .bin: only the size can be wrong; every size near the bank boundaries */
    static uint8_t bin[5 * 2048 + 2];
    for (size_t i = 0; i < sizeof bin; i++)
        bin[i] = (uint8_t)(i * 151u); /* binary: zero and high bytes, not text */
    int loaded = 0;
    for (size_t b = 0; b <= 5; b++)
        for (size_t len = b * 2048 < 2 ? 0 : b * 2048 - 2; len <= b * 2048 + 2; len++) {
            memset(&e, 0, sizeof e);
            int rc = agc_rope_parse(bin, len, "y.bin", fixed, parity, &info, &e);
            bool whole = len && len % 2048 == 0 && len >= 4 * 2048;
            loaded += rc == 0;
            if (rc != (whole ? 0 : -1) || (rc && strncmp(e.msg, "y.bin", 5) != 0))
                fail_msg("%zu bytes: rc %d, message '%s'", len, rc, e.msg);
        }
    assert_int_equal(loaded, 2); /* 4 and 5 banks */
}

static void test_hex_word_layout(void **s)
{
    (void)s;
    /* One bank's worth (4 banks minimum is not required for .hex): word 0 =
     * 0x7F8B: bit 16 = 0 (sign), bit 15 = 1 (parity), bits 14-1 = 037613:
     * the data word is 037613 (CA 7613), odd parity correct. Build 4 banks of
     * records, all other words zero. */
    size_t cap = 4 * 2048 / 16 * 50 + 100;
    char *t = malloc(cap);
    size_t n = 0;
    for (unsigned addr = 0; addr < 4 * 2048; addr += 16) {
        unsigned char rec[16] = { 0 };
        if (addr == 0) { rec[0] = 0x7F; rec[1] = 0x8B; }
        unsigned sum = 16 + (addr >> 8) + (addr & 0xff);
        n += (size_t)sprintf(t + n, ":10%04X00", addr);
        for (int i = 0; i < 16; i++) { n += (size_t)sprintf(t + n, "%02X", rec[i]); sum += rec[i]; }
        n += (size_t)sprintf(t + n, "%02X\n", (0x100 - (sum & 0xff)) & 0xff);
    }
    n += (size_t)sprintf(t + n, ":00000001FF\n");
    agdb_err e;
    agc_rope_info info;
    int rc = agc_rope_parse((uint8_t *)t, n, "x.hex", fixed, parity, &info, &e);
    free(t);
    assert_int_equal(rc, 0);
    assert_int_equal(info.banks, 4);
    assert_int_equal(fixed[0], 037613);
    assert_int_equal(parity[0], 1);
    assert_int_equal(info.parity_errors, 0);
}

static void test_reference_hex_if_present(void **s)
{
    (void)s;
    const char *refs = getenv("AGDB_REFS");
    char path[4096];
    snprintf(path, sizeof path, "%s/roms/Luminary099.hex", refs ? refs : "refs");
    if (access(path, R_OK) != 0)
        skip();
    agdb_err e;
    agc_rope_info info;
    assert_int_equal(agc_rope_load(&cpu, path, &info, &e), 0);
    /* A flight rope: every programmed bank sums to +-bank, parity all good. */
    assert_int_equal(info.banks, 36);
    assert_int_equal(info.n_bad_checksum, 0);
    assert_int_equal(info.parity_errors, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bank_sum_by_hand),
        cmocka_unit_test(test_bin_roundtrip),
        cmocka_unit_test(test_bad_checksum_warning),
        cmocka_unit_test(test_bad_inputs),
        cmocka_unit_test(test_mutation_smoke),
        cmocka_unit_test(test_hex_word_layout),
        cmocka_unit_test(test_reference_hex_if_present),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
