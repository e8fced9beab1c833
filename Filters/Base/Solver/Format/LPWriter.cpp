#include "Solver/Format/LPFormat.h"

#include "Common/Error.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace polycube
{
namespace qp
{

namespace
{

std::string Number(double v)
{
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

// LP names: letters, digits and !"#$%&()/,.;?@_`'{}|~ ; not starting with a digit, '.' or 'e'/'E'-ambiguity.
std::string SafeName(const std::string& name, std::set<std::string>& used)
{
  std::string s;
  for (char c : name)
  {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || std::string("_.!#$%&(),;?@{}~|").find(c) != std::string::npos;
    s += ok ? c : '_';
  }
  // Words a reader takes for a number or a keyword, whatever their place ("inf" read back as infinity was
  // found by the LP reader's fuzz harness; a variable called "end" would end the file).
  static const std::set<std::string> reserved = { "inf", "infinity", "nan", "free", "st", "s.t.", "st.", "subject",
    "such", "to", "that", "bounds", "bound", "general", "generals", "gen", "integer", "integers", "binary",
    "binaries", "bin", "end", "semi-continuous", "semis", "sos", "minimize", "minimum", "min", "maximize",
    "maximum", "max" };
  std::string lower;
  for (char c : s)
    lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '.' || s[0] == 'e' || s[0] == 'E' ||
    reserved.count(lower))
    s = "v_" + s;
  std::string unique = s;
  for (int k = 2; used.count(unique); ++k)
    unique = s + "_" + std::to_string(k);
  used.insert(unique);
  return unique;
}

// Writes "+ 3 x" style terms, breaking lines so no line gets long.
class TermWriter
{
public:
  explicit TermWriter(std::ostringstream& out)
    : Out(out)
  {
  }
  // `evenIfZero`: written as "+ 0 x" (to fix the variable order, see WriteLP).
  void Add(double coefficient, const std::string& what, bool evenIfZero = false)
  {
    if (coefficient == 0.0 && !evenIfZero)
      return;
    if (this->Count > 0 && this->Count % 8 == 0)
      this->Out << "\n   ";
    this->Out << (coefficient < 0 ? " - " : (this->Count > 0 ? " + " : " ")) << Number(std::abs(coefficient)) << ' ' << what;
    ++this->Count;
  }
  int Count = 0;

private:
  std::ostringstream& Out;
};

} // namespace

std::vector<std::string> LPNames(const Model& model)
{
  std::set<std::string> used{ kConstantName };
  std::vector<std::string> names;
  for (const auto& v : model.variables)
    names.push_back(SafeName(v.name, used));
  return names;
}

void WriteSolutionFile(const Model& model, const std::vector<long long>& x, const std::string& fileName)
{
  if (x.size() != model.variables.size())
    throw InputError(Message("a solution of ", x.size(), " values for a model of ", model.variables.size(),
      " variables"));
  std::ofstream out(fileName);
  if (!out)
    throw InputError(Message("cannot write '", fileName, "'"));
  const std::vector<std::string> names = LPNames(model);
  for (size_t i = 0; i < x.size(); ++i)
    out << names[i] << " = " << x[i] << "\n";
  if (!out)
    throw InputError(Message("writing '", fileName, "' failed"));
}

std::string WriteLP(const Model& input, const std::string& title)
{
  // The format has no (x - t)^2 terms: targets are expanded to w x^2 - 2 w t x + w t^2.
  Model model = input;
  for (const auto& t : input.targets)
  {
    model.variables[t.i].quadratic += t.weight;
    model.variables[t.i].linear += -2.0 * t.weight * t.value;
    model.constant += t.weight * t.value * t.value;
  }
  model.targets.clear();
  const std::vector<std::string> names = LPNames(model);
  std::ostringstream out;
  out << "\\ " << (title.empty() ? std::string("PolycubeLayout integer QP model") : title) << "\n";
  out << "\\ " << model.variables.size() << " integer variables, " << model.rows.size() << " rows, "
      << model.pairs.size() << " pair terms; objective constant " << Number(model.constant) << "\n";
  out << "Minimize\n obj:";
  TermWriter linear(out);
  // Every variable appears in the objective, in model order, even with a zero coefficient: LP readers
  // (ours, SCIP's, CPLEX's) number variables by first appearance, so the model read back has the same
  // column order, and a saved model solves exactly as it did here (found by the LP reader's fuzz harness).
  for (size_t i = 0; i < model.variables.size(); ++i)
    linear.Add(model.variables[i].linear, names[i], true);
  if (model.constant != 0.0)
    linear.Add(model.constant, kConstantName);
  // [ ... ] / 2: diagonal 2 W_i + 2 sum w, off-diagonal -4 w (x_i * x_j)
  std::map<int, double> diagonal;
  std::map<std::pair<int, int>, double> offDiagonal;
  for (size_t i = 0; i < model.variables.size(); ++i)
    if (model.variables[i].quadratic != 0.0)
      diagonal[static_cast<int>(i)] += 2.0 * model.variables[i].quadratic;
  for (const auto& p : model.pairs)
  {
    if (p.weight == 0.0 || p.i == p.j)
      continue;
    diagonal[p.i] += 2.0 * p.weight;
    diagonal[p.j] += 2.0 * p.weight;
    offDiagonal[{ std::min(p.i, p.j), std::max(p.i, p.j) }] -= 4.0 * p.weight;
  }
  if (!diagonal.empty())
  {
    out << (linear.Count > 0 ? " +" : "") << " [";
    TermWriter quadratic(out);
    for (const auto& d : diagonal)
      quadratic.Add(d.second, names[d.first] + " ^2"); // "x ^2": SCIP's reader wants no space after ^
    for (const auto& o : offDiagonal)
      quadratic.Add(o.second, names[o.first.first] + " * " + names[o.first.second]);
    out << " ] / 2";
  }
  else if (linear.Count == 0)
  {
    out << " 0 " << kConstantName;
  }
  out << "\nSubject To\n";
  std::set<std::string> rowNames;
  for (size_t r = 0; r < model.rows.size(); ++r)
  {
    const Row& row = model.rows[r];
    out << ' ' << SafeName(row.name.empty() ? "r" + std::to_string(r) : row.name, rowNames) << ':';
    TermWriter terms(out);
    for (const auto& t : row.terms)
      terms.Add(t.second, names[t.first]);
    if (terms.Count == 0)
      out << " 0 " << kConstantName;
    out << (row.sense == Sense::LessEqual ? " <= " : row.sense == Sense::GreaterEqual ? " >= " : " = ")
        << Number(row.rhs) << "\n";
  }
  out << "Bounds\n";
  for (size_t i = 0; i < model.variables.size(); ++i)
  {
    const Variable& v = model.variables[i];
    if (v.lower == v.upper)
      out << ' ' << names[i] << " = " << Number(v.lower) << "\n";
    else if (!std::isfinite(v.lower) && !std::isfinite(v.upper))
      out << ' ' << names[i] << " free\n";
    else
      out << ' ' << (std::isfinite(v.lower) ? Number(v.lower) : "-inf") << " <= " << names[i] << " <= "
          << (std::isfinite(v.upper) ? Number(v.upper) : "+inf") << "\n";
  }
  out << ' ' << kConstantName << " = 1\nGenerals\n";
  for (size_t i = 0; i < names.size(); ++i)
    out << (i % 10 == 0 ? " " : " ") << names[i] << ((i % 10 == 9) ? "\n" : "");
  out << (names.size() % 10 == 0 ? "" : "\n") << ' ' << kConstantName << "\nEnd\n";
  return out.str();
}

void WriteLPFile(const Model& model, const std::string& fileName, const std::string& title)
{
  std::ofstream out(fileName);
  if (!out)
    throw InputError(Message("cannot write '", fileName, "'"));
  out << WriteLP(model, title);
  if (!out)
    throw InputError(Message("writing '", fileName, "' failed"));
}

} // namespace qp
} // namespace polycube
