#include "script/world_reader.h"

#include <stdexcept>

namespace kestrel {
namespace {

// The NASA check cases' sphere (NASA/TM-2015-218675): the radius of the spherical Earth (its μ is WGS-84's).
constexpr double check_case_sphere_radius = 6371007.1809;

bool read_bool(const XmlNode& node, const char* name, bool fallback)
{
    return node.choice_attribute(name, {"true", "false"}, fallback ? "true" : "false") == "true";
}

Vec3 read_wind_vector(const XmlNode& node)
{
    const bool polar = node.attribute("speed").has_value() || node.attribute("from").has_value();
    if (polar)
        return Wind::from_direction(node.attribute_quantity("speed", dim::velocity),
                                    node.attribute_quantity("from", dim::angle));
    const auto unit = node.attribute("unit");
    const char* u = unit ? unit->c_str() : nullptr;
    return {node.optional_child_quantity("north", dim::velocity, u).value_or(0.0),
            node.optional_child_quantity("east", dim::velocity, u).value_or(0.0),
            node.optional_child_quantity("down", dim::velocity, u).value_or(0.0)};
}

} // namespace

Planet read_planet(const std::optional<XmlNode>& node)
{
    if (!node)
        return wgs84();
    const std::string model = node->choice_attribute("model", {"wgs84", "sphere"}, "wgs84");
    const Planet base = wgs84();
    const bool sphere = model == "sphere";
    const std::string gravity = node->choice_attribute("gravity", {"central", "j2"}, sphere ? "central" : "j2");
    const bool rotating = read_bool(*node, "rotating", true);

    const double a = node->optional_child_quantity("equatorial_radius", dim::length)
                         .value_or(sphere ? check_case_sphere_radius : base.a);
    const double f = node->optional_child_quantity("flattening", dim::none).value_or(sphere ? 0.0 : base.f);
    const auto rate = node->optional_child_quantity("rotation_rate", dim::angular_velocity);
    if (rate && !rotating)
        node->required_child("rotation_rate").fail("a <rotation_rate> contradicts rotating=\"false\"");
    const double omega = rotating ? rate.value_or(base.omega) : 0.0;
    const double mu = node->optional_child_quantity("gravitational_parameter", Dimension{3, 0, -2}, "m3/s2")
                          .value_or(base.mu);
    const double j2 = node->optional_child_quantity("j2", dim::none).value_or(base.j2);
    if (sphere && f != 0.0)
        node->fail("model=\"sphere\" has flattening 0; use model=\"wgs84\" with a <flattening> for an ellipsoid");
    try {
        return make_ellipsoid(a, f, omega, mu, j2, gravity == "j2" ? GravityModel::j2 : GravityModel::central);
    } catch (const std::invalid_argument& e) {
        node->fail(e.what());
    }
}

StandardAtmosphere1976 read_atmosphere(const std::optional<XmlNode>& node)
{
    if (!node)
        return StandardAtmosphere1976{};
    node->choice_attribute("model", {"us1976"}, "us1976");
    // A temperature difference: degC and degF count by their size, not their zero.
    double offset = 0.0;
    if (auto t = node->child("temperature_offset")) {
        const Unit u = t->unit(dim::temperature, "K");
        const auto v = parse_number(t->text());
        if (!v)
            t->fail("'" + t->text() + "' is not a number");
        offset = t->si_value(*v, Unit{u.scale, 0.0, u.dim}, t->text(), "K");
    }
    try {
        return StandardAtmosphere1976(offset);
    } catch (const std::invalid_argument& e) {
        node->fail(e.what());
    }
}

Wind read_wind(const std::optional<XmlNode>& node)
{
    if (!node)
        return Wind{};
    const auto steady = node->child("steady");
    const auto profile = node->child("profile");
    if (steady && profile)
        node->fail("give either <steady> or <profile>, not both");
    if (steady)
        return Wind::steady(read_wind_vector(*steady));
    if (!profile)
        node->fail("a <wind> needs a <steady> or a <profile>");
    std::vector<double> heights;
    std::vector<Vec3> winds;
    for (const auto& point : profile->children("point")) {
        heights.push_back(point.attribute_quantity("height", dim::length));
        winds.push_back(read_wind_vector(point));
    }
    if (heights.empty())
        profile->fail("a <profile> needs at least one <point height=\"…\" speed=\"…\" from=\"…\"/>");
    try {
        return Wind::profile(std::move(heights), std::move(winds));
    } catch (const std::invalid_argument& e) {
        profile->fail(std::string("heights of the points: ") + e.what());
    }
}

} // namespace kestrel
