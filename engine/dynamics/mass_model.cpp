#include "dynamics/mass_model.h"

namespace kestrel {

MassModel::MassModel(const MassProperties& p)
    : mass(p.mass), first_moment_bas(p.mass * p.cm_bas), cm_bas(p.cm_bas)
{
    // Steiner: I_O = I_CM + m (|r|² 1 − r rᵀ).
    inertia_o = p.inertia_cm + p.mass * (p.cm_bas.squaredNorm() * Mat3::Identity() - p.cm_bas * p.cm_bas.transpose());
    const Mat3 s_cross = skew(first_moment_bas);
    matrix.topLeftCorner<3, 3>() = mass * Mat3::Identity();
    matrix.topRightCorner<3, 3>() = -s_cross;  // Ω̇ × S
    matrix.bottomLeftCorner<3, 3>() = s_cross; // S × V̇
    matrix.bottomRightCorner<3, 3>() = inertia_o;
    inverse = Eigen::LLT<Mat6>(matrix).solve(Mat6::Identity());
}

} // namespace kestrel
