#include "components/aero/local_wind.h"

namespace kestrel {

void LocalWind::read(const XmlNode& parent, BuildContext& ctx)
{
    const auto node = parent.child("local_wind");
    if (!node)
        return;
    const char* names[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
        const auto signal = node->attribute(names[i]);
        if (!signal)
            continue;
        axis_[i] = ctx.read_signal(*node, *signal);
        if (!(ctx.info(axis_[i]).dim == dim::velocity))
            node->fail(std::string("<local_wind> ") + names[i] + "=\"" + *signal + "\" is not a velocity");
        has_[i] = present_ = true;
    }
    if (!present_)
        node->fail("<local_wind> names no signal: give x, y or z, the air's velocity along body axes");
}

} // namespace kestrel
