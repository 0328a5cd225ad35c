#pragma once
// Critical time steps of explicit DEM integration.
//  Hertz:  the Rayleigh time T_R = pi r sqrt(rho/G) / (0.1631 nu + 0.8766) of the smallest,
//          softest particle (Rayleigh waves carry the contact energy; Li et al. 2005);
//  linear: 2 sqrt(m/k), the central-difference limit of a mass on a spring, for the lightest
//          particle and the stiffest normal spring.
#include "material.h"
#include "particle_store.h"

namespace dem {

double rayleigh_time(double radius, const Material &m);

/// The smallest Rayleigh time over the particles (s); +inf if there are none.
double critical_step_hertz(const ParticleStore &p, const MaterialTable &materials);

/// 2 sqrt(m_min / k_max) over the particles and the material pairs in use (s).
double critical_step_linear(const ParticleStore &p, const MaterialTable &materials);

} // namespace dem
