#pragma once
// Critical time steps of explicit DEM integration.
//  Hertz:  the Rayleigh time T_R = pi r sqrt(rho/G) / (0.1631 nu + 0.8766) of the smallest,
//          softest particle (Rayleigh waves carry the contact energy; Li et al. 2005);
//  linear: 2 / omega, the central-difference (velocity Verlet) limit of an oscillator
//          omega^2 = k / m*, with the reduced mass m* = m_1 m_2 / (m_1 + m_2) of the contact:
//          two equal spheres of mass m give m* = m / 2, so dt_c = 2 sqrt(m / (2 k)) = sqrt(2 m / k).
//          A particle on a wall (m* = m) has the longer 2 sqrt(m / k); since a wall may be of any
//          material, the pair limit is taken for every pair: sqrt(2 m_min / k_max).
#include "dem/particles/material.h"
#include "dem/particles/particle_store.h"

namespace dem {

double rayleigh_time(double radius, const Material &m);

/// The smallest Rayleigh time over the particles (s); +inf if there are none.
double critical_step_hertz(const ParticleStore &p, const MaterialTable &materials);

/// sqrt(2 m_min / k_max) over the particles and the material pairs in use (s).
double critical_step_linear(const ParticleStore &p, const MaterialTable &materials);

} // namespace dem
