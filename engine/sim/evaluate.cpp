// One evaluation of the vehicle at a state (an RK4 stage, a step's end, or a full evaluation): the
// frames, air and core signals, every component the stage plan runs, the shafts, and the rigid body's
// derivative (eq. 2.3-2.4 for the loads, eq. 2.19-2.28 for the motion).
#include "sim/simulation.h"

#include "atmosphere/airspeed.h"
#include "earth/gravity.h"
#include "sim/derived_signals.h"

#include <type_traits>

namespace kestrel {

void Simulation::evaluate(const double* x, double* xdot, double t, StageKind kind)
{
    const bool later_stage = kind == StageKind::inner;
    const Planet& planet = env_.planet;
    const CoreSignals& cs = vehicle_->core;
    double* sig = signals_.data();

    const Eigen::Map<const Vec3> r_ecef(x + rigid::pos);
    const Eigen::Map<const Quat> att(x + rigid::att);
    const Eigen::Map<const Vec3> vel_bas(x + rigid::vel);
    const Eigen::Map<const Vec3> omg_bas(x + rigid::omg);

    const Mat3 ecef2bas = quat_to_dcm(att);
    // Only the wind and the ground need the local NED axes; otherwise the height is all a stage needs.
    const bool windy = !env_.wind.calm();
    const bool local = windy || vehicle_->needs_local_frame || vehicle_->derived_in_stage;
    // Latitude and longitude themselves only for components that read them (the axes do without).
    const bool angles = (vehicle_->derived_stage_groups & derived::position) != 0;
    // Without a local frame only its height is written; the rest is read only where `local` holds.
    GeodeticFrame& frame = frame_;
    if (local)
        geodetic_frame(planet, r_ecef, angles, frame);
    else
        frame.geo.h = ecef_to_height(planet, r_ecef);
    const Geodetic& geo = frame.geo;
    const auto ned2ecef = frame.ecef2ned.transpose(); // an expression: no copy unless used
    const AirState air = later_stage ? env_.atmosphere.at_geometric_height_near(geo.h, air_anchor_)
                                     : env_.atmosphere.at_geometric_height(geo.h);

    const Vec3 omg_earth_bas = ecef2bas.col(2) * planet.omega;
    const Vec3 omg_rel_bas = omg_bas - omg_earth_bas;

    // The view lives with the simulation: what a stage does not set (the frames without a local
    // frame) keeps its initial value, and nothing is built afresh per stage.
    FlightView& view = view_;
    view.time = t;
    view.vel_bas = vel_bas;
    view.vel_air_bas = vel_bas;
    const Vec3 wind_ned = windy ? env_.wind.wind_ned(geo.h, &hints_[vehicle_->component_hints]) : Vec3::Zero();
    if (windy)
        view.vel_air_bas -= ecef2bas * (ned2ecef * wind_ned);
    if (local) {
        view.ned2bas = ecef2bas * ned2ecef;
        if (env_.ground.slope == 0.0) {
            view.ground_up_bas = -view.ned2bas.col(2);
            view.ground_distance = geo.h - env_.ground.elevation;
        } else {
            view.ground_up_bas = ecef2bas * ground_up_ecef_;
            view.ground_distance = ground_up_ecef_.dot(r_ecef - ground_anchor_ecef_);
        }
    }
    view.omg_bas = omg_bas;
    view.omg_rel_bas = omg_rel_bas;
    view.ecef2bas = ecef2bas;
    view.height = geo.h;
    view.height_agl = geo.h - env_.ground.elevation;
    view.ground = &env_.ground;
    view.air = air;
    view.airspeed = view.vel_air_bas.norm();
    view.mach = view.airspeed / air.speed_of_sound;
    view.dynamic_pressure = 0.5 * air.density * view.airspeed * view.airspeed;
    const std::uint8_t* wanted = plan_.wanted(kind);
    const bool motion = !later_stage || later_writes_.motion, air_data = !later_stage || later_writes_.air;
    const bool loads = !later_stage;

    sig[cs.time] = t;
    if (motion) {
        sig[cs.height] = geo.h;
        sig[cs.height_agl] = view.height_agl;
        for (int i = 0; i < 3; ++i) {
            sig[(&cs.u)[i]] = vel_bas[i];
            sig[(&cs.p)[i]] = omg_rel_bas[i];
            sig[(&cs.p_inertial)[i]] = omg_bas[i];
        }
    }
    if (air_data) {
        sig[cs.temperature] = air.temperature;
        sig[cs.pressure] = air.pressure;
        sig[cs.density] = air.density;
        sig[cs.speed_of_sound] = air.speed_of_sound;
        sig[cs.dynamic_viscosity] = air.dynamic_viscosity;
        sig[cs.kinematic_viscosity] = air.kinematic_viscosity;
        sig[cs.true_airspeed] = view.airspeed;
        sig[cs.mach] = view.mach;
        sig[cs.dynamic_pressure] = view.dynamic_pressure;
    }

    // What the components read, from what this evaluation has computed already: the values are those
    // derived_inputs() would give from the state. Stages 2-4 need only those their components read.
    const std::uint32_t derived_groups = later_stage ? derived_inner_groups_ : vehicle_->derived_stage_groups;
    if (derived_groups != 0) {
        const DerivedInputs in{r_ecef, ecef2bas, vel_bas, geo, frame.ecef2ned, wind_ned, view.ned2bas};
        write_derived_signals(cs, env_, in, derived_groups, sig, wanted);
    }

    // Forces and moments about O from every component (eq. 2.3-2.4).
    Vec3 for_bas = Vec3::Zero(), mom_bas = Vec3::Zero();
    Vec3 aero_for_bas = Vec3::Zero(), aero_mom_bas = Vec3::Zero();
    ForceMoment unused; // what components that make no force are handed
    const double* z = z_.data();
    if (has_shafts_)
        shafts_.give_speeds(x, rigid::count, links_.data());
    // RK4 stages 2-4 fill no step cache (unless unscheduled): their loop has no test for it.
    const auto run = [&](auto fills_caches) {
        for (StageSlot& c : plan_.slots(kind)) {
            if (c.signal_map) {
                static_cast<const SignalMap*>(c.component)->evaluate_signals(sig, z + c.discrete_offset, c.io.hints);
                continue;
            }
            ComponentIo& io = c.io;
            if (fills_caches && c.fill_cache)
                c.component->fill_cache(sig, io.hints, c.cache);
            io.x = x + c.state_offset;
            io.xdot = xdot + c.state_offset;
            io.z = z + c.discrete_offset;
            if (c.loads == Loads::none) {
                c.component->evaluate(view, io, unused);
                continue;
            }
            ForceMoment fm;
            c.component->evaluate(view, io, fm);
            for_bas += fm.for_bas;
            mom_bas += fm.mom_bas;
            if (loads && c.loads == Loads::aerodynamic) { // their total is a signal only
                aero_for_bas += fm.for_bas;
                aero_mom_bas += fm.mom_bas;
            }
        }
    };
    if (later_stage && !unscheduled_)
        run(std::false_type{});
    else
        run(std::true_type{});
    if (has_shafts_)
        mom_bas += shafts_.loads(x, rigid::count, links_.data(), omg_bas, xdot, loads ? sig : nullptr);
    const Vec3& cm_bas = mass_.cm_bas;
    if (loads) {
        const Vec3 aero_mom_cm = aero_mom_bas - cm_bas.cross(aero_for_bas);
        for (int i = 0; i < 3; ++i) {
            sig[cs.aero_force[i]] = aero_for_bas[i];
            sig[cs.aero_moment[i]] = aero_mom_cm[i];
        }
        // Specific force: everything but gravitation, per unit mass (what an accelerometer at the CM reads).
        const double per_g0 = 1.0 / (mass_.mass * StandardAtmosphere1976::g0);
        sig[cs.load_factor[0]] = for_bas[0] * per_g0;
        sig[cs.load_factor[1]] = for_bas[1] * per_g0;
        sig[cs.load_factor[2]] = -for_bas[2] * per_g0;
    }
    last_ground_up_bas_ = view.ground_up_bas;
    last_ground_distance_ = view.ground_distance;

    const Vec3 grav_ecef = rigid_body_derivative(planet, mass_, x, ecef2bas, omg_earth_bas, omg_rel_bas,
                                                 {for_bas, mom_bas}, xdot);
    if (loads)
        sig[cs.gravity] = grav_ecef.norm();
}

} // namespace kestrel
