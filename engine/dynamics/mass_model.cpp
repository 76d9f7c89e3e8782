#include "dynamics/mass_model.h"

namespace kestrel {

MassSum mass_about_origin(const MassProperties& p)
{
    MassSum sum;
    sum.add_point(p.mass, p.cm_bas);
    sum.inertia_o += p.inertia_cm;
    return sum;
}

MassModel::MassModel(const MassSum& sum)
    : mass(sum.mass), first_moment_bas(sum.first_moment_bas), cm_bas(sum.first_moment_bas / sum.mass),
      inertia_o(sum.inertia_o)
{
    const Mat3 s_cross = skew(first_moment_bas);
    Mat6 matrix; // eq. 2.24
    matrix.topLeftCorner<3, 3>() = mass * Mat3::Identity();
    matrix.topRightCorner<3, 3>() = -s_cross;  // Ω̇ × S
    matrix.bottomLeftCorner<3, 3>() = s_cross; // S × V̇
    matrix.bottomRightCorner<3, 3>() = inertia_o;
    inverse = Eigen::LLT<Mat6>(matrix).solve(Mat6::Identity());
}

} // namespace kestrel
