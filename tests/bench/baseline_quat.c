/* baseline_quat.c — the benchmark's quaternion + two-sample coning baseline (see baseline_quat.h). */
#include "baseline_quat.h"

#include <math.h>

static void Normalise(float q[4])
{
    const float n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    const float inv = 1.0f / sqrtf(n2);
    q[0] *= inv;
    q[1] *= inv;
    q[2] *= inv;
    q[3] *= inv;
}

void BaselineQuatInitialise(BaselineQuatState *s, float sampleRateHz, const float q0[4])
{
    s->q[0] = q0[0];
    s->q[1] = q0[1];
    s->q[2] = q0[2];
    s->q[3] = q0[3];
    Normalise(s->q);
    s->halfInterval = 0.5f / sampleRateHz;
    s->sampleK.x = 0.0f;
    s->sampleK.y = 0.0f;
    s->sampleK.z = 0.0f;
    s->sampleMid = s->sampleK;
    s->samplesInStep = 0u;
    s->sampleIndex = 0u;
}

ConeattStatus BaselineQuatUpdate(BaselineQuatState *s, const ConeattVector3_f32 *rates)
{
    const ConeattVector3_f32 w = *rates;
    float d1[3];
    float d2[3];
    float phi[3];
    float theta2;
    float a; /* cos(|φ|/2) */
    float b; /* sin(|φ|/2)/|φ| */
    float q[4];
    if (s->samplesInStep == 0u) {
        s->sampleK = w;
        s->samplesInStep = 1u;
        return CONEATT_OK;
    }
    if (s->samplesInStep == 1u) {
        s->sampleMid = w;
        s->samplesInStep = 2u;
        return CONEATT_OK;
    }
    d1[0] = (s->sampleK.x + s->sampleMid.x) * s->halfInterval;
    d1[1] = (s->sampleK.y + s->sampleMid.y) * s->halfInterval;
    d1[2] = (s->sampleK.z + s->sampleMid.z) * s->halfInterval;
    d2[0] = (s->sampleMid.x + w.x) * s->halfInterval;
    d2[1] = (s->sampleMid.y + w.y) * s->halfInterval;
    d2[2] = (s->sampleMid.z + w.z) * s->halfInterval;
    /* φ = Δθ1 + Δθ2 + 2/3 Δθ1 × Δθ2 */
    phi[0] = d1[0] + d2[0] + (2.0f / 3.0f) * (d1[1] * d2[2] - d1[2] * d2[1]);
    phi[1] = d1[1] + d2[1] + (2.0f / 3.0f) * (d1[2] * d2[0] - d1[0] * d2[2]);
    phi[2] = d1[2] + d2[2] + (2.0f / 3.0f) * (d1[0] * d2[1] - d1[1] * d2[0]);
    theta2 = phi[0] * phi[0] + phi[1] * phi[1] + phi[2] * phi[2];
    if (theta2 < 1.0e-4f) {
        /* series of cos(θ/2) and sin(θ/2)/θ; the next terms are below 1e-14 here */
        a = 1.0f - theta2 * (1.0f / 8.0f) + theta2 * theta2 * (1.0f / 384.0f);
        b = 0.5f - theta2 * (1.0f / 48.0f) + theta2 * theta2 * (1.0f / 3840.0f);
    } else {
        const float theta = sqrtf(theta2);
        a = cosf(0.5f * theta);
        b = sinf(0.5f * theta) / theta;
    }
    /* q ⊗ r, r = (a, b·φ) */
    {
        const float rx = b * phi[0];
        const float ry = b * phi[1];
        const float rz = b * phi[2];
        q[0] = s->q[0] * a - s->q[1] * rx - s->q[2] * ry - s->q[3] * rz;
        q[1] = s->q[0] * rx + s->q[1] * a + s->q[2] * rz - s->q[3] * ry;
        q[2] = s->q[0] * ry - s->q[1] * rz + s->q[2] * a + s->q[3] * rx;
        q[3] = s->q[0] * rz + s->q[1] * ry - s->q[2] * rx + s->q[3] * a;
    }
    Normalise(q);
    s->q[0] = q[0];
    s->q[1] = q[1];
    s->q[2] = q[2];
    s->q[3] = q[3];
    s->sampleK = w;
    s->samplesInStep = 1u;
    s->sampleIndex += 2u;
    return CONEATT_OK;
}
