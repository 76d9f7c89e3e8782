// Reads a script's <planet>, <atmosphere> and <wind> into an Environment.
#pragma once

#include "sim/environment.h"
#include "xml/document.h"

#include <optional>

namespace kestrel {

// <planet model="wgs84|sphere" gravity="central|j2" rotating="true|false"> with optional overrides
// <equatorial_radius>, <flattening>, <rotation_rate>, <gravitational_parameter>, <j2>.
Planet read_planet(const std::optional<XmlNode>& node);
StandardAtmosphere1976 read_atmosphere(const std::optional<XmlNode>& node);
Wind read_wind(const std::optional<XmlNode>& node);

} // namespace kestrel
