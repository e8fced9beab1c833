// The alignment optimisation: expected alignments on hand-made cases, the face-plane rows, an infeasible
// step resolved, and validity, real alignments, kept input alignments and distances on every Data model.
#include "Alignment/AlignmentModel.h"
#include "Alignment/AlignmentOptimizer.h"
#include "Common/Error.h"
#include "Polycube/GridMapping.h"
#include "Polycube/PolycubeExtraction.h"
#include "Polycube/VoxelPolycube.h"
#include "Alignment/PolycubeValidation.h"
#include "Candidates/CandidatePairs.h"
#include "Candidates/DummyEdges.h"
#include "Layout/BaseComplex.h"
#include "Layout/QuadLayout.h"
#include "Layout/QuadMesh.h"
#include "Mesh/SurfaceIO.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace polycube;

namespace
{

Polycube OnGrid(const std::string& name, double spacing, int resolution)
{
  return polycube::testing::DataPolycubeOnGrid(name, spacing, resolution);
}

int Patches(const Polycube& pc)
{
  return static_cast<int>(LayoutPatches(pc));
}

const StepReport* Step(const AlignmentResult& r, const std::string& name)
{
  for (const auto& s : r.steps)
    if (s.step == name)
      return &s;
  return nullptr;
}

} // namespace

TEST(Alignment, TowerStepsAlign)
{
  const Polycube pc = OnGrid("tower_misaligned.obj", 0.2, 0);
  const AlignmentResult r = OptimizeAlignment(pc, nullptr, nullptr, AlignmentOptions());
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.totalAlignments, 2); // the two caps' step corners, on z
  EXPECT_EQ(Patches(pc), 24);
  EXPECT_EQ(Patches(r.polycube), 18); // worked out by hand in TestQuadLayout
  ASSERT_NE(Step(r, "1"), nullptr);
  EXPECT_EQ(Step(r, "1")->alignments, 2);
  EXPECT_TRUE(Step(r, "1")->proven);
  ASSERT_NE(Step(r, "f"), nullptr);
  EXPECT_TRUE(Step(r, "f")->accepted);
}

TEST(Alignment, AFaceWithAHoleStaysOnItsFace)
{
  // Pull the hole's corners (the small block's feet, on the large block's top face) up by 0.9 cells: without
  // the face-plane rows nothing ties the hole loop to its face, and it drifts off.
  const Polycube pc = OnGrid("two_block_tower.obj", 1.0, 0);
  std::vector<Vec3> target;
  for (const auto& c : pc.corners)
    target.push_back(c.position);
  int feet = 0;
  for (size_t i = 0; i < pc.corners.size(); ++i)
    if (pc.corners[i].type == CornerType::OneConvexTwoConcave)
    {
      target[i][2] += 0.9;
      ++feet;
    }
  ASSERT_EQ(feet, 4);
  const std::vector<CandidatePair> pairs;
  const std::vector<DummyVertex> dummies;
  const std::vector<KeptAlignment> kept;
  for (bool rows : { false, true })
  {
    AlignmentModelInput in;
    in.current = &pc;
    in.target = &target;
    in.alpha = 1.0;
    in.beta = 0.0;
    in.pairs = &pairs;
    in.dummies = &dummies;
    in.kept = &kept;
    in.facePlaneRows = rows;
    const AlignmentModel m = BuildAlignmentModel(in);
    const qp::Result r = qp::Solve(m.model);
    ASSERT_EQ(r.status, qp::Status::Optimal);
    Polycube out = pc;
    for (size_t i = 0; i < out.corners.size(); ++i)
      for (int k = 0; k < 3; ++k)
        out.corners[i].position[k] = static_cast<double>(r.x[m.cornerVariable[i][k]]);
    const ValidationResult v = ValidatePolycube(out, pc);
    EXPECT_EQ(v.valid, rows) << (rows ? "with" : "without") << " face-plane rows: " << v.failedCheck;
  }
}

// TetGen tetrahedralizes a result as given (PolycubeValidation.cpp): a result that passes through itself
// must be stopped before, by the exact test of the re-extraction. A C of voxels whose top arm (further back
// in y than the bottom one, overlapping it in y) ends in a hook; lowered, the hook's tip crosses the bottom
// arm, and every corner, edge and face stays (no face turns over or crosses itself).
TEST(Alignment, AResultThatPassesThroughItselfIsRejectedBeforeTetGen)
{
  VoxelGrid grid;
  for (int axis = 0; axis < 3; ++axis)
    for (int i = 0; i <= (axis == 0 ? 8 : axis == 1 ? 4 : 6); ++i)
      grid.lines[axis].push_back(i);
  grid.filled.assign(static_cast<size_t>(8 * 4 * 6), 0);
  auto fill = [&](int x0, int x1, int y0, int y1, int z0, int z1) {
    for (int i = x0; i < x1; ++i)
      for (int j = y0; j < y1; ++j)
        for (int k = z0; k < z1; ++k)
          grid.filled[grid.Index(i, j, k)] = 1;
  };
  fill(0, 8, 0, 3, 0, 2); // bottom arm
  fill(0, 2, 0, 4, 0, 6); // spine
  fill(0, 8, 2, 4, 4, 6); // top arm
  fill(6, 8, 2, 4, 3, 4); // the hook's tip, one cell above the bottom arm
  const Polycube hook = ExtractPolycube(VoxelBoundary(grid, true), ExtractionOptions()).polycube;
  ASSERT_TRUE(ValidatePolycube(hook, hook).valid) << ValidatePolycube(hook, hook).failedCheck;
  Polycube lowered = hook;
  for (auto& c : lowered.corners)
    if (c.position[2] == 3.0)
      c.position[2] = 1.0; // the tip now reaches into the bottom arm
  const ValidationResult v = ValidatePolycube(lowered, hook);
  EXPECT_FALSE(v.valid) << "the lowered hook was accepted";
  EXPECT_EQ(v.failedCheck.find("TetGen"), std::string::npos) << v.failedCheck;
  EXPECT_NE(v.failedCheck.find("intersects itself"), std::string::npos) << v.failedCheck;
}

TEST(Alignment, InfeasibleStepIsResolvedByDroppingAttempts)
{
  // On an 8-cell grid the fandisk's half-space rows contradict each other in step 1.
  const Polycube pc = OnGrid("fandisk_polycube.obj", 0.0, 8);
  const AlignmentResult r = OptimizeAlignment(pc, nullptr, nullptr, AlignmentOptions());
  ASSERT_NE(Step(r, "1"), nullptr);
  EXPECT_GT(Step(r, "1")->droppedAttempts, 0);
  EXPECT_GE(Step(r, "1")->solves, 3); // the step's model, feasibility checks, the model without the dropped
  EXPECT_TRUE(Step(r, "1")->accepted);
  EXPECT_TRUE(r.valid);
  EXPECT_TRUE(ValidatePolycube(r.polycube, pc).valid);
}

TEST(Alignment, TheStartRoundsOffGridPlanesInOrder)
{
  // A step of 0.2 cells (z = 2.2 to 2.4 at x = 1.4): plain rounding puts both planes on z = 2 (an edge of
  // length 0, not a solution); rounding in order keeps them apart, so the solver starts from a solution.
  const Polycube pc = polycube::testing::PolycubeOnGrid(
    polycube::testing::PrismFromProfile({ { 0, 0 }, { 0, 2.2 }, { 1.4, 2.2 }, { 1.4, 2.4 }, { 3.1, 2.4 }, { 3.1, 0 } }, 1.7),
    1.0);
  const std::vector<std::array<long long, 3>> rounded = RoundInOrder(pc);
  for (size_t c = 0; c < pc.corners.size(); ++c)
  {
    const Vec3& p = pc.corners[c].position;
    EXPECT_EQ(rounded[c][0], p[0] == 0 ? 0 : p[0] < 2 ? 1 : 3);
    EXPECT_EQ(rounded[c][1], p[1] == 0 ? 0 : 2);
    EXPECT_EQ(rounded[c][2], p[2] == 0 ? 0 : p[2] < 2.3 ? 2 : 3);
  }
  std::vector<Vec3> target;
  for (const auto& c : pc.corners)
    target.push_back(c.position);
  const std::vector<CandidatePair> noPairs;
  const std::vector<DummyVertex> dummies = ComputeDummies(pc);
  AlignmentModelInput in;
  in.current = &pc;
  in.target = &target;
  in.pairs = &noPairs;
  in.dummies = &dummies;
  const AlignmentModel m = BuildAlignmentModel(in);
  ASSERT_EQ(m.starts.size(), 2u);
  const std::vector<long long>& plain = m.starts[0]; // the nearest integers
  EXPECT_EQ(m.model.FirstViolation(plain).rfind("length_e", 0), 0u) << m.model.FirstViolation(plain);
  EXPECT_EQ(m.model.FirstViolation(m.starts[1]), "");
  ASSERT_EQ(m.Start(), &m.starts[1]);
  qp::Options firstNode;
  firstNode.maxNodes = 1;
  EXPECT_TRUE(qp::Solve(m.model, firstNode, m.Start()).startUsed);
}

TEST(Alignment, BadParameters)
{
  const Polycube pc = OnGrid("cube.obj", 0.25, 0);
  AlignmentOptions o;
  o.alpha = -1;
  EXPECT_THROW(OptimizeAlignment(pc, nullptr, nullptr, o), InputError);
  o = AlignmentOptions();
  o.maxIterations = 0;
  EXPECT_THROW(OptimizeAlignment(pc, nullptr, nullptr, o), InputError);
  o = AlignmentOptions();
  o.beta = std::nan("");
  EXPECT_THROW(OptimizeAlignment(pc, nullptr, nullptr, o), InputError);
}

class DataAlignment : public ::testing::TestWithParam<const char*>
{
};

TEST_P(DataAlignment, ValidRealKeptAndNoFartherThanStepOne)
{
  const Polycube pc = OnGrid(GetParam(), 0.0, 32);
  const std::vector<CandidatePair> inputPairs = ComputeVoronoiPairs(pc).pairs;
  const AlignmentResult r = OptimizeAlignment(pc, &inputPairs, nullptr, AlignmentOptions());
  ASSERT_TRUE(r.valid);
  EXPECT_TRUE(ValidatePolycube(r.polycube, pc).valid);
  for (const auto& c : r.polycube.corners)
    for (double v : c.position)
      EXPECT_EQ(v, std::round(v));
  // Every alignment counted or kept is real.
  for (const auto& k : r.kept)
    EXPECT_EQ(r.polycube.corners[k.a].position[k.axis], r.polycube.corners[k.b].position[k.axis]);
  int counted = 0;
  for (const auto& s : r.steps)
    if (s.step != "f" && s.step != "q")
      counted += s.alignments;
  EXPECT_EQ(counted, r.totalAlignments);
  // No alignment present in the input is lost.
  for (const auto& p : inputPairs)
    if (p.state == PairState::Attract || p.state == PairState::Aligned || p.state == PairState::NotChosen)
      for (int k = 0; k < 3; ++k)
        if ((p.alignedAxes >> k) & 1)
          EXPECT_EQ(r.polycube.corners[p.a].position[k], r.polycube.corners[p.b].position[k]);
  // The final step brings the shape back at least as close as step 1 left it.
  const StepReport* first = Step(r, "1");
  const StepReport* final = Step(r, "f");
  ASSERT_TRUE(first && final);
  EXPECT_TRUE(final->accepted) << final->validation;
  EXPECT_LE(final->distance, first->distance + 1e-9);
  // The layout count agrees with the patches of the unit-grid quad mesh (QuadGrid's labelling).
  EXPECT_EQ(Patches(r.polycube), ComputeQuadLayout(BuildQuadMesh(r.polycube, GridMode::UnitGrid)).numberOfPatches);
  // Every solve proven; every step's report counts its solves.
  for (const auto& s : r.steps)
  {
    EXPECT_TRUE(s.proven) << GetParam() << " step " << s.step << ": " << s.status;
    EXPECT_GE(s.solves, 1) << GetParam() << " step " << s.step;
  }
  // A step on the result (on the grid): the result itself, the model's start, satisfies every row of it, so a
  // solve stopped at its first node still has a solution.
  AlignmentModelInput in;
  std::vector<Vec3> target;
  for (const auto& c : pc.corners)
    target.push_back(c.position);
  const std::vector<CandidatePair> pairs = ComputeVoronoiPairs(r.polycube).pairs;
  const std::vector<DummyVertex> dummies = ComputeDummies(r.polycube);
  in.current = &r.polycube;
  in.target = &target;
  in.alpha = 0.1;
  in.beta = 1.0;
  in.pairs = &pairs;
  in.dummies = &dummies;
  in.kept = &r.kept;
  const AlignmentModel m = BuildAlignmentModel(in);
  ASSERT_NE(m.Start(), nullptr) << GetParam();
  const std::vector<long long>& start = *m.Start();
  EXPECT_EQ(m.model.FirstViolation(start), "") << GetParam();
  qp::Options firstNode;
  firstNode.maxNodes = 1;
  const qp::Result solved = qp::Solve(m.model, firstNode, &start);
  EXPECT_TRUE(solved.startUsed) << GetParam();
  EXPECT_TRUE(solved.hasSolution) << GetParam();
  EXPECT_LE(solved.objective, m.model.Objective(start) + 1e-9) << GetParam();
}

// Under the sanitizers every step runs about 30 times slower: the bunny (336 corners, 20 s here, 790 s there)
// is aligned by the main suite only; every other Data model runs in both configurations.
INSTANTIATE_TEST_SUITE_P(Data, DataAlignment,
  ::testing::Values("cube.obj", "l_prism.obj", "t_prism.obj", "u_prism.obj", "stairs.obj", "tower_misaligned.obj",
    "two_block_tower.obj", "ring.obj", "fandisk_polycube.obj", "eight_polycube.obj", "handle_polycube.obj",
    "bear_polycube.obj", "man_polycube.obj", "double_torus_polycube.obj",
#ifndef POLYCUBE_SANITIZED_BUILD
    "bunny_polycube.obj",
#endif
    "skyline_polycube.obj"),
  [](const ::testing::TestParamInfo<const char*>& info) {
    std::string name = info.param;
    return name.substr(0, name.find('.'));
  });

TEST(Alignment, AStepThatAlignsNothingNeverMakesTheLayoutWorse)
{
  // The skyline's corners are on the grid already and step 1 aligns nothing: the result must be the
  // quantized polycube's layout, not the step-1 polycube's (which had 360 patches; README, "Decisions").
  const Polycube pc = OnGrid("skyline_polycube.obj", 0.0, 32);
  AlignmentOptions o;
  o.quantizedReference = true;
  const AlignmentResult r = OptimizeAlignment(pc, nullptr, nullptr, o);
  ASSERT_TRUE(r.valid);
  ASSERT_TRUE(r.hasQuantized);
  ASSERT_NE(Step(r, "1"), nullptr);
  EXPECT_EQ(Step(r, "1")->alignments, 0);
  EXPECT_GT(Step(r, "1")->distance, 0.0); // step 1 did move corners (part-way pulls)
  EXPECT_EQ(Patches(pc), 334);
  EXPECT_EQ(Patches(r.quantized), 334);
  EXPECT_EQ(Patches(r.polycube), 334);
  ASSERT_NE(Step(r, "f"), nullptr);
  EXPECT_EQ(Step(r, "f")->distance, 0.0); // back on the input exactly
}

TEST(Alignment, KeepFewerPatchesOutputsTheQuantizedPolycubeWhenItIsBetter)
{
  // handle at 4 cells: the alignment steps end with 312 patches, quantization alone with 308 (eight at 10
  // cells, 242 against 224, is the README's example; this one is quicker).
  const Polycube pc = OnGrid("handle_polycube.obj", 0.0, 4);
  AlignmentOptions o;
  const AlignmentResult kept = OptimizeAlignment(pc, nullptr, nullptr, o);
  ASSERT_TRUE(kept.valid && kept.hasQuantized);
  EXPECT_EQ(kept.optimizedPatches, 312);
  EXPECT_EQ(kept.quantizedPatches, 308);
  EXPECT_TRUE(kept.outputIsQuantized);
  EXPECT_EQ(Patches(kept.polycube), 308);
  EXPECT_TRUE(ValidatePolycube(kept.polycube, pc).valid);
  for (const auto& k : kept.kept) // the alignments reported kept are those of the output
    EXPECT_EQ(kept.polycube.corners[k.a].position[k.axis], kept.polycube.corners[k.b].position[k.axis]);

  o.keepFewerPatches = false;
  const AlignmentResult steps = OptimizeAlignment(pc, nullptr, nullptr, o);
  EXPECT_FALSE(steps.outputIsQuantized);
  EXPECT_EQ(Patches(steps.polycube), 312);
}
