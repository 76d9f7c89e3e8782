#include "trim/trim_problem.h"

#include "earth/geodetic.h"
#include "sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace kestrel {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// A component may one day mark a state as not trimmable (a flag on StateInfo); until then every
// state takes part except those of dimension mass: fuel drains in any steady flight.
template <class Info>
bool trimmable(const Info& info)
{
    if constexpr (requires { info.trimmable; }) {
        if (!info.trimmable)
            return false;
    }
    return !(info.dim == dim::mass);
}

// The true airspeed that gives `cas` at this pressure and speed of sound (subsonic, as airspeed.h).
double true_from_calibrated(double cas, const AirState& air)
{
    using Atm = StandardAtmosphere1976;
    const double a0 = std::sqrt(Atm::gamma * Atm::R_star * Atm::T0 / Atm::M0);
    const double qc = Atm::p0 * (std::pow(1.0 + 0.2 * (cas / a0) * (cas / a0), 3.5) - 1.0);
    const double m2 = 5.0 * (std::pow(qc / air.pressure + 1.0, 2.0 / 7.0) - 1.0);
    if (!(m2 < 1.0))
        throw std::invalid_argument("trim: the calibrated airspeed is supersonic at the trim height");
    return std::sqrt(m2) * air.speed_of_sound;
}

// Rotation of the local NED axes relative to the Earth when moving at vel_ned (in NED axes): flying
// at constant height and heading over a curved Earth turns the body at this rate.
Vec3 transport_rate_ned(const Planet& planet, double lat, double h, const Vec3& vel_ned)
{
    const double s = std::sin(lat);
    const double w = 1.0 - planet.e2 * s * s;
    const double n = planet.a / std::sqrt(w);                        // prime vertical radius
    const double m = planet.a * (1.0 - planet.e2) / (w * std::sqrt(w)); // meridian radius
    return Vec3(vel_ned.y() / (n + h), -vel_ned.x() / (m + h), -vel_ned.y() * std::tan(lat) / (n + h));
}

} // namespace

TrimProblem::TrimProblem(Simulation& sim, const InitialConditions& base, const TrimTarget& target, double start_time)
    : sim_(sim), target_(target), base_(base), start_time_(start_time)
{
    using Mode = TrimTarget::Mode;
    const Vehicle& vehicle = sim.vehicle();
    const bool ground = target.mode == Mode::ground;
    bool has_track = false;
    height_ = target.height.value_or(base.position.h);
    heading_ = target.heading.value_or(base.heading.value_or(base.attitude.yaw));
    if (const std::string why = target_error(target); !why.empty())
        throw std::invalid_argument("trim: " + why);
    if (!ground) {
        const AirState air = sim.environment().atmosphere.at_geometric_height(height_);
        airspeed_ = target.airspeed_kind == TrimTarget::Airspeed::calibrated
                        ? true_from_calibrated(target.airspeed, air) : target.airspeed;
        attitude_ = resolved_unknowns(target, airspeed_) == TrimTarget::Unknowns::attitude;
        if (!attitude_ && !(airspeed_ > 0.0))
            throw std::invalid_argument("trim: alpha is not defined at zero airspeed; trim a hover with unknowns=attitude");
        // The climb rate is relative to the Earth; relative to the air it is that plus the wind's down
        // component, and the air-relative velocity has to hold it.
        TableHint hints[3] = {0, 0, 0};
        const double wind_down = sim.environment().wind.calm() ? 0.0 : sim.environment().wind.wind_ned(height_, hints).z();
        const double v_up = target.mode == Mode::climb ? 0.0 : target.climb_rate + wind_down;
        if (!(std::abs(v_up) <= airspeed_))
            throw std::invalid_argument("trim: the climb rate relative to the air, " + std::to_string(v_up) +
                                        " m/s, exceeds the true airspeed, " + std::to_string(airspeed_) + " m/s");
        // In a hover and straight up or down the air-relative velocity has no horizontal direction.
        has_track = std::abs(v_up) < airspeed_;
        if (attitude_ && !has_track && target.sideslip != 0.0)
            throw std::invalid_argument("trim: sideslip has no meaning in a hover or a vertical climb or descent");
    }

    sim.reset(base, start_time);
    base_states_.assign(sim.state().begin() + rigid::count, sim.state().end());

    for (const auto& c : target.controls) {
        const SignalInfo& info = vehicle.signals.info(c.signal);
        if (info.access != SignalAccess::input)
            throw std::invalid_argument("trim: '" + info.name + "' is not an input signal");
        if (!(c.min < c.max))
            throw std::invalid_argument("trim: the range of '" + info.name + "' is empty");
        const double guess = c.initial.value_or(std::isfinite(c.min + c.max) ? 0.5 * (c.min + c.max) : 0.0);
        const double range = std::isfinite(c.max - c.min) ? c.max - c.min : 1.0;
        add_unknown(info.name, info.dim, guess, c.min, c.max, 1e-6 * range);
    }
    for (const auto& s : target.settings)
        if (vehicle.signals.info(s.signal).access != SignalAccess::input)
            throw std::invalid_argument("trim: '" + vehicle.signals.info(s.signal).name + "' is not an input signal");

    using Axes = TrimTarget::Axes;
    const bool climb = target.mode == Mode::climb;
    const std::size_t controls_for_all = climb ? 3 : 4;
    const bool all_axes = ground || target.mode == Mode::turn || target.axes == Axes::all ||
                          (target.axes == Axes::automatic && target.controls.size() >= controls_for_all);
    if (target.mode == Mode::turn && target.axes == Axes::longitudinal)
        throw std::invalid_argument("trim: a turn balances all six axes, not the longitudinal ones only");
    rows_ = all_axes ? std::vector<int>{0, 1, 2, 3, 4, 5} : std::vector<int>{0, 2, 4};
    tolerance_ = target.tolerance.value_or(ground ? 1e-6 : 1e-8);
    if (!(tolerance_ > 0.0))
        throw std::invalid_argument("trim: the tolerance must be positive");

    if (ground) {
        height_index_ = static_cast<int>(unknowns_.size());
        add_unknown("position/height", dim::length, height_, -inf, inf, 1e-6);
        pitch_ = static_cast<int>(unknowns_.size());
        add_unknown("attitude/pitch", dim::angle, base.attitude.pitch, -target.max_pitch, target.max_pitch, 1e-7);
        roll_ = static_cast<int>(unknowns_.size());
        add_unknown("attitude/roll", dim::angle, base.attitude.roll, -target.max_roll, target.max_roll, 1e-7);
    } else {
        const double alpha0 = 0.05; // a cruise's α, and the pitch's first guess in both parametrizations
        if (!attitude_) {
            alpha_ = static_cast<int>(unknowns_.size());
            add_unknown("aero/alpha", dim::angle, alpha0, -target.max_alpha, target.max_alpha, 1e-7);
        }
        pitch_ = static_cast<int>(unknowns_.size());
        add_unknown("attitude/pitch", dim::angle, alpha0, -target.max_pitch, target.max_pitch, 1e-7);
        if (target.mode == Mode::turn) {
            // First guess: the coordinated level turn, ψ̇ = g tan Φ / V.
            turn_rate_ = static_cast<int>(unknowns_.size());
            add_unknown("attitude/turn-rate", dim::angular_velocity, 9.80665 * std::tan(target.bank) / airspeed_,
                        -target.max_turn_rate, target.max_turn_rate, 1e-8);
        } else if (all_axes) {
            roll_ = static_cast<int>(unknowns_.size());
            add_unknown("attitude/roll", dim::angle, 0.0, -target.max_roll, target.max_roll, 1e-7);
        }
        // Attitude: the track sets the sideslip. With the wings held level (longitudinal) both are 0.
        if (attitude_ && all_axes && has_track) {
            track_ = static_cast<int>(unknowns_.size());
            add_unknown("velocity/air-track", dim::angle, target.sideslip, -std::numbers::pi, std::numbers::pi, 1e-7);
            beta_constraint_ = true;
        }
        climb_constraint_ = !climb && !attitude_;
    }

    first_state_ = static_cast<int>(unknowns_.size());
    const auto& states = vehicle.component_state_info;
    for (std::size_t i = 0; i < states.size(); ++i) {
        bool held = !trimmable(states[i]);
        for (std::size_t h : target.held_states)
            held = held || h == i;
        if (held)
            continue;
        trimmed_states_.push_back(i);
        const double x = base_states_[i];
        add_unknown(states[i].name, states[i].dim, x, -inf, inf, 1e-6 * std::max(1.0, std::abs(x)));
    }
    for (std::size_t h : target.held_states)
        if (h >= states.size())
            throw std::invalid_argument("trim: held state index out of range");

    const char* names[6] = {"velocity/u-dot", "velocity/v-dot", "velocity/w-dot",
                            "rates/p-dot",    "rates/q-dot",    "rates/r-dot"};
    for (int i : rows_)
        residuals_.push_back({names[i], i < 3 ? dim::acceleration : dim::angular_acceleration, 0.0});
    for (std::size_t i : trimmed_states_)
        residuals_.push_back({states[i].name + "-dot", states[i].dim / dim::time, 0.0});
    // A state far larger than one SI unit (an engine's power in watts) is balanced relative to its
    // size: left in SI, its residual would outweigh the accelerations by many orders of magnitude in
    // the least squares, and the solve stalls on the others.
    for (std::size_t i : trimmed_states_)
        state_scale_.push_back(std::abs(base_states_[i]) > 1e3 ? 1.0 / std::abs(base_states_[i]) : 1.0);
    if (climb_constraint_)
        residuals_.push_back({"velocity/climb-rate", dim::velocity, 0.0});
    if (beta_constraint_)
        residuals_.push_back({"aero/beta-error", dim::angle, 0.0});
}

void TrimProblem::add_unknown(std::string name, const Dimension& dim, double value, double min, double max, double step)
{
    unknowns_.push_back({value, min, max, step});
    variables_.push_back({std::move(name), dim, value, min, max, 0});
}

TrimFlight TrimProblem::flight(const Eigen::VectorXd& z) const
{
    TrimFlight f;
    InitialConditions& ic = f.ic;
    ic = base_;
    ic.position.h = height_index_ >= 0 ? z[height_index_] : height_;
    ic.attitude.yaw = heading_;
    ic.attitude.pitch = z[pitch_];
    ic.attitude.roll = roll_ >= 0 ? z[roll_] : target_.mode == TrimTarget::Mode::turn ? target_.bank : 0.0;
    ic.heading.reset();
    ic.velocity_kind = InitialConditions::VelocityKind::ned;
    ic.rates_inertial = false;
    f.ned2bas = euler_to_dcm(ic.attitude);

    if (target_.mode == TrimTarget::Mode::ground) {
        ic.vel_ned = Vec3::Zero();
        ic.rates_bas = Vec3::Zero();
    } else {
        f.turn_rate = turn_rate_ >= 0 ? z[turn_rate_] : 0.0;
        const Environment& env = sim_.environment();
        Vec3 wind_ned = Vec3::Zero();
        if (!env.wind.calm()) {
            TableHint hints[3] = {0, 0, 0};
            wind_ned = env.wind.wind_ned(ic.position.h, hints);
        }
        f.wind_bas = f.ned2bas * wind_ned;
        if (attitude_) {
            // V·sinγ is the climb rate relative to the air (trim.h); α and β follow from the attitude.
            f.track = track_ >= 0 ? z[track_] : 0.0;
            const double sin_gamma = airspeed_ > 0.0 ? (target_.climb_rate + wind_ned.z()) / airspeed_ : 0.0;
            const double cos_gamma = std::sqrt(std::max(0.0, 1.0 - sin_gamma * sin_gamma));
            const double course = heading_ + f.track;
            const Vec3 vel_air_ned =
                airspeed_ * Vec3(cos_gamma * std::cos(course), cos_gamma * std::sin(course), -sin_gamma);
            const Vec3 vel_air_bas = f.ned2bas * vel_air_ned;
            // (0 in a hover: atan2 of a signed zero could give π)
            f.alpha = airspeed_ > 0.0 ? std::atan2(vel_air_bas.z(), vel_air_bas.x()) : 0.0;
            f.beta = airspeed_ > 0.0 ? std::asin(std::clamp(vel_air_bas.y() / airspeed_, -1.0, 1.0)) : 0.0;
            ic.vel_ned = vel_air_ned + wind_ned;
        } else {
            f.alpha = z[alpha_];
            f.beta = target_.sideslip;
            const double ca = std::cos(f.alpha), sa = std::sin(f.alpha), cb = std::cos(f.beta), sb = std::sin(f.beta);
            const Vec3 vel_air_bas = airspeed_ * Vec3(ca * cb, sb, sa * cb);
            ic.vel_ned = f.ned2bas.transpose() * vel_air_bas + wind_ned;
            const Vec3 vel_air_ned = ic.vel_ned - wind_ned;
            const double horizontal = std::hypot(vel_air_ned.x(), vel_air_ned.y());
            f.track = horizontal > 0.0 ? std::remainder(std::atan2(vel_air_ned.y(), vel_air_ned.x()) - heading_,
                                                        2.0 * std::numbers::pi)
                                       : 0.0;
        }
        const Vec3 omg_ned = transport_rate_ned(env.planet, ic.position.lat, ic.position.h, ic.vel_ned) +
                             Vec3(0.0, 0.0, f.turn_rate);
        ic.rates_bas = f.ned2bas * omg_ned;
    }
    f.vel_ned = ic.vel_ned;

    std::vector<double> states = base_states_;
    for (std::size_t k = 0; k < trimmed_states_.size(); ++k)
        states[trimmed_states_[k]] = z[first_state_ + static_cast<Eigen::Index>(k)];
    ic.state_values.clear();
    for (std::size_t i = 0; i < states.size(); ++i)
        ic.state_values.emplace_back(i, states[i]);
    return f;
}

std::vector<TrimSetting> TrimProblem::inputs(const Eigen::VectorXd& z) const
{
    std::vector<TrimSetting> in;
    for (std::size_t k = 0; k < target_.controls.size(); ++k)
        in.push_back({target_.controls[k].signal, z[static_cast<Eigen::Index>(k)]});
    for (const auto& s : target_.settings)
        in.push_back(s);
    return in;
}

bool TrimProblem::residual(const Eigen::VectorXd& z, Eigen::VectorXd& r)
{
    const TrimFlight f = flight(z);
    sim_.reset(f.ic, start_time_);
    for (const auto& in : inputs(z))
        sim_.set_input(in.signal, in.value);
    sim_.derivative(xdot_);

    const std::vector<double>& x = sim_.state();
    const Mat3 ecef2bas = quat_to_dcm(Eigen::Map<const Quat>(&x[rigid::att]));
    const Vec3 omg_earth_bas = ecef2bas.col(2) * sim_.environment().planet.omega;
    const Vec3 omg_rel_bas = Eigen::Map<const Vec3>(&x[rigid::omg]) - omg_earth_bas;
    const Vec3 vel_dot = Eigen::Map<const Vec3>(&xdot_[rigid::vel]);
    const Vec3 omg_dot = Eigen::Map<const Vec3>(&xdot_[rigid::omg]);
    // The rates of the body-axis air velocity and Earth-relative rates (see trim.h).
    Eigen::Matrix<double, 6, 1> all;
    all.head<3>() = vel_dot + omg_rel_bas.cross(f.wind_bas);
    all.tail<3>() = omg_dot + omg_rel_bas.cross(omg_earth_bas);
    Eigen::Index i = 0;
    for (int row : rows_)
        r[i++] = all[row];
    for (std::size_t k = 0; k < trimmed_states_.size(); ++k)
        r[i++] = xdot_[rigid::count + trimmed_states_[k]] * state_scale_[k];
    if (climb_constraint_)
        r[i++] = -f.vel_ned.z() - target_.climb_rate;
    if (beta_constraint_)
        r[i++] = f.beta - target_.sideslip;
    return r.allFinite();
}

void TrimProblem::bracket_ground_height(Eigen::VectorXd& z)
{
    Eigen::VectorXd r(residual_count());
    auto w_dot = [&](double h) {
        z[height_index_] = h;
        residual(z, r);
        return r[2]; // positive: falling
    };
    double lo = z[height_index_], f_lo = w_dot(lo);
    if (!std::isfinite(f_lo) || f_lo == 0.0)
        return;
    // Walk down while falling (up while pushed up), doubling the stride, until the sign changes.
    const double dir = f_lo > 0.0 ? -1.0 : 1.0;
    double stride = 0.05, hi = lo, f_hi = f_lo;
    bool found = false;
    for (int k = 0; k < 24 && !found; ++k) {
        lo = hi;
        f_lo = f_hi;
        hi = lo + dir * stride;
        f_hi = w_dot(hi);
        found = std::isfinite(f_hi) && (f_hi > 0.0) != (f_lo > 0.0);
        stride *= 2.0;
    }
    if (!found) {
        z[height_index_] = height_;
        return;
    }
    for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi), f_mid = w_dot(mid);
        if ((f_mid > 0.0) == (f_lo > 0.0)) {
            lo = mid;
            f_lo = f_mid;
        } else {
            hi = mid;
        }
    }
    z[height_index_] = 0.5 * (lo + hi);
}

double TrimProblem::residual_scale(Eigen::Index i) const
{
    const auto k = i - static_cast<Eigen::Index>(rows_.size());
    return k >= 0 && k < static_cast<Eigen::Index>(state_scale_.size()) ? state_scale_[static_cast<std::size_t>(k)] : 1.0;
}

} // namespace kestrel
