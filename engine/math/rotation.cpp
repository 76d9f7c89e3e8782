#include "math/rotation.h"

#include <algorithm>
#include <cmath>

namespace kestrel {

Mat3 euler_to_dcm(const EulerAngles& e)
{
    const double sf = std::sin(e.roll), cf = std::cos(e.roll);
    const double st = std::sin(e.pitch), ct = std::cos(e.pitch);
    const double sp = std::sin(e.yaw), cp = std::cos(e.yaw);
    Mat3 m;
    m << ct * cp, ct * sp, -st,
        cp * sf * st - cf * sp, cf * cp + sf * st * sp, ct * sf,
        sf * sp + cf * cp * st, cf * st * sp - cp * sf, cf * ct;
    return m;
}

EulerAngles dcm_to_euler(const Mat3& m)
{
    EulerAngles e;
    const double s = std::clamp(-m(0, 2), -1.0, 1.0);
    e.pitch = std::asin(s);
    if (std::abs(s) > 1.0 - 1e-12) {
        // Gimbal lock: only Ψ − Φ (or Ψ + Φ) is defined; put it all in the yaw.
        e.roll = 0.0;
        e.yaw = std::atan2(-m(1, 0), m(1, 1));
    } else {
        e.roll = std::atan2(m(1, 2), m(2, 2));
        e.yaw = std::atan2(m(0, 1), m(0, 0));
    }
    return e;
}

Mat3 quat_to_dcm(const Quat& q)
{
    const double n2 = q.squaredNorm();
    const double e0 = q[0], ex = q[1], ey = q[2], ez = q[3];
    const double s = 1.0 / n2;
    Mat3 m;
    m(0, 0) = (e0 * e0 + ex * ex - ey * ey - ez * ez) * s;
    m(1, 1) = (e0 * e0 - ex * ex + ey * ey - ez * ez) * s;
    m(2, 2) = (e0 * e0 - ex * ex - ey * ey + ez * ez) * s;
    m(0, 1) = 2.0 * (ex * ey + e0 * ez) * s;
    m(1, 0) = 2.0 * (ex * ey - e0 * ez) * s;
    m(0, 2) = 2.0 * (ex * ez - e0 * ey) * s;
    m(2, 0) = 2.0 * (ex * ez + e0 * ey) * s;
    m(1, 2) = 2.0 * (ey * ez + e0 * ex) * s;
    m(2, 1) = 2.0 * (ey * ez - e0 * ex) * s;
    return m;
}

Quat dcm_to_quat(const Mat3& m)
{
    // Pick the largest of 4e0², 4ex², 4ey², 4ez² to divide by (Shepperd 1978).
    const double tr = m.trace();
    const double t0 = 1.0 + tr, tx = 1.0 + 2.0 * m(0, 0) - tr, ty = 1.0 + 2.0 * m(1, 1) - tr,
                 tz = 1.0 + 2.0 * m(2, 2) - tr;
    Quat q;
    if (t0 >= tx && t0 >= ty && t0 >= tz) {
        const double e0 = 0.5 * std::sqrt(t0);
        const double f = 0.25 / e0;
        q << e0, (m(1, 2) - m(2, 1)) * f, (m(2, 0) - m(0, 2)) * f, (m(0, 1) - m(1, 0)) * f;
    } else if (tx >= ty && tx >= tz) {
        const double ex = 0.5 * std::sqrt(tx);
        const double f = 0.25 / ex;
        q << (m(1, 2) - m(2, 1)) * f, ex, (m(0, 1) + m(1, 0)) * f, (m(2, 0) + m(0, 2)) * f;
    } else if (ty >= tz) {
        const double ey = 0.5 * std::sqrt(ty);
        const double f = 0.25 / ey;
        q << (m(2, 0) - m(0, 2)) * f, (m(0, 1) + m(1, 0)) * f, ey, (m(1, 2) + m(2, 1)) * f;
    } else {
        const double ez = 0.5 * std::sqrt(tz);
        const double f = 0.25 / ez;
        q << (m(0, 1) - m(1, 0)) * f, (m(2, 0) + m(0, 2)) * f, (m(1, 2) + m(2, 1)) * f, ez;
    }
    if (q[0] < 0.0)
        q = -q;
    return q.normalized();
}

Mat3 rotation_z(double a)
{
    const double s = std::sin(a), c = std::cos(a);
    Mat3 m;
    m << c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0;
    return m;
}

} // namespace kestrel
