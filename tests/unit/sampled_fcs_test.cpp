// sampling="step" on a control law: computed at each step's end from that state and held through the
// next step's RK4 stages (a flight computer's sample and hold), so it and what it alone feeds leave the
// stages, and so do the derived signals only it reads.
#include <catch2/catch.hpp>

#include "components/registry.h"
#include "sim/simulation.h"
#include "test_kit.h"

#include <string>
#include <vector>

using namespace kestrel;

namespace {

// What the probe saw at one evaluation: the two laws' outputs and the evaluation's own pitch rate.
struct Seen {
    double held = 0.0, followed = 0.0, q = 0.0;
};

// A pitching moment that grows with time, so that q changes within every step, and a record of what
// the control laws above it gave at each evaluation.
class HoldProbe final : public Component {
public:
    HoldProbe(const XmlNode& node, BuildContext& ctx, std::vector<Seen>& seen)
        : Component("hold_probe", "probe", Loads::other), seen_(seen)
    {
        held_ = ctx.read_signal(node, "fcs/held");
        followed_ = ctx.read_signal(node, "fcs/followed");
    }
    void evaluate(const FlightView& flight, const ComponentIo& io, ForceMoment& out) const override
    {
        out = ForceMoment{};
        out.mom_bas = Vec3(0.0, 200.0 * (1.0 + flight.time), 0.0);
        seen_.push_back({io.signals[held_], io.signals[followed_], flight.omg_rel_bas.y()});
    }

private:
    std::vector<Seen>& seen_;
    SignalId held_ = 0, followed_ = 0;
};

// 100 kg with `components`.
std::string aircraft(const std::string& components)
{
    return test::aircraft_xml(
        {.mass =
             R"(<total unit="kg">100</total><inertia unit="kg*m2"><ixx>10</ixx><iyy>10</iyy><izz>10</izz></inertia>)",
         .components = components});
}

} // namespace

TEST_CASE("a sampled control law holds the value of each step's end through the next step's stages",
          "[fcs][sampled]")
{
    std::vector<Seen> seen;
    Registry registry = test::builtin_registry();
    registry.add(
        "hold_probe",
        [&seen](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<HoldProbe>(node, ctx, seen);
        },
        "test probe");
    const auto vehicle =
        test::load_text(aircraft(R"(    <gain name="held" sampling="step"><input>rates/q</input><gain>1</gain></gain>
    <gain name="followed" sampling="stage"><input>rates/q</input><gain>1</gain></gain>
    <hold_probe/>)"),
                        registry);
    Simulation sim(vehicle, Environment{}, 0.01);
    InitialConditions ic;
    ic.position.h = 1000.0;
    ic.vel_ned = Vec3(50.0, 0.0, 0.0);
    sim.reset(ic);
    REQUIRE(sim.signal(vehicle->core.q) == 0.0);
    seen.clear();
    constexpr int steps = 20;
    for (int i = 0; i < steps; ++i)
        REQUIRE(sim.step());
    // Each step evaluates stages 2, 3 and 4 and then its end (stage 1 is the last step's end).
    REQUIRE(seen.size() == 4 * steps);
    double q_at_last_end = 0.0;
    int held_apart = 0;
    for (std::size_t i = 0; i < seen.size(); ++i) {
        const Seen& s = seen[i];
        CHECK(s.followed == s.q); // sampling="stage": this evaluation's own q
        const bool step_end = i % 4 == 3;
        if (step_end)
            q_at_last_end = s.q;
        CHECK(s.held == q_at_last_end); // sampling="step": the q of the evaluation that ended the last step
        held_apart += s.held != s.q ? 1 : 0;
    }
    CHECK(held_apart == 3 * steps); // q moves within every step, so the held value lags at every stage
    CHECK(q_at_last_end > 0.0);
}

TEST_CASE("a sampled law is constant over a step and the derived signals only it reads leave the stages",
          "[fcs][sampled]")
{
    const auto vehicle = test::load_text(aircraft(
        R"(    <sum name="pitch-error" unit="rad" sampling="step"><input weight="-1">attitude/pitch</input></sum>
    <gain name="pitch-command" unit="rad"><input>fcs/pitch-error</input><gain>2</gain></gain>
    <aerodynamics name="aero" axes="body">
      <reference_area unit="m2">1</reference_area>
      <chord unit="m">1</chord>
      <pitch><derivative of="fcs/pitch-command" unit="1/rad">0.01</derivative></pitch>
    </aerodynamics>)"));
    const auto& c = vehicle->layout;
    REQUIRE(c.size() == 3);
    CHECK(vehicle->components[0]->sampled());
    CHECK(c[0].step_constant);
    CHECK(!c[0].in_stages);
    CHECK(c[1].step_constant); // fed by a sampled law only
    CHECK(!c[1].in_stages);
    CHECK(c[2].in_stages); // a force
    const SignalId pitch = vehicle->core.pitch;
    CHECK(vehicle->read_by_components[pitch] == 1);
    CHECK(vehicle->read_in_stages[pitch] == 0);
    CHECK(vehicle->derived_stage_groups != 0);
    CHECK(vehicle->derived_inner_groups == 0);
    CHECK(vehicle->read_in_stages[*vehicle->signals.find("fcs/pitch-command")] == 1);
}

TEST_CASE("a sampling other than stage or step fails at its element, naming both", "[fcs][sampled]")
{
    const std::string xml =
        aircraft(R"(    <gain name="g" sampling="50 Hz"><input>rates/q</input><gain>1</gain></gain>)");
    test::require_load_error(
        xml, {"inline.xml:" + std::to_string(test::line_of(xml, "<gain name")) + ": error: ",
              "<components>/<gain name=\"g\">: ", "attribute 'sampling' is '50 Hz'; expected one of 'stage', 'step'"});
}
