// The accepted range of a numeric parameter, declared once beside its option struct and used everywhere
// the parameter is checked or shown: the library's checks (a clear error, never a silent clamp), the
// filters' Get<Name>MinValue/MaxValue, and the plugin's XML (compared by the `parameters` test).
#pragma once

#include <limits>
#include <string>

namespace polycube
{

struct ParameterRange
{
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool minIncluded = true;
  bool maxIncluded = true;

  bool Contains(double value) const
  {
    return (this->minIncluded ? value >= this->min : value > this->min) &&
      (this->maxIncluded ? value <= this->max : value < this->max);
  }
  // "(0, 1e+06]", "[1, 1000]", ">= 0"
  std::string Describe() const;
};

// Throws InputError("<name> must be in <range>; got <value>" and `why` when given) unless `value` is in
// `range` (NaN never is).
void CheckParameter(const char* name, double value, const ParameterRange& range, const std::string& why = "");

} // namespace polycube
