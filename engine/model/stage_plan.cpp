#include "model/stage_plan.h"

#include "signals/core_signals.h"

namespace kestrel {

StagePlan::StagePlan(const Vehicle& vehicle, TableHint* hints, double* signals, double* cache, ShaftLink* links,
                     std::uint32_t state_base, Schedule schedule)
    : vehicle_(&vehicle)
{
    const CoreSignals& cs = vehicle.core;
    const bool unscheduled = schedule == Schedule::unscheduled;
    kept_ = unscheduled ? vehicle.every_signal : vehicle.read_by_components;
    inner_kept_ = unscheduled ? &vehicle.every_signal : &vehicle.read_in_stages;
    for (SignalId id = 0; id < vehicle.signals.size(); ++id) {
        const bool core = id < cs.first_derived;
        const bool input = vehicle.signals.info(id).access == SignalAccess::input;
        // refresh_derived computes the groups no component reads; the others come with the evaluation.
        const bool on_demand = id >= cs.first_derived && id <= cs.last_derived &&
                               (derived_group(cs, id) & vehicle.derived_stage_groups) == 0;
        if (core || input || on_demand)
            kept_[id] = 1;
    }
    for (std::size_t i = 0; i < vehicle.components.size(); ++i) {
        const Component& c = *vehicle.components[i];
        const ComponentLayout& at = vehicle.layout[i];
        const bool makes_something = c.loads() != Loads::none || at.state_count > 0 || at.link_count > 0;
        ComponentIo io;
        io.hints = hints + at.hint_offset;
        io.signals = signals;
        io.cache = at.cache_count > 0 ? cache + at.cache_offset : nullptr; // (StageSlot::cache)
        io.shafts = links + at.link_offset;
        StageSlot slot{&c, state_base + at.state_offset, at.discrete_offset, c.loads(), c.needs() == Needs::signals,
                       at.cache_count > 0, at.cache_count > 0 ? cache + at.cache_offset : nullptr, io};
        if (makes_something || at.output_count > 0) {
            full_.push_back(slot);
            step_end_.push_back(slot);
        }
        if (unscheduled) {
            if (!c.sampled()) // a sampled law holds its outputs through the stages by definition
                inner_.push_back(slot);
            continue;
        }
        slot.io.outputs_wanted = any_output(at, vehicle.read_in_stages);
        slot.fill_cache = false; // filled at the step's first evaluation
        if (at.in_stages)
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
    for (std::size_t i = 0, j = 0; i < vehicle_->components.size() && j < step_end_.size(); ++i)
        if (step_end_[j].component == vehicle_->components[i].get())
            step_end_[j++].io.outputs_wanted = any_output(vehicle_->layout[i], kept_);
}

} // namespace kestrel
