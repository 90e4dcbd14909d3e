/* xoshiro128** 1.1 (Blackman and Vigna, 2018, public domain algorithm,
 * https://prng.di.unimi.it/), written here from the published description:
 * 128-bit state, 32-bit outputs.  Seeded through splitmix32 so that any
 * 32-bit seed (0 included) gives a valid non-zero state.  The state lives
 * in the caller's model state: the same seed gives the same sequence, bit
 * for bit. */
#ifndef MDL_SENS_PRNG_H
#define MDL_SENS_PRNG_H

#include <stdint.h>

typedef struct {
    uint32_t s[4];
} mdl_sens_prng_t;

void mdl_sens_prng_seed(mdl_sens_prng_t *g, uint32_t seed);
uint32_t mdl_sens_prng_next(mdl_sens_prng_t *g);
/* Uniform in [0, 1): top 24 bits. */
double mdl_sens_prng_uniform(mdl_sens_prng_t *g);
/* Approximately standard normal: Irwin-Hall sum of 4 uniforms, centred and
 * scaled to unit variance (bounded at +/- 3.46); no libm, cheap. */
double mdl_sens_prng_normal(mdl_sens_prng_t *g);

#endif
