/* downlink.c - downlink list definitions and decoding (see agdb/downlink.h). */
#include "agdb/downlink.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "agdb/config.h"

static const char *const type_names[] = {"int", "uint", "octal", "cdu", "dp", "clock",
                                         "fraction", NULL};

/* Words a field spans. */
static unsigned width(enum agdb_dl_type t) { return t == AGDB_DL_DP || t == AGDB_DL_CLOCK ? 2 : 1; }

int agdb_downlink_load(agdb_downlink_def *d, const char *path, agdb_err *e)
{
    memset(d, 0, sizeof *d);
    d->time_field = -1;
    agdb_cfg *cfg;
    if (agdb_cfg_load(&cfg, path, e) < 0)
        return -1;
    int rc = -1;
    agdb_cfg_node *dl = agdb_cfg_need(agdb_cfg_root(cfg), "downlink", e);
    if (!dl || agdb_cfg_expect_map(dl, e) < 0)
        goto out;
    if (agdb_cfg_string(dl, "name", d->name, sizeof d->name, e) < 0)
        goto out;
    long words;
    if (agdb_cfg_int(dl, "words", 2, AGDB_DL_MAX_WORDS, &words, e) < 0)
        goto out;
    if (words % 2) {
        agdb_cfg_fail(e, agdb_cfg_find(dl, "words"), "words must be even (pairs)");
        goto out;
    }
    d->words = (unsigned)words;
    agdb_cfg_node *sync = agdb_cfg_need(dl, "sync", e);
    if (!sync)
        goto out;
    char *end;
    unsigned long sv = strtoul(sync->value ? sync->value : "", &end, 8);
    if (sync->kind != AGDB_CFG_SCALAR || *end || end == sync->value || sv > 077777) {
        agdb_cfg_fail(e, sync, "sync must be a 15-bit octal word");
        goto out;
    }
    d->sync = (uint16_t)sv;
    d->sync2 = -1;
    agdb_cfg_node *sync2 = agdb_cfg_find(dl, "sync2");
    if (sync2) {
        unsigned long s2 = strtoul(sync2->value ? sync2->value : "", &end, 8);
        if (sync2->kind != AGDB_CFG_SCALAR || *end || end == sync2->value || s2 > 077777) {
            agdb_cfg_fail(e, sync2, "sync2 must be a 15-bit octal word");
            goto out;
        }
        d->sync2 = (int)s2;
    }
    agdb_cfg_node *fl = agdb_cfg_need(dl, "fields", e);
    if (!fl || agdb_cfg_expect_seq(fl, e) < 0)
        goto out;
    if (fl->n_items > AGDB_DL_MAX_FIELDS) {
        agdb_cfg_fail(e, fl, "at most %d fields", AGDB_DL_MAX_FIELDS);
        goto out;
    }
    for (size_t i = 0; i < fl->n_items; i++) {
        agdb_cfg_node *it = fl->items[i];
        agdb_dl_field *f = &d->field[i];
        if (agdb_cfg_expect_map(it, e) < 0 ||
            agdb_cfg_string(it, "name", f->name, sizeof f->name, e) < 0 ||
            agdb_cfg_string(it, "unit", f->unit, sizeof f->unit, e) < 0)
            goto out;
        /* the name becomes a CSV header "NAME[UNIT]": characters that the reader
         * takes as structure would make a recording agdb writes and cannot read */
        size_t nl = strlen(f->name);
        if (nl == 0 || strpbrk(f->name, ",[]\"#\r\n\t") || f->name[0] == ' ' ||
            f->name[nl - 1] == ' ') {
            agdb_cfg_fail(e, agdb_cfg_find(it, "name"), "field name '%s' is empty or holds one "
                          "of , [ ] \" # or a tab, or starts or ends with a space", f->name);
            goto out;
        }
        if (!agdb_unit_to_si(f->unit, NULL, NULL)) {
            agdb_cfg_fail(e, agdb_cfg_find(it, "unit"), "unknown unit '%s'", f->unit);
            goto out;
        }
        int ti;
        if (agdb_cfg_choice(it, "type", type_names, &ti, e) < 0)
            goto out;
        f->type = (enum agdb_dl_type)(ti + 1);
        long w;
        if (agdb_cfg_int(it, "word", 0, (long)d->words - (long)width(f->type), &w, e) < 0)
            goto out;
        f->word = (unsigned)w;
        if (agdb_cfg_number_opt(it, "scale", "", 1.0, &f->scale, e) < 0)
            goto out;
        /* finite and bounded: every value of the field (|raw| < 2^28) stays finite, so the
         * recording made from it can be written and read back */
        if (!isfinite(f->scale) || fabs(f->scale) > 1e30) {
            agdb_cfg_fail(e, agdb_cfg_find(it, "scale"), "scale %g is not a finite number of "
                          "magnitude at most 1e30", f->scale);
            goto out;
        }
        for (unsigned j = 0; j < i; j++)
            if (strcmp(d->field[j].name, f->name) == 0) {
                agdb_cfg_fail(e, it, "duplicate field '%s'", f->name);
                goto out;
            }
        d->n_fields++;
    }
    char tf[AGDB_REC_NAME_MAX];
    if (agdb_cfg_string_opt(dl, "time", "", tf, sizeof tf, e) < 0)
        goto out;
    if (tf[0]) {
        for (unsigned j = 0; j < d->n_fields; j++)
            if (strcmp(d->field[j].name, tf) == 0)
                d->time_field = (int)j;
        if (d->time_field < 0 || d->field[d->time_field].type != AGDB_DL_CLOCK) {
            agdb_cfg_fail(e, agdb_cfg_find(dl, "time"), "time must name a clock field");
            goto out;
        }
    }
    if (d->n_fields - (d->time_field >= 0 ? 1u : 0u) == 0) {
        /* a recording needs a value column besides its time */
        agdb_cfg_fail(e, fl, "fields: at least one field besides the time field is needed");
        goto out;
    }
    if (agdb_cfg_check_unused(agdb_cfg_root(cfg), e) < 0)
        goto out;
    rc = 0;
out:
    agdb_cfg_free(cfg);
    return rc;
}

/* A 15-bit ones' complement word as a signed integer (-0 is 0). */
static int ones(uint16_t w)
{
    w &= 077777;
    return (w & 040000) ? -(int)(~w & 077777) : (int)w;
}

double agdb_downlink_value(const agdb_dl_field *f, const uint16_t *words)
{
    uint16_t w = words[f->word] & 077777;
    switch (f->type) {
    case AGDB_DL_INT:
        return ones(w) * f->scale;
    case AGDB_DL_UINT:
    case AGDB_DL_OCTAL:
        return w * f->scale;
    case AGDB_DL_CDU: {
        int c = (w & 040000) ? (int)w - 0100000 : (int)w; /* two's complement */
        return c * (360.0 / 32768.0) * f->scale;
    }
    case AGDB_DL_DP: {
        /* Both words carry the sign; a double-precision value is hi*2^14 + lo. */
        return ((double)ones(w) * 16384.0 + ones(words[f->word + 1])) * f->scale;
    }
    case AGDB_DL_CLOCK:
        return ((double)(w & 037777) * 16384.0 + (words[f->word + 1] & 037777)) * 0.01 * f->scale;
    case AGDB_DL_FRACTION:
        return ones(w) / 16384.0 * f->scale;
    }
    return NAN;
}

/* The quantisation step of a field in its unit. */
static double quantum(const agdb_dl_field *f)
{
    switch (f->type) {
    case AGDB_DL_CDU: return 360.0 / 32768.0 * fabs(f->scale);
    case AGDB_DL_CLOCK: return 0.01 * fabs(f->scale);
    case AGDB_DL_FRACTION: return fabs(f->scale) / 16384.0;
    default: return fabs(f->scale);
    }
}

int agdb_downlink_begin(agdb_downlink_decoder *dec, const agdb_downlink_def *def,
                        agdb_recording *rec, agdb_err *e)
{
    memset(dec, 0, sizeof *dec);
    dec->def = def;
    dec->rec = rec;
    dec->pos = -1;
    for (unsigned i = 0; i < def->n_fields; i++)
        if ((int)i != def->time_field &&
            agdb_recording_add_col(rec, def->field[i].name, def->field[i].unit,
                                   quantum(&def->field[i]), e) < 0)
            return -1;
    return 0;
}

int agdb_downlink_pair(agdb_downlink_decoder *dec, double t, uint16_t ch34, uint16_t ch35,
                       agdb_err *e)
{
    const agdb_downlink_def *d = dec->def;
    ch34 &= 077777;
    ch35 &= 077777;
    if (ch34 == d->sync && (d->sync2 < 0 || ch35 == (uint16_t)d->sync2)) {
        if (dec->pos > 0)
            dec->broken++; /* the previous list was cut short */
        dec->pos = 0;
        dec->t0 = t;
    } else if (dec->pos < 0) {
        dec->skipped++;
        return 0;
    }
    dec->buf[dec->pos++] = ch34;
    dec->buf[dec->pos++] = ch35;
    if ((unsigned)dec->pos < d->words)
        return 0;
    dec->pos = -1;
    double row[AGDB_DL_MAX_FIELDS];
    unsigned n = 0;
    for (unsigned i = 0; i < d->n_fields; i++)
        if ((int)i != d->time_field)
            row[n++] = agdb_downlink_value(&d->field[i], dec->buf);
    double rt = d->time_field >= 0 ? agdb_downlink_value(&d->field[d->time_field], dec->buf)
                                   : dec->t0;
    /* A clock that does not advance (repeated list, reset clock) cannot give a
     * row: count it as broken rather than failing the whole recording. */
    if (dec->rec->n_rows && !(rt > dec->rec->t[dec->rec->n_rows - 1])) {
        dec->broken++;
        return 0;
    }
    if (agdb_recording_add_row(dec->rec, rt, row, e) < 0)
        return -1;
    dec->lists++;
    return 0;
}
