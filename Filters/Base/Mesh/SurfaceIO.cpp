#include "Mesh/SurfaceIO.h"

#include "Common/Error.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace polycube
{

namespace
{

std::string ReadWholeFile(const std::string& fileName)
{
  std::ifstream in(fileName, std::ios::binary);
  if (!in)
  {
    throw InputError(Message("cannot open '", fileName, "'"));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool EndsWith(const std::string& s, const std::string& tail)
{
  if (s.size() < tail.size())
    return false;
  for (size_t i = 0; i < tail.size(); ++i)
  {
    const char a = static_cast<char>(std::tolower(static_cast<unsigned char>(s[s.size() - tail.size() + i])));
    if (a != tail[i])
      return false;
  }
  return true;
}

// Splits OFF text into whitespace-separated tokens with their line numbers, dropping '#' comments.
struct Tokens
{
  std::vector<std::string> words;
  std::vector<int> lines;
  size_t next = 0;
};

Tokens Tokenize(const std::string& text)
{
  Tokens t;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line))
  {
    ++number;
    const size_t hash = line.find('#');
    if (hash != std::string::npos)
      line.erase(hash);
    std::istringstream words(line);
    std::string w;
    while (words >> w)
    {
      t.words.push_back(w);
      t.lines.push_back(number);
    }
  }
  return t;
}

// A token as messages may show it: printable ASCII only (others as '?'), at most 24 characters — garbage
// input must not put invalid text into an error message.
std::string Quoted(const std::string& token)
{
  std::string out;
  for (char c : token.substr(0, 24))
    out += (c >= 32 && c < 127) ? c : '?';
  return out + (token.size() > 24 ? "..." : "");
}

} // namespace

SurfaceMesh ParseOFF(const std::string& text, const std::string& source)
{
  Tokens t = Tokenize(text);
  auto fail = [&](const std::string& what) -> InputError {
    const int line = t.next < t.lines.size() ? t.lines[t.next] : (t.lines.empty() ? 1 : t.lines.back());
    return InputError(Message(source, ":", line, ": ", what));
  };
  auto integer = [&](const char* what) {
    if (t.next >= t.words.size())
      throw fail(Message("unexpected end of file, expected ", what));
    const std::string& w = t.words[t.next];
    char* end = nullptr;
    const long v = std::strtol(w.c_str(), &end, 10);
    if (end == w.c_str() || *end != '\0' || v < 0 || v > 100000000)
      throw fail(Message("expected ", what, ", got '", Quoted(w), "'"));
    ++t.next;
    return static_cast<int>(v);
  };
  auto real = [&]() {
    if (t.next >= t.words.size())
      throw fail("unexpected end of file, expected a coordinate");
    const std::string& w = t.words[t.next];
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (end == w.c_str() || *end != '\0')
      throw fail(Message("expected a coordinate, got '", Quoted(w), "'"));
    ++t.next;
    return v;
  };
  if (t.words.empty())
    throw InputError(Message(source, ": the file is empty"));
  if (t.words[0] == "OFF")
    ++t.next;
  else if (t.words[0].size() >= 3 && t.words[0].compare(t.words[0].size() - 3, 3, "OFF") == 0)
    throw fail(Message("'", Quoted(t.words[0]), "' files (colours, normals, 4D) are not supported; plain OFF only"));
  const int nPoints = integer("the number of vertices");
  const int nFaces = integer("the number of faces");
  integer("the number of edges");
  SurfaceMesh mesh;
  mesh.points.resize(nPoints);
  for (int i = 0; i < nPoints; ++i)
    for (int a = 0; a < 3; ++a)
      mesh.points[i][a] = real();
  mesh.polygons.resize(nFaces);
  for (int f = 0; f < nFaces; ++f)
  {
    const int line = t.next < t.lines.size() ? t.lines[t.next] : -1;
    const int n = integer("a face size");
    if (n < 3)
      throw fail(Message("face ", f, " has ", n, " vertices"));
    for (int k = 0; k < n; ++k)
    {
      const int id = integer("a vertex index");
      if (id >= nPoints)
        throw fail(Message("face ", f, " refers to vertex ", id, " of ", nPoints));
      mesh.polygons[f].push_back(id);
    }
    // Skip an optional colour on the rest of the face's line.
    while (t.next < t.words.size() && t.lines[t.next] == line)
      ++t.next;
  }
  return mesh;
}

SurfaceMesh ParseOBJ(const std::string& text, const std::string& source)
{
  // Statements a surface OBJ may hold besides v and f; others are skipped unless they are not text.
  static const std::set<std::string> known = { "vt", "vn", "vp", "l", "p", "g", "o", "s", "usemtl", "mtllib",
    "cstype", "deg", "bmat", "step", "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "con",
    "mg", "bevel", "c_interp", "d_interp", "lod", "shadow_obj", "trace_obj", "ctech", "stech" };
  SurfaceMesh mesh;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line))
  {
    ++number;
    std::istringstream words(line);
    std::string tag;
    if (!(words >> tag) || tag[0] == '#')
      continue;
    if (tag == "v")
    {
      Vec3 p;
      const long vertex = static_cast<long>(mesh.points.size()) + 1; // OBJ numbers vertices from 1
      for (int k = 0; k < 3; ++k)
      {
        std::string word;
        if (!(words >> word))
          throw InputError(Message(source, ":", number, ": vertex ", vertex, " needs three coordinates"));
        char* end = nullptr;
        p[k] = std::strtod(word.c_str(), &end);
        if (end == word.c_str() || *end != '\0')
          throw InputError(Message(source, ":", number, ": vertex ", vertex, ": '", Quoted(word),
            "' is not a number"));
        if (!std::isfinite(p[k]))
          throw InputError(Message(source, ":", number, ": vertex ", vertex, " has a non-finite coordinate (",
            Quoted(word), ")"));
      }
      mesh.points.push_back(p);
    }
    else if (tag == "f")
    {
      std::vector<int> poly;
      std::string ref;
      while (words >> ref)
      {
        const long id = std::strtol(ref.c_str(), nullptr, 10); // "7/2/3" -> 7
        const long n = static_cast<long>(mesh.points.size());
        const long index = id > 0 ? id - 1 : n + id;
        if (id == 0 || index < 0 || index >= n)
          throw InputError(Message(source, ":", number, ": face refers to vertex ", Quoted(ref), " of ", n));
        poly.push_back(static_cast<int>(index));
      }
      if (poly.size() < 3)
        throw InputError(Message(source, ":", number, ": a face needs at least 3 vertices"));
      mesh.polygons.push_back(std::move(poly));
    }
    else if (!known.count(tag))
    {
      for (unsigned char ch : tag)
        if (ch < 0x20 || ch >= 0x7f)
          throw InputError(Message(source, ":", number, ": binary or unreadable data ('", Quoted(tag),
            "'): not a text OBJ file"));
    }
  }
  return mesh;
}

SurfaceMesh ReadOFF(const std::string& fileName)
{
  return ParseOFF(ReadWholeFile(fileName), fileName);
}

SurfaceMesh ReadOBJ(const std::string& fileName)
{
  return ParseOBJ(ReadWholeFile(fileName), fileName);
}

SurfaceMesh ReadSurface(const std::string& fileName)
{
  if (EndsWith(fileName, ".off"))
    return ReadOFF(fileName);
  if (EndsWith(fileName, ".obj"))
    return ReadOBJ(fileName);
  throw InputError(Message("'", fileName, "': only .off and .obj are read by the core"));
}

void WriteOBJ(const std::string& fileName, const SurfaceMesh& mesh, const std::vector<int>* groups,
  const std::string& groupPrefix)
{
  std::ofstream out(fileName);
  if (!out)
    throw InputError(Message("cannot write '", fileName, "'"));
  out.precision(17);
  for (const Vec3& p : mesh.points)
    out << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  std::map<int, std::vector<size_t>> byGroup;
  for (size_t c = 0; c < mesh.polygons.size(); ++c)
    byGroup[groups ? (*groups)[c] : 0].push_back(c);
  for (const auto& group : byGroup)
  {
    if (groups)
      out << "g " << groupPrefix << group.first << '\n';
    for (size_t c : group.second)
    {
      out << 'f';
      for (int id : mesh.polygons[c])
        out << ' ' << id + 1;
      out << '\n';
    }
  }
  if (!out)
    throw InputError(Message("writing '", fileName, "' failed"));
}

} // namespace polycube
