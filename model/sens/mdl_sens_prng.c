/* xoshiro128** and splitmix32 seeding: see mdl_sens_prng.h. */
#include "mdl_sens_prng.h"

static uint32_t rotl(uint32_t x, int k)
{
    return (x << k) | (x >> (32 - k));
}

static uint32_t splitmix32(uint32_t *x)
{
    uint32_t z = (*x += 0x9e3779b9u);
    z = (z ^ (z >> 16)) * 0x85ebca6bu;
    z = (z ^ (z >> 13)) * 0xc2b2ae35u;
    return z ^ (z >> 16);
}

void mdl_sens_prng_seed(mdl_sens_prng_t *g, uint32_t seed)
{
    uint32_t x = seed;
    for (int i = 0; i < 4; i++) {
        g->s[i] = splitmix32(&x);
    }
    if ((g->s[0] | g->s[1] | g->s[2] | g->s[3]) == 0u) {
        g->s[0] = 1u;
    }
}

uint32_t mdl_sens_prng_next(mdl_sens_prng_t *g)
{
    uint32_t *s = g->s;
    const uint32_t result = rotl(s[1] * 5u, 7) * 9u;
    const uint32_t t = s[1] << 9;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 11);
    return result;
}

double mdl_sens_prng_uniform(mdl_sens_prng_t *g)
{
    return (double)(mdl_sens_prng_next(g) >> 8) * (1.0 / 16777216.0);
}

double mdl_sens_prng_normal(mdl_sens_prng_t *g)
{
    double sum = 0.0;
    for (int i = 0; i < 4; i++) {
        sum += mdl_sens_prng_uniform(g);
    }
    /* mean 2, variance 4/12 = 1/3 */
    return (sum - 2.0) * 1.7320508075688772;
}
