// Constants the engine's sources share.
#pragma once

namespace popcard {

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace popcard
