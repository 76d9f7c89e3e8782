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

// The range of the body's mass and principal moments of inertia. The floors lie far below any vehicle
// (a milligram; a milligram a millimetre from its axis) and the ceilings far above (a million times a
// loaded supertanker), and between them the inverses and the cubes in the inverse of the tensor
// (mass_model.cpp) stay well inside the range of a double, so a mistaken 1e-300 fails at its element.
inline constexpr double min_body_mass = 1e-6;     // [kg]
inline constexpr double max_body_mass = 1e12;     // [kg]
inline constexpr double min_principal_moment = 1e-12; // [kg·m²]
inline constexpr double max_principal_moment = 1e24;  // [kg·m²]

// Reads <mass>: <total>, <center_of_mass>, <inertia> with <ixx> <iyy> <izz> and the products of
// inertia <ixy> <ixz> <iyz> written as the integrals ∫xy dm (eq. 2.20: the tensor holds their
// negatives). Fails at the element for a non-positive mass or one out of range, an inertia that is not positive definite,
// or principal moments that break the triangle inequality (no real body has them).
MassProperties read_mass_properties(const XmlNode& node);

// Builds the tensor from moments and products (products as ∫xy dm).
Mat3 inertia_tensor(double ixx, double iyy, double izz, double ixy, double ixz, double iyz);

// Checks a tensor is a physical inertia within the range above; returns an empty string or what is wrong.
std::string inertia_problem(const Mat3& inertia);

} // namespace kestrel
