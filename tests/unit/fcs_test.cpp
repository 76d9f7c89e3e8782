// Control-system components flown in a Simulation at dt = 0.01 s against their analytic responses: the
// exact zero-order-hold discretisations reproduce the continuous step responses at the sample times.
#include "fcs_rig.h"

#include "components/fcs/noise.h"

#include <numbers>
#include <vector>

using namespace kestrel;
using namespace kestrel::fcs_test;

TEST_CASE("a lag's step response is 1 - e^(-t/tau) at every sample and its decay e^(-t/tau) (exact ZOH)", "[fcs]")
{
    Rig rig("<lag name=\"l\"><input>test/u</input><time_constant unit=\"s\">0.5</time_constant></lag>");
    rig.set("test/u", 1.0);
    CHECK(max_error(rig, "fcs/l", 300, [](double t) { return 1.0 - std::exp(-t / 0.5); }) < 1e-12);

    Rig settled("<lag name=\"l\" start=\"input\"><input>test/u</input><time_constant>0.25</time_constant></lag>");
    settled.set("test/u", 1.0);
    settled.step();
    CHECK(settled.get("fcs/l") == 1.0); // started settled: no transient
    settled.set("test/u", 0.0);
    const double t0 = settled.sim->time();
    CHECK(max_error(settled, "fcs/l", 300, [&](double t) { return std::exp(-(t - t0) / 0.25); }) < 1e-12);
}

TEST_CASE("a lead-lag passes tau_lead/tau_lag at once and reaches 1 as 1 - (1 - D)e^(-t/tau_lag)", "[fcs]")
{
    Rig rig("<lead_lag name=\"ll\"><input>test/u</input><lead>0.2</lead><lag>0.5</lag></lead_lag>");
    rig.set("test/u", 1.0);
    CHECK(rig.get("fcs/ll") == Approx(0.4).margin(1e-15));
    CHECK(max_error(rig, "fcs/ll", 300, [](double t) { return 1.0 - 0.6 * std::exp(-t / 0.5); }) < 1e-12);
}

TEST_CASE("a washout passes a step, decays as e^(-t/tau) and has no steady-state output", "[fcs]")
{
    Rig rig("<washout name=\"w\"><input>test/u</input><time_constant>0.4</time_constant></washout>");
    rig.set("test/u", 2.0);
    CHECK(max_error(rig, "fcs/w", 400, [](double t) { return 2.0 * std::exp(-t / 0.4); }) < 1e-12);
    rig.step(1600); // 20 s = 50 time constants: the lag state has settled exactly on the input
    CHECK(rig.get("fcs/w") == 0.0);

    Rig held("<washout name=\"w\" start=\"input\"><input>test/u</input><time_constant>0.4</time_constant></washout>");
    held.set("test/u", 3.0);
    CHECK(max_error(held, "fcs/w", 100, [](double) { return 0.0; }) == 0.0);
}

TEST_CASE("a second-order filter's step response is the analytic one for under-, critically and over-damping", "[fcs]")
{
    const double w = 6.0;
    for (double zeta : {0.0, 0.3, 1.0, 2.5}) {
        INFO("zeta = " << zeta);
        Rig rig("<second_order name=\"s\"><input>test/u</input><natural_frequency unit=\"rad/s\">6</natural_frequency>"
                "<damping_ratio>" + std::to_string(zeta) + "</damping_ratio></second_order>");
        rig.set("test/u", 1.0);
        const auto analytic = [&](double t) {
            if (zeta < 1.0) {
                const double wd = w * std::sqrt(1.0 - zeta * zeta);
                return 1.0 - std::exp(-zeta * w * t) * (std::cos(wd * t) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t));
            }
            if (zeta == 1.0)
                return 1.0 - std::exp(-w * t) * (1.0 + w * t);
            const double d = w * std::sqrt(zeta * zeta - 1.0), s1 = -zeta * w + d, s2 = -zeta * w - d;
            return 1.0 + (s2 * std::exp(s1 * t) - s1 * std::exp(s2 * t)) / (s1 - s2);
        };
        CHECK(max_error(rig, "fcs/s", 500, analytic) < 1e-12);
    }
}

TEST_CASE("an integrator ramps exactly, its state stops at its limits and leaves them when the input turns", "[fcs]")
{
    Rig rig("<integrator name=\"i\"><input>test/u</input><gain>1.5</gain><min>-0.5</min><max>1</max>"
            "<reset>test/reset</reset></integrator>",
            "<signal name=\"test/reset\"/>");
    rig.set("test/u", 2.0);
    CHECK(max_error(rig, "fcs/i", 100, [](double t) { return std::min(3.0 * t, 1.0); }) < 1e-12);
    CHECK(rig.z("fcs/i/value") == 1.0);
    rig.set("test/u", -2.0);
    const double t0 = rig.sim->time();
    CHECK(max_error(rig, "fcs/i", 100, [&](double t) { return std::max(1.0 - 3.0 * (t - t0), -0.5); }) < 1e-12);
    rig.set("test/reset", 1.0);
    CHECK(rig.get("fcs/i") == 0.0);
    rig.step(10);
    CHECK(rig.get("fcs/i") == 0.0);
    rig.set("test/reset", 0.0);
    rig.step(10);
    CHECK(rig.get("fcs/i") == Approx(-0.3).margin(1e-12));
}

TEST_CASE("clamping anti-windup stops a PID's integrator at the output limit and recovers at once", "[fcs][pid]")
{
    // e = 1 for 3 s, then -0.5. kp = ki = 1, max = 2: the output reaches 2 at t = 1.
    const auto recovery = [](const std::string& mode, double& integral_at_flip) {
        Rig rig("<pid name=\"c\" anti_windup=\"" + mode + "\"><input>test/u</input><kp>1</kp><ki>1</ki>"
                "<min>-2</min><max>2</max></pid>");
        rig.set("test/u", 1.0);
        rig.step(300);
        CHECK(rig.get("fcs/c") == 2.0);
        integral_at_flip = rig.z("fcs/c/integral");
        rig.set("test/u", -0.5);
        const double t0 = rig.sim->time();
        while (rig.get("fcs/c") >= 2.0 - 1e-12)
            rig.step();
        return rig.sim->time() - t0;
    };
    double integral = 0.0;
    CHECK(recovery("clamp", integral) == 0.0);
    CHECK(integral == Approx(1.0).margin(1e-12)); // stopped where kp*e + I = max
    // Wound up to 3, the plain integrator holds the output at the limit for (3 - 2.5) / 0.5 = 1 s.
    const double wound = recovery("none", integral);
    CHECK(integral == Approx(3.0).margin(1e-12));
    CHECK(wound == Approx(1.0).margin(dt + 1e-9));
}

TEST_CASE("back-calculation relaxes a saturated PID's integral by e^(-dt/Tt) a step toward y_sat - kp e + Tt ki e",
          "[fcs][pid]")
{
    Rig rig("<pid name=\"c\" anti_windup=\"back_calculation\"><input>test/u</input><kp>1</kp><ki>1</ki>"
            "<max>2</max><tracking_time>0.1</tracking_time></pid>");
    rig.set("test/u", 1.0);
    rig.step(120); // saturated since t = 1
    const double target = 2.0 - 1.0 + 0.1 * 1.0;
    double prev = rig.z("fcs/c/integral") - target;
    double worst = 0.0;
    for (int k = 0; k < 20; ++k) {
        rig.step();
        const double dev = rig.z("fcs/c/integral") - target;
        worst = std::max(worst, std::abs(dev - prev * std::exp(-dt / 0.1)));
        prev = dev;
    }
    CHECK(worst < 1e-12);
    rig.step(200);
    CHECK(rig.z("fcs/c/integral") == Approx(target).margin(1e-9));
    rig.set("test/u", -0.5);
    CHECK(rig.get("fcs/c") == Approx(-0.5 + target).margin(1e-9)); // out of saturation at once
}

TEST_CASE("a PID's reset zeroes its integral while the reset signal exceeds 0.5", "[fcs][pid]")
{
    Rig rig("<pid name=\"c\"><input>test/u</input><ki>2</ki><reset>test/r</reset></pid>", "<signal name=\"test/r\"/>");
    rig.set("test/u", 1.0);
    rig.step(50);
    CHECK(rig.get("fcs/c") == Approx(1.0).margin(1e-12));
    rig.set("test/r", 0.6);
    CHECK(rig.get("fcs/c") == 0.0); // at once, not a step later
    rig.step(10);
    CHECK(rig.z("fcs/c/integral") == 0.0);
    rig.set("test/r", 0.5); // not above 0.5: integrates again
    rig.step(10);
    CHECK(rig.get("fcs/c") == Approx(0.2).margin(1e-12));
}

TEST_CASE("a PID's filtered derivative of a step is kd/Tf e^(-t/Tf), and on the measurement it ignores set-point steps",
          "[fcs][pid]")
{
    Rig rig("<pid name=\"d\"><input>test/u</input><kd>0.5</kd><derivative_filter>0.05</derivative_filter></pid>"
            "<pid name=\"m\"><input>test/u</input><kp>2</kp><kd>0.5</kd><measurement>test/y</measurement>"
            "<derivative_filter>0.05</derivative_filter></pid>",
            "<signal name=\"test/y\" initial=\"7\"/>");
    rig.step(); // both filters settle on their first input: no kick from test/y = 7
    CHECK(rig.get("fcs/m") == 0.0);
    rig.set("test/u", 1.0);
    const double t0 = rig.sim->time();
    CHECK(max_error(rig, "fcs/d", 60, [&](double t) { return 0.5 / 0.05 * std::exp(-(t - t0) / 0.05); }) < 1e-12);
    CHECK(rig.get("fcs/m") == 2.0); // kp·e only
    rig.set("test/y", 8.0);         // the measurement steps up: D = -kd/Tf at once
    CHECK(rig.get("fcs/m") == Approx(2.0 - 10.0).margin(1e-12));
}

TEST_CASE("a rate limiter moves at exactly its rising and falling rates and passes slower inputs", "[fcs]")
{
    Rig rig("<rate_limiter name=\"r\"><input>test/u</input><rising>0.5</rising><falling>2</falling></rate_limiter>");
    rig.step();
    rig.set("test/u", 1.0);
    double worst = 0.0, prev = rig.get("fcs/r");
    CHECK(prev == Approx(0.5 * dt).margin(1e-15)); // feedthrough limited from the last sample
    for (int k = 0; k < 199; ++k) {
        rig.step();
        worst = std::max(worst, std::abs((rig.get("fcs/r") - prev) / dt - 0.5));
        prev = rig.get("fcs/r");
    }
    CHECK(worst < 1e-9);
    CHECK(rig.get("fcs/r") == Approx(1.0).margin(1e-12));
    // Setting the input at t_n redefines sample n, which is limited from sample n-1 (1.99 s, 0.995).
    rig.set("test/u", -1.0);
    CHECK(rig.get("fcs/r") == Approx(0.995 - 2.0 * dt).margin(1e-12));
    rig.step(50);
    CHECK(rig.get("fcs/r") == Approx(0.995 - 2.0 * 0.51).margin(1e-12));
    rig.step(100);
    CHECK(rig.get("fcs/r") == -1.0);
    rig.set("test/u", -1.0 + 0.004); // within 0.5/s · dt: passes at once
    CHECK(rig.get("fcs/r") == -1.0 + 0.004);
}

TEST_CASE("a switch picks <then> while its condition holds, for every test, and a selector picks round(index)",
          "[fcs]")
{
    const char* tests[] = {"gt", "ge", "lt", "le", "eq", "ne"};
    const bool below[] = {false, false, true, true, false, true}, at[] = {false, true, false, true, true, false},
               above[] = {true, true, false, false, false, true};
    for (int i = 0; i < 6; ++i) {
        INFO(tests[i]);
        Rig rig(std::string("<switch name=\"s\" unit=\"deg\"><condition signal=\"test/c\" test=\"") + tests[i] +
                    "\" value=\"2\"/><then>5</then><else>test/a</else></switch>",
                "<signal name=\"test/c\"/><signal name=\"test/a\" unit=\"deg\" initial=\"-3\"/>");
        const double then_v = 5.0 * std::numbers::pi / 180.0, else_v = -3.0 * std::numbers::pi / 180.0;
        for (auto [c, expect] : {std::pair{1.5, below[i]}, {2.0, at[i]}, {2.5, above[i]}}) {
            rig.set("test/c", c);
            CHECK(rig.get("fcs/s") == Approx(expect ? then_v : else_v).epsilon(1e-15));
        }
    }
    Rig sel("<selector name=\"k\"><index>test/u</index><case>10</case><case>test/b</case><case>30</case></selector>",
            "<signal name=\"test/b\" initial=\"20\"/>");
    for (auto [index, expect] : {std::pair{-4.0, 10.0}, {0.4, 10.0}, {0.6, 20.0}, {1.49, 20.0}, {2.0, 30.0}, {9.0, 30.0}}) {
        sel.set("test/u", index);
        CHECK(sel.get("fcs/k") == expect);
    }
}

TEST_CASE("a deadband is zero inside +-width/2 and continuous outside, and limiter, gain, sum, product and table are exact",
          "[fcs]")
{
    Rig rig("<deadband name=\"db\"><input>test/u</input><width>0.2</width></deadband>"
            "<limiter name=\"lim\"><input>test/u</input><min>-0.5</min><max>0.25</max></limiter>"
            "<gain name=\"g\"><input>test/u</input><gain>-3</gain></gain>"
            "<sum name=\"s\"><input>test/u</input><input weight=\"-2\">fcs/g</input><bias>0.5</bias></sum>"
            "<product name=\"p\"><input>test/u</input><input>fcs/s</input><gain>2</gain></product>"
            "<table name=\"t\"><input>fcs/g</input><breakpoints of=\"test/u\">-1 0 1</breakpoints>"
            "<values>4 2 0</values></table>");
    for (double u : {-1.5, -0.3, -0.1, -0.05, 0.0, 0.07, 0.1, 0.2, 0.6, 2.0}) {
        INFO("u = " << u);
        rig.set("test/u", u);
        const double db = std::abs(u) <= 0.1 ? 0.0 : u - std::copysign(0.1, u);
        CHECK(rig.get("fcs/db") == Approx(db).margin(1e-15));
        CHECK(rig.get("fcs/lim") == std::clamp(u, -0.5, 0.25));
        CHECK(rig.get("fcs/g") == -3.0 * u);
        const double s = u + 6.0 * u + 0.5;
        CHECK(rig.get("fcs/s") == Approx(s).margin(1e-14));
        CHECK(rig.get("fcs/p") == Approx(2.0 * u * s).margin(1e-13));
        CHECK(rig.get("fcs/t") == Approx((2.0 - 2.0 * std::clamp(u, -1.0, 1.0)) * -3.0 * u).margin(1e-13));
    }
}

TEST_CASE("a unit delay outputs its input one step later", "[fcs]")
{
    Rig rig("<unit_delay name=\"d\"><input>test/u</input></unit_delay>");
    for (int k = 0; k < 20; ++k) {
        rig.set("test/u", k * k);
        CHECK(rig.get("fcs/d") == (k == 0 ? 0.0 : (k - 1) * (k - 1)));
        rig.step();
    }
}

TEST_CASE("an actuator lags its command exactly and holds its rate and position limits", "[fcs]")
{
    Rig rig("<actuator name=\"a\" start=\"zero\" unit=\"deg\"><input>test/cmd</input>"
            "<time_constant>0.1</time_constant></actuator>"
            "<actuator name=\"b\" start=\"zero\" unit=\"deg\"><input>test/cmd</input><time_constant>0.1</time_constant>"
            "<rate_limit>20</rate_limit><min>-25</min><max>15</max></actuator>",
            "<signal name=\"test/cmd\" unit=\"deg\"/>");
    const double deg = std::numbers::pi / 180.0;
    rig.set("test/cmd", 10.0 * deg);
    // b: the lag asks for 100 deg/s at first, so b moves at 20 deg/s until the lag's rate falls below it.
    double worst_lag = 0.0, worst_rate = 0.0;
    for (int k = 0; k <= 30; ++k) {
        const double t = rig.sim->time();
        worst_lag = std::max(worst_lag, std::abs(rig.get("fcs/a") - 10.0 * deg * (1.0 - std::exp(-t / 0.1))));
        if (k < 30)
            worst_rate = std::max(worst_rate, std::abs(rig.get("fcs/b") - 20.0 * deg * t));
        rig.step();
    }
    CHECK(worst_lag < 1e-12);
    CHECK(worst_rate < 1e-12);
    rig.set("test/cmd", 40.0 * deg);
    rig.step(500);
    CHECK(rig.get("fcs/b") == Approx(15.0 * deg).margin(1e-15));
}

TEST_CASE("a sensor's noise is bit-identical for one seed, differs for another, and has the stated sigma", "[fcs]")
{
    const auto run = [](const std::string& seed, std::vector<double>& out) {
        Rig rig("<sensor name=\"s\"><input>test/u</input><bias>0.5</bias><noise seed=\"" + seed + "\">0.1</noise>"
                "</sensor>");
        rig.set("test/u", 1.0);
        for (int k = 0; k < 4000; ++k) {
            out.push_back(rig.get("fcs/s"));
            rig.step();
        }
    };
    std::vector<double> a, b, c;
    run("42", a);
    run("42", b);
    run("43", c);
    CHECK(a == b);
    int same = 0;
    double mean = 0.0, var = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        same += a[k] == c[k];
        mean += (a[k] - 1.5) / static_cast<double>(a.size());
    }
    for (double v : a)
        var += (v - 1.5 - mean) * (v - 1.5 - mean) / static_cast<double>(a.size() - 1);
    CHECK(same == 0);
    CHECK(std::abs(mean) < 4.0 * 0.1 / std::sqrt(4000.0));
    CHECK(std::sqrt(var) == Approx(0.1).epsilon(0.05));
    CHECK(gaussian_sample(42, 7) == gaussian_sample(42, 7)); // a pure function of (seed, counter)

    Rig q("<sensor name=\"q\"><input>test/u</input><time_constant>0.2</time_constant><bias>0.01</bias>"
          "<quantization>0.05</quantization></sensor>");
    q.set("test/u", 1.0);
    q.step();
    CHECK(q.get("fcs/q") == Approx(1.0).margin(1e-15)); // settled on its first input, then quantized
    q.set("test/u", 2.0);
    q.step(10);
    const double lagged = 2.0 - std::exp(-0.1 / 0.2) + 0.01;
    CHECK(q.get("fcs/q") == Approx(0.05 * std::round(lagged / 0.05)).margin(1e-15));
}

