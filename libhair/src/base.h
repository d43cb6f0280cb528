/*
 * The bottom layer of libhair (docs/architecture.md): result texts, the
 * one message formatter and failure helper, numbers as text, number
 * checks and the seeded random generator. It knows no context, no mesh
 * and no model: every other private header builds on it. Never installed;
 * names are hair__ (two underscores) and nothing here is part of the ABI.
 */
#ifndef HAIR_BASE_H
#define HAIR_BASE_H

#include "hair/hair.h"

#include <stdarg.h>
#include <string.h>
#include <math.h> /* sqrtf, isfinite only: no transcendental function */

/* An invariant the code keeps: nothing in a release build; a trap in the
 * debug layout (HAIR_DEBUG_GUARDS), so a broken one stops at its place. */
#ifndef HAIR_ASSERT
#ifdef HAIR_DEBUG_GUARDS
#define HAIR_ASSERT(c) ((c) ? (void)0 : __builtin_trap())
#else
#define HAIR_ASSERT(c) ((void)0)
#endif
#endif

#define HAIR__NONE 0xFFFFFFFFu
#define HAIR__PI 3.14159265358979323846f
#define HAIR__TWO_PI 6.28318530717958647692f
/* Alignment of every block carved from caller memory (cache line). */
#define HAIR__ALIGN 64
/* Size of the last-message buffer of a context, mesh, CPT, shadow or raster. */
#define HAIR__MESSAGE_BYTES 256

/* ---- messages ------------------------------------------------------------ */

/* Formats into message (cap bytes, always terminated) and returns code;
 * with message NULL or cap 0 it only returns code. Supports %s %d %u %x
 * %g (6 significant digits) and %%: the library needs no stdio. */
hair_result hair__fail(char *message, size_t cap, hair_result code, const char *fmt, ...);
/* The first two arguments of hair__fail for an object with a `message`
 * array (context, mesh, CPT, shadow, raster); a NULL object gets none. */
#define HAIR__MSG(obj) ((obj) ? (obj)->message : (char *)0), sizeof (obj)->message

/* ---- numbers as text (messages and the text exports) ----------------------- */

/* Writes v in base 10 or 16 into out (at least 24 bytes, not terminated);
 * returns the length. */
size_t hair__uint_text(char *out, uint64_t v, unsigned base);
/* Writes x with `digits` (1..17) significant digits into out (at least 32
 * bytes, not terminated) and returns the length: correctly rounded, trailing
 * zeros dropped, -0 as 0, plain notation for 1e-5 <= |x| < 10^digits and
 * d.ddde+N / d.ddde-N outside it, "nan", "inf" and "-inf" for the rest. With
 * 9 digits every float reads back as the same binary32 value. */
size_t hair__float_text(char *out, double x, int digits);

/* ---- number checks ------------------------------------------------------- */

int hair__finite(float x);
int hair__finite_n(const float *x, uint32_t n);

/* The bound of every coordinate, radius, scale and colour a model holds
 * (cm or a factor): far beyond any hairstyle (10 km), and low enough that
 * nothing derived from it overflows a float. The calls that set them refuse
 * more and a model file cannot hold more (model_io.c), so every model the
 * calls make can be saved. */
#define HAIR__MAX_VALUE 1e6f

/* x finite and |x| <= limit (each of n). */
int hair__within(float x, float limit);
int hair__within_n(const float *x, uint32_t n, float limit);

/* ---- random numbers: PCG32, seedable and portable ---------------------------- */

typedef struct hair__rng {
    uint64_t state;
    uint64_t inc;
} hair__rng;

void hair__rng_seed(hair__rng *rng, uint64_t seed);
uint32_t hair__rng_u32(hair__rng *rng);
float hair__rng_unit(hair__rng *rng); /* [0,1) */
/* The splitmix64 finaliser; inline, since frizz hashes a strand's noise
 * lattice with it as the strand is made (frizz.c). */
static inline uint64_t hair__mix64(uint64_t x)
{
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}
float hair__hash_unit(uint64_t seed, uint64_t index); /* [0,1), stateless */

#endif /* HAIR_BASE_H */
