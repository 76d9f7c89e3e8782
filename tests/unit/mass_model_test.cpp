// The 6×6 mass matrix of eq. 2.24 inverted by blocks: checked against the matrix itself.
#include <catch2/catch.hpp>

#include "dynamics/mass_model.h"

using namespace kestrel;

TEST_CASE("the block inverse of the eq. 2.24 mass matrix is its inverse, centre of mass off the origin", "[dynamics]")
{
    MassSum sum;
    sum.add_point(900.0, Vec3(0.3, -0.05, 0.12));
    sum.add_point(150.0, Vec3(-2.0, 0.4, -0.3));
    sum.inertia_o += Vec3(1300.0, 1800.0, 2700.0).asDiagonal();
    sum.inertia_o(0, 2) = sum.inertia_o(2, 0) = 40.0;
    const MassModel model(sum);

    Mat6 matrix;
    const Mat3 s_cross = skew(sum.first_moment_bas);
    matrix << sum.mass * Mat3::Identity(), -s_cross, s_cross, sum.inertia_o;
    const Mat6 product = matrix * model.inverse;
    CHECK((product - Mat6::Identity()).cwiseAbs().maxCoeff() < 1e-13);
    CHECK((model.inverse - model.inverse.transpose()).cwiseAbs().maxCoeff() < 1e-15);
    CHECK(model.cm_bas.isApprox(sum.first_moment_bas / sum.mass));
}
