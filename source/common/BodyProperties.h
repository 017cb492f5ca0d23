#pragma once
// Mass properties of one floating body (a floating mkbound), computed by gencase (rigid/) and
// stored in the resolved case for the solver.
#include <string>

#include "common/Vec.h"

namespace blocksph {

struct BodyMassProperties {
    int mkbound = 0;
    int mk = 0;                   ///< global mk
    double mass = 0;              ///< kg (2D: kg per metre of width)
    double massParticle = 0;      ///< kg, mass / particle count (DualSPHysics "masspart")
    Vec3 center = Vec3::Zero();   ///< m
    Mat3 inertia = Mat3::Zero();  ///< kg m^2 about center, world axes at t = 0 (2D: per metre)
    bool centerGiven = false;     ///< center came from the XML, not from the particles
    bool inertiaGiven = false;    ///< inertia came from the XML, not from the particles
};

}  // namespace blocksph
