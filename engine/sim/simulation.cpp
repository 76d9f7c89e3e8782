#include "sim/simulation.h"

#include "atmosphere/airspeed.h"
#include "sim/derived_signals.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>


namespace kestrel {
namespace {

// The RK4 stage states out = x + a·k (eq. 2.32-2.35); the arrays never overlap. The rigid body's 13
// come first in every state vector: with their count known, the compiler unrolls them without a loop.
void add_scaled(double* __restrict out, const double* __restrict x, double a, const double* __restrict k,
                std::size_t n)
{
    for (std::size_t i = 0; i < rigid::count; ++i)
        out[i] = x[i] + a * k[i];
    for (std::size_t i = rigid::count; i < n; ++i)
        out[i] = x[i] + a * k[i];
}

// Eq. 2.36: x + h/6·(k1 + 2 k2 + 2 k3 + k4), the rigid body's part unrolled as above. Returns true when
// every value is finite (v·0 is 0 for a finite v, NaN otherwise), so that the step needs no second pass.
bool rk4_combine(double* __restrict out, const double* __restrict x, double h, const double* __restrict k1,
                 const double* __restrict k2, const double* __restrict k3, const double* __restrict k4,
                 std::size_t n)
{
    const double h6 = h / 6.0;
    double zero = 0.0;
    const auto combine = [&](std::size_t i) {
        out[i] = x[i] + h6 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        zero += out[i] * 0.0;
    };
    for (std::size_t i = 0; i < rigid::count; ++i)
        combine(i);
    for (std::size_t i = rigid::count; i < n; ++i)
        combine(i);
    return zero == 0.0;
}

// True when no value is infinite or NaN: v·0 is 0 for every finite v, NaN otherwise.
bool all_finite(const double* v, std::size_t n)
{
    double a = 0.0, b = 0.0;
    std::size_t i = 0;
    for (; i + 1 < n; i += 2) {
        a += v[i] * 0.0;
        b += v[i + 1] * 0.0;
    }
    if (i < n)
        a += v[i] * 0.0;
    return a + b == 0.0;
}

} // namespace

Simulation::Simulation(std::shared_ptr<const Vehicle> vehicle, Environment environment, double step,
                       Schedule schedule)
    : vehicle_(std::move(vehicle)), env_(std::move(environment)), mass_(mass_about_origin(vehicle_->mass)), dt_(step)
{
    if (!(dt_ > 0.0) || !std::isfinite(dt_))
        throw std::invalid_argument("the step must be positive and finite");
    const std::size_t n = rigid::count + vehicle_->component_states;
    for (auto* v : {&x_, &k1_, &k2_, &k3_, &k4_, &stage_})
        v->assign(n, 0.0);
    signals_.assign(vehicle_->signals.size(), 0.0);
    z_.assign(vehicle_->discrete_names.size(), 0.0);
    z_next_ = z_;
    hints_.assign(vehicle_->component_hints + 3, 0);
    cache_.assign(vehicle_->component_cache, 0.0);
    links_.assign(vehicle_->component_links, ShaftLink{});
    for (SignalId id = 0; id < vehicle_->signals.size(); ++id)
        if (vehicle_->signals.info(id).access == SignalAccess::input)
            inputs_.push_back(id);
    plan_ = StagePlan(*vehicle_, hints_.data(), signals_.data(), cache_.data(), links_.data(),
                      static_cast<std::uint32_t>(rigid::count), schedule);
    for (std::size_t i = 0; i < vehicle_->components.size(); ++i) {
        const Component* c = vehicle_->components[i].get();
        if (c->has_mass())
            (c->mass_from_inputs() ? input_mass_components_ : state_mass_components_)
                .push_back({c, static_cast<std::uint32_t>(rigid::count + vehicle_->layout[i].state_offset)});
    }
    base_mass_ = mass_about_origin(vehicle_->mass);

    const CoreSignals& cs = vehicle_->core;
    const auto read = [&](std::initializer_list<SignalId> ids) {
        bool any = false;
        for (SignalId id : ids)
            any = any || vehicle_->read_in_stages[id] != 0;
        return any;
    };
    const bool unscheduled = schedule == Schedule::unscheduled;
    later_writes_.motion = unscheduled || read({cs.height, cs.height_agl, cs.u, cs.v, cs.w, cs.p, cs.q, cs.r,
                                                cs.p_inertial, cs.q_inertial, cs.r_inertial});
    later_writes_.air = unscheduled || read({cs.temperature, cs.pressure, cs.density, cs.speed_of_sound,
                                             cs.dynamic_viscosity, cs.kinematic_viscosity, cs.true_airspeed,
                                             cs.mach, cs.dynamic_pressure});
    shafts_ = Shafts(vehicle_->shafts);
    for (std::size_t i : vehicle_->discrete_components)
        discrete_.emplace_back(vehicle_->components[i].get(), vehicle_->layout[i].discrete_offset);
    has_shafts_ = !shafts_.empty();
    unscheduled_ = unscheduled;
    derived_inner_groups_ = unscheduled ? vehicle_->derived_stage_groups : vehicle_->derived_inner_groups;
}

std::string Simulation::state_name(std::size_t i) const
{
    static const char* const names[rigid::count] = {
        "position/ecef-x", "position/ecef-y", "position/ecef-z", "attitude/quaternion-e0", "attitude/quaternion-ex",
        "attitude/quaternion-ey", "attitude/quaternion-ez", "velocity/u", "velocity/v", "velocity/w",
        "rates/inertial-p", "rates/inertial-q", "rates/inertial-r"};
    if (i < rigid::count)
        return names[i];
    return vehicle_->component_state_info.at(i - rigid::count).name;
}

void Simulation::reset(const InitialConditions& ic, double start_time)
{
    start_time_ = start_time;
    steps_ = 0;
    status_ = SimStatus::ok;
    failure_.clear();
    for (SignalId id : inputs_)
        signals_[id] = vehicle_->signals.info(id).initial;
    input_mass_valid_ = false;
    std::fill(hints_.begin(), hints_.end(), 0);

    const Planet& planet = env_.planet;
    const Vec3 r_ecef = geodetic_to_ecef(planet, ic.position);
    const Mat3 ned2bas = euler_to_dcm(ic.attitude);
    const Mat3 ecef2ned_m = ecef2ned(ic.position.lat, ic.position.lon);
    const Mat3 ecef2bas = ned2bas * ecef2ned_m;

    Vec3 vel_ned = ic.vel_ned;
    if (ic.velocity_kind == InitialConditions::VelocityKind::airspeed) {
        const double heading = ic.heading.value_or(ic.attitude.yaw);
        const Vec3 air_ned(ic.true_airspeed * std::cos(heading), ic.true_airspeed * std::sin(heading), 0.0);
        vel_ned = air_ned + env_.wind.wind_ned(ic.position.h, &hints_[vehicle_->component_hints]);
    }
    {
        // Sloped ground: a plane through the point below the start, falling toward `downhill`.
        const Ground& g = env_.ground;
        ground_anchor_ecef_ = geodetic_to_ecef(planet, {ic.position.lat, ic.position.lon, g.elevation});
        const Vec3 up_ned(std::sin(g.slope) * std::cos(g.downhill), std::sin(g.slope) * std::sin(g.downhill),
                          -std::cos(g.slope));
        ground_up_ecef_ = ecef2ned_m.transpose() * up_ned;
    }
    const Vec3 omg_earth_bas = ecef2bas.col(2) * planet.omega;
    const Vec3 omg_bas = ic.rates_inertial ? ic.rates_bas : Vec3(ic.rates_bas + omg_earth_bas);

    x_.assign(x_.size(), 0.0);
    Eigen::Map<Vec3> pos(&x_[rigid::pos]), vel(&x_[rigid::vel]), omg(&x_[rigid::omg]);
    Eigen::Map<Quat> att(&x_[rigid::att]);
    pos = r_ecef;
    att = dcm_to_quat(ecef2bas);
    vel = ned2bas * vel_ned;
    omg = omg_bas;
    std::fill(z_.begin(), z_.end(), 0.0);
    for (std::size_t i = 0; i < vehicle_->components.size(); ++i) {
        const ComponentLayout& at = vehicle_->layout[i];
        vehicle_->components[i]->initial_state(&x_[rigid::count + at.state_offset]);
        vehicle_->components[i]->initial_discrete(z_.data() + at.discrete_offset);
    }
    for (const auto& [index, value] : ic.state_values)
        x_.at(rigid::count + index) = value;
    update_mass();
    k1_valid_ = false;
    ensure_evaluated();
    check_vehicle_limits();
}

void Simulation::check_vehicle_limits()
{
    const Limits& limits = vehicle_->limits;
    if (limits.empty())
        return;
    const CoreSignals& cs = vehicle_->core;
    // The evaluation wrote the calibrated airspeed already when a component reads it (the same value).
    const bool cas_written = (vehicle_->derived_stage_groups & derived::air_data) != 0;
    const double cas = !limits.max_calibrated_airspeed ? 0.0
                       : cas_written                   ? signals_[cs.calibrated_airspeed]
                                                       : calibrated_airspeed(signals_[cs.mach], signals_[cs.pressure]);
    limit_check_ = check_limits(limits, last_ground_up_bas_, last_ground_distance_, cas, signals_[cs.load_factor[2]]);
    signals_[cs.limit_contact] = limit_check_.contact_point >= 0 ? 1.0 : 0.0;
    signals_[cs.limit_overspeed] = limit_check_.overspeed ? 1.0 : 0.0;
    signals_[cs.limit_over_g] = limit_check_.over_g ? 1.0 : 0.0;
    signals_[cs.limit_any] = limit_check_.any() ? 1.0 : 0.0;
}

void Simulation::update_mass()
{
    const CoreSignals& cs = vehicle_->core;
    if (vehicle_->variable_mass) {
        if (!input_mass_valid_) {
            input_mass_ = base_mass_;
            for (const auto& [component, state_offset] : input_mass_components_)
                component->add_mass(x_.data() + state_offset, signals_.data(), input_mass_);
            input_mass_valid_ = true;
        }
        MassSum sum = input_mass_;
        for (const auto& [component, state_offset] : state_mass_components_)
            component->add_mass(x_.data() + state_offset, signals_.data(), sum);
        mass_.set(sum);
    }
    signals_[cs.mass] = mass_.mass;
    for (int i = 0; i < 3; ++i)
        signals_[cs.cg[i]] = mass_.cm_bas[i];
}

void Simulation::set_state(const std::vector<double>& x)
{
    if (x.size() != x_.size())
        throw std::invalid_argument("set_state: the state has " + std::to_string(x_.size()) + " values");
    x_ = x;
    update_mass();
    k1_valid_ = false;
    ensure_evaluated();
    check_vehicle_limits();
}

void Simulation::derivative(std::vector<double>& xdot)
{
    ensure_evaluated();
    xdot = k1_;
}

void Simulation::set_input(SignalId id, double value)
{
    if (vehicle_->signals.info(id).access != SignalAccess::input)
        throw std::invalid_argument("signal '" + vehicle_->signals.info(id).name + "' is not an input");
    if (signals_[id] != value) {
        signals_[id] = value;
        k1_valid_ = false;
        input_mass_valid_ = false;
    }
}

void Simulation::ensure_evaluated()
{
    if (k1_valid_)
        return;
    evaluate(x_.data(), k1_.data(), time(), StageKind::step_end);
    k1_valid_ = true;
    derived_valid_ = false;
    full_valid_ = false;
}

void Simulation::ensure_full()
{
    if (full_valid_)
        return;
    ensure_evaluated();
    evaluate(x_.data(), k1_.data(), time(), StageKind::full);
    full_valid_ = true;
}

void Simulation::watch(SignalId id)
{
    if (plan_.watch(id) && !full_valid_)
        k1_valid_ = false; // the last evaluation may not have written it
}

bool Simulation::step()
{
    if (status_ != SimStatus::ok)
        return false;
    ensure_evaluated();
    const std::size_t n = x_.size();
    const double t = time(), h = dt_;
    // The stages find the air from the pressure at the step's start, which its evaluation wrote.
    air_anchor_ = env_.atmosphere.anchor(signals_[vehicle_->core.height], signals_[vehicle_->core.pressure]);
    for (const auto& [component, at] : discrete_)
        component->update_discrete(h, z_.data() + at, z_next_.data() + at, signals_.data());
    // Eq. 2.32-2.36 over the one state vector.
    double* stage = stage_.data();
    const double *x = x_.data(), *k1 = k1_.data(), *k2 = k2_.data(), *k3 = k3_.data(), *k4 = k4_.data();
    add_scaled(stage, x, 0.5 * h, k1, n);
    evaluate(stage, k2_.data(), t + 0.5 * h, StageKind::inner);
    add_scaled(stage, x, 0.5 * h, k2, n);
    evaluate(stage, k3_.data(), t + 0.5 * h, StageKind::inner);
    add_scaled(stage, x, h, k3, n);
    evaluate(stage, k4_.data(), t + h, StageKind::inner);
    const bool finite = rk4_combine(stage, x, h, k1, k2, k3, k4, n);

    // The quaternion's norm drifts by the integration error only; project it back each step (a zero
    // norm would make it NaN).
    Eigen::Map<Quat> att(&stage_[rigid::att]);
    const double norm = att.norm();
    att /= norm;

    if (!(finite && norm > 0.0 && std::isfinite(norm)) && !check_finite(stage_)) {
        // The stages overwrote the signals; make them those of the state that is kept.
        k1_valid_ = false;
        ensure_evaluated();
        return false;
    }
    x_.swap(stage_);
    z_.swap(z_next_);
    ++steps_;
    if (vehicle_->variable_mass)
        update_mass();
    k1_valid_ = false;
    ensure_evaluated();
    check_vehicle_limits();
    return true;
}

bool Simulation::check_finite(const std::vector<double>& x)
{
    if (all_finite(x.data(), x.size()))
        return true;
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (!std::isfinite(x[i])) {
            status_ = SimStatus::non_finite;
            failure_ = "state '" + state_name(i) + "' became non-finite in the step from t = " +
                       std::to_string(time()) + " s";
            return false;
        }
    }
    return true;
}

void Simulation::refresh_derived()
{
    if (derived_valid_)
        return;
    // Those the components read were computed with every evaluation already.
    const std::uint32_t groups = derived::all & ~vehicle_->derived_stage_groups;
    TableHint* wind_hints = &hints_[vehicle_->component_hints];
    write_derived_signals(vehicle_->core, env_, derived_inputs(env_, x_.data(), wind_hints), groups, signals_.data());
    derived_valid_ = true;
}

} // namespace kestrel
