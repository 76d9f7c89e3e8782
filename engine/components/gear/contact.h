// Where a strut meets the ground plane (eq. 2.206-2.207), and how far it is compressed.
#pragma once

#include "math/rotation.h"

namespace kestrel {

struct StrutContact {
    bool touching = false;           // the tyre end is at or below the ground
    double u = 1.0;                  // eq. 2.206: 0 at the attachment, 1 at the unloaded tyre end
    Vec3 r_contact_bas = Vec3::Zero(); // eq. 2.207 (the tyre end when not touching)
    double compression = 0.0;        // along the strut, from the unloaded tyre end [m]; 0 when not touching
};

// The ground plane is given as the FlightView gives it: its upward unit normal in body axes and the
// distance of the body reference point above it, so that r is at ground_distance + ground_up_bas·r.
StrutContact strut_contact(const Vec3& attachment_bas, const Vec3& unloaded_bas, const Vec3& ground_up_bas,
                           double ground_distance);

} // namespace kestrel
