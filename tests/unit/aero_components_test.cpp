// The fixed-wing aerodynamic components (section 2.5.1-2.5.3) judged by the physics they must show:
// moment signs by the motion they start, static stability of the C172 data, roll damping and
// autorotation from the half-wing model, downwash with the erratum's sign, control increments, ground
// effect and compressibility. The C172 data is tests/aero/c172_aero.xml (from c172-data.md).
#include "aero_probe.h"
#include "components/aero/aero_surface.h"

#include <iostream>

using namespace kestrel;
using namespace kestrel::test;

namespace {

constexpr double c172_area = 16.17, c172_mac = 1.49, c172_span = 11.0, speed = 50.0;

// The C172 data with the stabilizers removed: the tail-off alone.
std::string c172_tail_off_text()
{
    std::string text = test::read_file(c172_aero_file());
    const auto a = text.find("<stabilizer name=\"horizontal-tail\"");
    const auto b = text.find("</components>", a);
    REQUIRE(b != std::string::npos);
    return text.erase(a, b - a);
}
std::shared_ptr<const Vehicle> load_tail_off_only() { return load_text(c172_tail_off_text()); }

// Static and rotary coefficients of a vehicle about its centre of mass (moments normalised with the
// span b for roll and yaw, the chord for pitch: the usual stability-derivative convention).
struct Coefficients {
    double lift, cl, cm, cn;
};
Coefficients coefficients(Probe& p, double alpha, double beta, const Vec3& rates = Vec3::Zero())
{
    p.fly(air_velocity(speed, alpha, beta), rates);
    const Vec3 f = p.force_bas(), m = p.moment_cm();
    const double qs = p.qbar() * c172_area;
    const double lift = f.dot(Vec3(std::sin(alpha), 0.0, -std::cos(alpha)));
    return {lift / qs, m.x() / (qs * c172_span), m.y() / (qs * c172_mac), m.z() / (qs * c172_span)};
}

struct Figures {
    double cl_alpha, cm_alpha, cm_alpha_tail_off, cl_p, cn_beta, cl_beta, cm_q;
};
Figures c172_figures()
{
    Probe all(load_vehicle(c172_aero_file()));
    Probe wing(load_tail_off_only());
    Figures f{};
    const double a0 = 1.0 * deg, a1 = 3.0 * deg, db = 2.0 * deg;
    f.cl_alpha = (coefficients(all, a1, 0).lift - coefficients(all, a0, 0).lift) / (a1 - a0);
    f.cm_alpha = (coefficients(all, a1, 0).cm - coefficients(all, a0, 0).cm) / (a1 - a0);
    f.cm_alpha_tail_off = (coefficients(wing, a1, 0).cm - coefficients(wing, a0, 0).cm) / (a1 - a0);
    f.cn_beta = (coefficients(all, 2 * deg, db).cn - coefficients(all, 2 * deg, -db).cn) / (2 * db);
    f.cl_beta = (coefficients(all, 2 * deg, db).cl - coefficients(all, 2 * deg, -db).cl) / (2 * db);
    const double p = 0.2, p_hat = p * c172_span / (2 * speed);
    f.cl_p = (coefficients(all, 2 * deg, 0, {p, 0, 0}).cl - coefficients(all, 2 * deg, 0, {-p, 0, 0}).cl) / (2 * p_hat);
    const double q = 0.2, q_hat = q * c172_mac / (2 * speed);
    f.cm_q = (coefficients(all, 2 * deg, 0, {0, q, 0}).cm - coefficients(all, 2 * deg, 0, {0, -q, 0}).cm) / (2 * q_hat);
    return f;
}

} // namespace

TEST_CASE("positive pitching, rolling and yawing coefficients raise the nose, drop the right wing and yaw it right",
          "[aero]")
{
    for (const char* axis : {"pitch", "roll", "yaw"}) {
        INFO(axis);
        const std::string c = std::string("<") + axis + "><constant>0.1</constant></" + axis + ">";
        Probe body(load_text(aircraft_xml(
            {.mass = probe_mass,
             .components = "<fuselage name=\"body\"><area unit=\"m2\">10</area><length unit=\"m\">2</length>" + c +
                           "</fuselage>"})));
        Probe wing(load_text(aircraft_xml(
            {.mass = probe_mass,
             .components = "<tail_off name=\"wing\"><area unit=\"m2\">10</area><mac unit=\"m\">2</mac>"
                           "<left><aero_center unit=\"m\">0 -2 0</aero_center></left>"
                           "<right><aero_center unit=\"m\">0 2 0</aero_center></right>"
                           "<drag><constant>0</constant></drag><lift><constant>0</constant></lift>" +
                           (std::string(axis) == "pitch" ? c : "<pitch><constant>0</constant></pitch>" + c) +
                           "</tail_off>"})));
        const int i = std::string(axis) == "roll" ? 0 : std::string(axis) == "pitch" ? 1 : 2;
        const double inertia[3] = {1000, 2000, 2500};
        for (Probe* p : {&body, &wing}) {
            p->fly(air_velocity(speed, 0.0));
            const Vec3 wdot = p->omega_dot();
            // Each half-wing carries S/2: the two together give q·S·ĉ·C, as the whole body does.
            CHECK(wdot[i] == Approx(p->qbar() * 10 * 2 * 0.1 / inertia[i]).epsilon(1e-6));
            CHECK(std::abs(wdot[(i + 1) % 3]) < 1e-9);
        }
    }
}

TEST_CASE("each half-wing meets the air at V + omega x r: rolling right raises the right wing's angle of attack",
          "[aero]")
{
    Probe p(load_vehicle(c172_aero_file()));
    const double rate = 0.3;
    p.fly(air_velocity(speed, 2 * deg), {rate, 0, 0});
    const double left = p.signal("aero/wing/left-alpha"), right = p.signal("aero/wing/right-alpha");
    CHECK(right > left);
    // Ω × r_AC adds ∓p·y to w at the two centres (eq. 2.50).
    CHECK(right == Approx(std::atan2(speed * std::sin(2 * deg) + rate * 2.58, speed * std::cos(2 * deg))).epsilon(1e-9));
    CHECK(left == Approx(std::atan2(speed * std::sin(2 * deg) - rate * 2.58, speed * std::cos(2 * deg))).epsilon(1e-9));
}

TEST_CASE("roll damping emerges from the half-wing model: a rolling wing makes a moment against p", "[aero]")
{
    Probe wing(load_tail_off_only());
    for (double rate : {0.2, -0.2}) {
        wing.fly(air_velocity(speed, 2 * deg), {rate, 0, 0});
        CHECK(wing.moment_cm().x() * rate < 0.0);
    }
    const Figures f = c172_figures();
    CHECK(f.cl_p < -0.3);
    CHECK(f.cl_p > -0.8);
}

TEST_CASE("past the stall a rolling wing drives the roll on (autorotation), before it it damps", "[aero]")
{
    Probe wing(load_tail_off_only());
    const double rate = 0.1;
    // C_L falls from 1.196 at 15° to 0.982 at 17°: the half going down loses lift.
    wing.fly(air_velocity(speed, 16 * deg), {rate, 0, 0});
    CHECK(wing.moment_cm().x() > 0.0);
    wing.fly(air_velocity(speed, 8 * deg), {rate, 0, 0});
    CHECK(wing.moment_cm().x() < 0.0);
}

TEST_CASE("the C172 wing with its horizontal tail is stable in pitch about its centre of mass (Cm_alpha < 0)", "[aero]")
{
    const Figures f = c172_figures();
    // The wing's aerodynamic centre is 0.2 m ahead of the centre of mass: alone it is unstable.
    CHECK(f.cm_alpha_tail_off > 0.0);
    CHECK(f.cm_alpha < -0.2);
    CHECK(f.cl_alpha == Approx(5.3).margin(0.4));
    // The tail, 4.6 m behind, damps pitching.
    CHECK(f.cm_q < -5.0);
}

TEST_CASE("the fin is a lifting surface whose lift is the side force: v > 0 pushes it to -y, Cn_beta > 0", "[aero]")
{
    Probe p(load_vehicle(c172_aero_file()));
    p.fly(air_velocity(speed, 0.0, 5 * deg));
    CHECK(p.signal("aero/vertical-tail/beta") == Approx(5 * deg));
    CHECK(p.signal("aero/vertical-tail/side-coefficient") < 0.0);
    CHECK(p.signal("aero/vertical-tail/force-y") < 0.0);
    // Behind the centre of mass, a force to −y turns the nose right, into the wind.
    CHECK(p.signal("aero/vertical-tail/moment-n") > 0.0);
    CHECK(c172_figures().cn_beta > 0.05);
}

TEST_CASE("surfaces above the centre of mass give a dihedral effect (Cl_beta < 0), and below it the sign flips", "[aero]")
{
    CHECK(c172_figures().cl_beta < 0.0);
    auto cl_beta = [](const std::string& text) {
        Probe p(load_text(text));
        return (coefficients(p, 2 * deg, 2 * deg).cl - coefficients(p, 2 * deg, -2 * deg).cl) / (4 * deg);
    };
    const std::string high = c172_tail_off_text();
    std::string low = high;
    for (const char* side : {"-2.58 -0.73", "2.58 -0.73"}) {
        const auto at = low.find(side);
        low.replace(at, std::string(side).size(), std::string(side).substr(0, std::string(side).find(' ')) + " 0.73");
    }
    CHECK(cl_beta(high) < 0.0);
    CHECK(cl_beta(low) > 0.0);
}

TEST_CASE("downwash lowers the tail's angle of attack: alpha_h = alpha + i_h - 0.25 alpha (eq. 2.61 erratum)", "[aero]")
{
    Probe p(load_vehicle(c172_aero_file()));
    for (double alpha_deg : {0.0, 4.0, 8.0}) {
        p.fly(air_velocity(speed, alpha_deg * deg));
        CHECK(p.signal("aero/horizontal-tail/downwash") == Approx(0.25 * alpha_deg * deg));
        CHECK(p.signal("aero/horizontal-tail/alpha") == Approx((0.75 * alpha_deg - 2.5) * deg).margin(1e-12));
    }
}

TEST_CASE("the incidence turns the tail, not the air: at alpha = 0 its lift is along -z and its drag along -x",
          "[aero]")
{
    Probe p(load_vehicle(c172_aero_file()));
    p.fly(air_velocity(speed, 0.0));
    const double qs = p.qbar() * 2.0, mach = p.signal("velocity/mach");
    // α_h = −2.5°: C_L = −0.151, C_D = 0.0335 (midway between the −3° and −2° rows), times Prandtl–Glauert.
    const double cd = 0.0335 / std::sqrt(1 - mach * mach);
    CHECK(p.signal("aero/horizontal-tail/lift-coefficient") == Approx(-0.151));
    CHECK(p.signal("aero/horizontal-tail/force-z") == Approx(0.151 * qs));
    CHECK(p.signal("aero/horizontal-tail/force-x") == Approx(-cd * qs));
    // M = r × F about O (eq. 2.62): the tail's download behind O raises the nose.
    CHECK(p.signal("aero/horizontal-tail/moment-m") == Approx(-0.28 * -cd * qs - -4.79 * 0.151 * qs));
}

TEST_CASE("control increments: flaps lift, elevator and trim pitch, ailerons roll, rudder yaws, with their signs", "[aero]")
{
    Probe p(load_vehicle(c172_aero_file()));
    const double d = 10 * deg;
    p.fly(air_velocity(speed, 0.0));
    const double cl0 = p.signal("aero/wing/left-lift-coefficient");
    const Vec3 m0 = p.moment_cm();
    const double qbar = p.qbar();

    p.input("controls/flaps", 30 * deg); // a table of α times the flap signal
    p.fly(air_velocity(speed, 0.0));
    CHECK(p.signal("aero/wing/left-lift-coefficient") - cl0 == Approx(1.110 * 30 * deg));
    CHECK(p.signal("aero/wing/right-lift-coefficient") - cl0 == Approx(1.110 * 30 * deg));
    p.input("controls/flaps", 0.0);

    p.input("controls/aileron", d); // per half-wing C_l, both halves in the same sense
    p.fly(air_velocity(speed, 0.0));
    CHECK(p.moment_cm().x() - m0.x() == Approx(2.37 * d * qbar * c172_area * c172_mac));
    CHECK(p.omega_dot().x() > 0.0);
    p.input("controls/aileron", 0.0);

    for (const char* pitch : {"controls/elevator", "controls/elevator-trim"}) {
        p.input(pitch, d); // trailing edge down: more tail lift, nose down
        p.fly(air_velocity(speed, 0.0));
        CHECK(p.moment_cm().y() < m0.y());
        p.input(pitch, 0.0);
    }
    p.input("controls/elevator", d);
    p.fly(air_velocity(speed, 0.0));
    const double cd_down = p.signal("aero/horizontal-tail/drag-coefficient");
    p.input("controls/elevator", -d);
    p.fly(air_velocity(speed, 0.0));
    CHECK(p.signal("aero/horizontal-tail/drag-coefficient") == Approx(cd_down)); // drag grows with |δ_e|
    p.input("controls/elevator", 0.0);

    p.input("controls/rudder", d); // trailing edge left: side force +y at the tail, nose left
    p.fly(air_velocity(speed, 0.0));
    CHECK(p.signal("aero/vertical-tail/side-coefficient") == Approx(1.35 * d));
    CHECK(p.moment_cm().z() < m0.z());
}

TEST_CASE("ground effect scales lift and drag by factor tables of the height above ground", "[aero]")
{
    Probe p(load_tail_off_only());
    p.fly(air_velocity(speed, 4 * deg), Vec3::Zero(), 100.0);
    const double cl = p.signal("aero/wing/left-lift-coefficient"), cd = p.signal("aero/wing/left-drag-coefficient");
    CHECK(p.signal("aero/wing/ground-effect-lift") == 1.0);
    p.fly(air_velocity(speed, 4 * deg), Vec3::Zero(), 1.1);
    CHECK(p.signal("aero/wing/left-lift-coefficient") == Approx(1.15 * cl));
    CHECK(p.signal("aero/wing/left-drag-coefficient") / cd == Approx(1.05).epsilon(1e-3)); // Mach differs a little
    p.fly(air_velocity(speed, 4 * deg), Vec3::Zero(), 2.55);
    CHECK(p.signal("aero/wing/ground-effect-lift") == Approx(1.075));
}

TEST_CASE("compressibility multiplies drag by 1/sqrt(1 - M^2), with M clamped at max_mach", "[aero]")
{
    Probe p(load_text(
        aircraft_xml({.mass = probe_mass,
                      .components = "<fuselage name=\"body\"><area unit=\"m2\">1</area><drag><constant>0.1</constant>"
                                    "</drag><compressibility max_mach=\"0.8\"/></fuselage>"})));
    p.fly(air_velocity(10.0, 0.0));
    const double a = p.signal("atmosphere/speed-of-sound");
    for (double mach : {0.3, 0.7, 0.95}) {
        p.fly(air_velocity(mach * a, 0.0));
        const double m = std::min(mach, 0.8);
        CHECK(-p.signal("aero/body/force-x") / (p.qbar() * 0.1) == Approx(1.0 / std::sqrt(1.0 - m * m)));
    }
}

TEST_CASE("a fuselage that makes drag alone pushes against its local air velocity, in every RK4 stage", "[aero]")
{
    // The same drag at an arm, once alone (no angles found: drag_loads) and once beside a zero lift
    // coefficient (the general path through T(alpha, beta) of eq. 2.59). The two must fly alike.
    const std::string arm = "<aero_center unit=\"m\">-3 1 0.5</aero_center><drag><constant>0.3</constant></drag>";
    const std::string body = "<fuselage name=\"body\"><area unit=\"m2\">2</area>" + arm;
    const auto alone = load_text(aircraft_xml({.mass = probe_mass, .components = body + "</fuselage>"}));
    const auto general = load_text(
        aircraft_xml({.mass = probe_mass, .components = body + "<lift><constant>0</constant></lift></fuselage>"}));
    InitialConditions ic;
    ic.position.h = 1000.0;
    ic.vel_ned = air_velocity(speed, 8 * deg, -5 * deg);
    ic.rates_bas = Vec3(0.4, -0.3, 0.2);
    Simulation a(alone, Environment{}, 0.01), g(general, Environment{}, 0.01);
    a.reset(ic);
    g.reset(ic);
    const auto& cs = alone->core;
    // At the start: F = -q S C_D V/|V| of the local velocity V = V_O + omega x r (eq. 2.50), M = r x F.
    const Vec3 r(-3, 1, 0.5);
    const Vec3 v_local = ic.vel_ned + ic.rates_bas.cross(r);
    const double q = 0.5 * a.signal(cs.density) * v_local.squaredNorm();
    const Vec3 f_expected = -q * 2.0 * 0.3 * v_local.normalized();
    const Vec3 m_expected = r.cross(f_expected);
    for (int i = 0; i < 3; ++i) {
        CHECK(a.signal(cs.aero_force[i]) == Approx(f_expected[i]).epsilon(1e-12));
        CHECK(a.signal(cs.aero_moment[i]) == Approx(m_expected[i]).epsilon(1e-12));
    }
    for (int step = 0; step < 200; ++step) {
        REQUIRE(a.step());
        REQUIRE(g.step());
    }
    const std::vector<double> xa = a.state(), xg = g.state();
    REQUIRE(xa.size() == xg.size());
    for (std::size_t i = 0; i < xa.size(); ++i)
        CHECK(xa[i] == Approx(xg[i]).epsilon(1e-12).margin(1e-12));
    // The drag's moment changed the rates by far more than the tolerance: the flights compared moved.
    CHECK((Vec3(xa[rigid::omg], xa[rigid::omg + 1], xa[rigid::omg + 2]) - ic.rates_bas).norm() > 0.1);
}

namespace {

// A horizontal tail whose lift has a term of alpha and one of the elevator, an input (held through a
// step's stages), flown level at 50 m/s and 2 degrees.
std::shared_ptr<const Vehicle> elevator_tail()
{
    return load_text(aircraft_xml(
        {.mass = probe_mass,
         .inputs = "<signal name=\"controls/elevator\" unit=\"rad\"/>",
         .components = "<stabilizer name=\"tail\" type=\"horizontal\"><area unit=\"m2\">2</area>"
                       "<aero_center unit=\"m\">-4 0 0</aero_center><lift><derivative of=\"alpha\">4</derivative>"
                       "<derivative of=\"controls/elevator\">3</derivative></lift></stabilizer>"}));
}
InitialConditions tail_flight()
{
    InitialConditions ic;
    ic.position.h = 1000.0;
    ic.vel_ned = air_velocity(speed, 2 * deg);
    return ic;
}
// From `ic`, `steps` steps at that elevator setting.
void fly(Simulation& sim, const InitialConditions& ic, SignalId elevator, double setting, int steps)
{
    sim.reset(ic);
    sim.set_input(elevator, setting);
    for (int i = 0; i < steps; ++i)
        REQUIRE(sim.step());
}

} // namespace

TEST_CASE("a held elevator term follows an input set between steps", "[aero]")
{
    // The elevator's terms are held through a step's stages (an input is constant over a step). An
    // input set between steps must be in the next step's stages: a flight that sets it mid-way ends
    // where one started afresh from that state with the new setting ends, to the bit.
    const auto vehicle = elevator_tail();
    const SignalId elevator = *vehicle->signals.find("controls/elevator");
    const InitialConditions ic = tail_flight();
    Simulation a(vehicle, Environment{}, 0.01), b(vehicle, Environment{}, 0.01);
    fly(a, ic, elevator, 0.05, 50);
    b.reset(ic);
    b.set_state(a.state());
    a.set_input(elevator, -0.1);
    b.set_input(elevator, -0.1);
    for (int i = 0; i < 50; ++i) {
        REQUIRE(a.step());
        REQUIRE(b.step());
    }
    CHECK(a.state() == b.state());
    // And the setting made a difference the comparison would see.
    Simulation c(vehicle, Environment{}, 0.01);
    fly(c, ic, elevator, 0.05, 100);
    CHECK(std::abs(c.state()[rigid::omg + 1] - a.state()[rigid::omg + 1]) > 1e-3);
}

TEST_CASE("a restored snapshot carries the held terms: the flight goes on as the one it was taken from", "[aero]")
{
    // No <limits>: a restore with a valid derivative evaluates nothing, so the held sums must come with
    // the snapshot, not from whatever the restoring simulation flew before.
    const auto vehicle = elevator_tail();
    REQUIRE(vehicle->limits.empty());
    const SignalId elevator = *vehicle->signals.find("controls/elevator");
    const InitialConditions ic = tail_flight();
    Simulation a(vehicle, Environment{}, 0.01), b(vehicle, Environment{}, 0.01);
    fly(a, ic, elevator, 0.05, 50);
    const SimulationSnapshot snap = a.snapshot();
    for (int i = 0; i < 50; ++i)
        REQUIRE(a.step());
    fly(b, ic, elevator, -0.2, 30); // other held sums than a's
    b.restore(snap);
    for (int i = 0; i < 50; ++i)
        REQUIRE(b.step());
    CHECK(b.state() == a.state());
}

TEST_CASE("over the full range of alpha and beta the loads are finite and drag takes energy from the flow", "[aero]")
{
    Probe p(load_vehicle(c172_aero_file()));
    for (double beta : {-30.0, 0.0, 30.0})
        for (double alpha = -180.0; alpha <= 180.0; alpha += 15.0) {
            INFO("alpha " << alpha << " beta " << beta);
            const Vec3 vel = air_velocity(speed, alpha * deg, beta * deg);
            p.fly(vel);
            const Vec3 f = p.force_bas();
            REQUIRE(std::isfinite(f.norm()));
            REQUIRE(std::isfinite(p.moment_cm().norm()));
            // Lift and side force are normal to the air velocity (eq. 2.47): only drag does work.
            CHECK(f.dot(vel) < 0.0);
        }
}

TEST_CASE("the C172 figures (CL_alpha, Cm_alpha, Cl_p, Cn_beta, Cl_beta, Cm_q)", "[.figures]")
{
    const Figures f = c172_figures();
    std::cout << "C172 at 50 m/s, 1000 m, about the CG (-0.20, 0, -0.06); Cl, Cn per q*S*b, Cm per q*S*mac:\n"
              << "  CL_alpha " << f.cl_alpha << " /rad\n  Cm_alpha " << f.cm_alpha << " /rad (tail-off alone "
              << f.cm_alpha_tail_off << ")\n  Cm_q " << f.cm_q << "\n  Cl_p " << f.cl_p << "\n  Cn_beta "
              << f.cn_beta << " /rad\n  Cl_beta " << f.cl_beta << " /rad\n";
}

TEST_CASE("a wing in a pure crosswind neither lifts nor flips its lift as the flow crosses its span", "[aero]")
{
    // The cross-flow principle: lift and pitching moment scale with cos^2(beta), so at beta = 90 deg the
    // alpha = atan2(w, u) jump between 0 and 180 deg, as u changes sign, moves no force.
    kestrel::Vec3 a, b;
    for (int side = 0; side < 2; ++side) {
        kestrel::FlightView f;
        f.vel_air_bas = kestrel::Vec3(side ? 1e-6 : -1e-6, 8.0, 0.0);
        f.air.density = 1.225;
        f.airspeed = f.vel_air_bas.norm();
        f.dynamic_pressure = 0.5 * 1.225 * f.airspeed * f.airspeed;
        const kestrel::LocalFlow flow = kestrel::local_flow(f, kestrel::Vec3::Zero());
        double coef[6] = {0.05, 0.0, 0.3, 0.0, -0.05, 0.0};
        kestrel::apply_section_flow(flow, coef);
        (side ? b : a) = kestrel::surface_loads(flow, kestrel::Vec3::Zero(), 10.0, 1.5, coef).for_bas;
    }
    CHECK((a - b).norm() < 1e-4); // without the principle the lift flips: about 235 N
    CHECK(std::abs(a.z()) < 1e-4);
}
