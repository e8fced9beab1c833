// The files of the thesis steps' models: those saved (AlignmentOptions::modelPrefix; a step solved more than
// once keeps its earlier models as <name>.solve1.lp, <name>.solve2.lp, ... beside <name>.lp, and their
// .start), and the one the solver failed on.
#pragma once

#include "Alignment/AlignmentModel.h"
#include "Solver/Search/IntegerQP.h"

#include <string>

namespace polycube
{

// The file (without extension) of a step's k-th model when it was solved more than once.
std::string EarlierSolve(const std::string& file, int k);

// Moves a saved model, <from>.lp and <from>.start, to <to>.lp and <to>.start, replacing those (a missing file
// leaves none behind), or removes it when `to` is empty.
void MoveModelFiles(const std::string& from, const std::string& to);

// Removes <file>.solve1.lp, .start, <file>.solve2.lp, ... while there are such files.
void RemoveEarlierSolves(const std::string& file);

// A step's saved model with its earlier solves moved to `to` (MoveModelFiles), or removed.
void MoveModelWithEarlierSolves(const std::string& from, const std::string& to);

// Solves; when the solver fails internally, the model is saved as an LP file and the error names it, so it
// can be attached to a bug report.
qp::Result SolveOrReport(const AlignmentModel& m, const qp::Options& options);

} // namespace polycube
