// Components that are constant over a step (pure, fed only by inputs and other such components) are
// evaluated once per step instead of at every RK4 stage. The classification is what makes that exact.
#include <catch2/catch.hpp>

#include "sim/vehicle.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

using namespace kestrel;

namespace {

std::set<std::string> step_constant(const Vehicle& v)
{
    std::set<std::string> out;
    for (const auto& c : v.components)
        if (c->step_constant)
            out.insert(c->name());
    return out;
}

} // namespace

TEST_CASE("the C172's components constant over a step are those fed only by inputs and its sampled autopilot",
          "[step-constant]")
{
    const auto v = load_vehicle(std::filesystem::path(KESTREL_SOURCE_DIR) / "aircraft/c172/c172.xml");
    const auto constant = step_constant(*v);
    // Autopilot mode logic and the channels of pilot inputs, and the payload point masses.
    for (const char* name : {"ap-roll-engaged", "ap-roll-engage", "ap-roll-off", "ap-pitch-engage", "ap-climb-s",
                             "rudder", "flaps", "elevator-trim", "nose-wheel", "pilot", "baggage"})
        CHECK(constant.count(name) == 1);
    // The autopilot's laws read the flight but are sampled (sampling="step"); so are the pilot's
    // commands and channels they feed.
    for (const char* name : {"ap-heading-error", "ap-roll", "ap-aileron", "ap-pitch-damper", "aileron-command",
                             "aileron", "elevator", "throttle-lever"})
        CHECK(constant.count(name) == 1);
    // Whatever has a force or a state is evaluated at every stage.
    for (const char* name : {"wing", "engine", "nose", "tanks"})
        CHECK(constant.count(name) == 0);
}

TEST_CASE("a rate limiter reads the stage's time, so it and what it feeds are never constant over a step",
          "[step-constant]")
{
    namespace fs = std::filesystem;
    const auto path = fs::temp_directory_path() / "kestrel-step-constant.xml";
    {
        std::ofstream(path) << R"x(<?xml version="1.0"?>
<aircraft name="chain">
  <mass><total unit="kg">10</total><inertia unit="kg*m2"><ixx>1</ixx><iyy>1</iyy><izz>1</izz></inertia></mass>
  <inputs><signal name="test/u"/></inputs>
  <components>
    <gain name="g"><input>test/u</input><gain>2</gain></gain>
    <rate_limiter name="r"><input>fcs/g</input><rising unit="1/s">1</rising></rate_limiter>
    <gain name="after"><input>fcs/r</input><gain>1</gain></gain>
    <sum name="timed" unit="s"><input>time</input></sum>
  </components>
</aircraft>
)x";
    }
    const auto constant = step_constant(*load_vehicle(path));
    fs::remove(path);
    CHECK(constant == std::set<std::string>{"g"});
}

TEST_CASE("the C172's control-surface terms are held through a step's stages, its angle terms are not",
          "[step-constant]")
{
    const auto v = load_vehicle(std::filesystem::path(KESTREL_SOURCE_DIR) / "aircraft/c172/c172.xml");
    std::map<std::string, std::uint32_t> held;
    for (const auto& c : v->components)
        held[c->name()] = c->held_count;
    // Six sums per program: the aileron's roll on each half-wing, the elevator's and trim's on the
    // horizontal tail, the rudder's on the fin. The gear's drag is a constant, folded at load. The
    // engine's throttle (a sampled autothrottle's sum) and mixture: the three lever settings.
    CHECK(held["wing"] == 12);
    CHECK(held["horizontal-tail"] == 6);
    CHECK(held["vertical-tail"] == 6);
    CHECK(held["gear-drag"] == 0);
    CHECK(held["engine"] == 3);
    CHECK(v->component_held == 27);
}
