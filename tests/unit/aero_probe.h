// Test helpers for the fixed-wing aerodynamic components: the C172 data, a probe body to build on, and
// a Probe that puts a vehicle in a given flight state (body velocity relative to the air, body rates,
// height) and reads its loads.
#pragma once

#include "components/aero/aircraft_aerodynamics.h"
#include "sim/simulation.h"
#include "model/vehicle.h"
#include "test_kit.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>

namespace kestrel::test {

inline constexpr double deg = std::numbers::pi / 180.0;

inline std::filesystem::path c172_aero_file() { return std::filesystem::path(KESTREL_SOURCE_DIR) / "tests/aero/c172_aero.xml"; }


// The probe body's <mass>: 1000 kg, centre of mass at O, diagonal inertia (for test::aircraft_xml).
inline const std::string probe_mass = "<total unit=\"kg\">1000</total><inertia unit=\"kg*m2\"><ixx>1000</ixx>"
                                      "<iyy>2000</iyy><izz>2500</izz></inertia>";

// Body-axis air velocity of speed V at angle of attack α and sideslip β (eq. 2.48-2.49 inverted).
inline Vec3 air_velocity(double v, double alpha, double beta = 0.0)
{
    return v * Vec3(std::cos(alpha) * std::cos(beta), std::sin(beta), std::sin(alpha) * std::cos(beta));
}

class Probe {
public:
    explicit Probe(std::shared_ptr<const Vehicle> vehicle) : vehicle_(std::move(vehicle)), sim_(vehicle_, Environment{}, 0.01) {}

    // Level attitude over (0°, 0°), so the NED velocity is the body velocity; calm air; rates relative to the Earth.
    void fly(const Vec3& vel_bas, const Vec3& rates_bas = Vec3::Zero(), double height = 1000.0)
    {
        InitialConditions ic;
        ic.position.h = height;
        ic.vel_ned = vel_bas;
        ic.rates_bas = rates_bas;
        sim_.reset(ic);
        for (const auto& [id, value] : inputs_)
            sim_.set_input(id, value);
    }
    // Sets an input (SI) for this and later flights.
    void input(const std::string& name, double value)
    {
        const auto id = vehicle_->signals.find(name);
        REQUIRE(id);
        inputs_[*id] = value;
        sim_.set_input(*id, value);
    }
    double signal(const std::string& name)
    {
        const auto id = vehicle_->signals.find(name);
        REQUIRE(id);
        return sim_.signal(*id);
    }
    Vec3 force_bas()
    {
        const auto& c = vehicle_->core;
        return {sim_.signal(c.aero_force[0]), sim_.signal(c.aero_force[1]), sim_.signal(c.aero_force[2])};
    }
    // Aerodynamic moment about the centre of mass.
    Vec3 moment_cm()
    {
        const auto& c = vehicle_->core;
        return {sim_.signal(c.aero_moment[0]), sim_.signal(c.aero_moment[1]), sim_.signal(c.aero_moment[2])};
    }
    double qbar() { return sim_.signal(vehicle_->core.dynamic_pressure); }
    // ṗ, q̇, ṙ of the body rates.
    Vec3 omega_dot()
    {
        std::vector<double> xdot;
        sim_.derivative(xdot);
        return {xdot[rigid::omg], xdot[rigid::omg + 1], xdot[rigid::omg + 2]};
    }

private:
    std::shared_ptr<const Vehicle> vehicle_;
    Simulation sim_;
    std::map<SignalId, double> inputs_;
};

} // namespace kestrel::test
