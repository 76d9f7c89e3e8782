#include "math/rotation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kestrel {
namespace {

// fdlibm's s_atan.c: atan(x) for x >= 0 by reduction to |x| < 7/16 about atan(1/2), atan(1), atan(3/2)
// (each split into a high and a low part) and an odd polynomial of degree 23 (error below 1 ulp).
constexpr double atan_hi[4] = {4.63647609000806093515e-01, 7.85398163397448278999e-01, 9.82793723247329054082e-01,
                               1.57079632679489655800e+00};
constexpr double atan_lo[4] = {2.26987774529616870924e-17, 3.06161699786838301793e-17, 1.39033110312309984516e-17,
                               6.12323399573676603587e-17};
constexpr double atan_poly[11] = {3.33333333333329318027e-01,  -1.99999999998764832476e-01, 1.42857142725034663711e-01,
                                  -1.11111104054623557880e-01, 9.09088713343650656196e-02,  -7.69187620504482999495e-02,
                                  6.66107313738753120669e-02,  -5.83357013379057348645e-02, 4.97687799461593236017e-02,
                                  -3.65315727442169155270e-02, 1.62858201153657823623e-02};

double atan_non_negative(double x)
{
    int id = -1;
    if (x >= 0.4375) {
        if (x < 0.6875) {
            id = 0;
            x = (2.0 * x - 1.0) / (2.0 + x);
        } else if (x < 1.1875) {
            id = 1;
            x = (x - 1.0) / (x + 1.0);
        } else if (x < 2.4375) {
            id = 2;
            x = (x - 1.5) / (1.0 + 1.5 * x);
        } else {
            id = 3;
            x = -1.0 / x;
        }
    }
    const double* c = atan_poly;
    const double z = x * x, w = z * z;
    // Odd and even coefficients apart, as fdlibm does, for a shorter dependency chain.
    const double s1 = z * (c[0] + w * (c[2] + w * (c[4] + w * (c[6] + w * (c[8] + w * c[10])))));
    const double s2 = w * (c[1] + w * (c[3] + w * (c[5] + w * (c[7] + w * c[9]))));
    if (id < 0)
        return x - x * (s1 + s2);
    return atan_hi[id] - ((x * (s1 + s2) - atan_lo[id]) - x);
}

} // namespace

double fast_atan2(double y, double x)
{
    constexpr double inf = std::numeric_limits<double>::infinity();
    // |y/x| is finite and positive unless an input is zero, infinite or NaN (or the ratio underflows).
    const double t = std::abs(y) / std::abs(x);
    if (!(t > 0.0 && t < inf)) {
        if (y == 0.0 && x > 0.0)
            return y; // the common zero, with its sign
        return std::atan2(y, x);
    }
    const double a = atan_non_negative(t);
    // π − a with π's low part, as fdlibm's e_atan2.c.
    constexpr double pi_hi = 3.14159265358979311600e+00, pi_lo = 1.2246467991473531772e-16;
    const double r = x > 0.0 ? a : pi_hi - (a - pi_lo);
    return y < 0.0 ? -r : r;
}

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

EulerAngles dcm_to_euler(const Mat3& m, unsigned which)
{
    EulerAngles e;
    const double s = std::clamp(-m(0, 2), -1.0, 1.0);
    if (which & euler_pitch)
        e.pitch = std::asin(s);
    if (std::abs(s) > 1.0 - 1e-12) {
        // Gimbal lock: only Ψ − Φ (or Ψ + Φ) is defined; put it all in the yaw.
        if (which & euler_yaw)
            e.yaw = fast_atan2(-m(1, 0), m(1, 1));
    } else {
        if (which & euler_roll)
            e.roll = fast_atan2(m(1, 2), m(2, 2));
        if (which & euler_yaw)
            e.yaw = fast_atan2(m(0, 1), m(0, 0));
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
