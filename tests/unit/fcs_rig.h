// Shared by the control-system tests: a small vehicle with the input test/u and the components under
// test, loaded from text and flown by a Simulation at dt = 0.01 s, and helpers to read its signals and
// discrete states.
#pragma once

#include <catch2/catch.hpp>

#include "components/fcs/fcs.h"
#include "sim/simulation.h"
#include "model/vehicle.h"
#include "test_kit.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

namespace kestrel::fcs_test {

namespace fs = std::filesystem;

inline constexpr double dt = 0.01;

// The small vehicle: 10 kg, the input test/u (plus `inputs`) and `components`.
inline std::string fcs_aircraft(const std::string& components, const std::string& inputs = "")
{
    return test::aircraft_xml(
        {.name = "fcs test", .inputs = "<signal name=\"test/u\"/>" + inputs, .components = components});
}

struct Rig {
    std::shared_ptr<const Vehicle> vehicle;
    std::unique_ptr<Simulation> sim;

    explicit Rig(const std::string& components, const std::string& inputs = "", const Vec3& vel_ned = Vec3::Zero())
    {
        vehicle = test::load_text(fcs_aircraft(components, inputs));
        sim = std::make_unique<Simulation>(vehicle, Environment{}, dt);
        InitialConditions ic;
        ic.position.h = 10000.0;
        ic.vel_ned = vel_ned;
        sim->reset(ic);
    }
    SignalId id(const std::string& name) const { return *vehicle->signals.find(name); }
    double get(const std::string& name) const { return sim->signal(id(name)); }
    void set(const std::string& name, double v) const { sim->set_input(id(name), v); }
    void step(int n = 1) const
    {
        for (int i = 0; i < n; ++i)
            REQUIRE(sim->step());
    }
    double z(const std::string& name) const
    {
        const auto& names = vehicle->discrete_names;
        const auto it = std::find(names.begin(), names.end(), name);
        REQUIRE(it != names.end());
        return sim->discrete_state()[static_cast<std::size_t>(it - names.begin())];
    }
};

// Steps `n` times and returns the largest |y(t_k) − expected(t_k)| over the samples k = 0..n.
template <class F>
double max_error(const Rig& rig, const std::string& signal, int n, F expected)
{
    double worst = 0.0;
    for (int k = 0; k <= n; ++k) {
        worst = std::max(worst, std::abs(rig.get(signal) - expected(rig.sim->time())));
        if (k < n)
            rig.step();
    }
    return worst;
}

} // namespace kestrel::fcs_test
