#include "components/mass/shape_inertia.h"

namespace kestrel {

Mat3 box_inertia(double m, double a, double b, double c)
{
    return Vec3(b * b + c * c, a * a + c * c, a * a + b * b).asDiagonal() * (m / 12.0);
}

Mat3 cylinder_inertia(double m, double r_out, double r_in, double l, int axis)
{
    const double r2 = r_out * r_out + r_in * r_in;
    Vec3 d = Vec3::Constant(m * (3.0 * r2 + l * l) / 12.0);
    d[axis] = 0.5 * m * r2;
    return d.asDiagonal();
}

Mat3 sphere_inertia(double m, double r_out, double r_in)
{
    // (R⁵ − r⁵)/(R³ − r³) written so that it stays exact as r → 0 and finite as r → R.
    const double q = r_in / r_out;
    const double ratio = (1.0 + q + q * q + q * q * q + q * q * q * q) / (1.0 + q + q * q);
    return Mat3::Identity() * (0.4 * m * r_out * r_out * ratio);
}

Mat3 steiner(const Mat3& i_cm, double m, const Vec3& r_bas)
{
    return i_cm + m * (r_bas.squaredNorm() * Mat3::Identity() - r_bas * r_bas.transpose());
}

} // namespace kestrel
