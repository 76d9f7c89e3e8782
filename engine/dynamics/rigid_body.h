// The rigid body's equations of motion (eq. 2.21-2.28) with the Earth's rotation: from the state, the
// total force and moment about the body reference point O, and the mass model, the derivatives of the
// ECEF position, the attitude quaternion, the body-axis velocity and the inertial body rates.
#pragma once

#include "dynamics/mass_model.h"
#include "earth/gravity.h"
#include "earth/planet.h"
#include "math/rotation.h"

namespace kestrel {

// The rigid body's part of the state vector.
namespace rigid {
inline constexpr std::size_t pos = 0;  // r_ecef [m]
inline constexpr std::size_t att = 3;  // att_ecef2bas quaternion [e0 ex ey ez]
inline constexpr std::size_t vel = 7;  // vel_bas, relative to the Earth [m/s]
inline constexpr std::size_t omg = 10; // omg_bas, relative to inertial space [rad/s]
inline constexpr std::size_t count = 13;
} // namespace rigid

struct RigidBodyLoads {
    Vec3 for_bas;  // every force but gravitation [N]
    Vec3 mom_bas;  // their moment about O [N·m]
};

// Writes xdot[0, rigid::count) for state x. `ecef2bas` and `omg_rel_bas` are those of x (the caller has
// them already). Returns the gravitational acceleration at the centre of mass, ECEF axes.
// Inlined into the stage (GCC and Clang): the call and its arguments cost the sphere's step 1 %.
[[gnu::always_inline]] inline Vec3 rigid_body_derivative(const Planet& planet, const MassModel& mass, const double* x,
                                                         const Mat3& ecef2bas, const Vec3& omg_earth_bas,
                                                         const Vec3& omg_rel_bas, const RigidBodyLoads& loads,
                                                         double* xdot)
{
    const Eigen::Map<const Vec3> r_ecef(x + rigid::pos);
    const Eigen::Map<const Quat> att(x + rigid::att);
    const Eigen::Map<const Vec3> vel_bas(x + rigid::vel);
    const Eigen::Map<const Vec3> omg_bas(x + rigid::omg);

    // Gravitation acts at the centre of mass, so it is evaluated there; its moment about O is S × g.
    // With the centre of mass at O (S = 0: a sphere, a NASA brick) every term in S vanishes, and so do
    // the off-diagonal blocks of the inverse mass matrix.
    const Vec3& s_bas = mass.first_moment_bas;
    const bool centred = s_bas.x() == 0.0 && s_bas.y() == 0.0 && s_bas.z() == 0.0;
    const Vec3 grav_ecef =
        gravitation_ecef(planet, centred ? Vec3(r_ecef) : Vec3(r_ecef + ecef2bas.transpose() * mass.cm_bas));

    // Inertial acceleration of O is V̇ + (Ω + ω_e) × V + ω_e × (ω_e × r): the body-frame derivative of
    // the Earth-relative velocity plus the transport, Coriolis and centrifugal terms. The centrifugal
    // term joins the gravitation before one turn into body axes: g − ω_e × (ω_e × r), with ω_e along
    // ECEF z, is (g_x + ω²x, g_y + ω²y, g_z). What the body accelerates by, besides its loads, is then
    // a = g − ω_e × (ω_e × r) − (Ω + ω_e) × V.
    const double w = planet.omega;
    const Vec3 grav_app_ecef(grav_ecef.x() + w * (w * r_ecef.x()), grav_ecef.y() + w * (w * r_ecef.y()),
                             grav_ecef.z());
    const Vec3 acc_bas = ecef2bas * grav_app_ecef - (omg_bas + omg_earth_bas).cross(vel_bas);

    // Eq. 2.21-2.25 with those terms: M ṡ = R.
    Eigen::Map<Vec3> vel_dot(xdot + rigid::vel), omg_dot(xdot + rigid::omg);
    const Vec3 mom_rhs = loads.mom_bas - omg_bas.cross(mass.inertia_o * omg_bas);
    if (centred) {
        // M⁻¹'s force block is then I/m: a scalar.
        vel_dot = loads.for_bas * mass.inverse(0, 0) + acc_bas;
        omg_dot = mass.inverse.bottomRightCorner<3, 3>() * mom_rhs;
    } else {
        Vec6 rhs;
        rhs.head<3>() = loads.for_bas + mass.mass * acc_bas - omg_bas.cross(omg_bas.cross(s_bas));
        rhs.tail<3>() = mom_rhs + s_bas.cross(acc_bas);
        const Vec6 sdot = mass.inverse * rhs;
        vel_dot = sdot.head<3>();
        omg_dot = sdot.tail<3>();
    }

    // Eq. 2.26 (erratum): position rate in ECEF; eq. 2.28 with rates relative to ECEF.
    Eigen::Map<Vec3> pos_dot(xdot + rigid::pos);
    Eigen::Map<Quat> att_dot(xdot + rigid::att);
    pos_dot = ecef2bas.transpose() * vel_bas;
    att_dot = quat_rate(att, omg_rel_bas);
    return grav_ecef;
}


} // namespace kestrel
