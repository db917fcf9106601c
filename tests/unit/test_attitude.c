/*
 * test_attitude.c — host_sim/attitude.c: the cone DCM against the paper's eq. (3) (Cᵀ dC/dt = [ω×]
 * for random angles and rates), its inverse, and the attitude error (angle, twist about body x).
 */
#include <math.h>
#include <stdint.h>

#include "attitude.h"
#include "coneatt.h"
#include "unity.h"

#define PI_D 3.14159265358979323846
#define DEG  (PI_D / 180.0)

void setUp(void) {}
void tearDown(void) {}

/* a small deterministic generator for test inputs (not the simulator's) */
static uint64_t lcg = 12345u;
static double uniform(double lo, double hi)
{
    lcg = lcg * 6364136223846793005u + 1442695040888963407u;
    return lo + (hi - lo) * ((double)(lcg >> 11) * 0x1.0p-53);
}

static void rotX(double a, SimDcm *r)
{
    const double c = cos(a);
    const double s = sin(a);
    r->m[0][0] = 1.0;
    r->m[0][1] = 0.0;
    r->m[0][2] = 0.0;
    r->m[1][0] = 0.0;
    r->m[1][1] = c;
    r->m[1][2] = -s;
    r->m[2][0] = 0.0;
    r->m[2][1] = s;
    r->m[2][2] = c;
}

static void coneDcm(const ConeattCone_f64 *a, SimDcm *c)
{
    SimDcmFromCone(a->precession, a->nutation, a->spin - a->precession, c);
}

/* Cᵀ dC/dt, dC/dt by a central difference along the cone rates, against eq. (3) (the library's
 * ConeattBodyRatesFromCone_f64). 200 random attitudes and rates. */
void test_dcm_rate_is_eq3(void)
{
    uint32_t n;
    for (n = 0u; n < 200u; ++n) {
        ConeattCone_f64 a;
        ConeattCone_f64 r;
        ConeattCone_f64 ap;
        ConeattCone_f64 am;
        ConeattVector3_f64 w;
        SimDcm c;
        SimDcm cp;
        SimDcm cm;
        SimDcm d;
        SimDcm omega;
        const double h = 1e-6;
        uint32_t i;
        uint32_t j;
        a.precession = uniform(-PI_D, PI_D);
        a.nutation = uniform(0.02, 1.5);
        a.spin = uniform(-PI_D, PI_D);
        r.precession = uniform(-3.0, 3.0);
        r.nutation = uniform(-1.0, 1.0);
        r.spin = uniform(-30.0, 30.0);
        ap.precession = a.precession + h * r.precession;
        ap.nutation = a.nutation + h * r.nutation;
        ap.spin = a.spin + h * r.spin;
        am.precession = a.precession - h * r.precession;
        am.nutation = a.nutation - h * r.nutation;
        am.spin = a.spin - h * r.spin;
        coneDcm(&a, &c);
        coneDcm(&ap, &cp);
        coneDcm(&am, &cm);
        for (i = 0u; i < 3u; ++i) {
            for (j = 0u; j < 3u; ++j) {
                d.m[i][j] = (cp.m[i][j] - cm.m[i][j]) / (2.0 * h);
            }
        }
        SimDcmMulTransA(&c, &d, &omega);
        TEST_ASSERT_EQUAL_INT(CONEATT_OK, ConeattBodyRatesFromCone_f64(&a, &r, &w));
        /* [ω×] = [[0, −ωz, ωy], [ωz, 0, −ωx], [−ωy, ωx, 0]] */
        TEST_ASSERT_DOUBLE_WITHIN(1e-7, w.x, omega.m[2][1]);
        TEST_ASSERT_DOUBLE_WITHIN(1e-7, w.x, -omega.m[1][2]);
        TEST_ASSERT_DOUBLE_WITHIN(1e-7, w.y, omega.m[0][2]);
        TEST_ASSERT_DOUBLE_WITHIN(1e-7, w.y, -omega.m[2][0]);
        TEST_ASSERT_DOUBLE_WITHIN(1e-7, w.z, omega.m[1][0]);
        TEST_ASSERT_DOUBLE_WITHIN(1e-7, w.z, -omega.m[0][1]);
        TEST_ASSERT_DOUBLE_WITHIN(1e-7, 0.0, omega.m[0][0]);
        TEST_ASSERT_DOUBLE_WITHIN(1e-7, 0.0, omega.m[1][1]);
        TEST_ASSERT_DOUBLE_WITHIN(1e-7, 0.0, omega.m[2][2]);
    }
}

void test_dcm_is_a_rotation_and_inverts(void)
{
    uint32_t n;
    for (n = 0u; n < 200u; ++n) {
        const double p = uniform(-3.1, 3.1);
        const double nu = uniform(0.001, 3.1);
        const double psi = uniform(-3.1, 3.1);
        double p2;
        double nu2;
        double psi2;
        SimDcm c;
        SimDcm ctc;
        uint32_t i;
        uint32_t j;
        double det;
        SimDcmFromCone(p, nu, psi, &c);
        SimDcmMulTransA(&c, &c, &ctc);
        for (i = 0u; i < 3u; ++i) {
            for (j = 0u; j < 3u; ++j) {
                TEST_ASSERT_DOUBLE_WITHIN(1e-15, (i == j) ? 1.0 : 0.0, ctc.m[i][j]);
            }
        }
        det = c.m[0][0] * (c.m[1][1] * c.m[2][2] - c.m[1][2] * c.m[2][1]) -
              c.m[0][1] * (c.m[1][0] * c.m[2][2] - c.m[1][2] * c.m[2][0]) +
              c.m[0][2] * (c.m[1][0] * c.m[2][1] - c.m[1][1] * c.m[2][0]);
        TEST_ASSERT_DOUBLE_WITHIN(1e-14, 1.0, det);
        /* body x in the cone frame: (cos δ2, sin δ2 cos δ1, sin δ2 sin δ1) */
        TEST_ASSERT_DOUBLE_WITHIN(1e-15, cos(nu), c.m[0][0]);
        TEST_ASSERT_DOUBLE_WITHIN(1e-15, sin(nu) * cos(p), c.m[1][0]);
        TEST_ASSERT_DOUBLE_WITHIN(1e-15, sin(nu) * sin(p), c.m[2][0]);
        SimConeFromDcm(&c, &p2, &nu2, &psi2);
        TEST_ASSERT_DOUBLE_WITHIN(1e-12, p, p2);
        TEST_ASSERT_DOUBLE_WITHIN(1e-12, nu, nu2);
        TEST_ASSERT_DOUBLE_WITHIN(1e-12, psi, psi2);
    }
}

/* est = truth · Rx(ε) · R_tilt: the angle is that of the product, the roll is ε (swing–twist:
 * cos(angle/2) = cos(ε/2) cos(β/2) for a tilt β about an axis normal to x). */
void test_attitude_error_angle_and_roll(void)
{
    uint32_t n;
    for (n = 0u; n < 100u; ++n) {
        SimDcm truth;
        SimDcm rx;
        SimDcm tilt;
        SimDcm est;
        SimDcm tmp;
        double angle;
        double roll;
        const double eps = uniform(-3.0, 3.0);
        const double beta = uniform(-0.5, 0.5);
        SimDcmFromCone(uniform(-3.0, 3.0), uniform(0.05, 1.5), uniform(-3.0, 3.0), &truth);
        rotX(eps, &rx);
        SimDcmRotY(beta, &tilt); /* a tilt about body y */
        SimDcmMul(&truth, &rx, &tmp);
        SimDcmMul(&tmp, &tilt, &est);
        SimAttitudeError(&est, &truth, &angle, &roll);
        TEST_ASSERT_DOUBLE_WITHIN(1e-12, eps, roll);
        TEST_ASSERT_DOUBLE_WITHIN(1e-12, 2.0 * acos(cos(eps / 2.0) * cos(beta / 2.0)), angle);
    }
}

void test_attitude_error_small_angles_are_accurate(void)
{
    SimDcm truth;
    SimDcm rx;
    SimDcm est;
    double angle;
    double roll;
    SimDcmFromCone(0.3, 5.0 * DEG, 1.1, &truth);
    rotX(1e-9, &rx);
    SimDcmMul(&truth, &rx, &est);
    SimAttitudeError(&est, &truth, &angle, &roll);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 1e-9, roll);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 1e-9, angle);
}

/* Near a small δ2, a large precession error is almost no rotation: δ2 = 0.01°, δ1 off by 40° with
 * δ3 kept: the attitude error is below 2 sin(20°)·0.01° = 0.0069°; the δ1 "error" is 40°. */
void test_ill_conditioned_split_is_a_small_attitude_error(void)
{
    const double nu = 0.01 * DEG;
    const double p = 0.7;
    const double s = 2.1;
    SimDcm truth;
    SimDcm est;
    double angle;
    double roll;
    SimDcmFromCone(p, nu, s - p, &truth);
    SimDcmFromCone(p + 40.0 * DEG, nu, s - (p + 40.0 * DEG), &est);
    SimAttitudeError(&est, &truth, &angle, &roll);
    TEST_ASSERT_TRUE(angle < 0.0069 * DEG);
    TEST_ASSERT_TRUE(fabs(roll) < 0.0069 * DEG);
    TEST_ASSERT_TRUE(angle > 0.0);
}

void test_quaternion_from_dcm_all_branches(void)
{
    /* rotations of ~180° about each axis exercise each of Shepperd's branches */
    static const double axes[4][3] = {
        { 1.0, 0.0, 0.0 }, { 0.0, 1.0, 0.0 }, { 0.0, 0.0, 1.0 }, { 0.6, 0.0, 0.8 }
    };
    uint32_t i;
    for (i = 0u; i < 4u; ++i) {
        const double ang = 3.0;
        const double s = sin(ang / 2.0);
        const double q[4] = { cos(ang / 2.0), s * axes[i][0], s * axes[i][1], s * axes[i][2] };
        SimDcm c;
        SimQuat out;
        /* the DCM of q, written out from the quaternion rotation formula */
        c.m[0][0] = 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]);
        c.m[0][1] = 2.0 * (q[1] * q[2] - q[0] * q[3]);
        c.m[0][2] = 2.0 * (q[1] * q[3] + q[0] * q[2]);
        c.m[1][0] = 2.0 * (q[1] * q[2] + q[0] * q[3]);
        c.m[1][1] = 1.0 - 2.0 * (q[1] * q[1] + q[3] * q[3]);
        c.m[1][2] = 2.0 * (q[2] * q[3] - q[0] * q[1]);
        c.m[2][0] = 2.0 * (q[1] * q[3] - q[0] * q[2]);
        c.m[2][1] = 2.0 * (q[2] * q[3] + q[0] * q[1]);
        c.m[2][2] = 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]);
        SimQuatFromDcm(&c, &out);
        TEST_ASSERT_DOUBLE_WITHIN(1e-14, q[0], out.w);
        TEST_ASSERT_DOUBLE_WITHIN(1e-14, q[1], out.x);
        TEST_ASSERT_DOUBLE_WITHIN(1e-14, q[2], out.y);
        TEST_ASSERT_DOUBLE_WITHIN(1e-14, q[3], out.z);
    }
}
