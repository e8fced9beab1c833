// The names of the arrays PolycubeLayout filters read and write: part of the interface, documented once
// here (and in README.md, "Arrays"). Every filter uses these constants; scripts use the same strings.
#ifndef PolycubeArrayNames_h
#define PolycubeArrayNames_h

namespace PolycubeArrays
{
// ---- polycube structure (port 0 of PolycubeExtract, passed down the chain) ----
// Point data (one point per corner)
constexpr const char* CornerId = "CornerId";                   // int: corner index
constexpr const char* CornerType = "CornerType";               // int: 0 other, 1 three convex, 2 three concave,
                                                               //      3 two convex + one concave, 4 one convex + two concave
constexpr const char* GridCoordinates = "GridCoordinates";     // double[3]: current position on the grid
constexpr const char* InputGridCoordinates = "InputGridCoordinates"; // double[3]: input polycube's position on the grid
constexpr const char* SurfacePointId = "SurfacePointId";       // int: the corner's point in the dense surface
constexpr const char* PointKind = "PointKind";                 // int: 0 corner, 1 dummy vertex, 2 plane guard end (DummyEdges)
// Cell data (lines: polycube edges; polygons: face loops)
constexpr const char* ElementType = "ElementType";             // int: see ElementTypes below
constexpr const char* EdgeAxis = "EdgeAxis";                   // int: 0 x, 1 y, 2 z for edges, -1 otherwise
constexpr const char* EdgeFaces = "EdgeFaces";                 // int[2]: the two faces of an edge, -1 otherwise
constexpr const char* EdgeConvex = "EdgeConvex";               // int: 1 convex, 0 concave, -1 not an edge
constexpr const char* FaceId = "FaceId";                       // int: the face of a loop (also on the surface)
constexpr const char* FaceLabel = "FaceLabel";                 // int: 0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z
constexpr const char* LoopRole = "LoopRole";                   // int: 0 outer loop, 1 hole, -1 not a loop
constexpr const char* PairState = "PairState";                 // int: 0 attract, 1 already aligned, 2 not chosen,
                                                               //      3 dropped: edge, 4 dropped: shared neighbour,
                                                               //      5 dropped: external; -1 not a pair
constexpr const char* PairAxis = "PairAxis";                   // int: axis of the smallest non-zero delta, -1 none
constexpr const char* PairDelta = "PairDelta";                 // double: |delta| on PairAxis (grid units)
constexpr const char* PairAlignedAxes = "PairAlignedAxes";     // int: bit k set when the pair is level on axis k
constexpr const char* DummyAxis = "DummyAxis";                 // int: axis of a dummy edge, -1 otherwise
constexpr const char* DummySign = "DummySign";                 // int: +1/-1 direction from its corner
constexpr const char* DummyFace = "DummyFace";                 // int: the face its dummy vertex lies on
constexpr const char* DummyOnEdge = "DummyOnEdge";             // int: the edge it lies on (face boundary), or -1
constexpr const char* DummySourceEdge = "DummySourceEdge";     // int: the polycube edge that was extended
constexpr const char* GuardAxis = "GuardAxis";                 // int: the axis of a plane guard, -1 otherwise
constexpr const char* GuardFaces = "GuardFaces";               // int[2]: the two faces it keeps apart (lower first)
constexpr const char* ThesisColor = "ThesisColor";             // uchar[3]: the thesis's colours: pairs x red,
                                                               //   y blue, z green, aligned/ignored orange;
                                                               //   dummy edges black; edges grey
// Field data
constexpr const char* GridOrigin = "GridOrigin";               // double[3]: world = origin + spacing * grid
constexpr const char* GridSpacing = "GridSpacing";             // double: world units per grid cell
constexpr const char* Genus = "Genus";                         // int
constexpr const char* FaceCoordinates = "FaceCoordinates";     // double per face: its plane (world units)
constexpr const char* FaceLabels = "FaceLabels";               // int per face
constexpr const char* MaxSnapDistance = "MaxSnapDistance";     // double: largest corner move onto its planes
constexpr const char* SmallestPlaneGap = "SmallestPlaneGap";   // double: the closest two planes' distance, cells
constexpr const char* GridResolutionUsed = "GridResolutionUsed"; // int: GridResolution after HoldPlanesApart (0:
                                                               //   GridSpacing given)
constexpr const char* Warnings = "Warnings";                   // string per warning of the filter
constexpr const char* NumberOfPairs = "NumberOfPairs";         // int: Voronoi adjacencies kept (all states)
constexpr const char* AttractPairs = "AttractPairs";           // int[3]: pairs attracting on x, y, z
constexpr const char* AlignedPairs = "AlignedPairs";           // int: pairs level on some axis (A')
constexpr const char* ZeroAreaDuals = "ZeroAreaDuals";         // int: Delaunay edges dropped (zero-area face)
constexpr const char* NumberOfDummies = "NumberOfDummies";     // int
constexpr const char* NumberOfGuards = "NumberOfGuards";       // int: plane guards (DummyEdges)
constexpr const char* CandidateMode = "CandidateMode";         // int: 0 Voronoi, 1 PlaneOrder (VoronoiAdjacency)

// ---- results table (field data of vtkAlignmentSolve's outputs) ----
constexpr const char* StepName = "StepName";                   // string per step: 1, 2, ..., f (final), q (quantization only)
constexpr const char* StepAlpha = "StepAlpha";                 // double per step
constexpr const char* StepBeta = "StepBeta";                   // double per step
constexpr const char* StepAttempts = "StepAttempts";           // int per step: attracting pairs tried
constexpr const char* StepAlignments = "StepAlignments";       // int per step: attempts that became aligned
constexpr const char* StepDroppedAttempts = "StepDroppedAttempts";// int per step: attempts dropped to make it feasible
constexpr const char* StepObjective = "StepObjective";         // double per step
constexpr const char* StepBound = "StepBound";                 // double per step: the solver's lower bound
constexpr const char* StepGap = "StepGap";                     // double per step: relative gap (0 when proven)
constexpr const char* StepStatus = "StepStatus";               // string per step ("... (not proven)")
constexpr const char* StepNodes = "StepNodes";                 // int per step: branch-and-bound nodes (all its solves)
constexpr const char* StepSeconds = "StepSeconds";             // double per step: solver time (all its solves)
constexpr const char* StepWallSeconds = "StepWallSeconds";     // double per step: wall-clock time (checks side by side)
constexpr const char* StepSolves = "StepSolves";               // int per step: solver runs (re-solves after guarding, feasibility checks)
constexpr const char* StepPatches = "StepPatches";             // int per step: layout patches of its result (-1: none)
constexpr const char* StepHausdorff = "StepHausdorff";         // double per step: its distance from the input (world; -1: none)
constexpr const char* StepDistance = "StepDistance";           // double per step: sum of squared corner moves from the input
constexpr const char* StepAccepted = "StepAccepted";           // int per step: 1 when it passed validation
constexpr const char* StepValidation = "StepValidation";       // string per step: the failed check
constexpr const char* TotalAlignments = "TotalAlignments";     // double: alignments over all steps
constexpr const char* TotalSeconds = "TotalSeconds";           // double
constexpr const char* Valid = "Valid";                         // double: 1 when the output passed validation
constexpr const char* KeptAlignments = "KeptAlignments";       // double: alignments kept in the output
constexpr const char* InputPatches = "InputPatches";           // double: the input layout's patches
constexpr const char* QuantizedPatches = "QuantizedPatches";   // double: the quantization-only result's
constexpr const char* OptimizedPatches = "OptimizedPatches";   // double: the alignment steps' result's
constexpr const char* OutputPatches = "OutputPatches";         // double: the output's
constexpr const char* OutputIsQuantized = "OutputIsQuantized"; // int: 1 when KeepFewerPatches chose the quantized polycube
constexpr const char* Method = "Method";                       // int: 0 Thesis, 1 PlaneMerge
constexpr const char* HausdorffDistance = "HausdorffDistance"; // double: the output's symmetric Hausdorff distance from the input (world)
constexpr const char* HausdorffDistanceBound = "HausdorffDistanceBound"; // double: an upper bound of it (PolycubeDistance)
constexpr const char* HausdorffDistancePercent = "HausdorffDistancePercent"; // double: the same in % of the input's diagonal
constexpr const char* MaxDistance = "MaxDistance";             // double: the distance PlaneMerge was allowed (world; -1: none, Thesis)

// ---- dense surface (port 1 of PolycubeExtract) ----
constexpr const char* FaceColor = "FaceColor";                 // int: greedy colour, adjacent faces differ
constexpr const char* InputCellId = "InputCellId";             // int: the input cell a surface cell came from
constexpr const char* InputPointId = "InputPointId";           // int: the input point a surface point came from
constexpr const char* InputNumberOfPoints = "InputNumberOfPoints"; // int (field): the input surface's points
constexpr const char* InputNumberOfCells = "InputNumberOfCells"; // int (field): the input surface's polygons

// ---- quad mesh and layout (vtkQuadGrid) ----
constexpr const char* PatchId = "PatchId";                     // int per quad: its layout patch
constexpr const char* PatchColor = "PatchColor";               // int per quad: greedy colour, neighbours differ
constexpr const char* Valence = "Valence";                     // int per point: incident edges; per singular edge
                                                               //   of vtkHexGrid (port 1): hexahedra around it
constexpr const char* Singular = "Singular";                   // int per point: 1 when valence != 4
constexpr const char* SeparatrixId = "SeparatrixId";           // int per separatrix polyline (port 1)
constexpr const char* NumberOfPatches = "NumberOfPatches";     // int (field): the thesis's "# quad"
constexpr const char* NumberOfSingularVertices = "NumberOfSingularVertices"; // int (field)
constexpr const char* NumberOfSeparatrices = "NumberOfSeparatrices"; // int (field)
constexpr const char* NumberOfQuads = "NumberOfQuads";         // int (field)
constexpr const char* NonRectangularPatches = "NonRectangularPatches"; // int (field): 0 for a valid layout
constexpr const char* InputPolycubePoint = "InputPolycubePoint"; // double[3] per point: its place on the input
                                                               //   polycube (world; LayoutTransfer's start)
constexpr const char* InputMapUnlocated = "InputMapUnlocated"; // int (field): points in no triangle of their face
                                                               //   on the way to the input polycube (nearest used)

// ---- the layout on the model (vtkLayoutTransfer) ----
constexpr const char* ModelUnlocatedPoints = "ModelUnlocatedPoints"; // int (field): points in no triangle of the
                                                               //   polycube surface (nearest used)
constexpr const char* ModelLocationDistance = "ModelLocationDistance"; // double (field): their largest distance

// ---- hex mesh and its blocks (vtkHexGrid) ----
constexpr const char* BlockId = "BlockId";                     // int per hexahedron (port 0) and per block (port 2)
constexpr const char* BlockColor = "BlockColor";               // int: greedy colour, blocks sharing a face differ
constexpr const char* BlockCells = "BlockCells";               // int per block (port 2): its hexahedra
constexpr const char* NumberOfBlocks = "NumberOfBlocks";       // int (field): the hex base complex's blocks
constexpr const char* NumberOfHexahedra = "NumberOfHexahedra"; // int (field)
constexpr const char* NumberOfSingularEdges = "NumberOfSingularEdges"; // int (field): hex-mesh edges
constexpr const char* NumberOfSheets = "NumberOfSheets";       // int (field): separating sheets
constexpr const char* HexLatticeCells = "HexLatticeCells";     // double (field): cells of the hex lattice
constexpr const char* HexLatticeSkipped = "HexLatticeSkipped"; // int (field): 1 when SkipLargeLattices skipped it
constexpr const char* SurfaceFaceId = "SurfaceFaceId";         // int per point (port 0): the polycube face of a
                                                               //   boundary point's first quad, -1 inside

// ---- the hex mesh on the model (vtkHexTransfer) ----
constexpr const char* ScaledJacobian = "ScaledJacobian";       // double per hexahedron (Verdict's HexScaledJacobian)
constexpr const char* PaddingLayer = "PaddingLayer";           // int per hexahedron: 1 in the padding layer
constexpr const char* MinScaledJacobian = "MinScaledJacobian"; // double (field)
constexpr const char* MeanScaledJacobian = "MeanScaledJacobian"; // double (field)
constexpr const char* InvertedHexahedra = "InvertedHexahedra"; // int (field): scaled Jacobian <= 0 (0 in every result)
constexpr const char* HarmonicMinScaledJacobian = "HarmonicMinScaledJacobian"; // double (field): before untangling
constexpr const char* HarmonicMeanScaledJacobian = "HarmonicMeanScaledJacobian"; // double (field)
constexpr const char* HarmonicInvertedHexahedra = "HarmonicInvertedHexahedra"; // int (field)
constexpr const char* UntangledMinScaledJacobian = "UntangledMinScaledJacobian"; // double (field): before the worst are reshaped
constexpr const char* UntangledMeanScaledJacobian = "UntangledMeanScaledJacobian"; // double (field)
constexpr const char* ReshapedMinScaledJacobian = "ReshapedMinScaledJacobian"; // double (field): before the worst are improved
constexpr const char* ReshapedMeanScaledJacobian = "ReshapedMeanScaledJacobian"; // double (field)
constexpr const char* ImprovedMinScaledJacobian = "ImprovedMinScaledJacobian"; // double (field): before the mean is raised
constexpr const char* ImprovedMeanScaledJacobian = "ImprovedMeanScaledJacobian"; // double (field)
constexpr const char* PaddingHexahedra = "PaddingHexahedra";   // int (field)
constexpr const char* SlidingPoints = "SlidingPoints";         // int (field): boundary points that slid (not at feature corners)
constexpr const char* UntangleRounds = "UntangleRounds";       // int (field): foldover-free rounds run
constexpr const char* RelaxRounds = "RelaxRounds";             // int (field): rounds evening out the boundary quads
constexpr const char* RelaxLeastCornerBefore = "RelaxLeastCornerBefore"; // double (field): their smallest corner det J
constexpr const char* RelaxLeastCornerAfter = "RelaxLeastCornerAfter";   // double (field): the same after
constexpr const char* ReshapePasses = "ReshapePasses";         // int (field): passes reshaping around the worst kept
constexpr const char* ImproveSweeps = "ImproveSweeps";         // int (field): sweeps improving the worst hexahedra
constexpr const char* ImproveMoves = "ImproveMoves";           // int (field): their points' moves kept
constexpr const char* SmoothSweeps = "SmoothSweeps";           // int (field): sweeps raising the mean
constexpr const char* SmoothMoves = "SmoothMoves";             // int (field): their moves kept
constexpr const char* ModelVolume = "ModelVolume";             // double (field): the model's enclosed volume
constexpr const char* HexMeshVolume = "HexMeshVolume";         // double (field): the hex mesh's

// ---- the polycube map of an ordinary mesh (vtkPolycubeMap, both outputs) ----
constexpr const char* ChartLabel = "ChartLabel";               // int per triangle: 0..5 for +X, -X, +Y, -Y, +Z, -Z
constexpr const char* ChartId = "ChartId";                     // int per triangle: its chart
constexpr const char* NumberOfCharts = "NumberOfCharts";       // int (field)
constexpr const char* NumberOfCorners = "NumberOfCorners";     // int (field): vertices where three charts meet
constexpr const char* NumberOfRepairs = "NumberOfRepairs";     // int (field)
constexpr const char* MapRepairs = "MapRepairs";               // string (field): one sentence per repair
constexpr const char* FlippedTriangles = "FlippedTriangles";   // int (field): 0 in every result
constexpr const char* SplitEdges = "SplitEdges";               // int (field): edges split (points added)
constexpr const char* MapGuided = "MapGuided";                 // int (field): 1 when deformed from the label flow's guide
constexpr const char* LabelFlowIterations = "LabelFlowIterations"; // int (field): the label flow's (0: not run)
constexpr const char* MapCompactness = "MapCompactness";       // double (field): the Compactness whose labeling mapped
constexpr const char* InputWasPolycube = "InputWasPolycube";   // int (field): 1 when passed through (PassPolycubes)
constexpr const char* AreaDistortionMean = "AreaDistortionMean"; // double (field): area-weighted, >= 1
constexpr const char* AreaDistortionMax = "AreaDistortionMax";   // double (field)
constexpr const char* AngleDistortionMean = "AngleDistortionMean"; // double (field): s1 / s2, >= 1
constexpr const char* AngleDistortionMax = "AngleDistortionMax";   // double (field)

// ---- VoxelPolycube field data ----
constexpr const char* VoxelGridSize = "VoxelGridSize";         // int[3]
constexpr const char* SolidVoxels = "SolidVoxels";             // int
constexpr const char* RepairVoxels = "RepairVoxels";           // int: voxels added to make it manifold
constexpr const char* JitterPlanes = "JitterPlanes";           // int: planes given an independent offset
constexpr const char* MeshGenus = "MeshGenus";                 // int: the input mesh's genus (-1: not one closed piece)
constexpr const char* VoxelPolycubeGenus = "VoxelPolycubeGenus"; // int: the voxel polycube's (a warning when they differ)

// ---- BoxUnionSource field data ----
constexpr const char* RandomSeed = "RandomSeed";               // int: the seed that made the union (and Genus)
}

namespace PolycubeElementTypes
{
constexpr int Edge = 1;      // a polycube edge (line between two corners)
constexpr int FaceLoop = 2;  // a boundary loop of a polycube face (polygon of corners)
constexpr int Pair = 3;      // a Voronoi adjacency (candidate alignment) between two corners
constexpr int DummyEdge = 4; // from a corner to its dummy vertex
constexpr int PlaneGuard = 5; // between two faces of one axis that face each other (keeps their planes apart)
}

#endif
