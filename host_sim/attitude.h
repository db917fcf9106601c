/*
 * attitude.h — the cone attitude as a rotation (DCM, quaternion) and the frame-independent attitude
 * error, for the host simulators (double precision).
 *
 * DCM of the cone attitude. C maps body coordinates into the cone (= inertial, at launch) frame,
 * its columns are the body axes x (longitudinal), y, z seen from the cone frame:
 *     C(δ1, δ2, δ3) = Rx(δ1) · Rz(δ2) · Rx(δ3 − δ1)
 * with Rx, Rz the right-handed (active) rotations about x and z. Derived from the paper's eq. (3):
 * with ω the body rate, Cᵀ·dC/dt = [ω×], and for this C
 *     ωx = δ̇1 (cos δ2 − 1) + δ̇3,
 *     ωy = −δ̇1 cos(δ1 − δ3) sin δ2 − δ̇2 sin(δ1 − δ3),
 *     ωz = −δ̇1 sin(δ1 − δ3) sin δ2 + δ̇2 cos(δ1 − δ3),
 * which is eq. (3) term by term (checked numerically for random angles and rates in
 * tests/unit/test_attitude.c; of the 16 forms Rx(±δ1)·R{y,z}(±δ2)·Rx(±(δ3 − δ1)) only this one
 * matches). The body x axis in the cone frame is (cos δ2, sin δ2 cos δ1, sin δ2 sin δ1).
 *
 * Attitude error. With C_est and C_true from the estimated and the true cone attitude, the error is
 * the body-frame rotation E = C_trueᵀ · C_est (the estimated body axes seen from the true body; its
 * inertial-frame twin C_est · C_trueᵀ has the same angle). If the estimate differs from the truth by
 * a roll ε about the body x axis only, E = Rx(ε). Reported:
 *   - the attitude error angle: the rotation angle of E, in [0, π] (from the quaternion,
 *     2·atan2(|q_v|, |q_w|), accurate also for small angles);
 *   - the roll error: the twist of E about the body x axis (swing–twist decomposition,
 *     2·atan2(q_x, q_w)), equal to the x component of E's rotation vector when the tilt part is
 *     small. Near a small δ2 the split between δ1 and δ3 is ill-conditioned (a δ1 error and an equal
 *     and opposite δ3 error are almost no rotation); these two are not.
 */
#ifndef SIM_ATTITUDE_H
#define SIM_ATTITUDE_H

typedef struct {
    double m[3][3]; /* m[row][column] */
} SimDcm;

typedef struct {
    double w, x, y, z; /* unit quaternion, w >= 0 */
} SimQuat;

/* C(δ1, δ2, δ3) from δ1, δ2 and ψ = δ3 − δ1 (rad; pass reduced angles for precision). */
void SimDcmFromCone(double precessionRad, double nutationRad, double spinMinusPrecessionRad,
                    SimDcm *out);

/* The inverse: δ1 in (−π, π], δ2 in [0, π], ψ = δ3 − δ1 in (−π, π]. δ1 and ψ are undefined for
 * δ2 = 0 (then δ1 = 0 and ψ = the roll). */
void SimConeFromDcm(const SimDcm *c, double *precessionRad, double *nutationRad,
                    double *spinMinusPrecessionRad);

/* out = a · b */
void SimDcmMul(const SimDcm *a, const SimDcm *b, SimDcm *out);
/* out = aᵀ · b */
void SimDcmMulTransA(const SimDcm *a, const SimDcm *b, SimDcm *out);
/* Right-handed rotation about the y axis by angle (rad). */
void SimDcmRotY(double angleRad, SimDcm *out);

/* Unit quaternion of a rotation matrix (Shepperd's method), sign chosen so that w >= 0. */
void SimQuatFromDcm(const SimDcm *c, SimQuat *q);

/* Attitude error between two DCMs (see above): angle of C_trueᵀ C_est in [0, π] and its twist
 * about the body x axis in [−π, π] (rad). */
void SimAttitudeError(const SimDcm *est, const SimDcm *truth, double *angleRad, double *rollRad);

#endif /* SIM_ATTITUDE_H */
