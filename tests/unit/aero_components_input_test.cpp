// The XML of <tail_off>, <fuselage> and <stabilizer>: the multiply="signal" attribute of coefficient
// terms, and every bad input as a LoadError at the offending element's line, naming it.
#include "aero_probe.h"

#include "components/aero/aero_surface.h"
#include "xml/error.h"

using namespace kestrel;
using namespace kestrel::test;

namespace {

const std::string good_wing =
    "<tail_off name=\"wing\">\n<area unit=\"m2\">10</area>\n<mac unit=\"m\">1.5</mac>\n"
    "<left>\n<aero_center unit=\"m\">0 -2 -0.5</aero_center>\n"
    "<roll><derivative of=\"controls/aileron\" unit=\"1/rad\">0.2</derivative></roll>\n</left>\n"
    "<right>\n<aero_center unit=\"m\">0 2 -0.5</aero_center>\n</right>\n"
    "<drag><constant>0.03</constant></drag>\n"
    "<lift><table><breakpoints of=\"alpha\" unit=\"deg\">-180 0 180</breakpoints><values>0 0.2 0</values></table></lift>\n"
    "<pitch><constant>-0.05</constant></pitch>\n</tail_off>\n";
const std::string good_tail = "<stabilizer name=\"tail\" type=\"horizontal\">\n<area unit=\"m2\">2</area>\n"
                              "<aero_center unit=\"m\">-4 0 0</aero_center>\n"
                              "<lift><derivative of=\"alpha\">3.5</derivative></lift>\n</stabilizer>\n";
const std::string inputs = "<signal name=\"controls/aileron\" unit=\"deg\"/><signal name=\"controls/flaps\" unit=\"deg\"/>";

std::string replace(std::string text, const std::string& what, const std::string& with)
{
    const auto at = text.find(what);
    REQUIRE(at != std::string::npos);
    return text.replace(at, what.size(), with);
}

// Loading `components` must fail at the line holding `marker`, naming `element` and saying `message`.
void check_bad(const std::string& components, const std::string& marker, const std::string& element,
               const std::string& message)
{
    const std::string xml = aircraft_xml({.mass = probe_mass, .inputs = inputs, .components = components});
    INFO(xml);
    const LoadError e = require_load_error(xml, {message});
    CHECK(e.line() == line_of(xml, marker));
    CHECK(e.element().find(element) != std::string::npos);
}

} // namespace

TEST_CASE("a good tail-off, fuselage and stabilizer load and declare their signals", "[aero][xml]")
{
    auto v = load_text(aircraft_xml({.mass = probe_mass, .inputs = inputs, .components = good_wing + good_tail}));
    for (const char* name : {"aero/wing/force-z", "aero/wing/moment-l", "aero/wing/left-alpha", "aero/wing/right-beta",
                             "aero/tail/alpha", "aero/tail/downwash", "aero/tail/lift-coefficient"})
        CHECK(v->signals.find(name));
    CHECK(v->components.size() == 2);
}

TEST_CASE("multiply=\"signal\" makes a table or derivative term the term times the signal", "[aero][xml]")
{
    // Per degree of flap: 0.02/deg at α = 0, and 0.5 per rad² of α·δ.
    const std::string body =
        "<fuselage name=\"body\"><area unit=\"m2\">2</area><lift>\n"
        "<table multiply=\"controls/flaps\"><breakpoints of=\"alpha\" unit=\"deg\">-10 10</breakpoints>"
        "<values unit=\"1/deg\">0.01 0.03</values></table>\n"
        "<derivative of=\"alpha\" multiply=\"controls/flaps\" unit=\"1/rad2\">0.5</derivative>\n"
        "</lift></fuselage>\n"
        // The same attribute in the whole-body <aerodynamics> element.
        "<aerodynamics name=\"old\"><reference_area unit=\"m2\">1</reference_area>"
        "<side><derivative of=\"beta\" multiply=\"controls/flaps\" unit=\"1/rad2\">-1</derivative></side></aerodynamics>\n";
    Probe p(load_text(aircraft_xml({.mass = probe_mass, .inputs = inputs, .components = body})));
    const double alpha = 2 * deg, beta = 3 * deg, flaps = 10 * deg;
    p.input("controls/flaps", flaps);
    p.fly(air_velocity(30.0, alpha, beta));
    const double table = 0.02 + 0.001 * 2; // per degree, at α = 2°
    const double cl = table * 10 + 0.5 * alpha * flaps;
    const double lift = p.signal("aero/body/force-z") / -std::cos(alpha); // its side force and drag are zero
    CHECK(lift / (p.qbar() * 2) == Approx(cl).epsilon(1e-6));
    CHECK(p.signal("aero/old/force-y") / std::cos(beta) / p.qbar() == Approx(-beta * flaps).epsilon(1e-6));
    p.input("controls/flaps", 0.0);
    p.fly(air_velocity(30.0, alpha, beta));
    CHECK(std::abs(p.signal("aero/body/force-z")) < 1e-12);
}

TEST_CASE("bad tail-off, fuselage and stabilizer inputs are located errors naming the element", "[aero][xml]")
{
    SECTION("an empty coefficient table")
    {
        check_bad(replace(good_wing, "<values>0 0.2 0</values>", "<values></values>"), "<values></values>", "<values>",
                  "empty table");
    }
    SECTION("a stabilizer without an area")
    {
        check_bad(good_wing + replace(good_tail, "<area unit=\"m2\">2</area>\n", ""), "<stabilizer", "<stabilizer name=\"tail\">",
                  "missing required element <area>");
    }
    SECTION("a half-wing on the wrong side")
    {
        check_bad(replace(good_wing, "0 -2 -0.5", "0 2 -0.5"), "<aero_center unit=\"m\">0 2 -0.5", "<left>/<aero_center>",
                  "left half-wing's aerodynamic centre must have y < 0");
        check_bad(replace(good_wing, "0 2 -0.5", "0 -2 -0.5"), "<aero_center unit=\"m\">0 -2 -0.5</aero_center>\n</right>",
                  "<right>/<aero_center>", "must have y > 0");
    }
    SECTION("a control term driven by an unknown signal")
    {
        check_bad(replace(good_wing, "of=\"controls/aileron\"", "of=\"controls/ailerons\""), "controls/ailerons",
                  "<derivative>", "unknown signal 'controls/ailerons'");
        check_bad(replace(good_tail, "<derivative of=\"alpha\">", "<derivative of=\"alpha\" multiply=\"controls/flap\">"),
                  "controls/flap\"", "<derivative>", "unknown signal 'controls/flap'");
    }
    SECTION("a tail-off without its lift, or without a left half")
    {
        check_bad(replace(good_wing, "<pitch><constant>-0.05</constant></pitch>\n", ""), "<tail_off", "<tail_off name=\"wing\">",
                  "<pitch> is missing");
        check_bad(replace(replace(good_wing, "<left>", "<port>"), "</left>", "</port>"), "<tail_off", "<tail_off name=\"wing\">",
                  "missing required element <left>");
    }
    SECTION("a damping term without its reference length")
    {
        check_bad(replace(good_wing, "<constant>-0.05</constant>", "<damping rate=\"r\">-0.1</damping>"),
                  "<damping", "<pitch>", "needs a positive <span>");
    }
    SECTION("side force or a moment on a horizontal stabilizer, lift on a vertical one")
    {
        check_bad(replace(good_tail, "</lift>", "</lift>\n<side><constant>0.1</constant></side>"), "<side>", "<side>",
                  "a horizontal stabilizer makes drag and lift only");
        check_bad(replace(good_tail, "</lift>", "</lift>\n<pitch><constant>0.1</constant></pitch>"), "<pitch>", "<pitch>",
                  "moments come from r × F");
        check_bad(replace(good_tail, "type=\"horizontal\"", "type=\"vertical\""), "<lift>", "<lift>",
                  "a vertical stabilizer makes drag and side force only");
    }
    SECTION("incidence on a vertical stabilizer")
    {
        const std::string fin = replace(replace(good_tail, "type=\"horizontal\"", "type=\"vertical\""), "<lift>", "<side>");
        check_bad(replace(replace(fin, "</lift>", "</side>"), "<area", "<incidence unit=\"deg\">2</incidence><area"),
                  "<incidence", "<incidence>", "belongs to a type=\"horizontal\" stabilizer");
    }
    SECTION("a ground-effect table of something other than the height above ground")
    {
        check_bad(replace(good_wing, "</tail_off>",
                          "<ground_effect><lift><table>\n<breakpoints of=\"alpha\" unit=\"deg\">0 10</breakpoints>"
                          "<values>1 1</values></table></lift></ground_effect></tail_off>"),
                  "<breakpoints of=\"alpha\" unit=\"deg\">0 10", "<breakpoints>", "of=\"height_agl\" only");
    }
    SECTION("compressibility clamped at or beyond M = 1")
    {
        check_bad(replace(good_wing, "</tail_off>", "<compressibility max_mach=\"1.2\"/></tail_off>"), "<compressibility",
                  "<compressibility>", "max_mach must lie between 0 and 1");
    }
}

TEST_CASE("a coefficient set holds nothing unless its component asks, and reserves what it holds",
          "[aero][xml]")
{
    // A component of another kind that reads a coefficient set and never asks for held terms: its
    // program must not touch ComponentIo::cache, which it reserved none of.
    struct Reader final : Component {
        CoefficientTables tables;
        CoefficientSet set;
        Reader(const XmlNode& node, BuildContext& ctx) : Component("coefficient_reader", "reader", Loads::none)
        {
            std::uint32_t hint = 0;
            set = read_coefficient_set(node, ctx, tables, hint);
            if (node.attribute("hold"))
                set.hold_constant_terms(ctx, tables);
        }
        void evaluate(const FlightView&, const ComponentIo&, ForceMoment&) const override {}
    };
    Registry r = builtin_registry();
    r.add("coefficient_reader", [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
        return std::make_unique<Reader>(node, ctx);
    }, "test");
    const auto load = [&](const std::string& attrs) {
        return load_text(aircraft_xml({.mass = probe_mass,
                                       .inputs = inputs,
                                       .components = "<coefficient_reader" + attrs +
                                                     "><lift><derivative of=\"controls/aileron\">2</derivative>"
                                                     "</lift></coefficient_reader>"}),
                         r);
    };
    const auto program = [](const Vehicle& v) -> const auto& {
        return static_cast<const Reader&>(*v.components[0]).set.program;
    };
    const auto plain = load("");
    CHECK(program(*plain).cache_count() == 0);
    CHECK(plain->component_cache == 0);
    // An aileron term is held when asked: whatever the program holds, the component reserved.
    const auto holding = load(" hold=\"1\"");
    CHECK(program(*holding).cache_count() > 0);
    CHECK(holding->layout[0].cache_count == program(*holding).cache_count());
    CHECK(holding->component_cache == program(*holding).cache_count());
}
