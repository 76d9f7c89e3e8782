// The landing gear <wheel> (section 2.6): the strut's contact with the ground plane (eq. 2.206-2.207),
// the normal force of eq. 2.208 with its erratum, the bristle tyre friction, and the located errors
// for bad input. Flights on the ground are in gear_ground_test.cpp.
#include "components/gear/contact.h"
#include "components/gear/tyre_friction.h"
#include "gear_box.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace kestrel;
using namespace kestrel::test;

TEST_CASE("the contact point is where the strut meets the ground plane (eq. 2.206-2.207)", "[gear]")
{
    const Vec3 att(1.0, 0.5, 0.0), end(1.0, 0.5, 1.2);
    SECTION("level ground 1.0 m below the reference point: 0.2 m of the strut is below it")
    {
        const auto c = strut_contact(att, end, Vec3(0, 0, -1), 1.0);
        CHECK(c.touching);
        CHECK(c.u == Approx(1.0 / 1.2));
        CHECK(c.compression == Approx(0.2));
        CHECK((c.r_contact_bas - Vec3(1.0, 0.5, 1.0)).norm() < 1e-12);
    }
    SECTION("the ground below the tyre: no contact, no compression")
    {
        const auto c = strut_contact(att, end, Vec3(0, 0, -1), 1.3);
        CHECK_FALSE(c.touching);
        CHECK(c.compression == 0.0);
    }
    SECTION("a tilted plane gives the u of eq. 2.206 with any point of the plane")
    {
        const Vec3 n = Vec3(0.2, -0.1, -1.0).normalized();
        const double distance = 0.9;
        const auto c = strut_contact(att, end, n, distance);
        const Vec3 r_p = -distance * n + Vec3(0.3, 0.0, 0.06); // a point of the plane: n·(r_p) = −distance
        REQUIRE(n.dot(Vec3(0.3, 0.0, 0.06)) == Approx(0.0).margin(1e-3));
        const Vec3 r_plane = r_p - n.dot(r_p + distance * n) * n; // exactly on the plane
        const double u = n.dot(r_plane - att) / n.dot(end - att);
        CHECK(c.touching);
        CHECK(c.u == Approx(u).epsilon(1e-12));
        CHECK(distance + n.dot(c.r_contact_bas) == Approx(0.0).margin(1e-12)); // eq. 2.207 lies on the plane
        CHECK(c.compression == Approx((1.0 - u) * 1.2).epsilon(1e-12));
    }
    SECTION("a strut parallel to the ground, or pointing away from it, never touches")
    {
        CHECK_FALSE(strut_contact(att, end, Vec3(1, 0, 0), -5.0).touching);
        CHECK_FALSE(strut_contact(att, end, Vec3(0, 0, 1), -5.0).touching);
    }
    SECTION("past full compression the spring keeps compressing and the contact stays at the attachment")
    {
        const auto c = strut_contact(att, end, Vec3(0, 0, -1), -0.1);
        CHECK(c.compression == Approx(1.3));
        CHECK((c.r_contact_bas - att).norm() < 1e-12);
    }
}

TEST_CASE("the bristle holds the tyre like a spring below the friction limit and slides at it", "[gear]")
{
    TyreFrictionInput in;
    in.normal_force = 4000.0;
    in.mu_static = 0.9;
    in.mu_kinetic = 0.75;
    in.mu_rolling = 0.0135;
    in.brake = 1.0;
    in.stiffness = 4.2e4;
    in.damping = 1.0e4;
    SECTION("holding: force = −k·δ − c·v and the deflection follows the contact point")
    {
        in.deflection = Vec2(0.01, -0.02);
        in.slip_velocity = Vec2(0.001, 0.002);
        const auto out = tyre_friction(in);
        CHECK_FALSE(out.slipping);
        CHECK((out.force - (-4.2e4 * in.deflection - 1.0e4 * in.slip_velocity)).norm() < 1e-9);
        CHECK((out.deflection_rate - in.slip_velocity).norm() < 1e-15);
    }
    SECTION("sliding fast: kinetic friction opposes the slip and the deflection relaxes at k/c, not at v/δ")
    {
        in.slip_velocity = Vec2(20.0, 0.0);
        in.deflection = Vec2(0.05, 0.0);
        const auto out = tyre_friction(in);
        CHECK(out.slipping);
        const double mu = friction_coefficient(0.9, 0.75, 20.0, in.kinetic_speed);
        CHECK(mu == Approx(0.75).epsilon(1e-3));
        CHECK(out.force.x() == Approx(-mu * 4000.0));
        CHECK(out.force.y() == Approx(0.0).margin(1e-12));
        CHECK(out.deflection_rate.x() == Approx(-(out.force.x() + 4.2e4 * 0.05) / 1.0e4));
        CHECK(std::abs(out.deflection_rate.x()) < 1.0); // nothing like the slip speed of 20 m/s
    }
    SECTION("the friction circle limits braking and side force together to μ·F_N")
    {
        in.slip_velocity = Vec2(3.0, 3.0);
        const auto out = tyre_friction(in);
        const double mu = friction_coefficient(0.9, 0.75, out.slip_speed, in.kinetic_speed);
        CHECK(out.force.norm() == Approx(mu * 4000.0));
        CHECK(out.force.x() == Approx(out.force.y()));
    }
    SECTION("the law is continuous where holding turns into sliding")
    {
        const double limit = 0.9 * 4000.0; // at rest μ is static
        in.slip_velocity = Vec2::Zero();
        in.deflection = Vec2(limit / 4.2e4 * (1.0 - 1e-9), 0.0);
        const auto below = tyre_friction(in);
        in.deflection = Vec2(limit / 4.2e4 * (1.0 + 1e-9), 0.0);
        const auto above = tyre_friction(in);
        CHECK(below.force.x() == Approx(above.force.x()).epsilon(1e-8));
        CHECK(above.deflection_rate.x() == Approx(below.deflection_rate.x()).margin(1e-6));
    }
}

TEST_CASE("brakes blend rolling friction into full braking friction, and a caster resists only by rolling", "[gear]")
{
    TyreFrictionInput in;
    in.normal_force = 1000.0;
    in.mu_static = 0.9;
    in.mu_kinetic = 0.7;
    in.mu_rolling = 0.02;
    in.stiffness = 3e4;
    in.damping = 7e3;
    in.slip_velocity = Vec2(10.0, 0.0); // rolling forward at 10 m/s
    in.brake = 0.0;
    CHECK(tyre_friction(in).force.x() == Approx(-20.0));
    CHECK(tyre_friction(in).slip_speed == 0.0); // rolling is not sliding
    in.brake = 1.0;
    const double mu_skid = friction_coefficient(0.9, 0.7, 10.0, in.kinetic_speed);
    CHECK(tyre_friction(in).force.x() == Approx(-1000.0 * mu_skid));
    in.brake = 0.5;
    const double mu_half = friction_coefficient(0.9, 0.7, 5.0, in.kinetic_speed);
    CHECK(tyre_friction(in).force.x() == Approx(-1000.0 * (0.5 * 0.02 + 0.5 * mu_half)));
    in.brake = 3.0; // clamped to full braking
    CHECK(tyre_friction(in).force.x() == Approx(-1000.0 * mu_skid));

    in.brake = 0.0;
    in.slip_velocity = Vec2(0.0, 2.0); // sliding sideways
    CHECK(tyre_friction(in).force.y() == Approx(-1000.0 * friction_coefficient(0.9, 0.7, 2.0, in.kinetic_speed)));
    in.caster = true;
    CHECK(tyre_friction(in).force.y() == Approx(-20.0));
    in.slip_velocity = Vec2(3.0, 4.0);
    CHECK((tyre_friction(in).force - Vec2(-12.0, -16.0)).norm() < 1e-9); // along the slip, any direction
}

TEST_CASE("a tyre pushes but never pulls: F_N = max(0, k·x + c·ẋ) (erratum of eq. 2.208)", "[gear]")
{
    const auto v = load_text(box_xml());
    Simulation sim(v, Environment{}, 0.01);
    auto ic = on_ground(1.1); // level: nose compressed 0.15 m, mains 0.10 m
    const SignalId nose_fn = signal_id(*v, "gear/nose/normal-force"), left_fn = signal_id(*v, "gear/left/normal-force");
    const SignalId nose_x = signal_id(*v, "gear/nose/compression"), nose_rate = signal_id(*v, "gear/nose/compression-rate");

    ic.vel_ned = Vec3(0.0, 0.0, 0.2); // sinking at 0.2 m/s
    sim.reset(ic);
    CHECK(sim.signal(nose_x) == Approx(0.15).epsilon(1e-6));
    CHECK(sim.signal(nose_rate) == Approx(0.2).epsilon(1e-6));
    CHECK(sim.signal(nose_fn) == Approx(3.2e4 * 0.15 + 7.0e3 * 0.2).epsilon(1e-5));
    CHECK(sim.signal(left_fn) == Approx(4.2e4 * 0.10 + 1.0e4 * 0.2).epsilon(1e-5));

    ic.vel_ned = Vec3(0.0, 0.0, -2.0); // rising at 2 m/s: k·x + c·ẋ < 0 on every wheel
    sim.reset(ic);
    CHECK(sim.signal(signal_id(*v, "gear/nose/on-ground")) == 1.0);
    CHECK(sim.signal(nose_fn) == 0.0);
    CHECK(sim.signal(left_fn) == 0.0);
    CHECK(sim.signal(v->core.aero_force[2]) == 0.0);
    std::vector<double> xdot;
    sim.derivative(xdot);
    CHECK(xdot[rigid::vel + 2] > 9.0); // only gravity: the ground does not hold it down

    ic.position.h = 2.0; // airborne
    ic.vel_ned = Vec3::Zero();
    sim.reset(ic);
    for (const char* w : {"nose", "left", "right"}) {
        const std::string p = std::string("gear/") + w + "/";
        CHECK(sim.signal(signal_id(*v, (p + "on-ground").c_str())) == 0.0);
        CHECK(sim.signal(signal_id(*v, (p + "normal-force").c_str())) == 0.0);
        CHECK(sim.signal(signal_id(*v, (p + "compression").c_str())) == 0.0);
        CHECK(sim.signal(signal_id(*v, (p + "friction-force-x").c_str())) == 0.0);
        CHECK(sim.signal(signal_id(*v, (p + "friction-force-y").c_str())) == 0.0);
        CHECK(sim.signal(signal_id(*v, (p + "slip-speed").c_str())) == 0.0);
    }
}

TEST_CASE("the steering input turns the nose wheel's rolling direction, in fraction of max or as an angle", "[gear]")
{
    BoxOptions fraction, angle;
    angle.nose_extra = "<steering signal=\"controls/nose-wheel-angle\" max=\"10 deg\"/>";
    const std::tuple<BoxOptions, const char*, double> cases[] = {{fraction, "controls/nose-wheel", 0.5},
                                                                 {angle, "controls/nose-wheel-angle", 5.0 * gear_deg}};
    for (const auto& [opts, input, value] : cases) {
        const auto v = load_text(box_xml(opts));
        Simulation sim(v, Environment{}, 0.01);
        auto ic = on_ground(1.1);
        ic.vel_ned = Vec3(5.0, 0.0, 0.0); // rolling north at 5 m/s
        sim.reset(ic);
        sim.set_input(signal_id(*v, input), value);
        CHECK(sim.signal(signal_id(*v, "gear/nose/steer-angle")) == Approx(5.0 * gear_deg));
        CHECK(sim.signal(signal_id(*v, "gear/nose/rolling-speed")) == Approx(5.0 * std::cos(5.0 * gear_deg)));
        // Turned right and rolling forward, the tyre is pushed right: the nose yaws right.
        CHECK(sim.signal(signal_id(*v, "gear/nose/friction-force-y")) > 0.0);
        sim.set_input(signal_id(*v, input), 100.0); // clamped to max
        CHECK(sim.signal(signal_id(*v, "gear/nose/steer-angle")) == Approx(10.0 * gear_deg));
    }
}

namespace {

// The box with the first `from` replaced by `to` (which must be there).
std::string box_with(const std::string& from, const std::string& to)
{
    std::string xml = box_xml();
    const auto at = xml.find(from);
    REQUIRE(at != std::string::npos);
    return xml.replace(at, from.size(), to);
}

} // namespace

TEST_CASE("bad <wheel> input is a located error naming the element", "[gear][bad-input]")
{
    const auto bad = [](const std::string& from, const std::string& to, std::initializer_list<std::string> fragments) {
        require_load_error(box_with(from, to), fragments);
    };
    const std::string nose_unloaded = "<unloaded unit=\"m\">1.15 0 1.25</unloaded>";
    const std::string damping = "<damping unit=\"N*s/m\">7.0e3</damping>";
    bad(nose_unloaded, "<unloaded unit=\"m\">1.15 0 -0.2</unloaded>",
        {"inline.xml:", "<wheel name=\"nose\">/<unloaded>", "must be below the attachment point"});
    bad(nose_unloaded, "<unloaded unit=\"m\">1.15 0 0</unloaded>", {"<wheel name=\"nose\">/<unloaded>"});
    bad("3.2e4</stiffness>", "0</stiffness>", {"<wheel name=\"nose\">/<stiffness>", "must be positive"});
    bad("3.2e4</stiffness>", "-3.2e4</stiffness>", {"<stiffness> must be positive"});
    bad("7.0e3</damping>", "-1</damping>", {"<wheel name=\"nose\">/<damping>", "must be zero or positive"});
    bad("7.0e3</damping>", "0</damping>", {"needs a positive <tangential_damping>"});
    bad("brake=\"controls/brake-left\"", "brake=\"controls/brake-lft\"",
        {"<wheel name=\"left\">", "unknown signal 'controls/brake-lft'"});
    bad("brake=\"controls/brake-left\"", "brake=\"controls/nose-wheel-angle\"",
        {"<wheel name=\"left\">", "must be dimensionless"});
    bad("signal=\"controls/nose-wheel\"", "signal=\"controls/nose-whel\"",
        {"<wheel name=\"nose\">/<steering>", "unknown signal 'controls/nose-whel'"});
    bad("signal=\"controls/nose-wheel\"", "signal=\"position/height\"", {"<steering>", "must be an angle"});
    bad("max=\"10 deg\"", "max=\"10\"", {"<steering>", "needs a unit"});
    bad("max=\"10 deg\"", "max=\"95 deg\"", {"<steering>", "between 0 and 90"});
    bad("max=\"10 deg\"/>", "max=\"10 deg\"/><caster/>",
        {"<wheel name=\"nose\">/<caster>", "either steers or casters"});
    bad(damping, damping + "<tangential_stiffness unit=\"N/m\">0</tangential_stiffness>",
        {"<tangential_stiffness> must be positive"});
    bad(damping, damping + "<friction_factor>-1</friction_factor>",
        {"<wheel name=\"nose\">/<friction_factor>", "zero or positive"});
    bad("<stiffness unit=\"N/m\">3.2e4", "<stiffness unit=\"N*s/m\">3.2e4", {"<stiffness>", "expected a unit of"});
    bad(damping, "", {"<wheel name=\"nose\">", "missing required element <damping>"});
    bad(damping, damping + "<spring/>", {"unknown element <spring>"});
    // The unchanged box and the C172-style options load.
    CHECK_NOTHROW(load_text(box_with(
        "max=\"10 deg\"/>", "max=\"10 deg\"/><friction_factor>1.05</friction_factor>"
                            "<rolling_factor>1.5</rolling_factor><kinetic_speed unit=\"m/s\">0.5</kinetic_speed>")));
    CHECK_NOTHROW(load_text(box_with("<steering signal=\"controls/nose-wheel\" max=\"10 deg\"/>", "<caster/>")));
}

TEST_CASE("off the ground the wheel makes no force and its bristle relaxes as tyre_friction gives with F_N = 0",
          "[gear]")
{
    const auto v = load_text(box_xml());
    Simulation sim(v, Environment{}, 0.01);
    // 1.5 m: within the struts' reach (the contact is worked out, it is open); 50 m: beyond any reach.
    for (double h : {1.5, 50.0}) {
        auto ic = on_ground(h);
        ic.vel_ned = Vec3(20.0, 3.0, -1.0);
        sim.reset(ic);
        std::vector<double> x = sim.state();
        std::size_t first = x.size();
        for (std::size_t i = 0; i < x.size(); ++i)
            if (sim.state_name(i) == "gear/nose/deflection-rolling")
                first = i;
        REQUIRE(first + 1 < x.size());
        x[first] = 0.003;
        x[first + 1] = -0.002;
        sim.set_state(x);
        std::vector<double> xdot;
        sim.derivative(xdot);

        TyreFrictionInput in;
        in.deflection = Vec2(0.003, -0.002);
        in.mu_static = 0.9;
        in.mu_kinetic = 0.7;
        in.mu_rolling = 0.02;
        in.stiffness = 3.2e4; // the bristle defaults to the strut's spring and damper
        in.damping = 7.0e3;
        const TyreFrictionOutput expected = tyre_friction(in);
        INFO("h = " << h << " m");
        CHECK(xdot[first] == expected.deflection_rate.x());
        CHECK(xdot[first + 1] == expected.deflection_rate.y());
        CHECK(expected.force.norm() == 0.0);
        for (const char* s : {"gear/nose/normal-force", "gear/nose/friction-force-x", "gear/nose/friction-force-y",
                              "gear/nose/friction-force-z", "gear/nose/on-ground", "gear/nose/slip-speed",
                              "gear/nose/rolling-speed", "gear/nose/compression-rate"})
            CHECK(sim.signal(signal_id(*v, s)) == 0.0);
    }
}
