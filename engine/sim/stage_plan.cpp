#include "sim/stage_plan.h"

#include "sim/derived_signals.h"

namespace kestrel {

StagePlan::StagePlan(const Vehicle& vehicle, TableHint* hints, double* held, std::uint32_t state_base)
    : vehicle_(&vehicle)
{
    const CoreSignals& cs = vehicle.core;
    kept_ = vehicle.read_by_components;
    for (SignalId id = 0; id < vehicle.signals.size(); ++id) {
        const bool core = id < cs.first_derived;
        const bool input = vehicle.signals.info(id).access == SignalAccess::input;
        // refresh_derived computes the groups no component reads; the others come with the evaluation.
        const bool on_demand = id >= cs.first_derived && id <= cs.last_derived &&
                               (derived_group(cs, id) & vehicle.derived_stage_groups) == 0;
        if (core || input || on_demand)
            kept_[id] = 1;
    }
    for (const auto& c : vehicle.components) {
        const bool makes_something = c->group() != ForceGroup::none || c->state_count > 0;
        StageSlot slot{c.get(), state_base + c->state_offset, c->discrete_offset,
                       hints + c->hint_offset, held + c->held_offset, c->group(), c->maps_signals(), true};
        if (makes_something || c->output_count > 0) {
            full_.push_back(slot);
            step_end_.push_back(slot);
        }
        slot.outputs_wanted = any_output(*c, vehicle.read_in_stages);
        if (c->in_stages)
            inner_.push_back(slot);
    }
    set_outputs_wanted();
}

bool StagePlan::watch(SignalId id)
{
    if (kept_.at(id))
        return false;
    kept_[id] = 1;
    set_outputs_wanted();
    return true;
}

void StagePlan::set_outputs_wanted()
{
    for (StageSlot& slot : step_end_)
        slot.outputs_wanted = any_output(*slot.component, kept_);
}

} // namespace kestrel
