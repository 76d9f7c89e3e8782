// Propulsion components (section 2.8): a <shaft> that several components turn together, a
// <piston_engine> (eq. 2.214-2.218) that drives it and a fixed-pitch <propeller> (eq. 2.219-2.222)
// that it drives (schemas/shaft.md, schemas/piston_engine.md, schemas/propeller.md); a helicopter's
// drivetrain: <turboshaft> engines driving through freewheels, the rotor-speed <governor> that sets their
// demand, and a <shaft_load> for accessories and losses (schemas/turboshaft.md, governor.md, shaft_load.md).
#pragma once

#include "components/registry.h"

namespace kestrel {

void register_propulsion(Registry& registry);

// Per-file registration, gathered by register_propulsion.
void register_shaft(Registry& registry);
void register_piston_engine(Registry& registry);
void register_propeller(Registry& registry);
void register_turboshaft(Registry& registry);
void register_governor(Registry& registry);
void register_shaft_load(Registry& registry);

// The optional child `name` as a quantity of dimension `d`, at least zero; `fallback` when absent.
double non_negative_child(const XmlNode& node, const char* name, const Dimension& d, double fallback,
                          const char* default_unit = nullptr);

// The gear ratio to the shaft (<gear_ratio>: this axle's speed over the shaft's, default 1).
double gear_ratio_child(const XmlNode& node);

} // namespace kestrel
