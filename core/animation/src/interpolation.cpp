#include "glint/animation/interpolation.hpp"

namespace glint {

const char* to_string(Interpolation interpolation) {
  switch (interpolation) {
    case Interpolation::Constant:
      return "constant";
    case Interpolation::Linear:
      return "linear";
    case Interpolation::Smooth:
      return "smooth";
    case Interpolation::Ease:
      return "ease";
  }
  return "smooth";
}

std::optional<Interpolation> parse_interpolation(std::string_view name) {
  for (Interpolation i :
       {Interpolation::Constant, Interpolation::Linear, Interpolation::Smooth, Interpolation::Ease})
    if (name == to_string(i)) return i;
  return std::nullopt;
}

double eased(Interpolation interpolation, double t) {
  switch (interpolation) {
    case Interpolation::Constant:
      return 0;
    case Interpolation::Linear:
      return t;
    case Interpolation::Smooth:
    case Interpolation::Ease:
      return t * t * (3 - 2 * t);
  }
  return t;
}

double hermite(double a, double b, double ma, double mb, double t) {
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * a + (t3 - 2 * t2 + t) * ma + (-2 * t3 + 3 * t2) * b
         + (t3 - t2) * mb;
}

}  // namespace glint
