/*
 * tests/snap/test_snap_cpu.c - snapshots on the real cpu, with the hand-assembled
 * program of agc_program.h (timers, counter cycles, interrupts, a subroutine):
 * continuation through files and memory, reverse-stepi/step/continue/finish,
 * goto, diff, run-diff with a known injected difference.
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
#include "agc_program.h"

static char tmpdir[256];

/* The test's hooks: a breakpoint table (by physical address) and a hit log. */
typedef struct hooks {
    uint32_t bp[4];
    unsigned n_bp;
    agdb_pos hits[4096];
    unsigned n_hits;
    bool log;
    agdb_sim *sim;
} hooks;

static bool on_special(void *ctx, enum agc_access kind, uint32_t where, agc_mct when)
{
    hooks *h = ctx;
    for (unsigned i = 0; i < h->n_bp; i++)
        if (kind == AGC_ACC_EXEC && where == h->bp[i]) {
            if (h->log && h->n_hits < 4096)
                h->hits[h->n_hits++] = agdb_pos_of(h->sim);
            return true;
        }
    return false;
}

static agdb_sim *new_sim(hooks *h)
{
    agdb_sim *s = calloc(1, sizeof *s);
    prg_load(&s->cpu);
    if (h) {
        memset(h, 0, sizeof *h);
        h->sim = s;
        s->cpu.io.ctx = h;
        s->cpu.io.special = on_special;
    }
    agc_cpu_power_on(&s->cpu);
    s->seed = 42;
    return s;
}

static void set_bp(agdb_sim *s, hooks *h, unsigned addr)
{
    h->bp[h->n_bp++] = prg_phys(addr);
    agc_cpu_set_flags(&s->cpu, prg_phys(addr), AGC_F_EXEC, true);
}

static void step_n(agdb_sim *s, agdb_ring *ring, uint64_t n)
{
    for (uint64_t i = 0; i < n; i++) {
        agc_cpu_step(&s->cpu);
        if (ring)
            agdb_ring_maybe_capture(ring, s);
    }
}

#define T_END 170667u /* 2 s of AGC time */

static void test_program_runs(void **state)
{
    agdb_sim *s = new_sim(NULL);
    assert_int_equal(agc_cpu_run(&s->cpu, T_END), AGC_STOP_TIME);
    /* 100 Hz TIME3 from 037770 overflows every 8 ticks: ~25 interrupts in 2 s */
    assert_in_range(s->cpu.erasable[PRG_RUPTS], 20, 26);
    assert_true(s->cpu.erasable[PRG_LOOPS] > 1000);
    assert_true(s->cpu.erasable[PRG_CALLS] > 1000);
    assert_int_equal(s->cpu.restarts, 0);
    free(s);
}

/* run T  ==  run T/2, save, load into a fresh sim, run to T */
static void test_continuation(void **state)
{
    agdb_sim *ref = new_sim(NULL);
    agc_cpu_run(&ref->cpu, T_END);
    uint64_t want = agdb_snap_state_hash(ref);

    for (unsigned mode = 0; mode < 3; mode++) {
        agdb_sim *a = new_sim(NULL);
        agc_cpu_run(&a->cpu, T_END / 2 + 17);
        agdb_sim *b = calloc(1, sizeof *b); /* fresh: no rope, nothing */
        agdb_err e;
        char path[400];
        snprintf(path, sizeof path, "%s/cont%u.snap", tmpdir, mode);
        if (mode == 0) {
            assert_int_equal(agdb_snap_save(a, NULL, path, &e), 0);
            assert_int_equal(agdb_snap_load(b, NULL, path, &e), 0);
        } else if (mode == 1) {
            assert_int_equal(agdb_snap_save_flags(a, NULL, AGDB_SNAP_UNCOMPRESSED, path, &e), 0);
            assert_int_equal(agdb_snap_load(b, NULL, path, &e), 0);
        } else {
            agdb_snap_buf buf;
            assert_int_equal(agdb_snap_capture(a, NULL, 0, &buf, &e), 0);
            assert_int_equal(agdb_snap_restore(b, NULL, buf.data, buf.size, &e), 0);
            agdb_snap_buf_free(&buf);
        }
        assert_int_equal(agdb_snap_state_hash(a), agdb_snap_state_hash(b));
        agc_cpu_run(&b->cpu, T_END);
        assert_int_equal(agdb_snap_state_hash(b), want);
        free(a);
        free(b);
    }
    free(ref);
}

static agdb_ring *small_ring(void)
{
    agdb_ring_config cfg = { 5000, 0, 8 };
    agdb_err e;
    agdb_ring *r = agdb_ring_new(&cfg, &e);
    assert_non_null(r);
    return r;
}

static void test_reverse_stepi(void **state)
{
    agdb_sim *s = new_sim(NULL);
    agdb_ring *ring = small_ring();
    agdb_ring_run(ring, s, T_END / 2);
    step_n(s, ring, 3);
    agdb_pos p = agdb_pos_of(s);
    uint64_t hp = agdb_snap_state_hash(s);
    agdb_err e;
    agdb_reverse_result res;
    /* short, across several ring entries, and back-to-back */
    uint64_t ns[] = { 1, 7, 1000, 6000 };
    for (size_t i = 0; i < 4; i++) {
        step_n(s, ring, ns[i]);
        assert_int_equal(s->cpu.instructions, p.instructions + ns[i]);
        assert_int_equal(agdb_reverse_stepi(s, ring, ns[i], &res, &e), 0);
        assert_int_equal(res.stop, AGDB_REV_DONE);
        assert_int_equal(s->cpu.instructions, p.instructions);
        assert_int_equal(s->cpu.mct, p.mct);
        assert_int_equal(agdb_snap_state_hash(s), hp);
    }
    /* reverse-step with no symbols is one instruction back */
    step_n(s, ring, 1);
    assert_int_equal(agdb_reverse_step(s, ring, NULL, &res, &e), 0);
    assert_int_equal(agdb_snap_state_hash(s), hp);

    /* goto an exact position reached by run() (counter cycles after the instruction) */
    agdb_ring_run(ring, s, s->cpu.mct + 30000);
    agdb_pos q = agdb_pos_of(s);
    uint64_t hq = agdb_snap_state_hash(s);
    agdb_ring_run(ring, s, s->cpu.mct + 30000);
    assert_int_equal(agdb_goto_pos(s, ring, q, &res, &e), 0);
    assert_int_equal(agdb_snap_state_hash(s), hq);
    /* goto MCT backwards and forwards */
    assert_int_equal(agdb_goto_mct(s, ring, p.mct, &res, &e), 0);
    assert_true(s->cpu.mct >= p.mct && s->cpu.mct < p.mct + 16);
    assert_int_equal(agdb_goto_mct(s, ring, q.mct, &res, &e), 0);
    assert_int_equal(s->cpu.mct, q.mct);
    assert_int_equal(agdb_goto_instruction(s, ring, p.instructions, &res, &e), 0);
    assert_int_equal(agdb_snap_state_hash(s), hp);

    /* before the history: refused, sim unchanged */
    uint64_t h = agdb_snap_state_hash(s);
    agdb_ring_config cfg = agdb_ring_get_config(ring);
    assert_int_equal(cfg.interval, 5000);
    assert_int_equal(agdb_reverse_stepi(s, ring, s->cpu.instructions + 1, &res, &e), -1);
    assert_non_null(strstr(e.msg, "only"));
    agdb_ring *empty = small_ring();
    assert_int_equal(agdb_reverse_stepi(s, empty, 1, &res, &e), -1);
    assert_non_null(strstr(e.msg, "no history"));
    assert_int_equal(agdb_snap_state_hash(s), h);
    agdb_ring_free(empty);

    /* a user change: capture it, and replays after it include it */
    uint64_t x = s->cpu.instructions;
    s->cpu.erasable[0700] = 012345; /* the program never touches it */
    assert_int_equal(agdb_ring_capture(ring, s, &e), 0);
    step_n(s, ring, 100);
    assert_int_equal(agdb_reverse_stepi(s, ring, 50, &res, &e), 0);
    assert_int_equal(s->cpu.erasable[0700], 012345);
    assert_int_equal(agdb_goto_instruction(s, ring, x - 10, &res, &e), 0);
    assert_int_equal(s->cpu.erasable[0700], 0); /* before the change */

    char *txt = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&txt, &len);
    agdb_ring_describe(ring, s, f);
    fclose(f);
    assert_non_null(strstr(txt, "history:"));
    assert_non_null(strstr(txt, "state hash"));
    free(txt);
    agdb_ring_free(ring);
    free(s);
}

static void test_reverse_continue(void **state)
{
    hooks h;
    agdb_sim *s = new_sim(&h);
    agdb_ring *ring = small_ring();
    set_bp(s, &h, PRG_T3_INCR);
    h.log = true;
    /* the rewound part of the state at each forward stop */
    static uint64_t stop_hash[4096];
    unsigned n_stops = 0;
    while (s->cpu.mct < T_END / 2)
        if (agdb_ring_run(ring, s, T_END / 2) == AGC_STOP_SPECIAL && n_stops < 4096)
            stop_hash[n_stops++] = agdb_snap_dynamic_hash(s); /* stops at each T3RUPT: go on */
    unsigned n = h.n_hits;
    assert_int_equal(n_stops, n);
    assert_in_range(n, 10, 14);
    step_n(s, ring, 50);
    h.log = false;
    agdb_err e;
    agdb_reverse_result res;
    uint64_t rupts = s->cpu.erasable[PRG_RUPTS];
    for (unsigned k = 0; k < 3; k++) {
        assert_int_equal(agdb_reverse_continue(s, ring, &res, &e), 0);
        assert_int_equal(res.stop, AGDB_REV_HIT);
        agdb_pos want = h.hits[n - 1 - k];
        assert_int_equal(s->cpu.instructions, want.instructions);
        assert_int_equal(s->cpu.mct, want.mct);
        uint32_t phys;
        assert_true(agc_cpu_resolve(&s->cpu, s->cpu.z, &phys));
        assert_int_equal(phys, prg_phys(PRG_T3_INCR));
        /* about to count this interrupt: the count is one less each time back */
        assert_int_equal(s->cpu.erasable[PRG_RUPTS], rupts - 1 - k);
        /* and the state is the one the forward run stopped in (also the cpu's
         * "pass this breakpoint once" mark, so that continuing goes on) */
        assert_true(s->cpu.exec_skip);
        assert_true(agdb_snap_dynamic_hash(s) == stop_hash[n - 1 - k]);
    }
    /* the breakpoint survives rewinding (flags are not history) */
    assert_true(s->cpu.flags[prg_phys(PRG_T3_INCR)] & AGC_F_EXEC);
    /* with no breakpoint left, reverse-continue runs to the start of history */
    agc_cpu_set_flags(&s->cpu, prg_phys(PRG_T3_INCR), AGC_F_EXEC, false);
    h.n_bp = 0;
    agdb_ring_stats st;
    agdb_ring_stats_get(ring, &st);
    assert_int_equal(agdb_reverse_continue(s, ring, &res, &e), 0);
    assert_int_equal(res.stop, AGDB_REV_HISTORY_START);
    assert_int_equal(s->cpu.instructions, st.oldest.instructions);
    agdb_ring_free(ring);
    free(s);
}

/* A stop in the last 16 instructions before the start point: the replay takes
 * those one at a time, and a plain step passes over an EXEC stop at the word it
 * starts at, so this stop used to be skipped (reverse-continue went to the one
 * before, or to the start of history). The breakpoint is in the main loop (a
 * pass is 9 instructions), so the latest stop is always within 16. */
static void test_reverse_continue_near(void **state)
{
    hooks h;
    agdb_sim *s = new_sim(&h);
    agdb_ring *ring = small_ring();
    agdb_ring_run(ring, s, T_END / 4);
    set_bp(s, &h, 04104);
    h.log = true;
    agc_mct end = s->cpu.mct + 400;
    while (s->cpu.mct < end)
        agdb_ring_run(ring, s, end);
    /* to the next stop (a pass is ~20 MCT), then 2 instructions on: the stop
     * is well inside the replay's last 16 instructions */
    assert_int_equal(agdb_ring_run(ring, s, end + 1000), AGC_STOP_SPECIAL);
    step_n(s, ring, 2);
    h.log = false;
    agdb_pos start = agdb_pos_of(s);
    unsigned n = h.n_hits;
    assert_true(n >= 3);
    while (n && !(h.hits[n - 1].instructions < start.instructions))
        n--;
    assert_true(n >= 2);
    assert_int_equal(start.instructions - h.hits[n - 1].instructions, 2);
    agdb_err e;
    agdb_reverse_result res;
    for (unsigned k = 0; k < 2; k++) {
        assert_int_equal(agdb_reverse_continue(s, ring, &res, &e), 0);
        assert_int_equal(res.stop, AGDB_REV_HIT);
        assert_int_equal(res.pos.instructions, h.hits[n - 1 - k].instructions);
        assert_int_equal(s->cpu.instructions, h.hits[n - 1 - k].instructions);
        assert_int_equal(s->cpu.mct, h.hits[n - 1 - k].mct);
        uint32_t phys;
        assert_true(agc_cpu_resolve(&s->cpu, s->cpu.z, &phys));
        assert_int_equal(phys, prg_phys(04104));
    }
    agdb_ring_free(ring);
    free(s);
}

static void test_reverse_finish(void **state)
{
    agdb_sim *s = new_sim(NULL);
    agdb_ring *ring = small_ring();
    agdb_ring_run(ring, s, 20000);
    uint32_t phys;
    do { /* into the subroutine, past its first instruction */
        step_n(s, ring, 1);
        assert_true(agc_cpu_resolve(&s->cpu, s->cpu.z, &phys));
    } while (phys != prg_phys(PRG_SUB + 1));
    uint64_t calls = s->cpu.erasable[PRG_CALLS];
    uint64_t n = s->cpu.instructions;
    agdb_err e;
    agdb_reverse_result res;
    assert_int_equal(agdb_reverse_finish(s, ring, &res, &e), 0);
    assert_true(agc_cpu_resolve(&s->cpu, s->cpu.z, &phys));
    assert_int_equal(phys, prg_phys(PRG_CALL));    /* at the TC SUB */
    assert_true(s->cpu.instructions <= n - 2);
    assert_int_equal(s->cpu.erasable[PRG_CALLS], calls - 1);
    agdb_ring_free(ring);
    free(s);
}

static char *diff_text(const agdb_sim *a, const agdb_sim *b, size_t *count)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    *count = agdb_snap_diff(a, b, NULL, f, NULL);
    fclose(f);
    return buf;
}

static void test_diff(void **state)
{
    agdb_sim *a = new_sim(NULL);
    agc_cpu_run(&a->cpu, 30000);
    agdb_sim *b = malloc(sizeof *b);
    memcpy(b, a, sizeof *b);
    size_t n;
    char *t = diff_text(a, b, &n);
    assert_int_equal(n, 0);
    assert_non_null(strstr(t, "identical"));
    free(t);
    b->cpu.erasable[agc_phys_erasable(5, 017)] = 012345;
    b->cpu.channels[011] ^= 2;
    b->cpu.a ^= 1;
    agdb_diff_stats st;
    FILE *f = fopen("/dev/null", "w");
    agdb_snap_diff(a, b, NULL, f, &st);
    fclose(f);
    assert_int_equal(st.erasable, 1);
    assert_int_equal(st.channels, 1);
    assert_int_equal(st.registers, 1);
    t = diff_text(a, b, &n);
    assert_int_equal(n, 3);
    assert_non_null(strstr(t, "E5,1417")); /* bank 5 offset 017 at S-address 1400+17 */
    assert_non_null(strstr(t, "-> 12345"));
    assert_non_null(strstr(t, "ch011"));
    /* registers come first */
    assert_true(strstr(t, "registers") < strstr(t, "erasable"));
    free(t);
    free(a);
    free(b);
}

static void test_run_diff(void **state)
{
    /* Expected from the program: the first time the T3RUPT handler's CA RELOAD
     * executes, the patched constant lands in A. Find that instruction by
     * stepping sim a alone. */
    agdb_sim *probe = new_sim(NULL);
    uint64_t expect = 0;
    for (;;) {
        uint32_t phys;
        assert_true(agc_cpu_resolve(&probe->cpu, probe->cpu.z, &phys));
        bool at_ca = phys == prg_phys(PRG_T3_CA) && probe->cpu.instructions > 10;
        agc_cpu_step(&probe->cpu);
        if (at_ca) {
            expect = probe->cpu.instructions;
            break;
        }
    }
    free(probe);

    agdb_sim *a = new_sim(NULL), *b = new_sim(NULL);
    /* the main loop's start-up reads the constant too: patch b after it */
    for (int i = 0; i < 6; i++) {
        agc_cpu_step(&a->cpu);
        agc_cpu_step(&b->cpu);
    }
    prg_put(&b->cpu, PRG_RELOAD, 037771); /* the patched rope word */
    agdb_run_diff_result res;
    agdb_err e;
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    assert_int_equal(agdb_run_diff(a, b, NULL, 200000, 4096, AGDB_RUN_DIFF_ALL, NULL, f, &res, &e), 0);
    fclose(f);
    assert_true(res.differ);
    assert_int_equal(res.instruction, expect);
    assert_int_equal(a->cpu.instructions, expect);
    assert_int_equal(a->cpu.a, 037770);
    assert_int_equal(b->cpu.a, 037771);
    assert_non_null(strstr(buf, "first differ after instruction"));
    assert_true(res.reruns > 3);
    /* the instruction that made the difference, in both runs: CA RELOAD */
    assert_true(res.have_insn);
    assert_int_equal(res.insn_a, prg_phys(PRG_T3_CA));
    assert_int_equal(res.insn_b, prg_phys(PRG_T3_CA));
    free(buf);

    /* an erasable word patched at the start differs at once, named in the diff */
    agdb_sim *c = new_sim(NULL), *d = new_sim(NULL);
    d->cpu.erasable[0777] = 7;
    f = fopen("/dev/null", "w");
    assert_int_equal(agdb_run_diff(c, d, NULL, 1000, 0, AGDB_RUN_DIFF_ALL, NULL, f, &res, &e), 0);
    fclose(f);
    assert_true(res.differ);
    assert_int_equal(res.instruction, 0);
    assert_false(res.have_insn);
    /* identical runs: no difference */
    agdb_sim *x = new_sim(NULL), *y = new_sim(NULL);
    assert_int_equal(agdb_run_diff(x, y, NULL, 20000, 0, AGDB_RUN_DIFF_ALL, NULL, NULL, &res, &e), 0);
    assert_false(res.differ);
    free(a);
    free(b);
    free(c);
    free(d);
    free(x);
    free(y);
}

static int setup(void **state)
{
    snprintf(tmpdir, sizeof tmpdir, "/tmp/agdb-snapcpu-XXXXXX");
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
        cmocka_unit_test(test_program_runs),
        cmocka_unit_test(test_continuation),
        cmocka_unit_test(test_reverse_stepi),
        cmocka_unit_test(test_reverse_continue),
        cmocka_unit_test(test_reverse_continue_near),
        cmocka_unit_test(test_reverse_finish),
        cmocka_unit_test(test_diff),
        cmocka_unit_test(test_run_diff),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
