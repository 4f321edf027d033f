/*
 * test_asm_errors.c - agcasm on bad input: every error names file:line:column
 * and what is wrong, all errors of a file are reported, and nothing is
 * written when there is an error.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "agdb/asm.h"

/* Columns count bytes from 1, a tab being one column (as gcc counts). */
static agdb_asm_result *fails(const char *text)
{
    agdb_asm_result *r = malloc(sizeof *r);
    agdb_err e;
    int rc = agdb_asm_text("bad.agc", text, NULL, r, &e);
    assert_int_equal(rc, -1);
    assert_true(r->n_errors > 0);
    assert_non_null(strstr(e.msg, "bad.agc:"));
    return r;
}

/* the i-th error formatted, checked to start with file:line:col */
static void expect(agdb_asm_result *r, size_t i, const char *where, const char *what)
{
    char buf[400];
    assert_true(i < r->n_diags);
    agdb_asm_format_diag(r, i, buf, sizeof buf);
    if (strncmp(buf, where, strlen(where)) != 0 || !strstr(buf, what))
        fprintf(stderr, "got: %s\nwant: %s ... %s\n", buf, where, what);
    assert_int_equal(strncmp(buf, where, strlen(where)), 0);
    assert_non_null(strstr(buf, what));
}

static void done(agdb_asm_result *r)
{
    agdb_asm_result_free(r);
    free(r);
}

static void test_undefined_symbol(void **state)
{
    (void)state;
    agdb_asm_result *r = fails("\t\tBANK\t04\n"
                               "START\t\tTC\tSTRAT\n");
    expect(r, 0, "bad.agc:2:11: error:", "undefined symbol \"STRAT\" (did you mean \"START\"?)");
    done(r);
}

static void test_duplicate_symbol(void **state)
{
    (void)state;
    agdb_asm_result *r = fails("\t\tBANK\t04\n"
                               "X\t\tOCT\t1\n"
                               "X\t\tOCT\t2\n");
    expect(r, 0, "bad.agc:3:1: error:", "duplicate symbol \"X\" (first defined at bad.agc:2)");
    done(r);
}

static void test_operand_out_of_bank(void **state)
{
    (void)state;
    agdb_asm_result *r = fails("\t\tBANK\t05\n"
                               "FAR\t\tOCT\t0\n"
                               "\t\tBANK\t04\n"
                               "\t\tTC\tFAR\n");
    expect(r, 0, "bad.agc:4:6: error:", "bank 05, not reachable from bank 04");
    done(r);
}

static void test_ebank_mismatch(void **state)
{
    (void)state;
    /* a warning, not an error: flown programs do this with EBANK set at run time */
    agdb_asm_result *r = malloc(sizeof *r);
    agdb_err e;
    assert_int_equal(agdb_asm_text("bad.agc", "\t\tSETLOC\t1400\n"
                                              "E3W\t\tERASE\n"
                                              "\t\tSETLOC\t2000\n"
                                              "E4W\t\tERASE\n"
                                              "\t\tBANK\t04\n"
                                              "\t\tEBANK=\tE3W\n"
                                              "\t\tCA\tE4W\n"
                                              "\t\tCA\tE3W\n",
                                     NULL, r, &e),
                     0);
    assert_int_equal(r->n_warnings, 1);
    expect(r, 0, "bad.agc:7:6: warning:", "erasable bank 4 but EBANK= is 3");
    done(r);
}

static void test_adres_out_of_bank(void **state)
{
    (void)state;
    agdb_asm_result *r = fails("\t\tBANK\t05\n"
                               "FAR\t\tOCT\t0\n"
                               "\t\tBANK\t04\n"
                               "\t\tADRES\tFAR\n");
    expect(r, 0, "bad.agc:4:9: error:", "current fixed bank");
    done(r);
}

static void test_bank_overflow(void **state)
{
    (void)state;
    size_t n = 1030 * 10 + 32;
    char *text = malloc(n);
    size_t k = (size_t)snprintf(text, n, "\t\tBANK\t06\n");
    for (int i = 0; i < 1025; i++)
        k += (size_t)snprintf(text + k, n - k, "\t\tOCT\t1\n");
    agdb_asm_result *r = fails(text);
    expect(r, 0, "bad.agc:1026:3: error:", "bank 06 overflow");
    free(text);
    done(r);
}

static void test_bad_numbers(void **state)
{
    (void)state;
    agdb_asm_result *r = fails("\t\tBANK\t04\n"
                               "\t\tOCT\t18\n"
                               "\t\tDEC\t1.5\n"
                               "\t\tDEC\t.5 Q3\n"
                               "\t\tVN\t12X\n");
    expect(r, 0, "bad.agc:2:7: error:", "bad octal number \"18\"");
    expect(r, 1, "bad.agc:3:7: error:", "not below 1");
    expect(r, 2, "bad.agc:4:7: error:", "bad scale factor \"Q3\"");
    expect(r, 3, "bad.agc:5:6: error:", "decimal verb-noun");
    assert_int_equal(r->n_errors, 4); /* every error of the file, not just the first */
    done(r);
}

static void test_check_equals(void **state)
{
    (void)state;
    agdb_asm_result *r = fails("\t\tSETLOC\t100\n"
                               "V\t\tERASE\n"
                               "V\t\tCHECK=\t101\n");
    expect(r, 0, "bad.agc:3:11: error:", "CHECK= failed: V is 100, not 101");
    done(r);
}

static void test_unknown_opcode(void **state)
{
    (void)state;
    agdb_asm_result *r = fails("\t\tBANK\t04\n"
                               "\t\tTCX\tA\n"
                               "\t\tEXTEND\n"
                               "\t\tCA\t0\n"
                               "\t\tMP\t0\n");
    expect(r, 0, "bad.agc:2:3: error:", "unknown opcode \"TCX\" (did you mean");
    expect(r, 1, "bad.agc:4:3: error:", "follows EXTEND");
    expect(r, 2, "bad.agc:5:3: error:", "EXTEND is missing");
    done(r);
}

static void test_operand_kind(void **state)
{
    (void)state;
    agdb_asm_result *r = fails("\t\tSETLOC\t100\n"
                               "V\t\tERASE\n"
                               "\t\tBANK\t04\n"
                               "K\t\tOCT\t1\n"
                               "\t\tTS\tK\n"       /* TS needs erasable */
                               "\t\tCAF\tV\n"      /* CAF needs fixed */
                               "\t\tTCF\tV\n");    /* TCF needs fixed */
    expect(r, 0, "bad.agc:5:6: error:", "erasable");
    expect(r, 1, "bad.agc:6:7: error:", "fixed memory");
    expect(r, 2, "bad.agc:7:7: error:", "fixed memory");
    done(r);
}

static char tmpdir[256];

static void write_file(const char *name, const char *text)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", tmpdir, name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static void test_includes(void **state)
{
    (void)state;
    snprintf(tmpdir, sizeof tmpdir, "/tmp/agcasm-test-XXXXXX");
    assert_non_null(mkdtemp(tmpdir));
    write_file("MAIN.agc", "# main\n$A.agc\n$MISSING.agc\n");
    write_file("A.agc", "\t\tBANK\t04\n$B.agc\n");
    write_file("B.agc", "\t\tOCT\t1\n$A.agc\n");
    char path[512];
    snprintf(path, sizeof path, "%s/MAIN.agc", tmpdir);
    agdb_asm_result *r = malloc(sizeof *r);
    agdb_err e;
    assert_int_equal(agdb_asm_file(path, NULL, r, &e), -1);
    char want[600];
    snprintf(want, sizeof want, "%s/B.agc:2:1: error:", tmpdir);
    expect(r, 0, want, "include cycle");
    snprintf(want, sizeof want, "%s/MAIN.agc:3:1: error:", tmpdir);
    expect(r, 1, want, "include not found");
    done(r);

    /* the tool writes nothing when there are errors, and exits non-zero */
    const char *tool = getenv("AGCASM");
    if (tool) {
        char cmd[2000], out[600];
        snprintf(out, sizeof out, "%s/out.bin", tmpdir);
        snprintf(cmd, sizeof cmd, "'%s' -q -o '%s' -s '%s/out.sym' '%s' 2>/dev/null", tool, out,
                 tmpdir, path);
        int st = system(cmd);
        assert_int_not_equal(st, 0);
        struct stat sb;
        assert_int_not_equal(stat(out, &sb), 0);
        /* and a good program does get written */
        write_file("GOOD.agc", "\t\tBANK\t04\nX\t\tTC\tX\n");
        snprintf(cmd, sizeof cmd, "'%s' -q -o '%s' -s '%s/out.sym' '%s/GOOD.agc'", tool, out,
                 tmpdir, tmpdir);
        assert_int_equal(system(cmd), 0);
        assert_int_equal(stat(out, &sb), 0);
        assert_int_equal(sb.st_size, 36 * 1024 * 2);
        unlink(out);
        snprintf(out, sizeof out, "%s/out.sym", tmpdir);
        unlink(out);
        snprintf(out, sizeof out, "%s/GOOD.agc", tmpdir);
        unlink(out);
    }
    const char *names[] = {"MAIN.agc", "A.agc", "B.agc"};
    for (int i = 0; i < 3; i++) {
        snprintf(path, sizeof path, "%s/%s", tmpdir, names[i]);
        unlink(path);
    }
    rmdir(tmpdir);
}

/* A device named as an include ($/dev/zero) is refused at its line instead of
 * being read until memory runs out (found by the Z2 fuzzing). */
static void test_include_device(void **state)
{
    (void)state;
    agdb_asm_result *r = fails("\t\tSETLOC\t4000\n$/dev/zero\n");
    expect(r, 0, "bad.agc:2:1: error:", "cannot include /dev/zero: not a regular file");
    done(r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_undefined_symbol),
        cmocka_unit_test(test_duplicate_symbol),
        cmocka_unit_test(test_operand_out_of_bank),
        cmocka_unit_test(test_ebank_mismatch),
        cmocka_unit_test(test_adres_out_of_bank),
        cmocka_unit_test(test_bank_overflow),
        cmocka_unit_test(test_bad_numbers),
        cmocka_unit_test(test_check_equals),
        cmocka_unit_test(test_unknown_opcode),
        cmocka_unit_test(test_operand_kind),
        cmocka_unit_test(test_includes),
        cmocka_unit_test(test_include_device),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
