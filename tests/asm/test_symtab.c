/*
 * test_symtab.c - agdb/symbols.h: save and load, lookups by name, nearest
 * label, line table both ways, suggestions; and one-line assembly for patches.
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

#include "agdb/asm.h"

static const char *program =
    "ZERO\t\tEQUALS\t7\n"       /* line 1: the zero register, a constant */
    "\t\tSETLOC\t100\n"
    "COUNT\t\tERASE\n"          /* line 3: erasable 0100 */
    "TWO\t\tERASE\t+1\n"        /* line 4: 0101-0102 */
    "\t\tBANK\t04\n"
    "START\t\tCA\tCOUNT\n"      /* line 6: bank 4 word 0 */
    "\t\tTS\tTWO\n"             /* line 7 */
    "\t\tTCF\tSTART\n"          /* line 8 */
    "\n"
    "HERE\t\tEQUALS\tSTART +1\n" /* line 10: an equate */
    "\t\tBANK\t05\n"
    "OTHER\t\tTC\tOTHER\n";     /* line 12 */

static agdb_asm_result *build(void)
{
    agdb_asm_result *r = malloc(sizeof *r);
    agdb_err e;
    assert_int_equal(agdb_asm_text("prog/MAIN.agc", program, NULL, r, &e), 0);
    return r;
}

#define PHYS_FIXED(b, o) (2048u + (b) * 1024u + (o))

static void check_table(const agdb_symtab *t)
{
    const agdb_symbol *s = agdb_symtab_find(t, "START");
    assert_non_null(s);
    assert_int_equal(s->kind, AGDB_SYM_FIXED);
    assert_int_equal(s->phys, PHYS_FIXED(4, 0));
    assert_int_equal(s->value, 02000);
    assert_int_equal(s->line, 6);
    assert_string_equal(t->files[s->file], "prog/MAIN.agc");
    s = agdb_symtab_find(t, "TWO");
    assert_non_null(s);
    assert_int_equal(s->kind, AGDB_SYM_ERASABLE);
    assert_int_equal(s->phys, 0101);
    s = agdb_symtab_find(t, "ZERO");
    assert_non_null(s);
    assert_int_equal(s->kind, AGDB_SYM_CONSTANT);
    assert_int_equal(s->phys, AGDB_NO_PHYS);
    assert_int_equal(s->value, 7);
    s = agdb_symtab_find(t, "HERE");
    assert_non_null(s);
    assert_int_equal(s->kind, AGDB_SYM_EQUATE);
    assert_int_equal(s->phys, PHYS_FIXED(4, 1));
    assert_null(agdb_symtab_find(t, "NOPE"));

    /* nearest: START +2 (HERE is an equate at +1, so HERE +1 is nearer) */
    uint32_t off = 99;
    s = agdb_symtab_nearest(t, PHYS_FIXED(4, 2), &off);
    assert_non_null(s);
    assert_string_equal(s->name, "HERE");
    assert_int_equal(off, 1);
    s = agdb_symtab_nearest(t, PHYS_FIXED(4, 0), &off);
    assert_string_equal(s->name, "START");
    assert_int_equal(off, 0);
    /* the same answers without the address index (a table built by hand) */
    agdb_symtab lin = *t;
    lin.by_phys = NULL;
    s = agdb_symtab_nearest(&lin, PHYS_FIXED(4, 2), &off);
    assert_string_equal(s->name, "HERE");
    assert_int_equal(off, 1);
    assert_null(agdb_symtab_nearest(&lin, PHYS_FIXED(6, 3), &off));
    assert_null(agdb_symtab_nearest(t, PHYS_FIXED(6, 3), &off));
    /* never across a bank: nothing precedes bank 5's first word but OTHER */
    s = agdb_symtab_nearest(t, PHYS_FIXED(5, 0), &off);
    assert_string_equal(s->name, "OTHER");

    /* lines */
    const agdb_line_entry *l = agdb_symtab_line_of(t, PHYS_FIXED(4, 1));
    assert_non_null(l);
    assert_int_equal(l->line, 7);
    assert_null(agdb_symtab_line_of(t, PHYS_FIXED(7, 0)));
    uint32_t phys = 0;
    assert_true(agdb_symtab_phys_of_line(t, "MAIN.agc", 8, &phys));
    assert_int_equal(phys, PHYS_FIXED(4, 2));
    /* a line without code: the next line that has some */
    assert_true(agdb_symtab_phys_of_line(t, "prog/MAIN.agc", 9, &phys));
    assert_int_equal(phys, PHYS_FIXED(5, 0));
    assert_false(agdb_symtab_phys_of_line(t, "OTHER.agc", 1, &phys));

    /* word kinds: code, erasable and unused words */
    assert_non_null(t->word_kind);
    assert_int_equal(t->word_kind[PHYS_FIXED(4, 0)], AGDB_SYM_FIXED);
    assert_int_equal(t->word_kind[0101], AGDB_SYM_ERASABLE);
    assert_int_equal(t->word_kind[PHYS_FIXED(20, 0)], 0xff);

    /* suggestions */
    const char *sug[4];
    size_t n = agdb_symtab_suggest(t, "STRAT", sug, 4);
    assert_true(n >= 1);
    assert_string_equal(sug[0], "START");
}

static void test_tables(void **state)
{
    (void)state;
    agdb_asm_result *r = build();
    check_table(&r->symtab);
    agdb_asm_result_free(r);
    free(r);
}

static void test_save_load(void **state)
{
    (void)state;
    agdb_asm_result *r = build();
    char path[] = "/tmp/agdb-sym-XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    agdb_err e;
    assert_int_equal(agdb_symtab_save(&r->symtab, path, &e), 0);
    agdb_symtab t;
    assert_int_equal(agdb_symtab_load(&t, path, &e), 0);
    assert_int_equal(t.n_syms, r->symtab.n_syms);
    assert_int_equal(t.n_lines, r->symtab.n_lines);
    check_table(&t);
    agdb_symtab_free(&t);

    /* a truncated file is refused, naming the file */
    FILE *f = fopen(path, "w");
    fputs("agdb-symbols 1\nfiles 1\nF 0 x.agc\nsymbols 1\nS A fixed F00 2048 2000 0 1\n", f);
    fclose(f);
    assert_int_equal(agdb_symtab_load(&t, path, &e), -1);
    assert_non_null(strstr(e.msg, "truncated"));
    /* and so is garbage */
    f = fopen(path, "w");
    fputs("agdb-symbols 1\nS A nokind F00 1 2 3 4\nend\n", f);
    fclose(f);
    assert_int_equal(agdb_symtab_load(&t, path, &e), -1);
    assert_non_null(strstr(e.msg, ":2: bad symbol entry"));
    /* addresses outside memory are refused, not trusted */
    f = fopen(path, "w");
    fputs("agdb-symbols 1\nF 0 x\nS A fixed F00 99999 1 0 1\nend\n", f);
    fclose(f);
    assert_int_equal(agdb_symtab_load(&t, path, &e), -1);
    assert_non_null(strstr(e.msg, "outside memory"));
    f = fopen(path, "w");
    fputs("agdb-symbols 1\nW 4294967295 2 fixed\nend\n", f);
    fclose(f);
    assert_int_equal(agdb_symtab_load(&t, path, &e), -1);
    assert_non_null(strstr(e.msg, ":2: bad word-kind entry"));
    unlink(path);
    agdb_asm_result_free(r);
    free(r);
}

/* Writes text (len bytes) to a temporary file and loads it: the rc, message in e. */
static int load_text(const char *text, size_t len, agdb_err *e)
{
    char path[] = "/tmp/agdb-sym-XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    assert_int_equal(write(fd, text, len), (ssize_t)len);
    close(fd);
    agdb_symtab t;
    memset(e, 0, sizeof *e);
    int rc = agdb_symtab_load(&t, path, e);
    if (rc == 0) {
        /* what a loaded table must survive */
        uint32_t off;
        agdb_symtab_nearest(&t, 4137, &off);
        agdb_symtab_line_of(&t, 4137);
        agdb_symtab_free(&t);
    } else {
        assert_non_null(strstr(e->msg, path)); /* every refusal names the file */
    }
    unlink(path);
    return rc;
}
#define LOAD(text, e) load_text(text, sizeof text - 1, e)

/* Regressions found by mutation fuzzing under ASan+UBSan (each input is the
 * minimal form of what the fuzzer kept). */
static void test_bad_input(void **state)
{
    (void)state;
    agdb_err e;
    /* no symbols and no lines: loaded (qsort was handed a NULL table: UB) */
    assert_int_equal(LOAD("agdb-symbols 1\nend\n", &e), 0);
    /* numbers that wrapped around: -1 as the file index, 65536 truncated to 0 */
    assert_int_equal(LOAD("agdb-symbols 1\nF 0 x\nS A fixed F00 2048 2000 -1 1\nend\n", &e), -1);
    assert_non_null(strstr(e.msg, ":3: bad symbol entry A: file field \"-1\""));
    assert_int_equal(LOAD("agdb-symbols 1\nF 0 x\nS A fixed F00 2048 2000 65536 1\nend\n", &e), -1);
    assert_non_null(strstr(e.msg, ":3: bad symbol entry A: file field"));
    assert_int_equal(LOAD("agdb-symbols 1\nF 0 x\nL 2048 65536 1\nend\n", &e), -1);
    assert_non_null(strstr(e.msg, ":3: bad line entry: file field"));
    /* trailing garbage in a number was read as the number */
    assert_int_equal(LOAD("agdb-symbols 1\nF 0 x\nS A fixed F00 20x48 2000 0 1\nend\n", &e), -1);
    assert_non_null(strstr(e.msg, "address field \"20x48\""));
    assert_int_equal(LOAD("agdb-symbols 1\nF 0 x\nS A fixed F00 2048 2q00 0 1\nend\n", &e), -1);
    assert_non_null(strstr(e.msg, "value field \"2q00\" is not an octal number"));
    /* a word-kind run past the end of memory */
    /* (memory is 2048 erasable + 36 x 1024 fixed words = 38912) */
    assert_int_equal(LOAD("agdb-symbols 1\nW 38912 1 fixed\nend\n", &e), -1);
    assert_non_null(strstr(e.msg, ":2: bad word-kind entry"));
    /* a NUL byte: the rest of the file was silently ignored */
    assert_int_equal(LOAD("agdb-symbols 1\nF 0 x\n\0S A fixed F00 2048 2000 0 1\nend\n", &e), -1);
    assert_non_null(strstr(e.msg, ":3: not a text file (NUL byte"));
    /* CRLF line ends are read as LF ones */
    assert_int_equal(LOAD("agdb-symbols 1\r\nF 0 x\r\nS A fixed F00 2048 2000 0 1\r\nend\r\n", &e), 0);
    /* and the file index of an F line must be the next one */
    assert_int_equal(LOAD("agdb-symbols 1\nF 1 x\nend\n", &e), -1);
    assert_non_null(strstr(e.msg, ":2: bad file entry"));
}

static void test_assemble_line(void **state)
{
    (void)state;
    agdb_asm_result *r = build();
    const agdb_symtab *t = &r->symtab;
    uint16_t w[2];
    agdb_err e;
    /* CA COUNT at START +2: order 3, address 0100 */
    assert_int_equal(agdb_asm_assemble_line(t, PHYS_FIXED(4, 2), false, "CA COUNT", w, 2, &e), 1);
    assert_int_equal(w[0], 030100);
    /* CA ZERO: the zero register 7 */
    assert_int_equal(agdb_asm_assemble_line(t, PHYS_FIXED(4, 2), false, "CA ZERO", w, 2, &e), 1);
    assert_int_equal(w[0], 030007);
    /* TC START +1 from bank 4: 02001 */
    assert_int_equal(agdb_asm_assemble_line(t, PHYS_FIXED(4, 2), false, "TC START +1", w, 2, &e),
                     1);
    assert_int_equal(w[0], 002001);
    /* an extracode needs the EXTEND before it */
    assert_int_equal(agdb_asm_assemble_line(t, PHYS_FIXED(4, 2), true, "DCA TWO", w, 2, &e), 1);
    assert_int_equal(w[0], 030102);
    assert_int_equal(agdb_asm_assemble_line(t, PHYS_FIXED(4, 2), false, "DCA TWO", w, 2, &e), -1);
    assert_non_null(strstr(e.msg, "EXTEND"));
    /* a label in another bank cannot be reached */
    assert_int_equal(agdb_asm_assemble_line(t, PHYS_FIXED(4, 2), false, "TC OTHER", w, 2, &e), -1);
    assert_non_null(strstr(e.msg, "bank 05"));
    /* an undefined name says so, with a suggestion */
    assert_int_equal(agdb_asm_assemble_line(t, PHYS_FIXED(4, 2), false, "CA CUONT", w, 2, &e), -1);
    assert_non_null(strstr(e.msg, "COUNT"));
    /* two-word constants */
    assert_int_equal(agdb_asm_assemble_line(t, PHYS_FIXED(4, 2), false, "2DEC .5", w, 2, &e), 2);
    assert_int_equal(w[0], 020000);
    assert_int_equal(w[1], 0);
    agdb_asm_result_free(r);
    free(r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tables),
        cmocka_unit_test(test_save_load),
        cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_assemble_line),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
