// <drag_chute>: a drag parachute streamed for a short landing roll. While its `deploy` signal is above
// 0.5 it pulls at its attachment point against the air there (eq. 2.50 for the local flow):
// D = ½·ρ·V²·S·C_D, F = −D·V/|V|, M = r × F.
#include "components/registry.h"

namespace kestrel {
namespace {

class DragChute final : public Component {
public:
    DragChute(const XmlNode& node, BuildContext& ctx)
        : Component("drag_chute", node.attribute("name").value_or("chute"), Loads::aerodynamic)
    {
        deploy_ = ctx.read_signal(node, node.required_attribute("deploy"));
        for (auto [child, value, d] : {std::tuple{"area", &area_, dim::area},
                                       std::tuple{"drag_coefficient", &drag_coefficient_, dim::none}}) {
            const XmlNode c = node.required_child(child);
            *value = c.quantity(d);
            if (!(*value > 0.0))
                c.fail(std::string("<") + child + "> must be positive");
        }
        attachment_bas_ = node.required_child("attachment").vector3(dim::length);
        out_drag_ = ctx.add_output(node, "aero/" + name() + "/drag", dim::force, "the chute's drag");
    }

    void evaluate(const FlightView& flight, const ComponentIo& io, ForceMoment& out) const override
    {
        const Vec3 vel_bas = flight.vel_air_bas + flight.omg_rel_bas.cross(attachment_bas_);
        const double speed = vel_bas.norm();
        double drag = 0.0;
        if (io.signals[deploy_] > 0.5 && speed > 0.0) {
            drag = 0.5 * flight.air.density * speed * speed * area_ * drag_coefficient_;
            out.for_bas = -drag / speed * vel_bas;
            out.mom_bas = attachment_bas_.cross(out.for_bas);
        }
        io.signals[out_drag_] = drag;
    }

private:
    SignalId deploy_ = 0, out_drag_ = 0;
    double area_ = 0.0, drag_coefficient_ = 0.0;
    Vec3 attachment_bas_ = Vec3::Zero();
};

} // namespace

void register_drag_chute(Registry& registry)
{
    registry.add(
        "drag_chute",
        [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<DragChute>(node, ctx);
        },
        "a drag parachute at an attachment point, streamed while a signal is set");
}

} // namespace kestrel
