// Mathematical constants shared by the core, the LIGGGHTS styles and the tests.
#pragma once

namespace idem {

/// pi to double precision (the same double as M_PI and OpenFOAM's constant::mathematical::pi).
inline constexpr double kPi = 3.14159265358979323846;

}  // namespace idem
