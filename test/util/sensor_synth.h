/* Synthetic magnetometer / accelerometer data for the sensor suites (test_magcal,
 * test_calib, test_bad_sensor): a fixed-seed PRNG, random rotations and the distortion
 * u = W m + V with W = R diag(s) R^T (soft iron: axis scales s under rotation R), computed in
 * double. Everything is static; unused helpers are marked so. */
#ifndef IMUQ_TEST_SENSOR_SYNTH_H
#define IMUQ_TEST_SENSOR_SYNTH_H

#include <math.h>
#include <stdint.h>

#include "imuq/imuq.h"

#if defined(__GNUC__)
#define SYN_UNUSED __attribute__((unused))
#else
#define SYN_UNUSED
#endif

typedef struct {
    uint64_t s;
} syn_rng_t;

static SYN_UNUSED uint64_t syn_next(syn_rng_t *r)
{
    uint64_t z = (r->s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

/* uniform in [-1, 1) */
static SYN_UNUSED double syn_u(syn_rng_t *r)
{
    return (double)(syn_next(r) >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

/* standard normal (Box-Muller) */
static SYN_UNUSED double syn_gauss(syn_rng_t *r)
{
    double a = 0.5 * (syn_u(r) + 1.0);
    double b = 0.5 * (syn_u(r) + 1.0);
    if (a < 1e-300) {
        a = 1e-300;
    }
    return sqrt(-2.0 * log(a)) * cos(6.283185307179586 * b);
}

/* uniform direction on the sphere */
static SYN_UNUSED void syn_dir(syn_rng_t *r, double d[3])
{
    double n;
    do {
        d[0] = syn_u(r);
        d[1] = syn_u(r);
        d[2] = syn_u(r);
        n = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    } while (n > 1.0 || n < 1e-6);
    n = sqrt(n);
    d[0] /= n;
    d[1] /= n;
    d[2] /= n;
}

/* rotation matrix (row-major) of angle a about unit axis k */
static SYN_UNUSED void syn_rot(const double k[3], double a, double r[9])
{
    double c = cos(a);
    double s = sin(a);
    double t = 1.0 - c;
    r[0] = c + k[0] * k[0] * t;
    r[1] = k[0] * k[1] * t - k[2] * s;
    r[2] = k[0] * k[2] * t + k[1] * s;
    r[3] = k[1] * k[0] * t + k[2] * s;
    r[4] = c + k[1] * k[1] * t;
    r[5] = k[1] * k[2] * t - k[0] * s;
    r[6] = k[2] * k[0] * t - k[1] * s;
    r[7] = k[2] * k[1] * t + k[0] * s;
    r[8] = c + k[2] * k[2] * t;
}

typedef struct {
    double w[9]; /* W = R diag(s) R^T */
    double v[3]; /* hard iron */
} syn_distortion_t;

static SYN_UNUSED void syn_distortion(const double s[3], const double rot[9], const double v[3],
                                      syn_distortion_t *d)
{
    unsigned i;
    unsigned j;
    unsigned k;
    for (i = 0u; i < 3u; i++) {
        for (j = 0u; j < 3u; j++) {
            double acc = 0.0;
            for (k = 0u; k < 3u; k++) {
                acc += rot[3u * i + k] * s[k] * rot[3u * j + k];
            }
            d->w[3u * i + j] = acc;
        }
        d->v[i] = v[i];
    }
}

/* u = W m + V */
static SYN_UNUSED void syn_apply(const syn_distortion_t *d, const double m[3], double u[3])
{
    unsigned i;
    for (i = 0u; i < 3u; i++) {
        u[i] = d->w[3u * i] * m[0] + d->w[3u * i + 1u] * m[1] + d->w[3u * i + 2u] * m[2] + d->v[i];
    }
}

static SYN_UNUSED imuq_vec3_f32_t syn_vec(const double u[3])
{
    imuq_vec3_f32_t v;
    v.x = (float)u[0];
    v.y = (float)u[1];
    v.z = (float)u[2];
    return v;
}

/* angle in degrees between a calibrated float vector and the true direction m */
static SYN_UNUSED double syn_angle_deg(imuq_vec3_f32_t c, const double m[3])
{
    double a[3];
    double cr[3];
    double dot;
    a[0] = (double)c.x;
    a[1] = (double)c.y;
    a[2] = (double)c.z;
    cr[0] = a[1] * m[2] - a[2] * m[1];
    cr[1] = a[2] * m[0] - a[0] * m[2];
    cr[2] = a[0] * m[1] - a[1] * m[0];
    dot = a[0] * m[0] + a[1] * m[1] + a[2] * m[2];
    return atan2(sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]), dot) * 57.29577951308232;
}

/* A random distortion of the synthetic target: hard iron of length up to 2 B in a
 * random direction, soft-iron axis scales in [0.7, 1.3] under a random rotation. */
static SYN_UNUSED void syn_random_distortion(syn_rng_t *r, double field, syn_distortion_t *d)
{
    double axis[3];
    double rot[9];
    double s[3];
    double v[3];
    double dir[3];
    double len = 2.0 * field * 0.5 * (syn_u(r) + 1.0);
    unsigned i;
    syn_dir(r, axis);
    syn_rot(axis, 3.141592653589793 * syn_u(r), rot);
    for (i = 0u; i < 3u; i++) {
        s[i] = 1.0 + 0.3 * syn_u(r);
    }
    syn_dir(r, dir);
    for (i = 0u; i < 3u; i++) {
        v[i] = len * dir[i];
    }
    syn_distortion(s, rot, v, d);
}

#endif /* IMUQ_TEST_SENSOR_SYNTH_H */
