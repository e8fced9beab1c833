#include "Alignment/StepModelFiles.h"

#include <filesystem>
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

} // namespace polycube
