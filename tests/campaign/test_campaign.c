/* Tests of campaigns (agdb/campaign.h): file checks, reproducible draws with
 * the documented distributions, overlays, the local backend (resume, crash,
 * timeout) and the summary's ranking of failure correlates. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "agdb/campaign.h"
#include "agdb/config.h"

static char dir[] = "/tmp/agdb-camp-XXXXXX";

static const char *put(const char *name, const char *text)
{
    static char path[600];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
    return path;
}

static const char *SCENARIO =
    "vehicle:\n  dps:\n    thrust_full: 43245 N\n  rcs:\n    jet_fail:\n      B4U: none\n"
    "initial:\n  attitude:\n    roll: 0 deg\n";

static const char *CAMPAIGN =
    "campaign:\n  name: t\n  scenario: scen.yaml\n  runs: 40\n  seed: 1969\n  timeout: 2 s\n"
    "  metrics: [dv_error, index]\n"
    "  dispersions:\n"
    "    vehicle.dps.thrust_full: {normal: {sigma: 400 N, truncate: 3}}\n"
    "    initial.attitude.roll: {uniform: [-2 deg, 2 deg]}\n"
    "    vehicle.rcs.jet_fail.B4U: {choice: {none: 0.8, 'off': 0.2}}\n";

static void expect_load_error(const char *text, const char *needle)
{
    const char *p = put("bad.yaml", text);
    agdb_campaign c;
    agdb_err e = {{0}};
    assert_int_equal(agdb_campaign_load(&c, p, &e), -1);
    if (!strstr(e.msg, needle))
        fail_msg("'%s' lacks '%s'", e.msg, needle);
}

static void test_bad_campaigns_refused_with_line(void **state)
{
    (void)state;
    put("scen.yaml", SCENARIO);
    expect_load_error("campaign:\n  name: t\n  scenario: scen.yaml\n  runs: 4\n  seed: 1\n"
                      "  dispersions:\n    vehicle.dps.thrust_full: {normal: {sigma: -5 N}}\n",
                      "bad.yaml:7");
    expect_load_error("campaign:\n  name: t\n  scenario: scen.yaml\n  runs: 4\n  seed: 1\n"
                      "  dispersions:\n    vehicle.dps.thrust_full: {normal: {sigma: -5 N}}\n",
                      "sigma must be positive");
    expect_load_error("campaign:\n  name: t\n  scenario: scen.yaml\n  runs: 4\n  seed: 1\n"
                      "  dispersions:\n    vehicle.dps.thrust: {uniform: [1 N, 2 N]}\n",
                      "unknown parameter path 'vehicle.dps.thrust'");
    expect_load_error("campaign:\n  name: t\n  scenario: nowhere.yaml\n  runs: 4\n  seed: 1\n",
                      "scenario does not load");
    expect_load_error("campaign:\n  name: t\n  scenario: scen.yaml\n  runs: 4\n  seed: 1\n"
                      "  dispersions:\n    initial.attitude.roll: {uniform: [2 deg, 1 deg]}\n",
                      "uniform range is empty");
    expect_load_error("campaign:\n  name: t\n  scenario: scen.yaml\n  runs: 4\n  seed: 1\n"
                      "  dispersions:\n    vehicle.rcs.jet_fail.B4U: {choice: {a: 0.5, b: 0.6}}\n",
                      "probabilities sum to 1.1");
    expect_load_error("campaign:\n  name: t\n  scenario: scen.yaml\n  runs: 4\n  seed: 1\n"
                      "  dispersions:\n    initial.attitude.roll: {poisson: 3}\n",
                      "unknown distribution 'poisson'");
    expect_load_error("campaign:\n  name: t\n  scenario: scen.yaml\n  runs: 4\n  seed: 1\n"
                      "  ruins: 3\n", "ruins");
    /* Found by the Z2 fuzzing: a misspelt unit in a relative dispersion was
     * reported at the nominal's line in the scenario, not at its own. */
    expect_load_error("campaign:\n  name: t\n  scenario: scen.yaml\n  runs: 4\n  seed: 1\n"
                      "  dispersions:\n    vehicle.dps.thrust_full: {normal: {sigma: 400 Nn}}\n",
                      "bad.yaml:7: field 'campaign.dispersions.vehicle.dps.thrust_full.normal.sigma'"
                      ": unknown unit 'Nn'");
    /* a unit of another kind than the nominal's names this file's line too */
    expect_load_error("campaign:\n  name: t\n  scenario: scen.yaml\n  runs: 4\n  seed: 1\n"
                      "  dispersions:\n    vehicle.dps.thrust_full: {normal: {sigma: 400 deg}}\n",
                      "bad.yaml:7: field 'campaign.dispersions.vehicle.dps.thrust_full': the "
                      "nominal value does not fit the dispersion's unit 'deg'");
}

static void test_draws_reproducible_and_distributed(void **state)
{
    (void)state;
    put("scen.yaml", SCENARIO);
    const char *p = put("c.yaml", CAMPAIGN);
    agdb_campaign c;
    agdb_err e;
    assert_int_equal(agdb_campaign_load(&c, p, &e), 0);
    assert_int_equal(c.n_disp, 3);
    /* The relative normal is centred on the scenario's own value. */
    assert_true(c.disp[0].mean == 43245 && c.disp[0].sigma == 400);
    agdb_draw a[8], b[8];
    agdb_campaign_draw(&c, 17, a);
    agdb_campaign_draw(&c, 17, b);
    assert_memory_equal(a, b, sizeof(agdb_draw) * 3);
    /* Adding or removing a dispersion does not shift the others' draws. */
    agdb_campaign c2 = c;
    c2.disp[0] = c.disp[2];
    c2.n_disp = 1;
    agdb_draw d2[8];
    agdb_campaign_draw(&c2, 17, d2);
    assert_true(d2[0].value == a[2].value);
    /* Statistics over many runs: normal mean/sd within 4 standard errors,
     * truncation at 3 sigma, uniform inside its range with mean at the centre,
     * choice frequency within 4 standard errors of 0.2. */
    const unsigned N = 20000;
    double s = 0, s2 = 0, us = 0, maxz = 0;
    unsigned off = 0;
    for (unsigned k = 0; k < N; k++) {
        agdb_campaign_draw(&c, k, a);
        double z = (a[0].value - 43245) / 400;
        s += z;
        s2 += z * z;
        maxz = fmax(maxz, fabs(z));
        assert_true(a[1].value >= -2 && a[1].value < 2);
        us += a[1].value;
        off += strcmp(a[2].text, "off") == 0;
    }
    double mean = s / N, sd = sqrt(s2 / N - mean * mean);
    assert_true(fabs(mean) < 4 / sqrt((double)N));
    /* A normal truncated at 3 sigma has sd 0.9866 (1 - 2*3*phi(3)/(2*Phi(3)-1)). */
    assert_true(fabs(sd - 0.9866) < 0.02);
    assert_true(maxz <= 3.0);
    assert_true(fabs(us / N) < 4 * (4 / sqrt(12.0)) / sqrt((double)N));
    assert_true(fabs((double)off / N - 0.2) < 4 * sqrt(0.2 * 0.8 / N));
}

static void test_overlay_is_nested_yaml_with_units(void **state)
{
    (void)state;
    put("scen.yaml", SCENARIO);
    const char *p = put("c.yaml", CAMPAIGN);
    agdb_campaign c;
    agdb_err e;
    assert_int_equal(agdb_campaign_load(&c, p, &e), 0);
    agdb_draw d[8];
    agdb_campaign_draw(&c, 4, d);
    char op[600];
    snprintf(op, sizeof op, "%s/overlay.yaml", dir);
    FILE *f = fopen(op, "w");
    assert_int_equal(agdb_campaign_overlay(&c, d, false, f), 3);
    fclose(f);
    /* Read it back with the project's YAML loader: every value at its path. */
    agdb_cfg *cfg;
    assert_int_equal(agdb_cfg_load(&cfg, op, &e), 0);
    agdb_cfg_node *r = agdb_cfg_root(cfg);
    agdb_cfg_node *veh = agdb_cfg_find(r, "vehicle"), *dps = agdb_cfg_find(veh, "dps");
    double thrust, roll;
    assert_int_equal(agdb_cfg_number(dps, "thrust_full", "N", &thrust, &e), 0);
    assert_true(fabs(thrust - d[0].value) < 1e-9 * thrust);
    agdb_cfg_node *att = agdb_cfg_find(agdb_cfg_find(r, "initial"), "attitude");
    assert_int_equal(agdb_cfg_number(att, "roll", "deg", &roll, &e), 0);
    assert_true(fabs(roll - d[1].value) < 1e-12);
    char jf[16];
    agdb_cfg_node *jets = agdb_cfg_find(agdb_cfg_find(veh, "rcs"), "jet_fail");
    assert_int_equal(agdb_cfg_string(jets, "B4U", jf, sizeof jf, &e), 0);
    assert_string_equal(jf, d[2].text);
    agdb_cfg_free(cfg);
}

static void test_local_backend_resumes_and_records_crashes(void **state)
{
    (void)state;
    put("scen.yaml", SCENARIO);
    const char *p = put("c.yaml", CAMPAIGN);
    agdb_campaign c;
    agdb_err e;
    assert_int_equal(agdb_campaign_load(&c, p, &e), 0);
    char out[600], cfile[600];
    snprintf(out, sizeof out, "%s/out", dir);
    snprintf(cfile, sizeof cfile, "%s", p);
    const char *fake = getenv("FAKE_RUN");
    assert_non_null(fake);
    agdb_campaign_exec x = {{fake, "%c", "%k", "%o", NULL}, out, 2, NULL};
    setenv("FAKE_RUN_MISBEHAVE", "1", 1);
    assert_int_equal(agdb_campaign_run_local(&c, &x, &e), 0);
    agdb_run_result r;
    char path[4200];
    agdb_campaign_result_path(&x, 3, path, sizeof path);
    assert_int_equal(agdb_run_result_read(&c, 3, path, &r, &e), 0);
    assert_int_equal(r.outcome, AGDB_OUT_CRASHED);
    assert_non_null(strstr(r.detail, "signal 6"));
    agdb_campaign_result_path(&x, 5, path, sizeof path);
    assert_int_equal(agdb_run_result_read(&c, 5, path, &r, &e), 0);
    assert_int_equal(r.outcome, AGDB_OUT_TIMEOUT);
    /* Resume: a deleted result is recomputed, the others are kept as they are. */
    agdb_campaign_result_path(&x, 7, path, sizeof path);
    agdb_run_result before;
    assert_int_equal(agdb_run_result_read(&c, 7, path, &before, &e), 0);
    unlink(path);
    unsetenv("FAKE_RUN_MISBEHAVE");
    assert_int_equal(agdb_campaign_run_local(&c, &x, &e), 0);
    assert_int_equal(agdb_run_result_read(&c, 7, path, &r, &e), 0);
    assert_int_equal(r.outcome, before.outcome);
    agdb_campaign_result_path(&x, 3, path, sizeof path);
    assert_int_equal(agdb_run_result_read(&c, 3, path, &r, &e), 0);
    assert_int_equal(r.outcome, AGDB_OUT_CRASHED); /* finished runs are not redone */
    /* Summary: the failed-off jet is ranked first among failure correlates. */
    char sfile[700];
    snprintf(sfile, sizeof sfile, "%s/summary.stdout", dir);
    FILE *so = fopen(sfile, "w");
    assert_int_equal(agdb_campaign_summarize(&c, &x, so, &e), 0);
    fclose(so);
    uint8_t *text;
    size_t n;
    assert_int_equal(agdb_read_file(sfile, &text, &n, &e), 0);
    char *rank = strstr((char *)text, "ranked by correlation with failure:");
    assert_non_null(rank);
    assert_non_null(strstr(rank, " 1. vehicle.rcs.jet_fail.B4U"));
    assert_non_null(strstr((char *)text, "crashed"));
    assert_non_null(strstr((char *)text, "timeout"));
    free(text);
    snprintf(path, sizeof path, "%s/results.csv", out);
    assert_int_equal(access(path, R_OK), 0);
}

static void test_wilson_interval(void **state)
{
    (void)state;
    double lo, hi;
    /* 10 of 100: Wilson 95 % interval [0.0552, 0.1744] (standard tables). */
    agdb_wilson(10, 100, &lo, &hi);
    assert_true(fabs(lo - 0.0552) < 5e-4 && fabs(hi - 0.1744) < 5e-4);
    agdb_wilson(0, 20, &lo, &hi);
    assert_true(lo == 0 && fabs(hi - 0.1611) < 5e-4);
}

static int setup(void **state)
{
    (void)state;
    return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    char cmd[700];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    return system(cmd) == 0 ? 0 : -1;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_campaigns_refused_with_line),
        cmocka_unit_test(test_draws_reproducible_and_distributed),
        cmocka_unit_test(test_overlay_is_nested_yaml_with_units),
        cmocka_unit_test(test_local_backend_resumes_and_records_crashes),
        cmocka_unit_test(test_wilson_interval),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
