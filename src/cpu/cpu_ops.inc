/*
 * src/cpu/cpu_ops.inc - the instruction bodies, included twice by cpu.c: as the
 * careful step's switch (OP(name) = case label, OP_END = break) and as the fast
 * loop's threaded code (OP(name) = a label in run_fast's table, OP_END = the
 * accounting, then fetch and jump to the next body). One text, two dispatches.
 *
 * In scope where included: cpu, careful (const), instr (15-bit word, INDEX
 * applied), ext, k12 = instr & 07777, k10 = instr & 01777, mct (the table's MCT
 * count; a body may change it), tc (set for a transfer of control, as the TC
 * trap counts it), took_bz, v, t. A body ends with OP_END (also to leave early);
 * `break` is only for a switch of its own. A body that leaves an INDEX addend
 * or EXTEND pending (cpu->index, cpu->extracode) ends with OP_END_FULL instead:
 * the fast loop's plain fetch takes both as absent, which every other body
 * guarantees (the fetch before it consumed them).
 *
 * Operands go through RD(k) / WR(k, v), A and Z through AREG and ZREG, never
 * cpu->a or cpu->z: the fast loop keeps A, Z, the MCT count and the
 * instruction counts in host registers (cpu.c, hot_regs). A body that calls
 * something out of line that may look at agc_cpu (a hook, fold_rupt_seen,
 * DV/MP, the channels) brackets it with HOT_OUT() / HOT_IN(), and between
 * them uses cpu->a and cpu->z. L, Q and the rest stay in agc_cpu (keeping L
 * and Q in registers too measured no faster).
 *
 * Sources and semantics: see the comments at the top of cpu.c.
 */
OP(TC)                                 /* TC K */
        if (k12 == 3)
            cpu->inhibit = false;                     /* RELINT */
        else if (k12 == 4)
            cpu->inhibit = true;                      /* INHINT */
        else if (k12 == 6) {
            cpu->extracode = true;                    /* EXTEND */
            OP_END_FULL;
        } else {
            if (k12 != AGC_Q)                         /* TC Q (RETURN) keeps Q */
                cpu->q = ZREG;
            ZREG = (uint16_t)k12;
            tc = true;
        }
        if ((k12 == 3 || k12 == 4) && cpu->took_bz)
            tc = true;   /* INHINT/RELINT after a branching BZF/BZMF: TC0 transient */
        OP_END;
OP(TC_FIXED)                   /* TC K, K in fixed memory (quarter codes 1-3) */
        /* none of the special cases above has an address this high */
        cpu->q = ZREG;
        ZREG = (uint16_t)k12;
        tc = true;
        OP_END;
OP(CCS)                                         /* CCS K */
        v = RD(k10);
        t = (v & 0100000u) ? (uint16_t)~v : v;       /* |K| (16-bit) */
        AREG = t > 1 ? (uint16_t)(t - 1) : 0;       /* diminished absolute value */
        if (k10 < 3 && agc_ovf(v))
            ZREG = (uint16_t)(ZREG + ((v & 0100000u) ? 2 : 0));
        else {
            uint16_t w = agc_oc(v);
            if (w == 0) ZREG = (uint16_t)(ZREG + 1);
            else if (w == MINUS0_15) ZREG = (uint16_t)(ZREG + 3);
            else if (w & 040000u) ZREG = (uint16_t)(ZREG + 2);
        }
        restore(cpu, k10);
        OP_END;
OP(TCF)                                 /* TCF K */
        ZREG = (uint16_t)k12;
        tc = true;
        OP_END;
OP(DAS) {                                       /* DAS K (DDOUBL = DAS A) */
        unsigned km = (k10 - 1) & 01777u;
        uint16_t lsw = agc_add16(cpu->l, RD(k10));
        uint16_t msw = agc_add16(AREG, RD(km));
        if ((lsw & 0140000u) == 0040000u)
            msw = agc_add16(msw, 1);
        else if ((lsw & 0140000u) == 0100000u)
            msw = agc_add16(msw, 0177776u);
        AREG = agc_ovf_word(msw);                   /* A: the overflow, L: +0 */
        cpu->l = 0;
        WR(k10, agc_se(agc_oc(lsw)));
        WR(km, msw);
        OP_END;
    }
OP(LXCH)                                         /* LXCH K (ZL = LXCH 7) */
        if (k10 == AGC_L)
            OP_END;
        v = RD(k10);
        WR(k10, cpu->l);
        cpu->l = agc_se(agc_oc(v));
        OP_END;
OP(INCR)                                         /* INCR K */
        v = agc_add16(RD(k10), 1);
        WR(k10, v);
        if (k10 >= 3)
            instr_counter_overflow(cpu, k10, v);
        OP_END;
OP(ADS)                                         /* ADS K */
        AREG = agc_add16(AREG, RD(k10));
        WR(k10, AREG);
        OP_END;
OP(CA)                                 /* CA K (NOOP = CA A) */
        AREG = RD(k12);
        restore(cpu, k12);
        OP_END;
OP(CS)                                 /* CS K (COM = CS A) */
        AREG = (uint16_t)~RD(k12);
        restore(cpu, k12);
        tc = true;                                    /* TC0 transient */
        OP_END;
OP(INDEX)                                         /* INDEX K / RESUME */
        if (k10 == AGC_BRUPT) {
            ZREG = (uint16_t)((cpu->erasable[AGC_ZRUPT] - 1u) & W15);
            cpu->subst = true;
            HOT_OUT();                  /* fold_rupt_seen counts instructions */
            fold_rupt_seen(cpu);        /* RESUME itself counts as outside */
            cpu->in_rupt = false;
            if (!careful)
                cpu->fast_limit = 0;                  /* the next fetch needs care */
        } else
            cpu->index = agc_oc(RD(k10));
        OP_END_FULL;
OP(DXCH) {                                       /* DXCH K (DTCF, DTCB) */
        unsigned km = (k10 - 1) & 01777u;
        v = RD(k10);
        WR(k10, cpu->l);
        cpu->l = agc_se(agc_oc(v));
        v = RD(km);
        WR(km, AREG);
        AREG = v;
        tc = true;
        OP_END;
    }
OP(TS)                                         /* TS K (OVSK, TCAA) */
        tc = true;
        if (k10 == AGC_A) {
            if (agc_ovf(AREG))
                ZREG = (uint16_t)(ZREG + 1);
        } else if (k10 == AGC_Z) {
            ZREG = AREG & W15;
            if (agc_ovf(AREG))
                AREG = agc_ovf_word(AREG);
        } else {
            WR(k10, AREG);
            if (agc_ovf(AREG)) {
                AREG = agc_ovf_word(AREG);
                ZREG = (uint16_t)(ZREG + 1);
            }
        }
        OP_END;
OP(XCH)                                         /* XCH K */
        tc = true;
        if (k10 == AGC_A)
            OP_END;
        v = RD(k10);
        WR(k10, AREG);
        AREG = v;
        OP_END;
OP(AD)                                 /* AD K (DOUBLE = AD A) */
        AREG = agc_add16(AREG, RD(k12));
        restore(cpu, k12);
        OP_END;
OP(MASK)                                 /* MASK K */
        if (k12 < 3)
            AREG &= RD(k12);
        else
            AREG = agc_se(agc_oc(AREG) & agc_oc(RD(k12)));
        OP_END;

    /* ---- extracodes ---- */
OP(IO) {                               /* I/O channel instructions */
        unsigned ch = instr & 0777u, pc = (instr >> 9) & 7u;
        bool lq = (ch == 1 || ch == 2);
        HOT_OUT();          /* the channel hooks and the scaler channels see agc_cpu */
        switch (pc) {
        case 0:                                       /* READ */
            v = chan_read(cpu, ch);
            cpu->a = lq ? v : agc_se(v);
            break;
        case 1:                                       /* WRITE */
            chan_write(cpu, ch, cpu->a);
            break;
        case 2:                                       /* RAND */
            v = chan_read(cpu, ch);
            cpu->a = lq ? (uint16_t)(cpu->a & v) : agc_se(agc_oc(cpu->a) & v);
            break;
        case 3:                                       /* WAND */
            v = chan_read(cpu, ch);
            cpu->a = lq ? (uint16_t)(cpu->a & v) : agc_se(agc_oc(cpu->a) & v);
            chan_write(cpu, ch, cpu->a);
            break;
        case 4:                                       /* ROR */
            v = chan_read(cpu, ch);
            cpu->a = lq ? (uint16_t)(cpu->a | v) : agc_se(agc_oc(cpu->a) | v);
            break;
        case 5:                                       /* WOR */
            v = chan_read(cpu, ch);
            cpu->a = lq ? (uint16_t)(cpu->a | v) : agc_se(agc_oc(cpu->a) | v);
            chan_write(cpu, ch, cpu->a);
            break;
        case 6:                                       /* RXOR */
            v = chan_read(cpu, ch);
            cpu->a = lq ? (uint16_t)(cpu->a ^ v) : agc_se(agc_oc(cpu->a) ^ v);
            break;
        default: {                                    /* EDRUPT */
            /* An interrupt entry forced by the program (machine checkout):
             * to the highest pending request's vector, else to address 0. */
            cpu->erasable[AGC_ZRUPT] = cpu->z & W15;
            cpu->erasable[AGC_BRUPT] = instr;
            fold_rupt_seen(cpu);        /* EDRUPT itself counts as inside */
            cpu->in_rupt = true;
            int r = highest_rupt(cpu);
            cpu->z = (uint16_t)(r < 0 ? 0 : 04000 + 4 * (r + 1));
            mct = 3;
            break;
        }
        }
        HOT_IN();
        OP_END;
    }
OP(DV)                                         /* DV K */
        HOT_OUT();
        agc_cpu_dv(cpu, k10);
        HOT_IN();
        OP_END;
OP(BZF)                                 /* BZF K */
        if (AREG == 0 || AREG == W16) {
            ZREG = (uint16_t)k12;
            mct = 1;
            took_bz = 1;
            if (!careful) {
                cpu->took_bz = 1;     /* the TC-trap transient rule looks at the next one */
                cpu->fast_limit = 0;
            }
        }
        OP_END;
OP(MSU) {                                       /* MSU K */
        uint32_t d;
        if (k10 < 3)
            d = (uint32_t)AREG + (uint16_t)~RD(k10) + 1u;
        else
            d = (uint32_t)agc_oc(AREG) + (~agc_oc(RD(k10)) & W15) + 1u;
        /* Two's-complement difference; a negative result (bit 15) is
         * sign-extended and made ones' complement by subtracting 1. */
        if (d & 040000u) {
            d |= 0100000u;
            d--;
        }
        AREG = (k10 == AGC_Q) ? (uint16_t)(d & W16) : agc_se((uint16_t)(d & W15));
        restore(cpu, k10);
        OP_END;
    }
OP(QXCH)                                         /* QXCH K (ZQ = QXCH 7) */
        if (k10 == AGC_Q)
            OP_END;
        v = RD(k10);
        WR(k10, cpu->q);
        cpu->q = v;
        OP_END;
OP(AUG)                                         /* AUG K */
        v = RD(k10);
        v = agc_add16(v, (v & 0100000u) ? 0177776u : 1u);
        WR(k10, v);
        if (k10 >= 3)
            instr_counter_overflow(cpu, k10, v);
        OP_END;
OP(DIM)                                         /* DIM K */
        v = RD(k10);
        if (v != 0 && v != W16) {
            v = agc_add16(v, (v & 0100000u) ? 1u : 0177776u);
            WR(k10, v);
        }
        OP_END;
OP(DCA) {                               /* DCA K */
        unsigned km = (k12 - 1) & 07777u;
        cpu->l = agc_se(agc_oc(RD(k12)));
        restore(cpu, k12);
        AREG = RD(km);
        restore(cpu, km);
        OP_END;
    }
OP(DCS) {                               /* DCS K (DCOM = DCS A) */
        unsigned km = (k12 - 1) & 07777u;
        cpu->l = agc_se(agc_oc((uint16_t)~RD(k12)));
        restore(cpu, k12);
        AREG = (uint16_t)~RD(km);
        restore(cpu, km);
        OP_END;
    }
OP(EINDEX)                                 /* INDEX K (extended) */
        cpu->index = agc_oc(RD(k12));
        cpu->extracode = true;                        /* the next one is extracode too */
        OP_END_FULL;
OP(SU)                                         /* SU K */
        AREG = agc_add16(AREG, (uint16_t)~RD(k10));
        restore(cpu, k10);
        OP_END;
OP(BZMF)                                 /* BZMF K */
        if (AREG == 0 || (AREG & 0100000u)) {
            ZREG = (uint16_t)k12;
            mct = 1;
            took_bz = 2;
            if (!careful) {
                cpu->took_bz = 2;
                cpu->fast_limit = 0;
            }
        }
        OP_END;
OP(MP)                                          /* MP K (SQUARE = MP A) */
        v = RD(k12);
        HOT_OUT();
        do_mp(cpu, v);
        HOT_IN();
        OP_END;
