// Control-system components as the loader sees them: outputs read by later components (an aerodynamic
// derivative, a helicopter SAS), the schema's examples, and bad inputs as located errors.
#include "fcs_rig.h"

#include <iterator>
#include <numbers>

using namespace kestrel;
using namespace kestrel::fcs_test;

TEST_CASE("an aerodynamic derivative and a helicopter SAS read fcs outputs in the same evaluation", "[fcs]")
{
    // A pitch-rate SAS for a helicopter: nothing here is fixed-wing. Washout of q, gain, sum with the stick,
    // then a servo; an aerodynamic pitching-moment derivative of the servo output closes the loop.
    Rig rig("<washout name=\"q-washout\" unit=\"rad/s\"><input>rates/q</input><time_constant>1</time_constant></washout>"
            "<gain name=\"q-feedback\"><input>fcs/q-washout</input><gain>-0.2</gain></gain>"
            "<sum name=\"cyclic-cmd\"><input>controls/long-cyclic</input><input>fcs/q-feedback</input></sum>"
            "<limiter name=\"cyclic\"><input>fcs/cyclic-cmd</input><min>-1</min><max>1</max></limiter>"
            "<aerodynamics name=\"rotor\"><reference_area unit=\"m2\">1</reference_area><chord unit=\"m\">1</chord>"
            "<pitch><derivative of=\"fcs/cyclic\">0.01</derivative></pitch></aerodynamics>",
            "<signal name=\"controls/long-cyclic\"/>", Vec3(20.0, 0.0, 0.0));
    rig.set("controls/long-cyclic", 0.1);
    const double qbar = rig.get("aero/dynamic-pressure");
    CHECK(rig.get("fcs/cyclic") == Approx(0.1).margin(1e-15));
    CHECK(rig.get("aero/rotor/moment-m") == Approx(qbar * 0.01 * 0.1).epsilon(1e-12));
    rig.step(100);
    CHECK(rig.get("rates/q") > 0.0);
    CHECK(rig.get("fcs/q-feedback") < 0.0); // the SAS opposes the pitch rate
}

TEST_CASE("an attitude-hold loop reads the pitch attitude fresh at every evaluation", "[fcs]")
{
    // Pitch attitude error through a PID into a pitching moment: a derived signal read by a component.
    Rig rig("<sum name=\"theta-error\" unit=\"rad\"><input>test/theta-cmd</input>"
            "<input weight=\"-1\">attitude/pitch</input></sum>"
            "<pid name=\"theta-hold\"><input>fcs/theta-error</input><kp>2</kp><kd>1</kd>"
            "<derivative_filter>0.02</derivative_filter><min>-1</min><max>1</max></pid>"
            "<aerodynamics name=\"rotor\"><reference_area unit=\"m2\">1</reference_area><chord unit=\"m\">1</chord>"
            "<pitch><derivative of=\"fcs/theta-hold\">0.02</derivative></pitch></aerodynamics>",
            "<signal name=\"test/theta-cmd\" unit=\"deg\" initial=\"5\"/>", Vec3(30.0, 0.0, 0.0));
    CHECK(rig.get("fcs/theta-error") == Approx(5.0 * std::numbers::pi / 180.0).epsilon(1e-12));
    rig.step(1000);
    CHECK(rig.get("attitude/pitch") == Approx(5.0 * std::numbers::pi / 180.0).margin(0.01));
}

TEST_CASE("bad control-system inputs are located errors that name the element", "[fcs][bad-input]")
{
    const auto expect = [](const std::string& components, const std::string& element, const std::string& text) {
        const LoadError e = test::require_load_error(fcs_aircraft(components), {text});
        CHECK(e.line() > 0);
        CHECK(e.element().find(element) != std::string::npos);
    };
    expect("<pid name=\"p\"><kp>1</kp></pid>", "<pid name=\"p\">", "missing required element <input>");
    expect("<gain name=\"g\"><input>test/nope</input><gain>1</gain></gain>", "<gain name=\"g\">/<input>",
           "unknown signal 'test/nope'");
    expect("<sum name=\"s\"><input>test/u</input><input>fcs/s</input></sum>", "<sum name=\"s\">/<input>",
           "reads its own output 'fcs/s': an algebraic loop; put a <unit_delay>");
    expect("<lag name=\"l\"><input>test/u</input><time_constant>0</time_constant></lag>", "<lag name=\"l\">/<time_constant>",
           "must be positive");
    expect("<washout name=\"w\"><input>test/u</input><time_constant>-1</time_constant></washout>", "<washout name=\"w\">",
           "must be positive");
    expect("<limiter name=\"l\"><input>test/u</input><min>1</min><max>1</max></limiter>", "<limiter name=\"l\">",
           "must be less than <max>");
    expect("<pid name=\"p\"><input>test/u</input><kp>1</kp><min>3</min><max>-3</max></pid>", "<pid name=\"p\">",
           "must be less than <max>");
    expect("<pid name=\"p\"><input>test/u</input><kd>1</kd></pid>", "<pid name=\"p\">",
           "missing required element <derivative_filter>");
    expect("<lag name=\"l\"><input>rates/q</input><time_constant>1</time_constant></lag>", "<lag name=\"l\">/<input>",
           "but this component's output is dimensionless");
    expect("<rate_limiter name=\"r\"><input>test/u</input></rate_limiter>", "<rate_limiter name=\"r\">",
           "needs <rising>, <falling> or both");
    expect("<second_order name=\"s\"><input>test/u</input><natural_frequency>0</natural_frequency>"
           "<damping_ratio>1</damping_ratio></second_order>",
           "<second_order name=\"s\">/<natural_frequency>", "must be positive");
    expect("<selector name=\"k\"><index>test/u</index><case>1</case></selector>", "<selector name=\"k\">",
           "at least two <case>");
    expect("<sensor name=\"s\"><input>test/u</input><noise seed=\"-4\">1</noise></sensor>", "<sensor name=\"s\">/<noise>",
           "attribute 'seed'");

    // The hint that names a component declared below reads the aircraft again by its path: a text has
    // none (XmlDocument::from_text), so this case is a file.
    const test::TempDir dir("fcs-below");
    const auto file = dir.write("fcs.xml", fcs_aircraft("<gain name=\"a\"><input>fcs/b</input><gain>1</gain></gain>\n"
                                                        "<gain name=\"b\"><input>test/u</input><gain>2</gain></gain>"));
    try {
        load_vehicle(file);
        FAIL("the vehicle loaded, but it should not have");
    } catch (const LoadError& e) {
        INFO(e.what());
        CHECK(e.line() > 0);
        CHECK(e.element().find("<gain name=\"a\">/<input>") != std::string::npos);
        CHECK(e.message().find("is the output of <gain name=\"b\"> on line") != std::string::npos);
    }
}

TEST_CASE("every example in schemas/fcs.md loads, in order, as one components list and flies", "[fcs][schema]")
{
    std::ifstream in(fs::path(KESTREL_SOURCE_DIR) / "schemas" / "fcs.md");
    REQUIRE(in);
    const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::string inputs, components;
    for (std::size_t at = doc.find("```xml\n"); at != std::string::npos; at = doc.find("```xml\n", at)) {
        const std::size_t begin = at + 7, end = doc.find("```", begin);
        const std::string block = doc.substr(begin, end - begin);
        if (block.find("<inputs>") != std::string::npos)
            inputs = block.substr(block.find("<inputs>") + 8, block.find("</inputs>") - block.find("<inputs>") - 8);
        else
            components += block;
        at = end + 3;
    }
    REQUIRE(!inputs.empty());
    Rig rig(components, inputs, Vec3(60.0, 0.0, 0.0));
    for (const char* kind : {"gain", "sum", "product", "table", "limiter", "deadband", "switch", "selector", "lag",
                             "lead_lag", "washout", "second_order", "unit_delay", "integrator", "pid", "rate_limiter",
                             "actuator", "sensor"}) {
        INFO("an example of <" << kind << ">");
        CHECK(std::any_of(rig.vehicle->components.begin(), rig.vehicle->components.end(),
                          [&](const auto& c) { return c->kind() == kind; }));
    }
    rig.set("controls/stick", 0.2);
    rig.step(100);
    rig.set("autopilot/engage", 1.0);
    rig.set("autopilot/mode", 2.0);
    rig.step(100);
    for (const auto& info : rig.vehicle->signals.all())
        if (info.name.rfind("fcs/", 0) == 0) {
            INFO(info.name);
            CHECK(std::isfinite(rig.get(info.name)));
        }
    CHECK(rig.get("fcs/elevator-source") == rig.get("fcs/elevator-limit"));
}
