/* The issue-16 magnetometer distortion (mag_distort.h). */
#include "sim/mag_distort.h"

#include <math.h>

void imuq_host_mag_distort(const float in[3], float out[3])
{
    static const double s[3] = { 1.15, 0.90, 1.05 };
    static const double v[3] = { 20.0, -35.0, 10.0 };
    const double k = 1.0 / sqrt(3.0);
    const double a = 20.0 * 3.14159265358979323846 / 180.0;
    const double c = cos(a);
    const double sn = sin(a);
    const double t = 1.0 - c;
    const double rot[9] = { c + k * k * t,      k * k * t - k * sn, k * k * t + k * sn,
                            k * k * t + k * sn, c + k * k * t,      k * k * t - k * sn,
                            k * k * t - k * sn, k * k * t + k * sn, c + k * k * t };
    double m[3];
    double u[3];
    int i;
    int j;
    int n;
    for (i = 0; i < 3; ++i) {
        m[i] = (double)in[i];
    }
    for (i = 0; i < 3; ++i) {
        u[i] = v[i];
        for (j = 0; j < 3; ++j) {
            double w = 0.0;
            for (n = 0; n < 3; ++n) {
                w += rot[3 * i + n] * s[n] * rot[3 * j + n];
            }
            u[i] += w * m[j];
        }
    }
    for (i = 0; i < 3; ++i) {
        out[i] = (float)u[i];
    }
}
