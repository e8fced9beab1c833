/**
 * @class   vtkAlignmentSolve
 * @brief   Aligns a polycube's corners with the thesis's iterative integer QP (chapters 4 and 5.1).
 *
 * Input: a polycube structure on its grid (vtkPolycubeExtract's first output, optionally through
 * vtkVoronoiAdjacency and vtkDummyEdges, whose pairs and dummies are then used for the first step). Each step
 * builds the model of section 4.3 — E_shape weighted by Alpha (always measured against the input polycube),
 * E_align weighted by Beta, and every constraint of 4.2 plus "every corner of a face on the face's plane" —
 * and solves it exactly with the project's integer QP solver. Steps repeat on the new polycube (new pairs and
 * dummies, every alignment so far kept as an equality) until one makes no new alignment or MaxIterations;
 * Iterations > 0 runs exactly that many steps instead (to look at each one). Then the final optimisation
 * (Alpha = 1, Beta = 0, all alignments kept) brings the shape back as close to the input as it can. An
 * infeasible step drops the attempts whose half-space rows conflict (a deletion filter) and says so.
 *
 * Every result is validated (closed, manifold, axis-aligned, the input's combinatorics and genus, TetGen
 * volume = enclosed volume); a step that fails is not accepted and the last valid polycube is returned.
 *
 * Output port 0: the optimised structure (integer GridCoordinates; points in world coordinates). Port 1: the
 * optimised surface (faces triangulated). Port 2: the quantization-only structure (Alpha = 1, Beta = 0 from
 * the start, same grid and constraints), for comparison. Port 3: the results table as a vtkTable, one row
 * per step (the thesis's chapter-6 table, shown by ParaView's spreadsheet view): StepName, StepAlpha,
 * StepBeta, StepAttempts, StepAlignments, StepDroppedAttempts, StepObjective, StepBound, StepGap, StepStatus,
 * StepNodes, StepSeconds, StepDistance, StepAccepted, StepValidation. The same columns are also field data
 * of port 0 (for scripts), with TotalAlignments, TotalSeconds, InputPatches, QuantizedPatches,
 * OptimizedPatches, OutputPatches, OutputIsQuantized, Valid.
 */
#ifndef vtkAlignmentSolve_h
#define vtkAlignmentSolve_h

#include "PolycubeLayoutFiltersModule.h"
#include "vtkPolycubeAlgorithm.h"

#include <string>

class POLYCUBELAYOUTFILTERS_EXPORT vtkAlignmentSolve : public vtkPolycubeAlgorithm
{
public:
  static vtkAlignmentSolve* New();
  vtkTypeMacro(vtkAlignmentSolve, vtkPolycubeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Weight of E_shape in the alignment steps. Range (0, 1e6]; default 0.1 (thesis).
  vtkSetMacro(Alpha, double);
  vtkGetMacro(Alpha, double);
  /// The accepted range (values outside it are an error, not clamped).
  static double GetAlphaMinValue();
  static double GetAlphaMaxValue();
  ///@}

  ///@{
  /// Weight of E_align in the alignment steps. Range [0, 1e6]; default 1 (thesis).
  vtkSetMacro(Beta, double);
  vtkGetMacro(Beta, double);
  /// The accepted range (values outside it are an error, not clamped).
  static double GetBetaMinValue();
  static double GetBetaMaxValue();
  ///@}

  ///@{
  /// Alignment steps at most. Range [1, 1000]; default 10.
  vtkSetMacro(MaxIterations, int);
  vtkGetMacro(MaxIterations, int);
  /// The accepted range (values outside it are an error, not clamped).
  static double GetMaxIterationsMinValue();
  static double GetMaxIterationsMaxValue();
  ///@}

  ///@{
  /// When > 0, run exactly this many steps (convergence ignored). Range [0, 1000]; default 0.
  vtkSetMacro(Iterations, int);
  vtkGetMacro(Iterations, int);
  /// The accepted range (values outside it are an error, not clamped).
  static double GetIterationsMinValue();
  static double GetIterationsMaxValue();
  ///@}

  ///@{
  /// Run the final optimisation (Alpha = 1, Beta = 0). Default on.
  vtkSetMacro(RunFinalStep, bool);
  vtkGetMacro(RunFinalStep, bool);
  vtkBooleanMacro(RunFinalStep, bool);
  ///@}

  ///@{
  /// Also solve the quantization-only model (port 2, QuantizedPatches). Default on.
  vtkSetMacro(QuantizationReference, bool);
  vtkGetMacro(QuantizationReference, bool);
  vtkBooleanMacro(QuantizationReference, bool);
  ///@}

  ///@{
  /// When quantization alone (the reference) gives a layout with fewer patches than the alignment steps,
  /// output the quantized polycube (field OutputIsQuantized = 1, with a warning). Needs
  /// QuantizationReference. Default on.
  vtkSetMacro(KeepFewerPatches, bool);
  vtkGetMacro(KeepFewerPatches, bool);
  vtkBooleanMacro(KeepFewerPatches, bool);
  ///@}

  ///@{
  /// Check every result with TetGen (volume of the tetrahedralized interior). Default on.
  vtkSetMacro(ValidateWithTetGen, bool);
  vtkGetMacro(ValidateWithTetGen, bool);
  vtkBooleanMacro(ValidateWithTetGen, bool);
  ///@}

  ///@{
  /// Branch-and-bound nodes per solve; reached, the best solution is used and reported as not proven.
  /// Range [1, 1e9]; default 1000000.
  vtkSetMacro(SolverNodeLimit, int);
  vtkGetMacro(SolverNodeLimit, int);
  /// The accepted range (values outside it are an error, not clamped).
  static double GetSolverNodeLimitMinValue();
  static double GetSolverNodeLimitMaxValue();
  ///@}

  ///@{
  /// Seconds per solve; 0 (default) for no limit.
  vtkSetMacro(SolverTimeLimit, double);
  vtkGetMacro(SolverTimeLimit, double);
  /// The accepted range (values outside it are an error, not clamped).
  static double GetSolverTimeLimitMinValue();
  static double GetSolverTimeLimitMaxValue();
  ///@}

  ///@{
  /// When set, each model is written as a CPLEX LP file: <ModelFileName>step1.lp, ..., final.lp,
  /// quantized.lp (a folder path ending in "/" gives DIR/step1.lp ...).
  vtkSetStdStringFromCharMacro(ModelFileName);
  vtkGetCharFromStdStringMacro(ModelFileName);
  ///@}

protected:
  vtkAlignmentSolve();
  ~vtkAlignmentSolve() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  void Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;
  std::string FailurePrefix(bool badInput) const override;

  // Defaults: the library's polycube::AlignmentOptions (set in the constructor).
  double Alpha;
  double Beta;
  int MaxIterations;
  int Iterations;
  bool RunFinalStep;
  bool QuantizationReference;
  bool KeepFewerPatches;
  bool ValidateWithTetGen;
  int SolverNodeLimit;
  double SolverTimeLimit;
  std::string ModelFileName;

private:
  vtkAlignmentSolve(const vtkAlignmentSolve&) = delete;
  void operator=(const vtkAlignmentSolve&) = delete;
};

#endif
