#include "Common/Vec3.h"

namespace polycube
{

const char* LabelName(int label)
{
  static const char* names[6] = { "+x", "-x", "+y", "-y", "+z", "-z" };
  return (label >= 0 && label < 6) ? names[label] : "?";
}

const char* AxisName(int axis)
{
  static const char* names[3] = { "x", "y", "z" };
  return (axis >= 0 && axis < 3) ? names[axis] : "?";
}

} // namespace polycube
