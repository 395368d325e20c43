/* host_sim: the built-in synthetic IMU scenario with known truth (host code, double).
 *
 * Truth (earth frame ENU, q maps sensor -> earth, Euler ZYX as in conventions.h): the module
 * boots at rest, level and facing north, for rest_s (default 2 s); then, with the motion time
 * tm = t - rest_s and the envelope e(tm) rising from 0 to 1 over ramp_s (default 1 s, a
 * smoothstep u^2 (3 - 2u), so rates, velocity and position start from rest continuously):
 *   roll  = e 35 deg sin(2 pi 0.23 tm)
 *   pitch = e 25 deg sin(2 pi 0.17 tm + 0.6)
 *   yaw   = e (100 deg sin(2 pi 0.045 tm) + 4 deg/s tm)   (wrapped to +-180 deg)
 * so the body turns about all three axes at once; angular rate follows from the Euler rates
 * analytically. Translation: the sensor moves on e times a 3-D Lissajous path of +-0.4 m /
 * +-0.3 m / +-0.15 m (0.35, 0.5 and 0.8 Hz; per-axis peaks 1.9, 3.0 and 3.8 m/s^2, norm up to
 * 5.2 m/s^2, 6.0 m/s^2 during the fade-in, rms 3.7 m/s^2); the accelerometer sees R^T (a + g)
 * with g = 9.80665 m/s^2.
 * rest_s = 0 and ramp_s = 0 give the motion from the first sample (a moving start).
 * Magnetic field: 50 uT with 60 deg dip (northern hemisphere), m_E = B (0, cos I, -sin I).
 *
 * Sensor model (the defaults of imuq_scenario_default_config):
 *   gyro  white noise 0.003 rad/s rms, constant bias (0.010, -0.007, 0.004) rad/s,
 *         int16 over +-2000 deg/s (LSB 1.065e-3 rad/s);
 *   accel white noise 0.03 m/s^2 rms, int16 over +-8 g (LSB 2.394e-3 m/s^2);
 *   mag   white noise 0.4 uT rms, int16 at 0.15 uT/LSB;
 * a saturated count is clipped to the int16 range. Noise comes from a fixed-seed generator,
 * so a scenario is the same on every run and machine. */
#ifndef IMUQ_HOST_SCENARIO_H
#define IMUQ_HOST_SCENARIO_H

#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct imuq_scenario_config {
    double rate_hz;          /* sample rate (> 0) */
    double duration_s;       /* length (> 0) */
    uint64_t seed;           /* noise seed */
    double gyro_noise_rad_s; /* white noise rms */
    double gyro_bias_rad_s[3];
    double gyro_lsb_rad_s;   /* int16 step; <= 0: no quantisation */
    double acc_noise_m_s2;
    double acc_lsb_m_s2;
    double mag_noise_ut;
    double mag_lsb_ut;
    double mag_field_ut;     /* total intensity */
    double mag_dip_deg;      /* inclination, positive downwards */
    bool translate;          /* false: rotation only */
    double rest_s;           /* [0, 1e6) s at rest (level, heading north) before the motion */
    double ramp_s;           /* [0, 1e6) s over which the motion fades in (smoothstep) */
} imuq_scenario_config_t;

typedef struct imuq_scenario_sample {
    double t_s;
    /* truth */
    double q[4];        /* w, x, y, z; sensor -> earth (ENU) */
    double euler_rad[3];/* roll, pitch, yaw (yaw wrapped to +-pi) */
    double gyr_true[3]; /* rad/s, sensor frame */
    double acc_lin_e[3];/* linear acceleration, earth frame, m/s^2 */
    /* what the sensor reports (after noise, bias, quantisation) */
    float gyr[3];       /* rad/s */
    float acc[3];       /* m/s^2 */
    float mag[3];       /* uT */
    int16_t raw_gyr[3]; /* the int16 counts behind gyr, acc, mag */
    int16_t raw_acc[3];
    int16_t raw_mag[3];
    uint32_t saturated; /* channels clipped in this sample */
} imuq_scenario_sample_t;

typedef struct imuq_scenario {
    imuq_scenario_config_t cfg;
    uint64_t rng;
    uint64_t index;
    uint64_t count; /* samples in the scenario */
} imuq_scenario_t;

/* 200 Hz, 20 s (2 s rest, 1 s fade-in, 17 s full motion), seed 1, the sensor model above. */
imuq_scenario_config_t imuq_scenario_default_config(void);

/* Validates cfg (rate, duration > 0, finite; rest_s, ramp_s in [0, 1e6)). Returns 0, or -1. */
int imuq_scenario_init(imuq_scenario_t *s, const imuq_scenario_config_t *cfg);

/* Next sample; returns 1, or 0 after the last sample. */
int imuq_scenario_next(imuq_scenario_t *s, imuq_scenario_sample_t *out);

/* Truth only, at any time t (no noise). */
void imuq_scenario_truth(const imuq_scenario_config_t *cfg, double t_s, double q[4],
                         double euler_rad[3], double gyr_rad_s[3], double acc_lin_e[3]);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_HOST_SCENARIO_H */
