#include "dynamics/mass_properties.h"

#include <Eigen/Eigenvalues>

#include <sstream>

namespace kestrel {

Mat3 inertia_tensor(double ixx, double iyy, double izz, double ixy, double ixz, double iyz)
{
    Mat3 i;
    i << ixx, -ixy, -ixz, -ixy, iyy, -iyz, -ixz, -iyz, izz;
    return i;
}

std::string inertia_problem(const Mat3& inertia)
{
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(inertia);
    const Vec3 p = eig.eigenvalues();
    std::ostringstream msg;
    if (!(p.minCoeff() > 0.0)) {
        msg << "inertia tensor is not positive definite (principal moments " << p[0] << ", " << p[1] << ", " << p[2]
            << " kg*m2)";
        return msg.str();
    }
    if (p.minCoeff() < min_principal_moment || p.maxCoeff() > max_principal_moment) {
        msg << "inertia out of range: principal moments " << p[0] << ", " << p[1] << ", " << p[2]
            << " kg*m2; each must lie within " << min_principal_moment << " … " << max_principal_moment << " kg*m2";
        return msg.str();
    }
    // Each principal moment is at most the sum of the other two; allow for rounding of a flat plate.
    const double tol = 1e-9 * p.sum();
    if (p[0] + p[1] < p[2] - tol) {
        msg << "inertia breaks the triangle inequality: principal moments " << p[0] << " + " << p[1] << " < " << p[2]
            << " kg*m2";
        return msg.str();
    }
    return {};
}

MassProperties read_mass_properties(const XmlNode& node)
{
    MassProperties m;
    const auto total = node.required_child("total");
    m.mass = total.quantity(dim::mass);
    if (!(m.mass > 0.0))
        total.fail("mass must be positive, got " + total.text());
    if (m.mass < min_body_mass || m.mass > max_body_mass) {
        std::ostringstream msg;
        msg << "mass must lie within " << min_body_mass << " … " << max_body_mass << " kg, got " << m.mass << " kg";
        total.fail(msg.str());
    }
    if (auto cm = node.child("center_of_mass"))
        m.cm_bas = cm->vector3(dim::length);

    const auto in = node.required_child("inertia");
    const auto u = in.attribute("unit");
    const char* unit = u ? u->c_str() : nullptr;
    auto moment = [&](const char* name, bool required) {
        if (!required) {
            auto c = in.child(name);
            return c ? c->quantity(dim::inertia, unit) : 0.0;
        }
        return in.child_quantity(name, dim::inertia, unit);
    };
    const double ixx = moment("ixx", true), iyy = moment("iyy", true), izz = moment("izz", true);
    const double ixy = moment("ixy", false), ixz = moment("ixz", false), iyz = moment("iyz", false);
    m.inertia_cm = inertia_tensor(ixx, iyy, izz, ixy, ixz, iyz);
    if (const auto problem = inertia_problem(m.inertia_cm); !problem.empty())
        in.fail(problem);
    return m;
}

} // namespace kestrel
