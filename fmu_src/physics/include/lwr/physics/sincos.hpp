// sin and cos of a joint angle together, for the recursive algorithms: each call of aba() needs
// one pair per joint, and glibc's sincos spends ~200 instructions on each (a fifth of aba() on
// the arm). Joint angles are small, so a short Cody-Waite reduction by pi/2 and the minimax
// polynomials of Cephes (Moshier) on [-pi/4, pi/4] give the same result to an ulp or two
// (tests/physics/test_sincos.cpp) in about 40 instructions. Angles beyond |x| = 1e5 rad, NaN and
// infinity go to the library.
#pragma once

#include <cmath>

namespace lwr::physics {

inline void sin_cos(double x, double& s, double& c) {
  if (!(std::abs(x) < 1e5)) {  // also NaN and infinity
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  // x = k pi/2 + r, |r| <= pi/4, with pi/2 split in three parts so that k * part is exact.
  constexpr double kTwoOverPi = 0.63661977236758134308;
  constexpr double kPio2Hi = 1.5707963267341256e+00;   // 33 bits of pi/2
  constexpr double kPio2Mid = 6.0771005065061922e-11;  // the next 33 bits
  constexpr double kPio2Lo = 2.0222662487959506e-21;   // the rest
  // Round to the nearest integer by adding and removing 1.5 * 2^52 (exact for |x| < 1e5 in the
  // default rounding mode; std::nearbyint would be a library call).
  constexpr double kShift = 6755399441055744.0;
  volatile double shifted = x * kTwoOverPi + kShift;  // volatile: the compiler must not fold it
  const double k = shifted - kShift;
  const double r = ((x - k * kPio2Hi) - k * kPio2Mid) - k * kPio2Lo;
  const double z = r * r;
  // Cephes sin.c / cos.c kernels on [-pi/4, pi/4].
  const double sin_r =
      r + r * z *
              (-1.66666666666666307295e-1 +
               z * (8.33333333332211858878e-3 +
                    z * (-1.98412698295895385996e-4 +
                         z * (2.75573136213857245213e-6 + z * (-2.50507477628578072866e-8 + z * 1.58962301576546568060e-10)))));
  const double cos_r =
      1.0 - 0.5 * z +
      z * z *
          (4.16666666666665929218e-2 +
           z * (-1.38888888888730564116e-3 +
                z * (2.48015872888517045348e-5 +
                     z * (-2.75573141792967388112e-7 + z * (2.08757008419747316778e-9 + z * -1.13585365213876817300e-11)))));
  switch (static_cast<long>(k) & 3) {
    case 0: s = sin_r; c = cos_r; break;
    case 1: s = cos_r; c = -sin_r; break;
    case 2: s = -sin_r; c = -cos_r; break;
    default: s = -cos_r; c = sin_r; break;
  }
}

}  // namespace lwr::physics
