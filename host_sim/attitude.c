/*
 * attitude.c — cone attitude DCM, quaternion and attitude error (see attitude.h).
 */
#include "attitude.h"

#include <math.h>

void SimDcmFromCone(double precessionRad, double nutationRad, double spinMinusPrecessionRad,
                    SimDcm *out)
{
    /* Rx(a) Rz(b) Rx(c) written out: a = δ1, b = δ2, c = ψ */
    const double ca = cos(precessionRad);
    const double sa = sin(precessionRad);
    const double cb = cos(nutationRad);
    const double sb = sin(nutationRad);
    const double cc = cos(spinMinusPrecessionRad);
    const double sc = sin(spinMinusPrecessionRad);
    /* M = Rz(b) Rx(c) */
    const double m10 = sb;
    const double m11 = cb * cc;
    const double m12 = -cb * sc;
    const double m20 = 0.0;
    const double m21 = sc;
    const double m22 = cc;
    out->m[0][0] = cb;
    out->m[0][1] = -sb * cc;
    out->m[0][2] = sb * sc;
    out->m[1][0] = ca * m10 - sa * m20;
    out->m[1][1] = ca * m11 - sa * m21;
    out->m[1][2] = ca * m12 - sa * m22;
    out->m[2][0] = sa * m10 + ca * m20;
    out->m[2][1] = sa * m11 + ca * m21;
    out->m[2][2] = sa * m12 + ca * m22;
}

void SimConeFromDcm(const SimDcm *c, double *precessionRad, double *nutationRad,
                    double *spinMinusPrecessionRad)
{
    const double radial = hypot(c->m[1][0], c->m[2][0]);
    *nutationRad = atan2(radial, c->m[0][0]);
    if (radial > 0.0) {
        *precessionRad = atan2(c->m[2][0], c->m[1][0]);
        *spinMinusPrecessionRad = atan2(c->m[0][2], -c->m[0][1]);
    } else {
        /* body x on the cone axis: C = Rx(roll) */
        *precessionRad = 0.0;
        *spinMinusPrecessionRad = atan2(c->m[2][1], c->m[1][1]);
    }
}

void SimDcmMul(const SimDcm *a, const SimDcm *b, SimDcm *out)
{
    SimDcm r;
    unsigned i;
    unsigned j;
    for (i = 0u; i < 3u; ++i) {
        for (j = 0u; j < 3u; ++j) {
            r.m[i][j] = a->m[i][0] * b->m[0][j] + a->m[i][1] * b->m[1][j] + a->m[i][2] * b->m[2][j];
        }
    }
    *out = r;
}

void SimDcmMulTransA(const SimDcm *a, const SimDcm *b, SimDcm *out)
{
    SimDcm r;
    unsigned i;
    unsigned j;
    for (i = 0u; i < 3u; ++i) {
        for (j = 0u; j < 3u; ++j) {
            r.m[i][j] = a->m[0][i] * b->m[0][j] + a->m[1][i] * b->m[1][j] + a->m[2][i] * b->m[2][j];
        }
    }
    *out = r;
}

void SimDcmRotY(double angleRad, SimDcm *out)
{
    const double c = cos(angleRad);
    const double s = sin(angleRad);
    out->m[0][0] = c;
    out->m[0][1] = 0.0;
    out->m[0][2] = s;
    out->m[1][0] = 0.0;
    out->m[1][1] = 1.0;
    out->m[1][2] = 0.0;
    out->m[2][0] = -s;
    out->m[2][1] = 0.0;
    out->m[2][2] = c;
}

void SimQuatFromDcm(const SimDcm *c, SimQuat *q)
{
    const double tr = c->m[0][0] + c->m[1][1] + c->m[2][2];
    double w;
    double x;
    double y;
    double z;
    double n;
    /* Shepperd: divide by the largest of 4w², 4x², 4y², 4z² */
    if ((tr >= c->m[0][0]) && (tr >= c->m[1][1]) && (tr >= c->m[2][2])) {
        const double s = 2.0 * sqrt(1.0 + tr);
        w = 0.25 * s;
        x = (c->m[2][1] - c->m[1][2]) / s;
        y = (c->m[0][2] - c->m[2][0]) / s;
        z = (c->m[1][0] - c->m[0][1]) / s;
    } else if ((c->m[0][0] >= c->m[1][1]) && (c->m[0][0] >= c->m[2][2])) {
        const double s = 2.0 * sqrt(1.0 + c->m[0][0] - c->m[1][1] - c->m[2][2]);
        w = (c->m[2][1] - c->m[1][2]) / s;
        x = 0.25 * s;
        y = (c->m[0][1] + c->m[1][0]) / s;
        z = (c->m[0][2] + c->m[2][0]) / s;
    } else if (c->m[1][1] >= c->m[2][2]) {
        const double s = 2.0 * sqrt(1.0 + c->m[1][1] - c->m[0][0] - c->m[2][2]);
        w = (c->m[0][2] - c->m[2][0]) / s;
        x = (c->m[0][1] + c->m[1][0]) / s;
        y = 0.25 * s;
        z = (c->m[1][2] + c->m[2][1]) / s;
    } else {
        const double s = 2.0 * sqrt(1.0 + c->m[2][2] - c->m[0][0] - c->m[1][1]);
        w = (c->m[1][0] - c->m[0][1]) / s;
        x = (c->m[0][2] + c->m[2][0]) / s;
        y = (c->m[1][2] + c->m[2][1]) / s;
        z = 0.25 * s;
    }
    n = sqrt(w * w + x * x + y * y + z * z);
    if (w < 0.0) {
        n = -n;
    }
    q->w = w / n;
    q->x = x / n;
    q->y = y / n;
    q->z = z / n;
}

void SimAttitudeError(const SimDcm *est, const SimDcm *truth, double *angleRad, double *rollRad)
{
    SimDcm e;
    SimQuat q;
    SimDcmMulTransA(truth, est, &e);
    SimQuatFromDcm(&e, &q);
    *angleRad = 2.0 * atan2(sqrt(q.x * q.x + q.y * q.y + q.z * q.z), q.w);
    *rollRad = 2.0 * atan2(q.x, q.w);
}
