#include "components/gear/contact.h"

namespace kestrel {

StrutContact strut_contact(const Vec3& attachment_bas, const Vec3& unloaded_bas, const Vec3& ground_up_bas,
                           double ground_distance)
{
    StrutContact c;
    c.r_contact_bas = unloaded_bas;
    const double h_begin = ground_distance + ground_up_bas.dot(attachment_bas);
    const double h_end = ground_distance + ground_up_bas.dot(unloaded_bas);
    // The denominator of eq. 2.206 with the sign turned: how much lower the tyre end is than the
    // attachment. Zero or less means a strut parallel to the ground or pointing away from it (the
    // aircraft on its side or inverted): no wheel contact then.
    const double drop = h_begin - h_end;
    if (!(h_end < 0.0) || !(drop > 0.0))
        return c;
    c.touching = true;
    const Vec3 strut_bas = unloaded_bas - attachment_bas;
    // Eq. 2.206 with r_p − r_b written through the heights: n·(r_p − r_b) = −h_begin.
    c.u = h_begin / drop;
    // Past full compression (u < 0, the attachment itself below the ground) the spring keeps its
    // linear law, so the force goes on rising instead of letting the airframe sink through the plane;
    // the contact point stays at the attachment.
    c.compression = strut_bas.norm() * (1.0 - c.u);
    c.r_contact_bas = attachment_bas + (c.u > 0.0 ? c.u : 0.0) * strut_bas; // eq. 2.207
    return c;
}

} // namespace kestrel
