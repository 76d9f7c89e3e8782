// What is constant over a step (inputs, and components fed only by them or sampled) is evaluated once per
// step instead of at every RK4 stage, and components may hold what depends on it through the stages.
// These tests hold the contract, not the bookkeeping: what is constant costs at most one evaluation a
// step, and what reads the stage's time sees it at every stage. That a flight is the same flight
// whatever is held is schedule_contract_test's.
#include <catch2/catch.hpp>

#include "reference_data.h"
#include "script/runner.h"
#include "script/scenario.h"
#include "sim/simulation.h"
#include "test_kit.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

using namespace kestrel;

namespace {

// What the spies of one registry share: each one's evaluations, by name.
struct Watch {
    std::map<std::string, int> evaluations;
};

// A component as the registry builds it, watched from outside: it counts the evaluations and forwards
// everything else. A signal map is watched by a signal map, so the schedule treats both alike.
class MapSpy final : public SignalMap
{
public:
    MapSpy(std::unique_ptr<Component> inner, Watch& watch)
        : SignalMap(inner->kind(), inner->name()), inner_(std::move(inner)), watch_(watch)
    {
    }
    void evaluate_signals(double* signals, const double* z, TableHint* hints) const override
    {
        ++watch_.evaluations[name()];
        static_cast<const SignalMap&>(*inner_).evaluate_signals(signals, z, hints);
    }
    bool sampled() const override { return inner_->sampled(); }
    bool has_mass() const override { return inner_->has_mass(); }
    bool mass_from_inputs() const override { return inner_->mass_from_inputs(); }
    void add_mass(const double* x, const double* signals, MassSum& sum) const override
    {
        inner_->add_mass(x, signals, sum);
    }
    void update_discrete(double dt, const double* z, double* z_next, const double* signals) const override
    {
        inner_->update_discrete(dt, z, z_next, signals);
    }
    void initial_discrete(double* z) const override { inner_->initial_discrete(z); }

private:
    std::unique_ptr<Component> inner_;
    Watch& watch_;
};

class FlightSpy final : public Component
{
public:
    FlightSpy(std::unique_ptr<Component> inner, Watch& watch)
        : Component(inner->kind(), inner->name(), inner->loads()), inner_(std::move(inner)), watch_(watch)
    {
    }
    void evaluate(const FlightView& flight, const ComponentIo& io, ForceMoment& out) const override
    {
        ++watch_.evaluations[name()];
        inner_->evaluate(flight, io, out);
    }
    void initial_state(double* x) const override { inner_->initial_state(x); }
    void fill_cache(const double* signals, TableHint* hints, double* cache) const override
    {
        inner_->fill_cache(signals, hints, cache);
    }
    bool has_mass() const override { return inner_->has_mass(); }
    bool mass_from_inputs() const override { return inner_->mass_from_inputs(); }
    void add_mass(const double* x, const double* signals, MassSum& sum) const override
    {
        inner_->add_mass(x, signals, sum);
    }
    void update_discrete(double dt, const double* z, double* z_next, const double* signals) const override
    {
        inner_->update_discrete(dt, z, z_next, signals);
    }
    void initial_discrete(double* z) const override { inner_->initial_discrete(z); }

private:
    std::unique_ptr<Component> inner_;
    Watch& watch_;
};

// The built-in components, each built inside a Spy reporting to `watch`.
Registry spied_registry(Watch& watch)
{
    const Registry builtin = test::builtin_registry();
    Registry spied;
    for (const auto& kind : builtin.names()) {
        const ComponentFactory factory = *builtin.find(kind);
        spied.add(
            kind,
            [factory, &watch](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
                auto inner = factory(node, ctx);
                if (inner->needs() == Needs::signals)
                    return std::make_unique<MapSpy>(std::move(inner), watch);
                return std::make_unique<FlightSpy>(std::move(inner), watch);
            },
            builtin.summary(kind));
    }
    return spied;
}

} // namespace

TEST_CASE("the C172's components constant over a step are evaluated at most once a step, its forces and states at "
          "every stage",
          "[step-constant]")
{
    Watch watch;
    const auto vehicle = load_vehicle(test::source_dir() / "aircraft/c172/c172.xml", spied_registry(watch));
    Simulation sim(vehicle, Environment{}, 0.01);
    InitialConditions ic;
    ic.position.h = 1000.0;
    ic.velocity_kind = InitialConditions::VelocityKind::airspeed;
    ic.true_airspeed = 50.0;
    sim.reset(ic);
    watch.evaluations.clear();
    constexpr int steps = 100;
    for (int i = 0; i < steps; ++i)
        REQUIRE(sim.step()); // no signal read: no extra evaluation
    // Autopilot mode logic and the channels of pilot inputs, and the payload point masses; the
    // autopilot's laws read the flight but are sampled (sampling="step"), and so are the pilot's
    // commands and the channels they feed.
    for (const char* name :
         {"ap-roll-engaged", "ap-roll-engage", "ap-roll-off", "ap-pitch-engage", "ap-climb-s", "rudder", "flaps",
          "elevator-trim", "nose-wheel", "pilot", "baggage", "ap-heading-error", "ap-roll", "ap-aileron",
          "ap-pitch-damper", "aileron-command", "aileron", "elevator", "throttle-lever"}) {
        INFO(name);
        CHECK(watch.evaluations[name] <= steps);
    }
    // Whatever has a force or a state is evaluated at every stage.
    for (const char* name : {"wing", "engine", "propeller", "nose", "tanks"}) {
        INFO(name);
        CHECK(watch.evaluations[name] == 4 * steps);
    }
}

namespace
{

// What a component below the chain saw at one evaluation.
struct Seen {
    double time, limited, after, timed;
};

// A force component of zero force (so that every stage evaluates it) reading the chain's outputs.
class ChainProbe final : public Component
{
public:
    ChainProbe(const XmlNode& node, BuildContext& ctx, std::vector<Seen>& seen)
        : Component("chain_probe", "probe", Loads::other), seen_(seen)
    {
        limited_ = ctx.read_signal(node, "fcs/r");
        after_ = ctx.read_signal(node, "fcs/after");
        timed_ = ctx.read_signal(node, "fcs/timed");
    }
    void evaluate(const FlightView& flight, const ComponentIo& io, ForceMoment& out) const override
    {
        out = ForceMoment{};
        seen_.push_back({flight.time, io.signals[limited_], io.signals[after_], io.signals[timed_]});
    }

private:
    std::vector<Seen>& seen_;
    SignalId limited_ = 0, after_ = 0, timed_ = 0;
};

} // namespace

TEST_CASE("a rate limiter reads the stage's time, so it and what it feeds change within a step", "[step-constant]")
{
    Watch watch;
    std::vector<Seen> seen;
    Registry registry = spied_registry(watch);
    registry.add(
        "chain_probe",
        [&seen](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<ChainProbe>(node, ctx, seen);
        },
        "test probe");
    const auto vehicle =
        test::load_text(test::aircraft_xml({.name = "chain", .inputs = R"(<signal name="test/u"/>)", .components = R"(
    <gain name="g"><input>test/u</input><gain>2</gain></gain>
    <rate_limiter name="r"><input>fcs/g</input><rising unit="1/s">1</rising></rate_limiter>
    <gain name="after"><input>fcs/r</input><gain>1</gain></gain>
    <sum name="timed" unit="s"><input>time</input></sum>
    <chain_probe/>)"}),
                        registry);
    Simulation sim(vehicle, Environment{}, 0.01);
    sim.reset(InitialConditions{});
    REQUIRE(sim.step());                                    // r's first sample, at 0
    sim.set_input(*vehicle->signals.find("test/u"), 100.0); // far above: from here r ramps at 1/s
    REQUIRE(sim.step());
    seen.clear();
    watch.evaluations.clear();
    constexpr int steps = 20;
    for (int i = 0; i < steps; ++i)
        REQUIRE(sim.step());
    // Each step evaluates stages 2, 3 and 4 and then its end, the start of the next.
    REQUIRE(seen.size() == 4 * steps);
    Seen start = seen[3]; // the end of the first step counted
    for (std::size_t i = 4; i < seen.size(); ++i) {
        const Seen& s = seen[i];
        INFO("evaluation " << i << " at t = " << s.time);
        CHECK(s.timed == s.time);
        CHECK(s.after == s.limited);
        CHECK(s.limited == Approx(start.limited + (s.time - start.time)).margin(1e-12));
        if (i % 4 == 3)
            start = s;
    }
    CHECK(seen.back().limited > seen.front().limited + 0.15);
    // The gain of an input alone is constant over the step: evaluated once a step.
    CHECK(watch.evaluations["g"] <= steps);
    CHECK(watch.evaluations["r"] == 4 * steps);
}
