<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="AlignmentSolve" class="vtkAlignmentSolve" label="Alignment Solve">
      <Documentation
        long_help="Aligns the polycube's planes for a coarser layout, keeping it valid: plane merging within a distance (default), or the thesis's integer QP steps."
        short_help="Polycube plane alignment (plane merging or the thesis's integer QP).">
        Method PlaneMerge (default): the coarsest layout found within MaxDistance of the input (symmetric
        Hausdorff distance), by merging neighbouring face planes where no plane guard keeps them apart.
        Method Thesis: the thesis's algorithm 5.1, optimisation steps on the grid (E_shape weighted by Alpha
        against the input polycube, E_align weighted by Beta, the constraints of chapter 4) until no new
        alignment, then the final step (Alpha 1, Beta 0). Every result is validated (re-extraction, TetGen).
        Output 0: the optimised structure; 1: its surface; 2: the quantization-only structure (Thesis); 3: the
        results table (one row per trial or step; open it in a spreadsheet view). Progress shows per stage.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A polycube structure (PolycubeExtract, VoronoiAdjacency or DummyEdges output).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Thesis"/>
          <Entry value="1" text="PlaneMerge"/>
        </EnumerationDomain>
        <Documentation>PlaneMerge: the coarsest layout found within MaxDistance of the input (neighbouring planes merged
          where no plane guard keeps them apart; use VoronoiAdjacency's PlaneOrder candidates). Thesis: the thesis's
          algorithm 5.1, the integer QP steps on the grid (use VoronoiAdjacency's Voronoi candidates).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MethodCandidateMode" command="GetMethodCandidateMode" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>The VoronoiAdjacency CandidateMode the Method takes its candidates from (0 Voronoi for
          Thesis, 1 PlaneOrder for PlaneMerge): the chain and the macro set VoronoiAdjacency from it.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaxDistance" command="SetMaxDistance" number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>PlaneMerge: how far the surface may move (symmetric Hausdorff distance to the input), in
          MaxDistanceUnit. 0: the input's own layout.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxDistanceUnit" command="SetMaxDistanceUnit" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="World"/>
          <Entry value="1" text="PercentOfDiagonal"/>
        </EnumerationDomain>
        <Documentation>MaxDistance in world units, or in % of the input's bounding-box diagonal.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Alpha" command="SetAlpha" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="1e6"/>
        <Documentation>Weight of E_shape in the alignment steps (thesis: 0.1).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Beta" command="SetBeta" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1e6"/>
        <Documentation>Weight of E_align in the alignment steps (thesis: 1).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxIterations" command="SetMaxIterations" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Alignment steps at most.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Iterations" command="SetIterations" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>When above 0, run exactly this many steps (to look at each step).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RunFinalStep" command="SetRunFinalStep" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Run the final optimisation (Alpha 1, Beta 0) after the steps.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="QuantizationReference" command="SetQuantizationReference" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Also solve the quantization-only model (output 2).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="KeepFewerPatches" command="SetKeepFewerPatches" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>When quantization alone gives fewer layout patches than the alignment steps, output the
          quantized polycube (field OutputIsQuantized; needs QuantizationReference).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ValidateWithTetGen" command="SetValidateWithTetGen" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Check every result's volume with TetGen.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SolverNodeLimit" command="SetSolverNodeLimit" number_of_elements="1"
                         default_values="1000000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000000000"/>
        <Documentation>Branch-and-bound nodes per solve (reached: best solution, reported not proven).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SolverTimeLimit" command="SetSolverTimeLimit" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Seconds per solve (Thesis) or for the whole search (PlaneMerge, which keeps the best found);
          0 for no limit.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="ModelFileName" command="SetModelFileName" number_of_elements="1"
                            default_values="" panel_visibility="advanced">
        <Documentation>When set, each step's model is written as an LP file: prefix + step1.lp, ..., final.lp, quantized.lp, with the solver's start as prefix + step1.start, ... (polycube-solve --start).</Documentation>
      </StringVectorProperty>
      <OutputPort name="Optimized Structure" index="0"/>
      <OutputPort name="Optimized Surface" index="1"/>
      <OutputPort name="Quantized Structure" index="2"/>
      <OutputPort name="Results Table" index="3"/>
      <Hints>
        <ShowInMenu category="Polycube Layout"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
