#include "script/trim_reader.h"

#include "earth/geodetic.h"

#include "xml/diagnostics.h"

#include <cmath>
#include <set>

namespace kestrel {
namespace {

SignalId input_signal(const XmlNode& node, const Vehicle& vehicle, const char* what)
{
    const std::string name = node.required_attribute("signal");
    const auto id = vehicle.signals.find(name);
    if (!id)
        fail_unknown_name(node, name, unknown_signal_message(vehicle.signals, name));
    if (vehicle.signals.info(*id).access != SignalAccess::input)
        node.fail("signal '" + name + "' is computed by the engine; a trim " + what +
                  " must be an input declared in the aircraft's <inputs>");
    return *id;
}

void forbid(const XmlNode& node, const char* attribute, const std::string& why)
{
    if (node.attribute(attribute))
        node.fail(std::string("attribute '") + attribute + "' " + why);
}

} // namespace

TrimTarget read_trim(const XmlNode& node, const Vehicle& vehicle)
{
    using Mode = TrimTarget::Mode;
    TrimTarget t;
    const std::string mode = node.choice_attribute("mode", {"level", "climb", "turn", "ground"}, nullptr);
    t.mode = mode == "level" ? Mode::level : mode == "climb" ? Mode::climb : mode == "turn" ? Mode::turn : Mode::ground;
    const bool ground = t.mode == Mode::ground;

    if (ground) {
        for (const char* a : {"airspeed", "calibrated_airspeed", "sideslip", "axes", "unknowns", "climb_rate"})
            forbid(node, a, "has no meaning on the ground (mode=\"ground\" trims height, pitch and roll at rest)");
    } else {
        const bool tas = node.attribute("airspeed").has_value(), cas = node.attribute("calibrated_airspeed").has_value();
        if (tas == cas)
            node.fail("a " + mode + " trim needs either airspeed (true) or calibrated_airspeed, not both");
        t.airspeed_kind = cas ? TrimTarget::Airspeed::calibrated : TrimTarget::Airspeed::true_airspeed;
        t.airspeed = node.attribute_quantity(cas ? "calibrated_airspeed" : "airspeed", dim::velocity);
        if (t.mode == Mode::level ? !(t.airspeed >= 0.0) : !(t.airspeed > 0.0))
            node.fail(t.mode == Mode::level ? "the airspeed must be positive, or 0 for a hover"
                                            : "the airspeed must be positive (only a level trim may hover)");
        const std::string axes = node.choice_attribute("axes", {"auto", "all", "longitudinal"}, "auto");
        t.axes = axes == "all" ? TrimTarget::Axes::all
                 : axes == "longitudinal" ? TrimTarget::Axes::longitudinal : TrimTarget::Axes::automatic;
        if (t.mode == Mode::turn && t.axes == TrimTarget::Axes::longitudinal)
            node.fail("a turn balances all six axes; axes=\"longitudinal\" is only for level flight and climbs");
        const std::string unknowns = node.choice_attribute("unknowns", {"auto", "air_angles", "attitude"}, "auto");
        t.unknowns = unknowns == "air_angles" ? TrimTarget::Unknowns::air_angles
                     : unknowns == "attitude" ? TrimTarget::Unknowns::attitude : TrimTarget::Unknowns::automatic;
        if (t.mode == Mode::climb && t.unknowns == TrimTarget::Unknowns::attitude)
            node.fail("a climb trim solves for alpha and leaves the climb rate free; for a given climb rate with "
                      "unknowns=\"attitude\", use mode=\"level\" with climb_rate");
        if (node.attribute("climb_rate")) {
            if (t.mode == Mode::climb)
                node.fail("attribute 'climb_rate' is for mode=\"level\" and \"turn\": a climb trim leaves the climb "
                          "rate free (its <set> inputs fix it)");
            t.climb_rate = node.attribute_quantity("climb_rate", dim::velocity);
            if ((tas || t.airspeed == 0.0) && !(std::abs(t.climb_rate) <= t.airspeed))
                node.fail("climb_rate (" + node.required_attribute("climb_rate") + ") must not exceed the airspeed (" +
                          node.required_attribute(tas ? "airspeed" : "calibrated_airspeed") +
                          ") in size; a hover has none");
        }
        if (t.airspeed == 0.0 && t.unknowns == TrimTarget::Unknowns::air_angles)
            node.fail("alpha is not defined at zero airspeed: trim a hover with unknowns=\"attitude\" (or \"auto\")");
    }
    if (node.attribute("height"))
        t.height = node.attribute_quantity("height", dim::length);
    if (t.height && *t.height < min_file_height)
        node.fail("height must be at least -10 km");
    if (t.height && *t.height > max_file_height)
        node.fail("height must be at most 1000 km");
    if (node.attribute("heading"))
        t.heading = node.attribute_quantity("heading", dim::angle);
    if (t.mode == Mode::turn) {
        t.bank = node.attribute_quantity("bank", dim::angle);
        if (!(std::abs(t.bank) < t.max_roll))
            node.fail("bank must lie within ±85°");
        forbid(node, "sideslip", "has no meaning in a turn: a coordinated turn has no sideslip");
    } else {
        forbid(node, "bank", "is for mode=\"turn\"");
        if (!ground && node.attribute("sideslip"))
            t.sideslip = node.attribute_quantity("sideslip", dim::angle);
        if (!(std::abs(t.sideslip) < 1.0))
            node.fail("sideslip must lie within about ±57° (1 rad)");
        if (t.sideslip != 0.0 && !ground && t.airspeed == 0.0)
            node.fail("sideslip has no meaning in a hover: there is no air-relative velocity");
        if (t.sideslip != 0.0 && t.unknowns == TrimTarget::Unknowns::attitude && t.axes == TrimTarget::Axes::longitudinal)
            node.fail("a longitudinal trim with unknowns=\"attitude\" holds the wings level at zero sideslip");
    }
    if (node.attribute("tolerance")) {
        t.tolerance = node.attribute_quantity("tolerance", dim::none);
        if (!(*t.tolerance > 0.0))
            node.fail("tolerance must be positive");
    }
    if (const auto it = node.attribute("max_iterations")) {
        const auto n = parse_number(*it);
        if (!n || *n != std::floor(*n) || *n < 1 || *n > 10000)
            node.fail("max_iterations must be a whole number from 1 to 10000, got '" + *it + "'");
        t.max_iterations = static_cast<int>(*n);
    }

    std::set<SignalId> seen;
    for (const auto& c : node.children("control")) {
        if (ground)
            c.fail("a ground trim holds the controls; give their values with <set signal=\"…\" value=\"…\"/>");
        TrimControl tc;
        tc.signal = input_signal(c, vehicle, "control");
        const SignalInfo& info = vehicle.signals.info(tc.signal);
        if (!seen.insert(tc.signal).second)
            c.fail("signal '" + info.name + "' appears twice in this <trim>");
        tc.min = c.attribute_quantity("min", info.dim);
        tc.max = c.attribute_quantity("max", info.dim);
        if (!(tc.min < tc.max))
            c.fail("min (" + c.required_attribute("min") + ") must be less than max (" + c.required_attribute("max") + ")");
        if (c.attribute("initial")) {
            tc.initial = c.attribute_quantity("initial", info.dim);
            if (*tc.initial < tc.min || *tc.initial > tc.max)
                c.fail("initial (" + c.required_attribute("initial") + ") must lie within min and max");
        }
        t.controls.push_back(tc);
    }
    for (const auto& s : node.children("set")) {
        TrimSetting ts;
        ts.signal = input_signal(s, vehicle, "setting");
        const SignalInfo& info = vehicle.signals.info(ts.signal);
        if (!seen.insert(ts.signal).second)
            s.fail("signal '" + info.name + "' appears twice in this <trim>");
        ts.value = s.attribute_quantity("value", info.dim);
        t.settings.push_back(ts);
    }
    for (const auto& h : node.children("hold")) {
        const std::size_t index = component_state_index(vehicle, h, h.required_attribute("state"));
        t.held_states.push_back(index);
    }
    return t;
}

} // namespace kestrel
