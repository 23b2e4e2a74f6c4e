/*
 * decode_stats.c: runs one harness (compiled with -DFUZZ_COUNT_CODES, without libFuzzer) on seeded
 * pseudo-random byte strings of random length and prints how often each return code came back, to
 * show that the decoder makes the functions compute most of the time instead of stopping at the
 * input check (tests/test_hardening.py). Usage: decode_stats N SEED.
 */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#define STATS_MAX_LEN 512

extern long fuzz_code_count[8];
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static uint64_t next(uint64_t *s)
{
    /* xorshift64* */
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return *s * 0x2545F4914F6CDD1Du;
}

int main(int argc, char **argv)
{
    uint8_t buf[STATS_MAX_LEN];
    long n = argc > 1 ? atol(argv[1]) : 10000;
    uint64_t state = argc > 2 ? (uint64_t)atol(argv[2]) * 2654435761u + 1u : 1u;
    long k;
    size_t i;
    for (k = 0; k < n; ++k) {
        size_t len = (size_t)(next(&state) % (STATS_MAX_LEN + 1u));
        for (i = 0; i < len; ++i) {
            buf[i] = (uint8_t)(next(&state) >> 56);
        }
        LLVMFuzzerTestOneInput(buf, len);
    }
    printf("calls %ld ok %ld null %ld nonfinite %ld singular %ld range %ld other %ld\n", n, fuzz_code_count[0], fuzz_code_count[1], fuzz_code_count[2],
           fuzz_code_count[3], fuzz_code_count[4], fuzz_code_count[5] + fuzz_code_count[6] + fuzz_code_count[7]);
    return 0;
}
