#include "Common/ParameterRange.h"

#include "Common/Error.h"

#include <cmath>

namespace polycube
{

std::string ParameterRange::Describe() const
{
  if (std::isinf(this->max))
    return Message(this->minIncluded ? ">= " : "> ", this->min);
  if (std::isinf(this->min))
    return Message(this->maxIncluded ? "<= " : "< ", this->max);
  return Message(this->minIncluded ? "[" : "(", this->min, ", ", this->max, this->maxIncluded ? "]" : ")");
}

void CheckParameter(const char* name, double value, const ParameterRange& range, const std::string& why)
{
  if (!range.Contains(value))
  {
    const std::string verb = std::isinf(range.max) || std::isinf(range.min) ? " must be " : " must be in ";
    throw InputError(Message(name, verb, range.Describe(), "; got ", value, why.empty() ? "" : " (" + why + ")"));
  }
}

} // namespace polycube
