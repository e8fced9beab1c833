/**
 * @class   vtkAlignmentSolve
 * @brief   Aligns a polycube's planes for a coarse layout: plane merging within a distance (default), or
 *          the thesis's iterative integer QP (chapters 4 and 5.1).
 *
 * Input: a polycube structure (vtkPolycubeExtract's first output, optionally through vtkVoronoiAdjacency and
 * vtkDummyEdges, whose candidates, dummies and plane guards are then used).
 *
 * Method PlaneMerge (1, default): the coarsest layout the method finds within MaxDistance (world units, or %
 * of the input's bounding-box diagonal, MaxDistanceUnit) of the input, measured as the symmetric Hausdorff
 * distance of the surfaces (CGAL): neighbouring planes along each axis (VoronoiAdjacency's PlaneOrder
 * candidates) merge unless a plane guard (DummyEdges) keeps them apart; the search and its guarantees are
 * documented in polycube::MergePlanes. The output planes are where the merged runs lie (real coordinates;
 * vtkQuadGrid's Graded mode meshes them). MaxDistance 0 gives the input's own layout.
 *
 * Method Thesis (0): the thesis's algorithm 5.1, unchanged: each step builds the model of section 4.3 —
 * E_shape weighted by Alpha (always measured against the input polycube), E_align weighted by Beta, and
 * every constraint of 4.2 plus "every corner of a face on the face's plane" — and solves it exactly with the
 * project's integer QP solver, on the integer grid. Steps repeat on the new polycube (new Voronoi pairs and
 * dummies, every alignment so far kept as an equality) until one makes no new alignment or MaxIterations;
 * Iterations > 0 runs exactly that many steps instead. Then the final optimisation (Alpha = 1, Beta = 0, all
 * alignments kept) brings the shape back as close to the input as it can. An infeasible step drops the
 * attempts whose half-space rows conflict (a minimal conflicting set) and says so. MaxDistance does not apply (the
 * distance is reported).
 *
 * Every result is validated (closed, manifold, axis-aligned, the input's combinatorics and genus, TetGen
 * volume = enclosed volume); a result that fails is not accepted, never an invalid one is returned.
 *
 * Output port 0: the optimised structure (points in world coordinates). Port 1: the optimised surface
 * (faces triangulated). Port 2: the quantization-only structure (Thesis: Alpha = 1, Beta = 0 from the start,
 * same grid and constraints), for comparison. Port 3: the results table as a vtkTable, one row per step or
 * search trial (the thesis's chapter-6 table, shown by ParaView's spreadsheet view): StepName, StepAlpha,
 * StepBeta, StepAttempts, StepAlignments, StepDroppedAttempts, StepObjective, StepBound, StepGap, StepStatus,
 * StepNodes, StepSeconds, StepSolves (nodes and seconds over all of a step's solves), StepWallSeconds (the
 * step's wall-clock time: its conflict checks run two at a time, so StepSeconds can exceed it), StepDistance, StepPatches,
 * StepHausdorff, StepAccepted, StepValidation. The same columns are also field data of port 0 (for scripts),
 * with Method, TotalAlignments, TotalSeconds, InputPatches, QuantizedPatches, OptimizedPatches, OutputPatches,
 * OutputIsQuantized, Valid, HausdorffDistance and HausdorffDistancePercent (of the output from the input, every run), MaxDistance.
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

  enum Methods
  {
    Thesis = 0,
    PlaneMerge = 1
  };
  enum DistanceUnits
  {
    World = 0,
    PercentOfDiagonal = 1
  };

  /// The VoronoiAdjacency CandidateMode each Method takes its candidates from (Thesis: Voronoi; PlaneMerge:
  /// PlaneOrder): the one rule the ParaView chain, the macro and the Python pipeline all use.
  static int CandidateModeForMethod(int method);
  /// CandidateModeForMethod of this filter's Method (an information property in ParaView).
  int GetMethodCandidateMode() { return CandidateModeForMethod(this->Method); }

  ///@{
  /// PlaneMerge (1, default): the coarsest layout within MaxDistance; Thesis (0): algorithm 5.1.
  vtkSetMacro(Method, int);
  vtkGetMacro(Method, int);
  void SetMethodToThesis() { this->SetMethod(Thesis); }
  void SetMethodToPlaneMerge() { this->SetMethod(PlaneMerge); }
  ///@}

  ///@{
  /// How far PlaneMerge may move the surface (symmetric Hausdorff distance to the input), in
  /// MaxDistanceUnit. Range [0, inf); default 2 (% of the diagonal). 0: the input's own layout.
  vtkSetMacro(MaxDistance, double);
  vtkGetMacro(MaxDistance, double);
  /// The accepted range (values outside it are an error, not clamped).
  static double GetMaxDistanceMinValue();
  static double GetMaxDistanceMaxValue();
  ///@}

  ///@{
  /// World (0): MaxDistance in world units; PercentOfDiagonal (1, default): in % of the input's
  /// bounding-box diagonal.
  vtkSetMacro(MaxDistanceUnit, int);
  vtkGetMacro(MaxDistanceUnit, int);
  ///@}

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
  /// Seconds per solve (Thesis) or for the whole search (PlaneMerge: the best found so far is kept); 0
  /// (default) for no limit.
  vtkSetMacro(SolverTimeLimit, double);
  vtkGetMacro(SolverTimeLimit, double);
  /// The accepted range (values outside it are an error, not clamped).
  static double GetSolverTimeLimitMinValue();
  static double GetSolverTimeLimitMaxValue();
  ///@}

  ///@{
  /// When set, each model is written as a CPLEX LP file: <ModelFileName>step1.lp, ..., final.lp,
  /// quantized.lp (a folder path ending in "/" gives DIR/step1.lp ...), each with the solver's start as
  /// step1.start, ... (polycube-solve MODEL.lp --start MODEL.start repeats the solve).
  vtkSetStdStringFromCharMacro(ModelFileName);
  vtkGetCharFromStdStringMacro(ModelFileName);
  ///@}

protected:
  vtkAlignmentSolve();
  ~vtkAlignmentSolve() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  void Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;
  std::string FailurePrefix(bool badInput) const override;

  // Defaults: the library's polycube::AlignmentOptions, kDefaultAlignmentMethod and DistanceLimit (set in the
  // constructor).
  int Method;
  double MaxDistance;
  int MaxDistanceUnit;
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
