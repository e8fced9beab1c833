// Defines a filter's Get<Name>MinValue() / Get<Name>MaxValue() (declared in its header) from a range of the
// VTK-free library, so the library, the filters and (through the `parameters` test) the plugin's XML agree.
// Private to the module (not wrapped).
#ifndef PolycubeFilterRanges_h
#define PolycubeFilterRanges_h

#include "Common/ParameterRange.h"

#define polycubeDefineRangeMacro(filter, name, range)                                                          \
  double filter::Get##name##MinValue()                                                                         \
  {                                                                                                            \
    return (range).min;                                                                                        \
  }                                                                                                            \
  double filter::Get##name##MaxValue()                                                                         \
  {                                                                                                            \
    return (range).max;                                                                                        \
  }

#endif
