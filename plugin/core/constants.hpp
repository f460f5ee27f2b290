// adpack core: numerical constants shared by the contact-law files (values spelled out).
#pragma once

namespace adpack {
namespace core {

constexpr double pi = 3.14159265358979323846;
constexpr double cbrt_6 = 1.8171205928321396589;                       // 6^{1/3}, appears in (2.2), (2.3), (2.7)
constexpr double six_pow_minus_two_thirds = 0.30285343213868994315;    // 6^{-2/3}, prefactor of (2.7)
constexpr double three_pow_minus_two_thirds = 0.48074985676913612744;  // 3^{-2/3}: pull-off overlap (D1)

}  // namespace core
}  // namespace adpack
