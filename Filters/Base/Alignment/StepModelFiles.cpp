#include "Alignment/StepModelFiles.h"

#include "Common/Error.h"
#include "Solver/Format/LPFormat.h"

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <system_error>

namespace polycube
{

std::string EarlierSolve(const std::string& file, int k)
{
  return file + ".solve" + std::to_string(k);
}

void MoveModelFiles(const std::string& from, const std::string& to)
{
  std::error_code ignored;
  for (const char* extension : { ".lp", ".start" })
  {
    if (!to.empty())
    {
      std::filesystem::remove(to + extension, ignored);
      std::filesystem::rename(from + extension, to + extension, ignored);
    }
    std::filesystem::remove(from + extension, ignored);
  }
}

void RemoveEarlierSolves(const std::string& file)
{
  std::error_code ignored;
  for (int k = 1; std::filesystem::exists(EarlierSolve(file, k) + ".lp", ignored); ++k)
    MoveModelFiles(EarlierSolve(file, k), "");
}

void MoveModelWithEarlierSolves(const std::string& from, const std::string& to)
{
  std::error_code ignored;
  if (!to.empty())
    RemoveEarlierSolves(to); // more than `from` has
  for (int k = 1; std::filesystem::exists(EarlierSolve(from, k) + ".lp", ignored); ++k)
    MoveModelFiles(EarlierSolve(from, k), to.empty() ? "" : EarlierSolve(to, k));
  MoveModelFiles(from, to);
}

qp::Result SolveOrReport(const AlignmentModel& m, const qp::Options& options)
{
  const qp::Model& model = m.model;
  try
  {
    return qp::Solve(model, options, m.Start()); // the step's polycube on the grid (AlignmentModel::starts)
  }
  catch (const std::runtime_error& e)
  {
    if (dynamic_cast<const InputError*>(&e))
      throw;
    std::error_code ignored;
    const std::filesystem::path file = std::filesystem::temp_directory_path(ignored) /
      ("polycube-failed-model-" + std::to_string(std::hash<std::string>()(qp::WriteLP(model)) % 1000000007) + ".lp");
    try
    {
      qp::WriteLPFile(model, file.string(), "model on which the solver failed");
    }
    catch (...)
    {
    }
    throw std::runtime_error(std::string(e.what()) + " (model saved to " + file.string() + ")");
  }
}

} // namespace polycube
