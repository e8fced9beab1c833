// Errors of the VTK-free core. Every message names what is wrong and where (cell, edge, face, corner ids),
// because the VTK wrappers pass it to vtkErrorMacro unchanged.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace polycube
{

// The input (or a parameter) is not acceptable. Never thrown for internal bugs.
class InputError : public std::runtime_error
{
public:
  explicit InputError(const std::string& what)
    : std::runtime_error(what)
  {
  }
};

// Builds a message from streamable parts: throw InputError(Message("cell ", id, " is degenerate")).
template <typename... Parts>
std::string Message(const Parts&... parts)
{
  std::ostringstream out;
  out.precision(4);
  (out << ... << parts);
  return out.str();
}

} // namespace polycube
