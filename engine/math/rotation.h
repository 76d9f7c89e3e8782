// Passive rotations (section 1.1): a matrix named a2b turns a vector's components in axes a into its
// components in axes b, v_b = a2b * v_a. A quaternion att_a2b describes the same rotation.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace kestrel {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Quaternion as [e0, ex, ey, ez] (scalar first), the order of eq. 2.28.
using Quat = Eigen::Vector4d;

struct EulerAngles {
    double roll = 0.0;  // Φ
    double pitch = 0.0; // Θ
    double yaw = 0.0;   // Ψ
};

// atan2(y, x) to within 1 ulp in about a third of the instructions of the libm one (fdlibm's
// reduction and polynomial): angles of attack, sideslip, latitude and Euler angles need one to four per
// evaluation each. Zeros, infinities and NaN give exactly what std::atan2 gives.
double fast_atan2(double y, double x);

// T(Φ, Θ, Ψ) of eq. 1.4: the passive rotation from a frame (e.g. NED) to the frame turned by the
// Tait-Bryan angles ψ-θ-φ in z-y-x order (e.g. body axes).
Mat3 euler_to_dcm(const EulerAngles& e);

// Inverse of eq. 1.4. Θ is kept in [-90°, 90°], Φ and Ψ in (-180°, 180°]; at Θ = ±90° the roll is 0.
// `which` picks the angles to compute (euler_roll | euler_pitch | euler_yaw); the others are left 0.
enum : unsigned { euler_roll = 1, euler_pitch = 2, euler_yaw = 4, euler_all = 7 };
EulerAngles dcm_to_euler(const Mat3& a2b, unsigned which = euler_all);

// The passive rotation matrix of a unit quaternion (eq. 2.28 uses the same sign convention):
// C = (e0² − e·e) I + 2 e eᵀ − 2 e0 [e×]. A non-unit quaternion is normalised on the way.
Mat3 quat_to_dcm(const Quat& q);

// Shepperd's method: the quaternion of a passive rotation matrix, with e0 >= 0.
Quat dcm_to_quat(const Mat3& a2b);

// Eq. 2.28: rate of the attitude quaternion for body rates omg_bas = [p, q, r] of the body axes
// relative to the frame the quaternion starts from.
inline Quat quat_rate(const Quat& e, const Vec3& omg_bas)
{
    const double p = omg_bas.x(), q = omg_bas.y(), r = omg_bas.z();
    return Quat(-0.5 * (p * e[1] + q * e[2] + r * e[3]),
                -0.5 * (-p * e[0] - r * e[2] + q * e[3]),
                -0.5 * (-q * e[0] + r * e[1] - p * e[3]),
                -0.5 * (-r * e[0] - q * e[1] + p * e[2]));
}

// Passive rotation about the z axis by angle a (eq. 1.3).
Mat3 rotation_z(double a);

inline Mat3 skew(const Vec3& v)
{
    Mat3 m;
    m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
    return m;
}

} // namespace kestrel
