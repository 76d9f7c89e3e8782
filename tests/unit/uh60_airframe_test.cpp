// The UH-60A airframe of aircraft/uh60/uh60.xml (no rotors yet): its mass and centre of mass, the
// GenHel fuselage's drag and the signs of its side force and yawing moment, the control rigging with
// its mechanical mixing, and the stabilator schedule. Also the engine extension it needs: a horizontal
// <stabilizer> whose incidence follows a signal (schemas/stabilizer.md).
#include "aero_probe.h"
#include "reference_data.h"

#include "xml/error.h"

#include <cmath>

using namespace kestrel;
using namespace kestrel::test;

namespace {

constexpr double inch = 0.0254, ft2 = 0.3048 * 0.3048, knot = 1852.0 / 3600.0;

std::shared_ptr<const Vehicle> uh60() { return load_vehicle(source_dir() / "aircraft/uh60/uh60.xml"); }

// A 1000 kg probe with one horizontal tail whose incidence is `incidence` (the element, written out).
std::string stabilator_xml(const std::string& incidence, const std::string& input_unit = "deg")
{
    return aircraft_xml({.mass = probe_mass,
                         .inputs = "<signal name=\"controls/stab\" unit=\"" + input_unit + "\"/>",
                         .components = "<stabilizer name=\"tail\" type=\"horizontal\">\n<area unit=\"m2\">2</area>\n"
                                       "<aero_center unit=\"m\">-4 0 0</aero_center>\n" +
                                       incidence +
                                       "\n<lift><table><breakpoints of=\"alpha\" unit=\"deg\">-20 0 20</breakpoints>"
                                       "<values>-2 0 2</values></table></lift>\n</stabilizer>\n"});
}

} // namespace

TEST_CASE("a stabilator's incidence follows its signal, and its lift follows the table at alpha + i_h",
          "[uh60][stabilizer][aero]")
{
    Probe p(load_text(stabilator_xml("<incidence signal=\"controls/stab\"/>")));
    for (const double stab : {3.0, -4.0, 0.0}) {
        INFO("stabilator " << stab << " deg");
        p.input("controls/stab", stab * deg);
        p.fly(air_velocity(50.0, 2 * deg));
        const double alpha_h = 2.0 + stab; // deg; the table is 0.1 per degree
        CHECK(p.signal("aero/tail/alpha") == Approx(alpha_h * deg).epsilon(1e-12));
        CHECK(p.signal("aero/tail/lift-coefficient") == Approx(0.1 * alpha_h).epsilon(1e-12).margin(1e-15));
        // Lift across the local air, which comes at 2 deg: its body z component is -L cos(2 deg).
        CHECK(p.signal("aero/tail/force-z") ==
              Approx(-p.qbar() * 2 * 0.1 * alpha_h * std::cos(2 * deg)).epsilon(1e-9).margin(1e-9));
    }

    // A value and a signal add; and a signal gives, to the bit, what the same fixed value gives.
    Probe both(load_text(stabilator_xml("<incidence unit=\"deg\" signal=\"controls/stab\">1</incidence>")));
    both.input("controls/stab", 3 * deg);
    both.fly(air_velocity(50.0, 2 * deg));
    CHECK(both.signal("aero/tail/alpha") == Approx(6 * deg).epsilon(1e-12));
    Probe fixed(load_text(stabilator_xml("<incidence unit=\"deg\">3</incidence>")));
    fixed.fly(air_velocity(50.0, 2 * deg));
    p.input("controls/stab", 3 * deg);
    p.fly(air_velocity(50.0, 2 * deg));
    CHECK(p.signal("aero/tail/force-z") == fixed.signal("aero/tail/force-z"));
    CHECK(p.signal("aero/tail/force-x") == fixed.signal("aero/tail/force-x"));
}

TEST_CASE("a stabilator's incidence signal that is unknown or not an angle is a located error",
          "[uh60][stabilizer][aero][xml]")
{
    const std::string unknown = stabilator_xml("<incidence signal=\"controls/stabb\"/>");
    const LoadError e = require_load_error(unknown, {"unknown signal 'controls/stabb'"});
    CHECK(e.line() == line_of(unknown, "<incidence"));
    CHECK(e.element().find("<stabilizer name=\"tail\">/<incidence>") != std::string::npos);

    const std::string plain = stabilator_xml("<incidence signal=\"controls/stab\"/>", "");
    const LoadError d = require_load_error(plain, {"incidence signal 'controls/stab' must be an angle"});
    CHECK(d.line() == line_of(plain, "<incidence"));

    const std::string unit_only = stabilator_xml("<incidence signal=\"controls/stab\" unit=\"deg\"/>");
    const LoadError u = require_load_error(unit_only, {"<incidence>: a unit but no value"});
    CHECK(u.line() == line_of(unit_only, "<incidence"));
}

TEST_CASE("the UH-60A's mass and centre of mass are the flight test's, placed through the datum", "[uh60]")
{
    const auto v = uh60();
    CHECK(v->mass.mass == Approx(16000 * 0.45359237).epsilon(1e-12));
    // FS 351.0 in, WL 231.5 in; x = -(SL - 8.67 m), z = -(WL - 6.38 m).
    CHECK(v->mass.cm_bas.x() == Approx(-(351.0 * inch - 8.67)).epsilon(1e-12));
    CHECK(v->mass.cm_bas.y() == 0.0);
    CHECK(v->mass.cm_bas.z() == Approx(-(231.5 * inch - 6.38)).epsilon(1e-12));
    CHECK(v->mass.cm_bas.x() == Approx(-0.2454).epsilon(1e-12));
    CHECK(v->mass.cm_bas.z() == Approx(0.4999).epsilon(1e-12));
    // NASA CR-166309's inertia; the tensor holds the negative of the integral of xz dm (+2134).
    CHECK(v->mass.inertia_cm(0, 0) == Approx(7406));
    CHECK(v->mass.inertia_cm(1, 1) == Approx(53513));
    CHECK(v->mass.inertia_cm(2, 2) == Approx(50012));
    CHECK(v->mass.inertia_cm(0, 2) == Approx(-2134));
}

TEST_CASE("the UH-60A fuselage: GenHel's 23.58 ft2 of drag at zero angles, side force against the sideslip",
          "[uh60]")
{
    Probe p(uh60());
    const double speed = 100 * knot;
    p.fly(air_velocity(speed, 0.0), Vec3::Zero(), 0.0);
    const double rho = p.signal("atmosphere/density");
    CHECK(rho == Approx(1.225).epsilon(1e-4)); // sea level
    const double drag = 0.5 * rho * speed * speed * 23.58 * ft2;
    CHECK(-p.signal("aero/fuselage/force-x") == Approx(drag).epsilon(1e-6));
    CHECK(p.signal("aero/fuselage/force-y") == Approx(0.0).margin(1e-9));

    // The wind from the right (beta > 0) pushes the fuselage and the fin to the left. The bare fuselage
    // yaws away from the wind (unstable); the fin, behind, turns the nose into it.
    p.fly(air_velocity(speed, 0.0, 10 * deg), Vec3::Zero(), 0.0);
    CHECK(p.signal("aero/fuselage/beta") == Approx(10 * deg));
    CHECK(p.signal("aero/fuselage/force-y") < 0.0);
    CHECK(p.signal("aero/fuselage/moment-n") < 0.0);
    CHECK(p.signal("aero/fin/force-y") < 0.0);
    CHECK(p.signal("aero/fin/moment-n") > 0.0);
    // At psi_WF = -10 deg: Y/q = -23 ft2, D/q = 23.58 + 4.00 ft2 (its sideslip increment); the body y
    // force is Y cos(beta) - D sin(beta) (eq. 2.59).
    const double qbar = 0.5 * rho * speed * speed;
    CHECK(p.signal("aero/fuselage/force-y") ==
          Approx(qbar * ft2 * (-23 * std::cos(10 * deg) - (23.58 + 4.00) * std::sin(10 * deg))).epsilon(1e-6));
}

TEST_CASE("the UH-60A rigging: pilot inputs through the mixing to the four blade angles", "[uh60]")
{
    const auto v = uh60();
    Simulation sim(v, Environment{}, 0.01);
    InitialConditions ic;
    ic.position.h = 1000.0;
    sim.reset(ic);
    auto set = [&](const char* name, double value) { sim.set_input(*v->signals.find(name), value); };
    auto angle = [&](const char* name) { return sim.signal(*v->signals.find(name)) / deg; };
    struct Case {
        double collective, longitudinal, lateral, pedal;
        double theta0, theta1s, theta1c, theta_tr; // deg, worked by hand below
    };
    // 1: x_c = 3 in, x_b = 2 in, x_a = -3 in, x_p = 1.345 in;
    //    x_p' = 1.345 - 0.289·3 = 0.478, x_b' = 2 - 0.164·3 - 0.575·1.345 = 0.734625, x_a' = -3 - 0.16·3 = -3.48;
    //    θ0 = 9.9 + 16·0.8 = 22.7, θ1s = -2.1 + 2.88·0.734625 = 0.01572, θ1c = -1.6·-3.48 = 5.568,
    //    θ_TR = 15 - 5.54·0.478 = 12.35188.
    // 2: full forward, right and left pedal, collective low: x_c = -4, x_b = -5, x_a = 5, x_p = -2.69;
    //    x_p' = -2.69 + 1.156 = -1.534, x_b' = -5 + 0.656 + 1.54675 = -2.79725, x_a' = 5 + 0.64 = 5.64;
    //    θ0 = 11.5, θ1s = -2.1 - 8.05608 = -10.15608, θ1c = -9.024, θ_TR = 15 + 8.49836 = 23.49836.
    // 3: as 2, with the inputs past their stops: the same.
    for (const Case& c : {Case{0.8, 0.4, -0.6, 0.5, 22.7, 0.01572, 5.568, 12.35188},
                          Case{0.1, -1.0, 1.0, -1.0, 11.5, -10.15608, -9.024, 23.49836},
                          Case{0.1, -1.3, 1.2, -2.0, 11.5, -10.15608, -9.024, 23.49836}}) {
        INFO("collective " << c.collective << ", longitudinal " << c.longitudinal << ", lateral " << c.lateral
                           << ", pedal " << c.pedal);
        set("controls/collective", c.collective);
        set("controls/longitudinal", c.longitudinal);
        set("controls/lateral", c.lateral);
        set("controls/pedal", c.pedal);
        CHECK(angle("fcs/main-rotor-collective") == Approx(c.theta0).epsilon(1e-12));
        CHECK(angle("fcs/main-rotor-cyclic-longitudinal") == Approx(c.theta1s).epsilon(1e-12));
        CHECK(angle("fcs/main-rotor-cyclic-lateral") == Approx(c.theta1c).epsilon(1e-12));
        CHECK(angle("fcs/tail-rotor-collective") == Approx(c.theta_tr).epsilon(1e-12));
    }
    // Mid collective, centred stick and pedals: no mixing, the offsets alone.
    for (const char* name : {"controls/longitudinal", "controls/lateral", "controls/pedal"})
        set(name, 0.0);
    set("controls/collective", 0.5);
    CHECK(sim.signal(*v->signals.find("fcs/mixed-longitudinal")) == 0.0);
    CHECK(angle("fcs/main-rotor-collective") == Approx(17.9).epsilon(1e-12));
    CHECK(angle("fcs/main-rotor-cyclic-longitudinal") == Approx(-2.1).epsilon(1e-12));
    CHECK(angle("fcs/main-rotor-cyclic-lateral") == Approx(0.0).margin(1e-12));
    CHECK(angle("fcs/tail-rotor-collective") == Approx(15.0).epsilon(1e-12));
    CHECK(sim.signal(*v->signals.find("fcs/stick-pedal")) == Approx(0.0).margin(1e-15));
}

TEST_CASE("the UH-60A stabilator follows the flight test's schedule, held at its travel near hover", "[uh60]")
{
    Probe p(uh60());
    struct Point {
        double knots, stabilator; // deg
    };
    // 0 kt: the schedule's 44.5 deg is past the 35 deg of travel; 60 kt: 40.5 + (10/22)·(19.6 - 40.5) = 31.0;
    // 140 kt: 6.7; 52 kt: 38.6 from the schedule, held at 35; past 163 kt the last value, 4.5.
    for (const Point& point : {Point{0, 35.0}, Point{60, 31.0}, Point{140, 6.7}, Point{52, 35.0}, Point{190, 4.5}}) {
        INFO(point.knots << " kt");
        p.fly(air_velocity(point.knots * knot, 0.0));
        CHECK(p.signal("fcs/stabilator") / deg == Approx(point.stabilator).epsilon(1e-12));
        // The stabilator's angle of attack is its incidence in level flight with no rates (no downwash).
        if (point.knots > 0)
            CHECK(p.signal("aero/stabilator/alpha") / deg == Approx(point.stabilator).epsilon(1e-12));
    }
    // Manual mode holds the pilot's angle, within the travel.
    p.input("controls/stabilator-manual-mode", 1.0);
    p.input("controls/stabilator-manual", 10 * deg);
    p.fly(air_velocity(60 * knot, 0.0));
    CHECK(p.signal("fcs/stabilator") / deg == Approx(10.0).epsilon(1e-12));
    p.input("controls/stabilator-manual", -45 * deg);
    p.fly(air_velocity(60 * knot, 0.0));
    CHECK(p.signal("fcs/stabilator") / deg == Approx(-30.0).epsilon(1e-12));
}

TEST_CASE("the UH-60A dropped with its collective down lands on its wheels and rests there", "[uh60]")
{
    const auto v = uh60();
    Simulation sim(v, Environment{}, 0.005);
    InitialConditions ic;
    ic.position.h = 3.0; // the wheels 1.24 m above the ground
    sim.reset(ic);
    for (int i = 0; i < 1000; ++i) // 5 s
        REQUIRE(sim.step());
    CHECK(sim.signal(*v->signals.find("gear/left-main/on-ground")) == 1.0);
    CHECK(sim.signal(*v->signals.find("gear/tail/on-ground")) == 1.0);
    CHECK(sim.signal(*v->signals.find("limits/structure-contact")) == 0.0);
    // At rest: the three tyres and the rotors' flat-pitch thrust, less the wash on the airframe, carry
    // the weight.
    const double weight = v->mass.mass * sim.signal(*v->signals.find("gravity/magnitude"));
    double up = 0.0;
    for (const char* wheel : {"left-main", "right-main", "tail"})
        up += sim.signal(*v->signals.find(std::string("gear/") + wheel + "/normal-force"));
    for (const char* force : {"rotor/main-rotor/force-z", "rotor/tail-rotor/force-z", "aero/force-z"})
        up -= sim.signal(*v->signals.find(force));
    CHECK(up == Approx(weight).epsilon(0.01));
    CHECK(std::abs(sim.signal(*v->signals.find("velocity/w"))) < 0.05);
}
