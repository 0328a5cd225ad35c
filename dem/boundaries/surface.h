#pragma once
// Everything particles touch that is not a particle is a surface: the plane walls, the rigid
// cylinder, and bodies owned outside dem/ (the membrane, through ExternalBoundary).  A surface
// answers, for a sphere of centre x and radius r,
//   gap(x, r)      the distance from the sphere's surface to it (m), < 0 in contact;
//   contact(x, r)  the contact: unit normal from the surface into the sphere, overlap = -gap,
//                  velocity of the surface at the contact point, a feature tag;
// and receives the reactions of its contacts (SurfaceReaction).  The built-in surfaces are
// classes with these members, iterated by one templated kernel (surface_forces in
// contact_forces.h): no virtual call per contact.
#include "dem/common_names.h"

namespace dem {

/// A sphere's contact with a surface at one point.
struct SurfaceContact {
  Vec3 normal;     ///< unit, from the surface into the sphere
  double overlap;  ///< m, > 0 in contact
  Vec3 velocity;   ///< of the surface at the contact point (m/s)
  int feature = 0; ///< which part of the surface: a face, an edge, a vertex (0 on a smooth one)
};

/// What a surface receives from the contacts of one force evaluation.
struct SurfaceReaction {
  Vec3 force = Vec3::Zero(); ///< sum of the forces the particles exert on the surface (N)
  double normal_force = 0.0; ///< sum of their compressive normal components (N)
  double elastic_force = 0.0; ///< the elastic part of normal_force (N): what a stress servo holds
  double stiffness = 0.0;     ///< summed normal contact stiffness (N/m)
};

} // namespace dem
