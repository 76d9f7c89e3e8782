// Control-system components: gains, sums, schedules, filters, integrators, PID controllers, limiters,
// switches, actuators and sensors written as data in an aircraft's <components>. Each makes no force
// and writes one output signal ("fcs/<name>" unless `output` says otherwise) that scripts, outputs and
// the components below it read. They run every evaluation in declared order; those with memory keep it
// in discrete states stepped once per step (see Component::update_discrete and schemas/fcs.md).
#pragma once

#include "components/registry.h"

namespace kestrel {

void register_fcs_components(Registry& registry);

} // namespace kestrel
