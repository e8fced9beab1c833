// Minimal 3-vector used by the VTK-free core (keeps Eigen/CGAL out of the public headers).
#pragma once

#include <array>
#include <cmath>

namespace polycube
{

using Vec3 = std::array<double, 3>;

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return { a[0] + b[0], a[1] + b[1], a[2] + b[2] }; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return { a[0] - b[0], a[1] - b[1], a[2] - b[2] }; }
inline Vec3 operator*(double s, const Vec3& a) { return { s * a[0], s * a[1], s * a[2] }; }
inline double Dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
inline double Norm(const Vec3& a) { return std::sqrt(Dot(a, a)); }

// Axis-and-sign label of a polycube face: 0:+x 1:-x 2:+y 3:-y 4:+z 5:-z (the thesis's six directions).
inline int LabelAxis(int label) { return label / 2; }
inline int LabelSign(int label) { return (label % 2 == 0) ? 1 : -1; }
inline int MakeLabel(int axis, int sign) { return 2 * axis + (sign > 0 ? 0 : 1); }
const char* LabelName(int label); // "+x", "-x", ...
const char* AxisName(int axis);   // "x", "y", "z"

} // namespace polycube
