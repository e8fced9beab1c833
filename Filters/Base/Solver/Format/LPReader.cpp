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

struct Token
{
  std::string text;
  int line;
};

std::vector<Token> TokenizeLP(const std::string& text)
{
  std::vector<Token> tokens;
  int line = 1;
  size_t i = 0;
  while (i < text.size())
  {
    const char c = text[i];
    if (c == '\n')
    {
      ++line;
      ++i;
    }
    else if (std::isspace(static_cast<unsigned char>(c)))
      ++i;
    else if (c == '\\')
    {
      while (i < text.size() && text[i] != '\n')
        ++i;
    }
    else if (std::string("[]^*+-:").find(c) != std::string::npos || c == '/')
    {
      tokens.push_back({ std::string(1, c), line });
      ++i;
    }
    else if (c == '<' || c == '>' || c == '=')
    {
      std::string op(1, c);
      ++i;
      if (i < text.size() && (text[i] == '=' || text[i] == '<' || text[i] == '>'))
        op += text[i++];
      tokens.push_back({ op, line });
    }
    else
    {
      size_t j = i;
      while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])) &&
        std::string("[]^*+-:<>=\\/").find(text[j]) == std::string::npos)
      {
        // keep exponents of numbers ("1e-5", "2.5E+3") in one token
        if ((text[j] == 'e' || text[j] == 'E') && j > i && j + 1 < text.size() && (text[j + 1] == '-' || text[j + 1] == '+') &&
          std::all_of(text.begin() + static_cast<long>(i), text.begin() + static_cast<long>(j),
            [](char d) { return std::isdigit(static_cast<unsigned char>(d)) || d == '.'; }))
          j += 2;
        else
          ++j;
      }
      tokens.push_back({ text.substr(i, j - i), line });
      i = j;
    }
  }
  return tokens;
}

std::string ToLower(std::string s)
{
  for (char& c : s)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool ParseNumber(const std::string& s, double& value)
{
  const std::string l = ToLower(s);
  if (l == "inf" || l == "infinity")
  {
    value = kInfinity;
    return true;
  }
  char* end = nullptr;
  value = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0' && (std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '.');
}

class LPParser
{
public:
  LPParser(const std::string& text, const std::string& source)
    : Tokens(TokenizeLP(text))
    , Source(source)
  {
  }

  Model Parse()
  {
    this->SkipTo("minimize");
    this->ParseObjective();
    while (this->Position < this->Tokens.size())
    {
      const std::string section = this->Section();
      if (section == "subject to")
        this->ParseRows();
      else if (section == "bounds")
        this->ParseBounds();
      else if (section == "generals" || section == "binaries")
        this->ParseIntegers(section == "binaries");
      else if (section == "end")
        break;
      else
        throw this->Error("unexpected '" + this->Peek() + "'");
    }
    return this->Build();
  }

private:
  InputError Error(const std::string& what) const
  {
    // the line of the token just read (or the next one at the start)
    const size_t at = this->Position > 0 ? this->Position - 1 : 0;
    const int line = at < this->Tokens.size() ? this->Tokens[at].line : (this->Tokens.empty() ? 1 : this->Tokens.back().line);
    return InputError(Message(this->Source, ":", line, ": ", what));
  }
  std::string Peek(size_t ahead = 0) const
  {
    return this->Position + ahead < this->Tokens.size() ? this->Tokens[this->Position + ahead].text : "";
  }
  std::string Next()
  {
    if (this->Position >= this->Tokens.size())
      throw this->Error("unexpected end of file");
    return this->Tokens[this->Position++].text;
  }

  // Recognises a section keyword at the current position (consuming it) and returns its canonical name.
  std::string Section()
  {
    const std::string a = ToLower(this->Peek()), b = ToLower(this->Peek(1));
    if (a == "subject" && b == "to")
    {
      this->Position += 2;
      return "subject to";
    }
    if (a == "such" && b == "that")
    {
      this->Position += 2;
      return "subject to";
    }
    if (a == "st" || a == "s.t." || a == "st.")
    {
      ++this->Position;
      return "subject to";
    }
    if (a == "bounds" || a == "bound")
    {
      ++this->Position;
      return "bounds";
    }
    if (a == "general" || a == "generals" || a == "gen" || a == "integer" || a == "integers")
    {
      ++this->Position;
      return "generals";
    }
    if (a == "binary" || a == "binaries" || a == "bin")
    {
      ++this->Position;
      return "binaries";
    }
    if (a == "end")
    {
      ++this->Position;
      return "end";
    }
    if (a == "semi-continuous" || a == "semis" || a == "sos")
      throw this->Error("section '" + this->Peek() + "' is not supported");
    return "";
  }
  bool AtSection()
  {
    const size_t saved = this->Position;
    const bool is = !this->Section().empty();
    this->Position = saved;
    return is;
  }

  void SkipTo(const std::string& keyword)
  {
    const std::string first = ToLower(this->Peek());
    if (first == "maximize" || first == "maximum" || first == "max")
      throw this->Error("maximization is not supported (the solver minimizes a convex objective)");
    if (first != "minimize" && first != "minimum" && first != "min")
      throw this->Error("expected 'Minimize', got '" + this->Peek() + "'");
    ++this->Position;
    (void)keyword;
  }

  int Variable(const std::string& name)
  {
    auto it = this->Index.find(name);
    if (it != this->Index.end())
      return it->second;
    const int id = static_cast<int>(this->Names.size());
    this->Index[name] = id;
    this->Names.push_back(name);
    this->Lower.push_back(0.0); // the LP format's default bounds: [0, +inf)
    this->Upper.push_back(kInfinity);
    this->Linear.push_back(0.0);
    this->Integer.push_back(false);
    return id;
  }

  bool IsName(const std::string& s) const
  {
    double v;
    return !s.empty() && !ParseNumber(s, v) && std::string("[]^*+-:<>=/").find(s[0]) == std::string::npos;
  }

  // [sign] [number] [name]; returns false at the end of the expression.
  bool Term(double& coefficient, std::string& name, bool& hasName)
  {
    double sign = 1.0;
    bool any = false;
    while (this->Peek() == "+" || this->Peek() == "-")
    {
      sign *= (this->Next() == "-") ? -1.0 : 1.0;
      any = true;
    }
    double value = 1.0;
    bool number = ParseNumber(this->Peek(), value);
    if (number)
      ++this->Position;
    else
      value = 1.0;
    hasName = false;
    if (this->IsName(this->Peek()) && !this->AtSection())
    {
      name = this->Next();
      hasName = true;
    }
    if (!number && !hasName)
    {
      if (any)
        throw this->Error("a sign without a term");
      return false;
    }
    coefficient = sign * value;
    return true;
  }

  // Linear expression into (variable, coefficient); constants into `constant`.
  void Expression(std::vector<std::pair<int, double>>& terms, double& constant, bool allowQuadratic)
  {
    double coefficient;
    std::string name;
    bool hasName;
    while (true)
    {
      if (allowQuadratic && (this->Peek() == "[" || ((this->Peek() == "+" || this->Peek() == "-") && this->Peek(1) == "[")))
      {
        double sign = 1.0;
        if (this->Peek() != "[")
          sign = this->Next() == "-" ? -1.0 : 1.0;
        this->Quadratic(sign);
        continue;
      }
      const size_t saved = this->Position;
      if (!this->Term(coefficient, name, hasName))
      {
        this->Position = saved;
        return;
      }
      if (hasName)
        terms.push_back({ this->Variable(name), coefficient });
      else
        constant += coefficient;
    }
  }

  void Quadratic(double sign)
  {
    if (this->Next() != "[")
      throw this->Error("expected '['");
    while (this->Peek() != "]")
    {
      double coefficient;
      std::string a;
      bool hasName;
      if (!this->Term(coefficient, a, hasName) || !hasName)
        throw this->Error("expected a quadratic term (c x ^ 2 or c x * y)");
      if (this->Peek() == "^")
      {
        this->Next();
        if (this->Next() != "2")
          throw this->Error("only squares (^ 2) are supported");
        this->Square[this->Variable(a)] += sign * coefficient;
      }
      else if (this->Peek() == "*")
      {
        this->Next();
        const std::string b = this->Next();
        if (!this->IsName(b))
          throw this->Error("expected a variable after '*'");
        const int i = this->Variable(a), j = this->Variable(b);
        if (i == j)
          this->Square[i] += sign * coefficient;
        else
          this->Product[{ std::min(i, j), std::max(i, j) }] += sign * coefficient;
      }
      else
        throw this->Error("expected '^ 2' or '* y' in the quadratic part");
    }
    this->Next();
    if (this->Peek() == "/")
    {
      this->Next();
      double divisor = 0;
      if (!ParseNumber(this->Next(), divisor) || divisor != 2.0)
        throw this->Error("the quadratic part must be written [ ... ] / 2");
      this->Halved = true;
    }
    else
    {
      throw this->Error("the quadratic objective must be written [ ... ] / 2");
    }
  }

  void ParseObjective()
  {
    if (this->IsName(this->Peek()) && this->Peek(1) == ":")
      this->Position += 2;
    std::vector<std::pair<int, double>> terms;
    this->Expression(terms, this->Constant, true);
    for (const auto& t : terms)
      this->Linear[t.first] += t.second;
  }

  void ParseRows()
  {
    while (this->Position < this->Tokens.size() && !this->AtSection())
    {
      Row row;
      if (this->IsName(this->Peek()) && this->Peek(1) == ":")
      {
        row.name = this->Next();
        this->Next();
      }
      else
        row.name = "R" + std::to_string(this->Rows.size() + 1);
      double constant = 0.0;
      this->Expression(row.terms, constant, false);
      const std::string op = this->Next();
      if (op == "<=" || op == "=<" || op == "<")
        row.sense = Sense::LessEqual;
      else if (op == ">=" || op == "=>" || op == ">")
        row.sense = Sense::GreaterEqual;
      else if (op == "=")
        row.sense = Sense::Equal;
      else
        throw this->Error("expected <=, >= or = in row " + row.name + ", got '" + op + "'");
      double sign = 1.0;
      while (this->Peek() == "-" || this->Peek() == "+")
        sign *= this->Next() == "-" ? -1.0 : 1.0;
      double rhs;
      if (!ParseNumber(this->Next(), rhs) || !std::isfinite(rhs))
        throw this->Error("expected a finite right-hand side in row " + row.name);
      row.rhs = sign * rhs - constant;
      if (row.terms.empty())
        throw this->Error("row " + row.name + " has no variables");
      this->Rows.push_back(std::move(row));
    }
  }

  bool BoundValue(double& value)
  {
    double sign = 1.0;
    size_t saved = this->Position;
    while (this->Peek() == "-" || this->Peek() == "+")
      sign *= this->Next() == "-" ? -1.0 : 1.0;
    if (ParseNumber(this->Peek(), value))
    {
      ++this->Position;
      value *= sign;
      return true;
    }
    this->Position = saved;
    return false;
  }

  void ParseBounds()
  {
    while (this->Position < this->Tokens.size() && !this->AtSection())
    {
      double first;
      if (this->BoundValue(first))
      {
        // l <= x [<= u]
        const std::string op = this->Next();
        const int v = this->Variable(this->Next());
        if (op == "<=" || op == "=<" || op == "<")
          this->Lower[v] = first;
        else if (op == ">=" || op == "=>" || op == ">")
          this->Upper[v] = first;
        else if (op == "=")
          this->Lower[v] = this->Upper[v] = first;
        else
          throw this->Error("bad bound operator '" + op + "'");
        if (this->Peek() == "<=" || this->Peek() == "=<" || this->Peek() == "<")
        {
          this->Next();
          double u;
          if (!this->BoundValue(u))
            throw this->Error("expected an upper bound");
          this->Upper[v] = u;
        }
        continue;
      }
      const std::string name = this->Next();
      if (!this->IsName(name))
        throw this->Error("expected a bound, got '" + name + "'");
      const int v = this->Variable(name);
      if (ToLower(this->Peek()) == "free")
      {
        this->Next();
        this->Lower[v] = -kInfinity;
        this->Upper[v] = kInfinity;
        continue;
      }
      const std::string op = this->Next();
      double value;
      if (!this->BoundValue(value))
        throw this->Error("expected a bound value for " + name);
      if (op == "<=" || op == "=<" || op == "<")
        this->Upper[v] = value;
      else if (op == ">=" || op == "=>" || op == ">")
        this->Lower[v] = value;
      else if (op == "=")
        this->Lower[v] = this->Upper[v] = value;
      else
        throw this->Error("bad bound operator '" + op + "'");
    }
  }

  void ParseIntegers(bool binary)
  {
    while (this->Position < this->Tokens.size() && !this->AtSection())
    {
      const int v = this->Variable(this->Next());
      this->Integer[v] = true;
      if (binary)
      {
        this->Lower[v] = 0;
        this->Upper[v] = 1;
      }
    }
  }

  // The writer's objective constant is the coefficient of "__constant", fixed to 1: read back as the
  // model's constant (and row right-hand sides), not as a variable, so that writing what was read gives
  // the same text (found by the LP reader's fuzz harness: each round trip added a variable).
  void FoldWriterConstant()
  {
    const auto found = this->Index.find(kConstantName);
    if (found == this->Index.end())
      return;
    const int c = found->second;
    if (this->Lower[c] != 1.0 || this->Upper[c] != 1.0 || this->Square.count(c))
      return;
    for (const auto& p : this->Product)
      if (p.first.first == c || p.first.second == c)
        return;
    this->Constant += this->Linear[c];
    for (Row& row : this->Rows)
    {
      std::vector<std::pair<int, double>> kept;
      for (const auto& t : row.terms)
        if (t.first == c)
          row.rhs -= t.second;
        else
          kept.emplace_back(t.first > c ? t.first - 1 : t.first, t.second);
      row.terms = std::move(kept);
    }
    auto shift = [c](int i) { return i > c ? i - 1 : i; };
    std::map<int, double> square;
    for (const auto& q : this->Square)
      square[shift(q.first)] = q.second;
    std::map<std::pair<int, int>, double> product;
    for (const auto& q : this->Product)
      product[{ shift(q.first.first), shift(q.first.second) }] = q.second;
    this->Square = std::move(square);
    this->Product = std::move(product);
    this->Names.erase(this->Names.begin() + c);
    this->Lower.erase(this->Lower.begin() + c);
    this->Upper.erase(this->Upper.begin() + c);
    this->Linear.erase(this->Linear.begin() + c);
    this->Integer.erase(this->Integer.begin() + c);
    this->Index.erase(found);
    for (auto& entry : this->Index)
      entry.second = shift(entry.second);
  }

  Model Build()
  {
    this->FoldWriterConstant();
    // A constant moved across (e.g. "x + 1e999 >= 0") can make a right-hand side infinite even when the
    // written one is finite: rejected here as a written infinite one is (found by the fuzz harness).
    for (const Row& row : this->Rows)
      if (!std::isfinite(row.rhs))
        throw InputError(Message(this->Source, ": row ", row.name, " has a non-finite right-hand side"));
    Model model;
    const int n = static_cast<int>(this->Names.size());
    for (int i = 0; i < n; ++i)
    {
      if (!this->Integer[i])
        throw InputError(Message(this->Source, ": variable ", this->Names[i],
          " is continuous; this solver takes all-integer models (list it under Generals)"));
      model.AddVariable(this->Names[i], this->Lower[i], this->Upper[i]);
      model.variables[i].linear = this->Linear[i];
    }
    model.constant = this->Constant;
    if (!this->Halved && (!this->Square.empty() || !this->Product.empty()))
      throw InputError(Message(this->Source, ": the quadratic part must be divided by 2"));
    // Actual objective coefficients are half of those inside [ ] / 2.
    std::vector<double> diagonal(n, 0.0), scale(n, 0.0);
    for (const auto& s : this->Square)
    {
      diagonal[s.first] += 0.5 * s.second;
      scale[s.first] += std::abs(0.5 * s.second);
    }
    for (const auto& p : this->Product)
    {
      const double a = 0.5 * p.second; // a x_i x_j
      if (a > 0)
        throw InputError(Message(this->Source, ": the term ", this->Names[p.first.first], " * ",
          this->Names[p.first.second], " has a positive coefficient: the objective is not a sum of squared differences"));
      if (a == 0)
        continue;
      const double w = -0.5 * a; // w (x_i - x_j)^2 = w x_i^2 + w x_j^2 - 2 w x_i x_j
      model.AddPair(p.first.first, p.first.second, w);
      diagonal[p.first.first] -= w;
      diagonal[p.first.second] -= w;
    }
    for (int i = 0; i < n; ++i)
    {
      // What is left of x_i^2 once the pairs took theirs: rounding residue (|r| <= 1e-12 of the square's
      // size) is zero, not a tiny weight that would pull x_i towards -b / (2 r).
      if (std::abs(diagonal[i]) <= 1e-12 * scale[i])
        diagonal[i] = 0.0;
      if (diagonal[i] < 0)
        throw InputError(Message(this->Source, ": the objective is not convex in the solver's sense: variable ",
          this->Names[i], " is left with a negative square coefficient"));
      model.variables[i].quadratic = std::max(0.0, diagonal[i]);
    }
    model.rows = std::move(this->Rows);
    return model;
  }

  std::vector<Token> Tokens;
  std::string Source;
  size_t Position = 0;
  std::map<std::string, int> Index;
  std::vector<std::string> Names;
  std::vector<double> Lower, Upper, Linear;
  std::vector<bool> Integer;
  std::map<int, double> Square;
  std::map<std::pair<int, int>, double> Product;
  bool Halved = false;
  double Constant = 0.0;
  std::vector<Row> Rows;
};

} // namespace

Model ParseLP(const std::string& text, const std::string& sourceName)
{
  return LPParser(text, sourceName).Parse();
}

SolutionValues ReadSolutionFile(const Model& model, const std::string& fileName)
{
  std::ifstream in(fileName);
  if (!in)
    throw InputError(Message("cannot open '", fileName, "'"));
  std::map<std::string, double> values;
  std::string line;
  while (std::getline(in, line))
  {
    std::replace(line.begin(), line.end(), '=', ' ');
    std::istringstream words(line);
    std::string name;
    double value;
    if (words >> name >> value)
      values[name] = value;
  }
  SolutionValues r;
  r.x.assign(model.variables.size(), 0);
  for (size_t i = 0; i < model.variables.size(); ++i)
  {
    const auto it = values.find(model.variables[i].name);
    if (it == values.end() || !std::isfinite(it->second) || std::abs(it->second) > kMaxIntegerBound)
    {
      ++r.missing;
      continue;
    }
    r.x[i] = std::llround(it->second);
    r.fractional += std::abs(it->second - static_cast<double>(r.x[i])) > 1e-6 ? 1 : 0;
  }
  return r;
}

Model ReadLPFile(const std::string& fileName)
{
  std::ifstream in(fileName, std::ios::binary);
  if (!in)
    throw InputError(Message("cannot open '", fileName, "'"));
  std::ostringstream text;
  text << in.rdbuf();
  return ParseLP(text.str(), fileName);
}

} // namespace qp
} // namespace polycube
