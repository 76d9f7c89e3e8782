// Shared by the control-system tests: a small vehicle with the input test/u and the components under
// test, flown by a Simulation at dt = 0.01 s, and helpers to read its signals and discrete states.
#pragma once

#include <catch2/catch.hpp>

#include "components/fcs/fcs.h"
#include "sim/simulation.h"
#include "sim/vehicle.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

namespace kestrel::fcs_test {

namespace fs = std::filesystem;

inline constexpr double dt = 0.01;

struct TempDir {
    fs::path path;
    TempDir()
    {
        static std::atomic<int> counter{0};
        const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
        path = fs::temp_directory_path() / ("kestrel-fcs-" + std::to_string(stamp) + "-" + std::to_string(counter++));
        fs::create_directories(path);
    }
    ~TempDir()
    {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

inline const Registry& registry()
{
    static const Registry r = [] {
        Registry reg;
        register_builtin_components(reg);
        if (!reg.find("gain")) // until builtin.cpp registers them itself
            register_fcs_components(reg);
        return reg;
    }();
    return r;
}

// A small vehicle with the input test/u (plus `inputs`) and `components`, written to a file and loaded.
inline std::shared_ptr<const Vehicle> load(const TempDir& dir, const std::string& components, const std::string& inputs = "")
{
    const std::string xml = "<?xml version=\"1.0\"?>\n<aircraft name=\"fcs test\">\n"
                            "  <mass><total unit=\"kg\">10</total><center_of_mass unit=\"m\">0 0 0</center_of_mass>\n"
                            "    <inertia unit=\"kg*m2\"><ixx>1</ixx><iyy>1</iyy><izz>1</izz></inertia></mass>\n"
                            "  <inputs><signal name=\"test/u\"/>" + inputs + "</inputs>\n"
                            "  <components>\n" + components + "\n  </components>\n</aircraft>\n";
    const fs::path file = dir.path / "fcs.xml";
    std::ofstream(file, std::ios::binary) << xml;
    return load_vehicle(file, registry());
}

struct Rig {
    TempDir dir;
    std::shared_ptr<const Vehicle> vehicle;
    std::unique_ptr<Simulation> sim;

    explicit Rig(const std::string& components, const std::string& inputs = "", const Vec3& vel_ned = Vec3::Zero())
    {
        vehicle = load(dir, components, inputs);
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

inline LoadError load_error(const std::string& components, const std::string& inputs = "")
{
    TempDir dir;
    try {
        load(dir, components, inputs);
    } catch (const LoadError& e) {
        return e;
    }
    FAIL("the vehicle loaded, but it should not have");
    return LoadError("", 0, "", "");
}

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
