/*
 * src/snap/reverse.c - reverse execution: restore the nearest earlier ring entry,
 * re-run forward deterministically to the target position.
 *
 * A position is (instructions, mct). "Right after instruction n" is where a step
 * that executed instruction n ends; run() may stop a few counter cycles later at
 * the same count, which is why exact positions carry the MCT too.
 *
 * Every operation works on the live sim but keeps a full copy: on failure the
 * copy is put back, and on success the parts the ring does not rewind (flags,
 * diag, fixed memory, hooks) are put back too, so the replay's side effects on
 * them (hit counts, a lifted EXEC flag) vanish.
 */
#include <stdlib.h>
#include <string.h>

#include "snap_internal.h"
#include "symtab_weak.h"

static int pos_cmp(agdb_pos a, agdb_pos b)
{
    if (a.instructions != b.instructions)
        return a.instructions < b.instructions ? -1 : 1;
    if (a.mct != b.mct)
        return a.mct < b.mct ? -1 : 1;
    return 0;
}

static bool pos_eq(agdb_pos a, agdb_pos b) { return pos_cmp(a, b) == 0; }

/* ---- hits seen while replaying ------------------------------------------------ */

typedef struct hit_rec {
    agdb_pos pos;
    unsigned n;
    agdb_hit h[AGDB_MAX_HITS];
    bool exec_stop;   /* a stop before a word ran (the cpu's exec_skip was set) */
} hit_rec;

typedef struct hit_list {
    hit_rec *v;
    size_t n, cap;
    bool on;
} hit_list;

/* Before a run or step of a replay that collects hits: the diag's record of
 * "the accesses that stopped the last run" starts empty, as in agdb_sim_run. */
static void hit_arm(hit_list *h, agdb_sim *sim)
{
    if (h && h->on)
        sim->diag.n_hits = 0;
}

/* A special-processing stop at the current position: keep it with the diag's
 * records of it. */
static void hit_add(hit_list *h, const agdb_sim *sim)
{
    if (!h || !h->on)
        return;
    agdb_pos p = agdb_pos_of(sim);
    unsigned nd = sim->diag.n_hits < AGDB_MAX_HITS ? sim->diag.n_hits : AGDB_MAX_HITS;
    if (h->n && pos_eq(h->v[h->n - 1].pos, p)) { /* a second stop at the same place */
        hit_rec *r = &h->v[h->n - 1];
        for (unsigned i = 0; i < nd && r->n < AGDB_MAX_HITS; i++)
            r->h[r->n++] = sim->diag.hits[i];
        r->exec_stop |= sim->cpu.exec_skip;
        return;
    }
    if (h->n == h->cap) {
        size_t nc = h->cap ? h->cap * 2 : 64;
        hit_rec *nv = realloc(h->v, nc * sizeof *nv);
        if (!nv)
            return; /* a hit lost to memory exhaustion; reverse-continue then stops earlier */
        h->v = nv;
        h->cap = nc;
    }
    hit_rec *r = &h->v[h->n++];
    memset(r, 0, sizeof *r);
    r->pos = p;
    r->n = nd;
    memcpy(r->h, sim->diag.hits, nd * sizeof r->h[0]);
    r->exec_stop = sim->cpu.exec_skip;
}


/* ---- forward replay ------------------------------------------------------------- */

static int interrupted(agdb_err *e)
{
    return agdb_fail(e, "replay interrupted (stop request, or no cpu to run)");
}

/* A run that stopped before executing anything stopped at an EXEC flag on the
 * next word: step over it (recording what that step hits) so replay moves on. */
static int pass_exec_stop(agdb_sim *sim, const agdb_runner *r, hit_list *hits, agdb_pos before,
                          agdb_err *e)
{
    hit_arm(hits, sim);
    agc_stop s = snap_step(r, sim);
    if (s == AGC_STOP_REQUEST)
        return interrupted(e);
    if (s == AGC_STOP_SPECIAL)
        hit_add(hits, sim);
    if (pos_eq(before, agdb_pos_of(sim)))
        return agdb_fail(e, "replay: no progress at instruction %llu, MCT %llu",
                         (unsigned long long)before.instructions,
                         (unsigned long long)before.mct);
    return 0;
}

static int run_to_instr(agdb_sim *sim, const agdb_runner *r, uint64_t target, hit_list *hits,
                        agdb_err *e)
{
    if (sim->cpu.instructions > target)
        return agdb_fail(e, "replay: already past instruction %llu (at %llu)",
                         (unsigned long long)target,
                         (unsigned long long)sim->cpu.instructions);
    while (sim->cpu.instructions < target) {
        uint64_t rem = target - sim->cpu.instructions;
        agdb_pos before = agdb_pos_of(sim);
        agc_stop s;
        hit_arm(hits, sim);
        /* Each instruction takes at least 1 MCT, so a run to mct + rem cannot
         * overshoot; near the target it ends a few counter cycles late, so the
         * last instructions go one at a time. A step passes over an EXEC stop at
         * the word it starts at, though, and a replay that collects stops must
         * see that one: it advances by runs to mct + 1 instead, each of which
         * does one thing (a counter cycle, an interrupt entry or one
         * instruction) or stops before a flagged word, as the forward run did. */
        if (rem > 16)
            s = snap_run(r, sim, sim->cpu.mct + rem);
        else if (hits && hits->on)
            s = snap_run(r, sim, sim->cpu.mct + 1);
        else
            s = snap_step(r, sim);
        if (s == AGC_STOP_REQUEST)
            return interrupted(e);
        if (s == AGC_STOP_SPECIAL) {
            hit_add(hits, sim);
            if (pos_eq(before, agdb_pos_of(sim)) && pass_exec_stop(sim, r, hits, before, e))
                return -1;
        }
    }
    return 0;
}

/* Runs until mct >= until without executing an instruction once there. */
static int run_to_mct(agdb_sim *sim, const agdb_runner *r, agc_mct until, hit_list *hits,
                      agdb_err *e)
{
    while (sim->cpu.mct < until) {
        agdb_pos before = agdb_pos_of(sim);
        hit_arm(hits, sim);
        agc_stop s = snap_run(r, sim, until);
        if (s == AGC_STOP_REQUEST)
            return interrupted(e);
        if (s == AGC_STOP_SPECIAL) {
            hit_add(hits, sim);
            if (pos_eq(before, agdb_pos_of(sim)) && sim->cpu.mct < until &&
                pass_exec_stop(sim, r, hits, before, e))
                return -1;
        }
    }
    return 0;
}

static int run_to_pos(agdb_sim *sim, const agdb_runner *r, agdb_pos target, hit_list *hits,
                      agdb_err *e)
{
    if (run_to_instr(sim, r, target.instructions, hits, e))
        return -1;
    if (sim->cpu.mct < target.mct && run_to_mct(sim, r, target.mct, hits, e))
        return -1;
    if (!pos_eq(agdb_pos_of(sim), target))
        return agdb_fail(e, "replay diverged: reached instruction %llu at MCT %llu, expected "
                            "MCT %llu (non-deterministic state outside the sim?)",
                         (unsigned long long)sim->cpu.instructions,
                         (unsigned long long)sim->cpu.mct, (unsigned long long)target.mct);
    return 0;
}

int agdb_run_to_instruction(agdb_sim *sim, const agdb_runner *r, uint64_t target, agdb_err *e)
{
    return run_to_instr(sim, r, target, NULL, e);
}

/* ---- operation frame: backup, then commit or roll back --------------------------- */

typedef struct op {
    agdb_sim *sim;
    agdb_ring *ring;
    agdb_sim *backup;
    agdb_pos start;
    const agdb_runner *runner;
    const hit_rec *stop_hits; /* reverse-continue: the hit stopped at */
} op;

static const agdb_runner default_runner;

static int op_begin(op *o, agdb_sim *sim, agdb_ring *ring, agdb_err *e)
{
    o->sim = sim;
    o->ring = ring;
    o->start = agdb_pos_of(sim);
    o->stop_hits = NULL;
    o->runner = ring ? snap_ring_runner(ring) : &default_runner;
    o->backup = ring ? snap_ring_backup(ring) : malloc(sizeof *o->backup);
    if (!o->backup)
        return agdb_fail(e, "reverse: out of memory");
    memcpy(o->backup, sim, sizeof *sim);
    return 0;
}

static void put_back_kept(agdb_sim *sim, const agdb_sim *from)
{
    size_t n;
    const snap_range *k = snap_kept_ranges(&n, NULL);
    for (size_t i = 0; i < n; i++)
        memcpy((uint8_t *)sim + k[i].off, (const uint8_t *)from + k[i].off, k[i].len);
}

static int op_end(op *o, int rc, agdb_reverse_result *res, enum agdb_reverse_stop stop)
{
    if (rc == 0) {
        put_back_kept(o->sim, o->backup);
        if (o->ring)
            snap_ring_drop_after(o->ring, agdb_pos_of(o->sim));
        if (o->stop_hits) {
            o->sim->diag.n_hits = o->stop_hits->n;
            memcpy(o->sim->diag.hits, o->stop_hits->h, sizeof o->sim->diag.hits);
            /* A breakpoint stop happens at the fetch, before the word runs, and
             * leaves the cpu to pass that flag once on the next run: land as
             * the forward stop did, so that the two states are the same
             * (tests/snap test_reverse_continue compares them). */
            if (o->stop_hits->exec_stop)
                o->sim->cpu.exec_skip = true;
        }
        if (res) {
            memset(res, 0, sizeof *res);
            res->stop = stop;
            res->pos = agdb_pos_of(o->sim);
            if (o->stop_hits) {
                res->n_hits = o->stop_hits->n;
                memcpy(res->hits, o->stop_hits->h, sizeof res->hits);
            }
        }
    } else {
        memcpy(o->sim, o->backup, sizeof *o->sim);
    }
    if (!o->ring)
        free(o->backup);
    return rc;
}

/* Puts the sim at ring entry i (or the live start state when i == SIZE_MAX). */
static int op_restore(op *o, size_t i, agdb_err *e)
{
    if (i == SIZE_MAX) {
        memcpy(o->sim, o->backup, sizeof *o->sim);
        return 0;
    }
    put_back_kept(o->sim, o->backup);
    return snap_ring_restore(o->ring, i, o->sim, e);
}

static int no_history(const op *o, agdb_err *e)
{
    if (!o->ring || snap_ring_count(o->ring) == 0)
        return agdb_fail(e, "no history: the rewind ring is empty (enable it with "
                            "`set rewind on`, then run)");
    agdb_pos old = snap_ring_pos(o->ring, 0);
    return agdb_fail(e, "target is before the oldest snapshot in the ring (instruction %llu, "
                        "MCT %llu)", (unsigned long long)old.instructions,
                     (unsigned long long)old.mct);
}

/* Latest ring entry i with pos < limit (strict), or SIZE_MAX. */
static size_t entry_before(const op *o, agdb_pos limit)
{
    if (!o->ring)
        return SIZE_MAX;
    for (size_t i = snap_ring_count(o->ring); i-- > 0;)
        if (pos_cmp(snap_ring_pos(o->ring, i), limit) < 0)
            return i;
    return SIZE_MAX;
}

/* ---- goto ---------------------------------------------------------------------- */

enum goto_kind { GO_POS, GO_INSTR, GO_MCT };

static bool usable(agdb_pos p, enum goto_kind k, agdb_pos t, bool oldest)
{
    switch (k) {
    case GO_POS: return pos_cmp(p, t) <= 0;
    case GO_INSTR: return p.instructions < t.instructions ||
                          (p.instructions == t.instructions && oldest);
    case GO_MCT: return p.mct <= t.mct;
    }
    return false;
}

static int go(op *o, enum goto_kind k, agdb_pos t, agdb_err *e)
{
    /* start from the latest usable of: the live state, the ring entries */
    size_t best = SIZE_MAX;
    bool live_ok = usable(o->start, k, t, false);
    if (k == GO_INSTR && o->start.instructions == t.instructions)
        return 0; /* already there */
    if (o->ring)
        for (size_t i = snap_ring_count(o->ring); i-- > 0;) {
            agdb_pos p = snap_ring_pos(o->ring, i);
            if (usable(p, k, t, i == 0)) {
                best = i;
                break;
            }
        }
    if (best != SIZE_MAX && live_ok && pos_cmp(snap_ring_pos(o->ring, best), o->start) <= 0)
        best = SIZE_MAX; /* the live state is nearer */
    else if (best == SIZE_MAX && !live_ok)
        return no_history(o, e);
    if (op_restore(o, best, e))
        return -1;
    switch (k) {
    case GO_POS: return run_to_pos(o->sim, o->runner, t, NULL, e);
    case GO_INSTR: return run_to_instr(o->sim, o->runner, t.instructions, NULL, e);
    case GO_MCT: return run_to_mct(o->sim, o->runner, t.mct, NULL, e);
    }
    return -1;
}

int agdb_goto_pos(agdb_sim *sim, agdb_ring *ring, agdb_pos target, agdb_reverse_result *res,
                  agdb_err *e)
{
    op o;
    if (op_begin(&o, sim, ring, e))
        return -1;
    return op_end(&o, go(&o, GO_POS, target, e), res, AGDB_REV_DONE);
}

int agdb_goto_mct(agdb_sim *sim, agdb_ring *ring, agc_mct target, agdb_reverse_result *res,
                  agdb_err *e)
{
    op o;
    if (op_begin(&o, sim, ring, e))
        return -1;
    agdb_pos t = { 0, target };
    int rc = (sim->cpu.mct == target) ? 0 : go(&o, GO_MCT, t, e);
    return op_end(&o, rc, res, AGDB_REV_DONE);
}

int agdb_goto_instruction(agdb_sim *sim, agdb_ring *ring, uint64_t target,
                          agdb_reverse_result *res, agdb_err *e)
{
    op o;
    if (op_begin(&o, sim, ring, e))
        return -1;
    agdb_pos t = { target, 0 };
    return op_end(&o, go(&o, GO_INSTR, t, e), res, AGDB_REV_DONE);
}

int agdb_reverse_stepi(agdb_sim *sim, agdb_ring *ring, uint64_t n, agdb_reverse_result *res,
                       agdb_err *e)
{
    if (n == 0) {
        if (res) {
            res->stop = AGDB_REV_DONE;
            res->pos = agdb_pos_of(sim);
        }
        return 0;
    }
    if (n > sim->cpu.instructions)
        return agdb_fail(e, "reverse-stepi %llu: only %llu instructions since power-on",
                         (unsigned long long)n, (unsigned long long)sim->cpu.instructions);
    op o;
    if (op_begin(&o, sim, ring, e))
        return -1;
    agdb_pos t = { sim->cpu.instructions - n, 0 };
    int rc = (!ring || snap_ring_count(ring) == 0) ? no_history(&o, e) : go(&o, GO_INSTR, t, e);
    return op_end(&o, rc, res, AGDB_REV_DONE);
}

/* ---- reverse-continue ------------------------------------------------------------ */

int agdb_reverse_continue(agdb_sim *sim, agdb_ring *ring, agdb_reverse_result *res,
                          agdb_err *e)
{
    op o;
    if (op_begin(&o, sim, ring, e))
        return -1;
    hit_list hits = { NULL, 0, 0, true };
    agdb_pos hi = o.start;
    size_t i = entry_before(&o, hi);
    int rc = 0;
    enum agdb_reverse_stop stop = AGDB_REV_HISTORY_START;
    if (i == SIZE_MAX) {
        rc = no_history(&o, e);
        goto out;
    }
    for (;;) {
        hits.n = 0;
        if ((rc = op_restore(&o, i, e)) || (rc = run_to_pos(sim, o.runner, hi, &hits, e)))
            goto out;
        size_t last = SIZE_MAX;
        for (size_t h = 0; h < hits.n; h++)
            if (pos_cmp(hits.v[h].pos, hi) < 0)
                last = h;
        if (last != SIZE_MAX) {
            agdb_pos t = hits.v[last].pos;
            hits.on = false;
            o.stop_hits = &hits.v[last];
            if (!(rc = op_restore(&o, i, e)))
                rc = run_to_pos(sim, o.runner, t, NULL, e);
            stop = AGDB_REV_HIT;
            goto out;
        }
        if (i == 0)
            break;
        hi = snap_ring_pos(ring, i);
        i--;
    }
    rc = op_restore(&o, 0, e); /* nothing earlier: the start of history */
out:
    rc = op_end(&o, rc, res, stop);
    free(hits.v);
    return rc;
}

/* ---- traced replay: reverse-step, reverse-finish ---------------------------------- */

typedef struct trace_pt {
    agdb_pos pos;
    uint64_t key;
} trace_pt;

typedef uint64_t (*key_fn)(const agdb_sim *sim, const void *ctx);

/* Steps from the current state to limit, recording (pos, key) at each boundary
 * before limit. */
static int trace_to(agdb_sim *sim, const agdb_runner *r, agdb_pos limit, key_fn key,
                    const void *ctx, trace_pt **v, size_t *n, agdb_err *e)
{
    size_t cap = 0;
    *v = NULL;
    *n = 0;
    while (pos_cmp(agdb_pos_of(sim), limit) < 0) {
        if (*n == cap) {
            cap = cap ? cap * 2 : 4096;
            trace_pt *nv = realloc(*v, cap * sizeof *nv);
            if (!nv)
                return agdb_fail(e, "reverse: out of memory tracing %zu instructions", *n);
            *v = nv;
        }
        (*v)[(*n)++] = (trace_pt){ agdb_pos_of(sim), key(sim, ctx) };
        if (sim->cpu.instructions >= limit.instructions)
            return run_to_mct(sim, r, limit.mct, NULL, e);
        agdb_pos before = agdb_pos_of(sim);
        agc_stop s = snap_step(r, sim);
        if (s == AGC_STOP_SPECIAL && pos_eq(before, agdb_pos_of(sim)))
            s = snap_step(r, sim); /* a runner's step that stopped at an EXEC point */
        if (s == AGC_STOP_REQUEST)
            return interrupted(e);
        if (pos_eq(before, agdb_pos_of(sim)))
            return agdb_fail(e, "replay: no progress at instruction %llu",
                             (unsigned long long)before.instructions);
    }
    return 0;
}

/* Walks the history backwards one ring interval at a time, handing each
 * interval's trace (oldest first) to `scan`, which returns 1 with *found set
 * when done, 0 to look further back. At the start of history, scan is called
 * with history_start set and must decide. */
typedef int (*scan_fn)(void *st, const trace_pt *v, size_t n, bool history_start,
                       agdb_pos *found);

static int traced_search(op *o, key_fn key, const void *kctx, scan_fn scan, void *st,
                         agdb_pos *found, agdb_err *e)
{
    agdb_pos hi = o->start;
    size_t i = entry_before(o, hi);
    if (i == SIZE_MAX)
        return no_history(o, e);
    for (;;) {
        trace_pt *v;
        size_t n;
        if (op_restore(o, i, e))
            return -1;
        if (trace_to(o->sim, o->runner, hi, key, kctx, &v, &n, e)) {
            free(v);
            return -1;
        }
        int r = scan(st, v, n, i == 0, found);
        free(v);
        if (r)
            return r < 0 ? agdb_fail(e, "reverse: no earlier target in the history") : 0;
        hi = snap_ring_pos(o->ring, i);
        i--;
    }
}

/* reverse-step: keys are source lines (or words); skip the current line's run,
 * then take the earliest boundary of the previous line's run. */
typedef struct step_state {
    int phase; /* 0: skipping the current line, 1: inside the previous line */
    uint64_t k0, k1;
    agdb_pos cand;
} step_state;

/* A boundary whose next word has no source line (a RETURN through Q executes
 * the word in Q; code the assembler did not list): stepped over, as gdb does. */
#define NO_LINE (UINT64_MAX - 1)

static int scan_step(void *stv, const trace_pt *v, size_t n, bool start, agdb_pos *found)
{
    step_state *s = stv;
    for (size_t j = n; j-- > 0;) {
        if (v[j].key == NO_LINE)
            continue;
        if (s->phase == 0) {
            if (v[j].key == s->k0)
                continue;
            s->phase = 1;
            s->k1 = v[j].key;
            s->cand = v[j].pos;
        } else if (v[j].key == s->k1) {
            s->cand = v[j].pos;
        } else {
            *found = s->cand;
            return 1;
        }
    }
    if (start) {
        if (s->phase == 0)
            return -1;
        *found = s->cand;
        return 1;
    }
    return 0;
}

static uint64_t line_key(const agdb_sim *sim, const void *ctx)
{
    uint32_t phys;
    if (!snap_next_phys(sim, &phys))
        return UINT64_MAX;
    if (snap_have_symtab(ctx) && ((const agdb_symtab *)ctx)->n_lines) {
        const agdb_line_entry *l = agdb_symtab_line_of(ctx, phys);
        return l ? ((uint64_t)1 << 62) | ((uint64_t)l->file << 32) | l->line : NO_LINE;
    }
    return phys;
}

int agdb_reverse_step(agdb_sim *sim, agdb_ring *ring, const struct agdb_symtab *symtab,
                      agdb_reverse_result *res, agdb_err *e)
{
    op o;
    if (op_begin(&o, sim, ring, e))
        return -1;
    step_state st = { 0, line_key(sim, symtab), 0, { 0, 0 } };
    agdb_pos t;
    int rc = traced_search(&o, line_key, symtab, scan_step, &st, &t, e);
    if (rc == 0)
        rc = go(&o, GO_POS, t, e);
    return op_end(&o, rc, res, AGDB_REV_DONE);
}

/* reverse-finish: the latest boundary whose next word is the caller's TC. */
typedef struct finish_state {
    uint32_t target;
} finish_state;

static int scan_finish(void *stv, const trace_pt *v, size_t n, bool start, agdb_pos *found)
{
    const finish_state *s = stv;
    for (size_t j = n; j-- > 0;)
        if (v[j].key == s->target) {
            *found = v[j].pos;
            return 1;
        }
    return start ? -1 : 0;
}

static uint64_t phys_key(const agdb_sim *sim, const void *ctx)
{
    uint32_t phys;
    return snap_next_phys(sim, &phys) ? phys : UINT64_MAX;
}

int agdb_reverse_finish(agdb_sim *sim, agdb_ring *ring, agdb_reverse_result *res,
                        agdb_err *e)
{
    uint16_t ret = (uint16_t)(sim->cpu.q & 07777);
    uint32_t phys;
    if (ret == 0 || !snap_resolve(sim, (uint16_t)(ret - 1), &phys))
        return agdb_fail(e, "reverse-finish: Q = %05o holds no return address",
                         (unsigned)sim->cpu.q);
    op o;
    if (op_begin(&o, sim, ring, e))
        return -1;
    finish_state st = { phys };
    agdb_pos t;
    int rc = traced_search(&o, phys_key, NULL, scan_finish, &st, &t, e);
    if (rc == 0)
        rc = go(&o, GO_POS, t, e);
    return op_end(&o, rc, res, AGDB_REV_DONE);
}
