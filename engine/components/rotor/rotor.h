// The helicopter rotors (model document section 2.5.4): <main_rotor> and <tail_rotor>.
#pragma once

#include "components/registry.h"

namespace kestrel {

void register_rotors(Registry& registry);

} // namespace kestrel
