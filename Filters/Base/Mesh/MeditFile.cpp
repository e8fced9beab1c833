#include "Mesh/MeditFile.h"

#include "Common/Error.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace polycube
{

void WriteMedit(const std::string& path, const HexahedralMesh& mesh)
{
  std::ofstream out(path);
  if (!out)
    throw InputError("cannot write " + path);
  out.precision(17);
  out << "MeshVersionFormatted 2\nDimension 3\n\nVertices\n" << mesh.points.size() << "\n";
  for (const Vec3& p : mesh.points)
    out << p[0] << " " << p[1] << " " << p[2] << " 0\n";
  out << "\nHexahedra\n" << mesh.hexahedra.size() << "\n";
  for (size_t h = 0; h < mesh.hexahedra.size(); ++h)
  {
    for (int v : mesh.hexahedra[h])
    {
      if (v < 0 || static_cast<size_t>(v) >= mesh.points.size())
        throw InputError(Message("hexahedron ", h, " names point ", v, "; the mesh has ", mesh.points.size()));
      out << v + 1 << " ";
    }
    out << (h < mesh.references.size() ? mesh.references[h] : 0) << "\n";
  }
  out << "\nEnd\n";
  if (!out)
    throw InputError("cannot write " + path + " (disk full?)");
}

HexahedralMesh ReadMedit(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw InputError("cannot read " + path);
  HexahedralMesh mesh;
  std::string word;
  // Keywords and numbers are whitespace-separated; '#' starts a comment to the end of its line.
  auto next = [&](std::string& token) {
    while (in >> token)
    {
      if (token[0] != '#')
        return true;
      std::string rest;
      std::getline(in, rest);
    }
    return false;
  };
  auto count = [&](const char* section) {
    std::string token;
    if (!next(token))
      throw InputError(Message(path, ": ", section, " has no count"));
    char* end = nullptr;
    const long n = std::strtol(token.c_str(), &end, 10);
    if (*end != '\0' || n < 0 || n > 1000000000L)
      throw InputError(Message(path, ": ", section, " count '", token, "' is not a number of elements"));
    return n;
  };
  auto number = [&](const char* what, long element) {
    std::string token;
    if (!next(token))
      throw InputError(Message(path, ": the file ends inside ", what, " ", element + 1));
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (*end != '\0' || !std::isfinite(v))
      throw InputError(Message(path, ": ", what, " ", element + 1, " has '", token, "', not a number"));
    return v;
  };
  while (next(word))
  {
    if (word == "Vertices")
    {
      const long n = count("Vertices");
      mesh.points.resize(static_cast<size_t>(n));
      for (long i = 0; i < n; ++i)
      {
        for (int a = 0; a < 3; ++a)
          mesh.points[static_cast<size_t>(i)][a] = number("vertex", i);
        number("vertex", i); // reference
      }
    }
    else if (word == "Hexahedra")
    {
      const long n = count("Hexahedra");
      mesh.hexahedra.resize(static_cast<size_t>(n));
      mesh.references.resize(static_cast<size_t>(n));
      for (long h = 0; h < n; ++h)
      {
        for (int c = 0; c < 8; ++c)
        {
          const double v = number("hexahedron", h);
          if (v != std::round(v) || v < 1 || v > static_cast<double>(mesh.points.size()))
            throw InputError(Message(path, ": hexahedron ", h + 1, " names vertex ", v, "; there are ",
              mesh.points.size(), " (Vertices must come first)"));
          mesh.hexahedra[static_cast<size_t>(h)][c] = static_cast<int>(v) - 1;
        }
        mesh.references[static_cast<size_t>(h)] = static_cast<int>(number("hexahedron", h));
      }
    }
    else if (word == "End")
      break;
  }
  if (mesh.points.empty())
    throw InputError(path + ": no Vertices section");
  return mesh;
}

} // namespace polycube
