#include "components/fcs/fcs.h"

#include "components/fcs/fcs_reader.h"

namespace kestrel {

void register_fcs_components(Registry& registry)
{
    register_fcs_arithmetic(registry);
    register_fcs_switching(registry);
    register_fcs_schedule(registry);
    register_fcs_filters(registry);
    register_fcs_second_order(registry);
    register_fcs_integrator(registry);
    register_fcs_pid(registry);
    register_fcs_rate_limiter(registry);
    register_fcs_actuator(registry);
    register_fcs_sensor(registry);
}

} // namespace kestrel
