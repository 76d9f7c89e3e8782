#include "components/propulsion/piston_engine_model.h"

#include "xml/table_reader.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace kestrel {
namespace {

// A one-axis table whose single breakpoint axis must be `of` (dimensionless, as are its values).
Table1D read_lever_table(const XmlNode& node, const char* of)
{
    auto loaded = read_table(
        node,
        [&](const XmlNode& axis, const std::string& name) {
            if (name != of)
                axis.fail("this table is a function of '" + std::string(of) + "', not '" + name + "'");
            return dim::none;
        },
        dim::none);
    auto* t = std::get_if<Table1D>(&loaded.table);
    if (!t)
        node.fail(std::string("expected one <breakpoints of=\"") + of + "\"> axis");
    return std::move(*t);
}

} // namespace

void PistonEngineModel::calibrate_static_scale()
{
    const double map0 = manifold_pressure(1.0, max_rpm, sea_level_pressure, idle_map_ratio);
    const double s0 = map0 * (static_slope * max_rpm - static_offset);
    static_scale = 1.0 + (friction - printed_friction) * max_rpm / s0;
}

double manifold_pressure(double throttle, double rpm, double pressure, double idle_map_ratio)
{
    const double printed = pressure + (PistonEngineModel::map_throttle_gain * throttle -
                                       PistonEngineModel::map_rpm_drop) * rpm; // eq. 2.214
    return std::clamp(printed, idle_map_ratio * pressure, pressure);
}

double mapped_manifold_pressure(double ratio, double rpm, double pressure, double idle_map_ratio)
{
    const double drop = PistonEngineModel::map_rpm_drop - PistonEngineModel::map_throttle_gain; // 1.8623 Pa/rpm
    return std::clamp(pressure * ratio - drop * rpm, idle_map_ratio * pressure, pressure);
}

EngineLevers engine_levers(const PistonEngineModel& m, double throttle, double mixture, TableHint* hints)
{
    EngineLevers levers;
    levers.throttle = std::clamp(throttle, 0.0, 1.0);
    if (m.throttle_map)
        levers.map_ratio = (*m.throttle_map)(levers.throttle, hints[2]);
    levers.sea_level_far = m.fuel_air_ratio(std::clamp(mixture, 0.0, 1.0), hints[0]);
    return levers;
}

EnginePoint evaluate_engine(const PistonEngineModel& m, const EngineLevers& levers, const EngineInputs& in,
                            TableHint* hints)
{
    EnginePoint out;
    const double rpm = std::max(in.rpm, 0.0);
    out.map = m.throttle_map ? mapped_manifold_pressure(levers.map_ratio, rpm, in.pressure, m.idle_map_ratio)
                             : manifold_pressure(levers.throttle, rpm, in.pressure, m.idle_map_ratio);
    // Eq. 2.215 (erratum): the lever meters a sea-level fuel-air ratio; thinner air enriches it.
    out.fuel_air_ratio = levers.sea_level_far * PistonEngineModel::sea_level_density / std::max(in.density, 1e-6);
    const bool fires = in.fuel && rpm >= m.min_rpm;
    out.power_factor = fires ? std::max(m.power_factor(out.fuel_air_ratio, hints[1]), 0.0) : 0.0;
    // Eq. 2.216: combustion power, none below b/a ≈ 256 rpm.
    out.static_power = m.static_scale * m.max_power * out.map *
                       std::max(PistonEngineModel::static_slope * rpm - PistonEngineModel::static_offset, 0.0);
    if (m.temperature_exponent != 0.0) {
        const double ratio = PistonEngineModel::sea_level_temperature / std::max(in.temperature, 1.0);
        // pow(x, 1) is x exactly; skip the libm call for the common exponent.
        out.static_power *= m.temperature_exponent == 1.0 ? ratio : std::pow(ratio, m.temperature_exponent);
    }
    out.friction_power = m.max_power * m.friction * rpm * rpm / m.max_rpm; // eq. 2.217
    out.power = out.static_power * out.power_factor - out.friction_power; // eq. 2.218
    out.fuel_flow = out.power_factor > 0.0 ? m.sfc * std::max(out.power, 0.0) : 0.0;
    return out;
}

PistonEngineModel read_engine_model(const XmlNode& node)
{
    PistonEngineModel m;
    m.max_power = node.child_quantity("max_power", dim::power);
    if (!(m.max_power > 0.0))
        node.required_child("max_power").fail("<max_power> must be positive");
    const double rpm = 60.0 / (2.0 * 3.14159265358979323846); // rad/s → rpm
    if (auto c = node.child("max_rpm")) {
        m.max_rpm = c->quantity(dim::angular_velocity, "rpm") * rpm;
        if (!(m.max_rpm > 0.0))
            c->fail("<max_rpm> must be positive");
    }
    if (auto c = node.child("min_rpm")) {
        m.min_rpm = c->quantity(dim::angular_velocity, "rpm") * rpm;
        if (!(m.min_rpm >= 0.0) || m.min_rpm >= m.max_rpm)
            c->fail("<min_rpm> must be at least 0 and below <max_rpm>");
    }
    if (auto c = node.child("idle_map_ratio")) {
        m.idle_map_ratio = c->quantity(dim::none);
        if (!(m.idle_map_ratio > 0.0 && m.idle_map_ratio < 1.0))
            c->fail("<idle_map_ratio> is the idle manifold pressure over the ambient pressure: between 0 and 1");
    }
    if (auto c = node.child("throttle_map")) {
        m.throttle_map = read_lever_table(*c, "throttle");
        TableHint hint = 0;
        if (std::abs((*m.throttle_map)(1.0, hint) - 1.0) > 1e-12)
            c->fail("<throttle_map> must give 1 at full throttle (the rated point is at ambient pressure)");
    }
    if (auto c = node.child("friction_coefficient")) {
        m.friction = c->quantity(dim::none);
        if (!(m.friction >= 0.0))
            c->fail("<friction_coefficient> (c of eq. 2.217) must not be negative");
    }
    if (auto c = node.child("temperature_exponent")) {
        m.temperature_exponent = c->quantity(dim::none);
        if (!(m.temperature_exponent >= 0.0 && m.temperature_exponent <= 2.0))
            c->fail("<temperature_exponent> must be between 0 (eq. 2.216 as printed) and 2");
    }
    m.calibrate_static_scale();
    if (!(m.static_scale > 0.0))
        node.required_child("friction_coefficient")
            .fail("<friction_coefficient> is so large that no combustion power is left at the rated point");
    const auto sfc = node.required_child("sfc");
    m.sfc = sfc.quantity(dim::mass / dim::energy);
    if (!(m.sfc >= 0.0))
        sfc.fail("<sfc> must not be negative");
    m.fuel_air_ratio = read_lever_table(node.required_child("fuel_air_ratio"), "mixture");
    for (double v : m.fuel_air_ratio.y())
        if (!(v >= 0.0))
            node.required_child("fuel_air_ratio").fail("a fuel-air ratio must not be negative");
    m.power_factor = read_lever_table(node.required_child("power_factor"), "fuel_air_ratio");
    return m;
}

} // namespace kestrel
