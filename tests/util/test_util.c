/* Tests of agdb/util.h: atomic writes leave either the old or the new file, never a mix. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "agdb/rng.h"
#include "agdb/util.h"

static void test_atomic_write_replaces_whole_file(void **state)
{
    (void)state;
    char path[] = "/tmp/agdb-util-XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    agdb_err e;
    assert_int_equal(agdb_write_file_atomic(path, "first", 5, &e), 0);
    assert_int_equal(agdb_write_file_atomic(path, "second!", 7, &e), 0);
    uint8_t *data;
    size_t size;
    assert_int_equal(agdb_read_file(path, &data, &size, &e), 0);
    assert_int_equal(size, 7);
    assert_memory_equal(data, "second!", 7);
    free(data);
    unlink(path);
}

static void test_atomic_abort_keeps_old_file(void **state)
{
    (void)state;
    char path[] = "/tmp/agdb-util-XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    agdb_err e;
    assert_int_equal(agdb_write_file_atomic(path, "keep", 4, &e), 0);
    agdb_atomic_file af;
    assert_int_equal(agdb_atomic_open(&af, path, &e), 0);
    fputs("half-written", af.f);
    agdb_atomic_abort(&af);
    uint8_t *data;
    size_t size;
    assert_int_equal(agdb_read_file(path, &data, &size, &e), 0);
    assert_int_equal(size, 4);
    assert_memory_equal(data, "keep", 4);
    free(data);
    assert_int_equal(access(af.tmp, F_OK), -1);
    unlink(path);
}

static void test_read_missing_file_names_path(void **state)
{
    (void)state;
    agdb_err e;
    uint8_t *data;
    size_t size;
    assert_int_equal(agdb_read_file("/nonexistent/agdb/x.bin", &data, &size, &e), -1);
    assert_non_null(strstr(e.msg, "/nonexistent/agdb/x.bin"));
}

static void test_read_endless_device_refused(void **state)
{
    (void)state;
    /* /dev/zero never ends: refused once past the size limit, not read until
     * memory runs out (found by fuzzing: "include: /dev/zero" in a YAML file) */
    agdb_err e;
    uint8_t *data = (uint8_t *)"untouched";
    size_t size = 7;
    assert_int_equal(agdb_read_file("/dev/zero", &data, &size, &e), -1);
    assert_null(data);
    assert_int_equal(size, 0);
    assert_non_null(strstr(e.msg, "/dev/zero"));
    assert_non_null(strstr(e.msg, "256 MiB"));
}

static void test_fnv1a_known_values(void **state)
{
    (void)state;
    /* FNV-1a 64 published test vectors: "" and "a". */
    assert_true(agdb_hash64("", 0) == 0xcbf29ce484222325ull);
    assert_true(agdb_hash64("a", 1) == 0xaf63dc4c8601ec8cull);
}

static void test_rng_streams_reproducible_and_independent(void **state)
{
    (void)state;
    agdb_rng a, b, c;
    agdb_rng_seed(&a, 42, AGDB_RNG_IMU);
    agdb_rng_seed(&b, 42, AGDB_RNG_IMU);
    agdb_rng_seed(&c, 42, AGDB_RNG_RCS);
    int same_ac = 0;
    for (int i = 0; i < 100; i++) {
        uint32_t x = agdb_rng_u32(&a), y = agdb_rng_u32(&b), z = agdb_rng_u32(&c);
        assert_true(x == y);
        same_ac += (x == z);
    }
    assert_true(same_ac < 3);
    /* Mean and variance of 20000 gaussian draws: within 4 standard errors. */
    double s = 0, s2 = 0;
    for (int i = 0; i < 20000; i++) {
        double g = agdb_rng_gaussian(&a, 2.0);
        s += g;
        s2 += g * g;
    }
    double mean = s / 20000, var = s2 / 20000 - mean * mean;
    assert_true(mean > -4 * 2.0 / 141.4 && mean < 4 * 2.0 / 141.4);
    assert_true(var > 4.0 * 0.96 && var < 4.0 * 1.04);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_atomic_write_replaces_whole_file),
        cmocka_unit_test(test_atomic_abort_keeps_old_file),
        cmocka_unit_test(test_read_missing_file_names_path),
        cmocka_unit_test(test_read_endless_device_refused),
        cmocka_unit_test(test_fnv1a_known_values),
        cmocka_unit_test(test_rng_streams_reproducible_and_independent),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
