// The mass, centre of mass and inertia of the rigid body, as the <mass> element gives them.
#pragma once

#include "math/rotation.h"
#include "xml/document.h"

namespace kestrel {

struct MassProperties {
    double mass = 0.0;               // [kg]
    Vec3 cm_bas = Vec3::Zero();      // centre of mass from the body reference point, body axes [m]
    Mat3 inertia_cm = Mat3::Zero();  // inertia tensor about the centre of mass, body axes [kg·m²]
};

// Reads <mass>: <total>, <center_of_mass>, <inertia> with <ixx> <iyy> <izz> and the products of
// inertia <ixy> <ixz> <iyz> written as the integrals ∫xy dm (eq. 2.20: the tensor holds their
// negatives). Fails at the element for a non-positive mass, an inertia that is not positive definite,
// or principal moments that break the triangle inequality (no real body has them).
MassProperties read_mass_properties(const XmlNode& node);

// Builds the tensor from moments and products (products as ∫xy dm).
Mat3 inertia_tensor(double ixx, double iyy, double izz, double ixy, double ixz, double iyz);

// Checks a tensor is a physical inertia; returns an empty string or what is wrong.
std::string inertia_problem(const Mat3& inertia);

} // namespace kestrel
