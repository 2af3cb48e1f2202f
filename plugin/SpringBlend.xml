<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <!--
    SpringBlend plugin: the "Spring Blend" filter (vtkSpringBlendFilter) and the "Blend
    Distortion" analysis filter (vtkBlendDistortionFilter), both in the SpringBlend::Filters
    module. Property names are the C++ names, and every label is the name with spaces, so that
    Python (paraview.simple) sees the C++ names: SpringBlend(Source=..., Targets=[...], Alpha=...).
  -->
  <ProxyGroup name="sources">
    <SourceProxy name="SpringBlendOBJReader"
                 label="SpringBlend OBJ Reader"
                 class="vtkSpringBlendOBJReader">
      <Documentation short_help="Reads OBJ with its v list as the points, in file order.">
        Reads an OBJ surface with its v list as the points, in file order, and its faces as
        polygons (corners v, v/vt, v//vn or v/vt/vn; negative indices count back). VTK's own
        OBJ reader makes one point per distinct v/vt/vn corner, which breaks the vertex
        correspondence that blending needs.
      </Documentation>
      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            animateable="0">
        <FileListDomain name="files" />
        <Documentation>The OBJ file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="obj"
                       file_description="OBJ with vertex correspondence (SpringBlend)" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="SpringBlendOFFReader"
                 label="SpringBlend OFF Reader"
                 class="vtkSpringBlendOFFReader">
      <Documentation short_help="Reads OFF with its vertex list as the points, in file order.">
        Reads an OFF surface (Object File Format: OFF, COFF, NOFF headers; 0-based faces), the
        format of TOSCA and many research shape sets, with its vertex list as the points in
        file order and its faces as polygons.
      </Documentation>
      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            animateable="0">
        <FileListDomain name="files" />
        <Documentation>The OFF file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off"
                       file_description="OFF surface (SpringBlend)" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <!-- ================================================================== -->
    <SourceProxy name="SpringNetwork"
                 class="vtkSpringNetworkFilter"
                 label="Spring Network">
      <Documentation
        short_help="Build the mass-spring network of corresponding shapes once, to save, look at and blend."
        long_help="The first stage of a spring blend: the source is filled with tetrahedra (or given a shell), springs sit on the tet edges and across faces, and the interior is embedded in every target. Connect its output to Spring Blend's Source, or save it (.vtu) and read it back: it blends exactly as the shapes do, without building again.">
        The network as one unstructured grid: the tets, the springs (lines) and
        the surface triangles as cells, with cell data NetworkCell (0 tet, 1
        structure spring, 2 bending spring, 3 surface triangle), VolumeRatio1..
        (a tet's volume in each target over the source's: below 0 it is
        inverted), RestLengthRatio1.. (a spring's length in each target over the
        source's), InvertingShapes and Stiffness; point data Shape1.. (every
        point in each target); field data with the build's properties.
        Threshold NetworkCell to see the tets or the springs alone. TetGen is
        AGPL-3.0 licensed.
      </Documentation>

      <InputProperty name="Source"
                     command="SetInputConnection"
                     port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The source shape, as Spring Blend's Source.</Documentation>
      </InputProperty>

      <InputProperty name="Targets"
                     command="AddInputConnection"
                     clean_command="RemoveAllTargets"
                     port_index="1"
                     multiple_input="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The target shape(s), in weight order, as Spring Blend's Targets.</Documentation>
      </InputProperty>

      <IntVectorProperty name="NetworkMode"
                         label="Network Mode"
                         command="SetNetworkMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto" />
          <Entry value="1" text="Volumetric" />
          <Entry value="2" text="Surface" />
          <Entry value="3" text="Shell" />
        </EnumerationDomain>
        <Documentation>Which network to build, as Spring Blend's Network Mode.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="StructureStiffness"
                            label="Structure Stiffness"
                            command="SetStructureStiffness"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="1e-12" />
        <Documentation>Stiffness of the structure springs, as Spring Blend's.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="BendingStiffness"
                            label="Bending Stiffness"
                            command="SetBendingStiffness"
                            number_of_elements="1"
                            default_values="0.1">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Stiffness of the bending springs, as Spring Blend's.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ShellThickness"
                            label="Shell Thickness"
                            command="SetShellThickness"
                            number_of_elements="1"
                            default_values="0.01" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0001" max="0.5" />
        <Documentation>Thickness of the shell behind an open surface, as Spring Blend's.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="TetGenRadiusEdgeRatio"
                            label="TetGen Radius Edge Ratio"
                            command="SetTetGenRadiusEdgeRatio"
                            number_of_elements="1"
                            default_values="1.414" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="10" />
        <Documentation>TetGen's radius-edge quality bound (-q), as Spring Blend's.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaxTetVolume"
                            label="Max Tet Volume"
                            command="SetMaxTetVolume"
                            number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Largest tet volume as a fraction of the enclosed volume (TetGen -a), as Spring Blend's.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Tolerance"
                            label="Tolerance"
                            command="SetTolerance"
                            number_of_elements="1"
                            default_values="1e-6" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-12" max="0.1" />
        <Documentation>The embedding's convergence tolerance, as Spring Blend's Tolerance.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="MaxIterations"
                         label="Max Iterations"
                         command="SetMaxIterations"
                         number_of_elements="1"
                         default_values="1000"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000" />
        <Documentation>The embedding's iterations at most per solve, as Spring Blend's.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="LinearSolver"
                         label="Linear Solver"
                         command="SetLinearSolver"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Cholesky" />
          <Entry value="1" text="Multigrid" />
          <Entry value="2" text="Automatic" />
        </EnumerationDomain>
        <Documentation>The embedding's linear algebra, as Spring Blend's Linear Solver.</Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="SpringBlend" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="SpringBlend"
                 class="vtkSpringBlendFilter"
                 label="Spring Blend">
      <Documentation
        short_help="Blend corresponding shapes as the equilibrium of a volumetric mass-spring network."
        long_help="Physically plausible blendshapes (Ma, Wang, Fyffe, Barbic, Chen, Debevec, SIGGRAPH Asia 2011): the source is filled with tetrahedra, springs on the tet edges and bending springs across faces get rest lengths interpolated between the shapes, and the blend is the network's static equilibrium. It keeps the volume where a linear blend collapses.">
        The source surface is tetrahedralized (TetGen, interior points added),
        structure springs sit on every tet edge and bending springs across every
        interior face and surface edge. The network is embedded in every target,
        the spring rest lengths are blended with the weights (1 - Alpha, Alpha for
        one target) and the output is the static equilibrium of the network,
        rigidly aligned to the linear blend. Output "Mesh" is the equilibrium tet
        mesh (points 0..n-1 are the source's points in order; point data Strain,
        Displacement, Contact, ContactForce; cell data VolumeError, Inverted),
        "Springs" the springs as lines (Strain, RestLength, Length, SpringType,
        Stiffness), and "Surface" the blended surface with exactly the source's
        cells, what an animator exports. Field data on Mesh and Surface: Alpha,
        Weights, Converged, Iterations, Factorizations, Residual, Energy,
        VolumeError, AreaError, TriangleAreaDistortionMean and Max,
        MaxPenetration, ContactPoints, SolveSeconds, SolveTimings, InvertedTets,
        ClampedRestLengths and the linear blend's errors for comparison
        (docs/method.md in the sources defines each). With "Use Time
        As Alpha" the filter offers time steps over [0, 1] and the animation plays
        the blend; with a Channels table (a CSV file of a frame column and one
        weight column per target) the time steps are the frames and each frame
        blends with its row's weights. TetGen is AGPL-3.0 licensed.
      </Documentation>

      <OutputPort index="0" name="Mesh" />
      <OutputPort index="1" name="Springs" />
      <OutputPort index="2" name="Surface" />

      <!-- Inputs ======================================================= -->
      <InputProperty name="Source"
                     command="SetInputConnection"
                     port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
          <DataType value="vtkUnstructuredGrid" />
        </DataTypeDomain>
        <Documentation>
          The source shape: one polygonal surface (triangles; quads and polygons
          are split as fans, points are never reordered). Its points and cells
          are the ones of every output. Or a spring network (Spring Network's
          output, or its .vtu file read back), which carries its shapes: then no
          Targets, and the network properties are the network's own.
        </Documentation>
      </InputProperty>

      <!-- vtkSIInputProperty calls clean_command without arguments, then
           AddInputConnection(1, connection) for each target: the clean command
           must clear port 1 only (vtkAlgorithm::RemoveAllInputs would also
           drop the Source). -->
      <InputProperty name="Targets"
                     command="AddInputConnection"
                     clean_command="RemoveAllTargets"
                     port_index="1"
                     multiple_input="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          The target shape(s), in weight order: surfaces with the source's number
          of points, in the same order, and the same cells. One target blends
          with Alpha; several need Weights (one per shape, source first).
        </Documentation>
      </InputProperty>

      <InputProperty name="InBetweens"
                     command="AddInputConnection"
                     clean_command="RemoveAllInBetweens"
                     port_index="3"
                     multiple_input="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          Optional in-between shapes (the source's points and cells): in-between i
          belongs to target In Between Targets[i] (counted from 1) at position In
          Between Positions[i] (0 &lt; p &lt; 1) of that target's weight. As the
          weight goes from 0 to 1 the rest lengths follow the piecewise-linear
          path source, in-betweens, target: at weight p the blend is the
          in-between's shape.
        </Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>

      <IntVectorProperty name="InBetweenTargets"
                         command="SetInBetweenTarget"
                         set_number_command="SetNumberOfInBetweenTargets"
                         repeat_command="1"
                         use_index="1"
                         number_of_elements_per_command="1"
                         number_of_elements="0">
        <Documentation>
          Per in-between input, the target (counted from 1) it belongs to.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="InBetweenPositions"
                            command="SetInBetweenPosition"
                            set_number_command="SetNumberOfInBetweenPositions"
                            repeat_command="1"
                            use_index="1"
                            number_of_elements_per_command="1"
                            number_of_elements="0">
        <Documentation>
          Per in-between input, its position 0 &lt; p &lt; 1 on its target's weight.
        </Documentation>
      </DoubleVectorProperty>

      <StringVectorProperty name="WeightMapArrayName"
                            command="SetWeightMapArrayName"
                            number_of_elements="1"
                            default_values="">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Targets" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          A painted weight map: the point array (0..1 per point) on the targets that
          scales each target's weight point by point; a target without it applies
          everywhere, the source takes what the targets leave. A spring takes the
          mean of its end points' scales, an interior point that of its nearest
          surface point. Empty: no maps.
        </Documentation>
      </StringVectorProperty>

      <InputProperty name="Obstacles"
                     command="AddInputConnection"
                     clean_command="RemoveAllObstacles"
                     port_index="2"
                     multiple_input="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          Optional closed obstacle surfaces. Obstacles push the blend and never
          pull it: no output surface point ends deeper inside an obstacle than
          Contact Tolerance x the bounding-box diagonal, and points that leave an
          obstacle are released. The push is a smooth one-sided penalty on the
          depth d of each surface point inside: cubic (kappa d^3 / 6s) up to a
          smoothing depth s of a quarter of the tolerance depth, quadratic beyond,
          with a stiffness kappa that grows tenfold until the tolerance holds.
        </Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>

      <!-- The table's frames become the time steps (RequestInformation reads
           them); null_on_empty disconnects port 4 when the input is cleared. -->
      <InputProperty name="Channels"
                     command="SetInputConnection"
                     port_index="4"
                     null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable" />
        </DataTypeDomain>
        <Documentation>
          Optional animation channels: a table (a CSV file read by the CSV
          Reader) with a "frame" column (increasing numbers) and one weight
          column per target, in the Targets' order; the source takes what the
          targets leave (1 - their sum). The filter then offers the frames as
          its time steps, and at each time blends with the weights of the last
          row whose frame is at most the time (the first row before the first
          frame), in place of Alpha, Weights and Use Time As Alpha. Each frame
          starts from the nearest blend solved before. A table without a frame
          column, with a weight column count other than the targets', a value
          that is not a number or no rows is an error naming the column and the
          row, and the outputs are empty.
        </Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>

      <!-- Blend ========================================================= -->
      <DoubleVectorProperty name="Alpha"
                            label="Alpha"
                            command="SetAlpha"
                            number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="-1" max="2" />
        <Documentation>
          Blend parameter for one target: the weights are (1 - Alpha, Alpha).
          Default 0.5. Values outside [0, 1] extrapolate (rest lengths stay
          positive). Ignored when Weights are given or a Channels table is
          connected, and replaced by the time when Use Time As Alpha is on.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="enabled_state"
                                   property="UseTimeAsAlpha"
                                   value="0" />
        </Hints>
      </DoubleVectorProperty>

      <!-- RemoveAllWeights(); SetNumberOfWeights(n); SetWeight(i, w_i) for
           i < n. Empty (the default) pushes RemoveAllWeights() and
           SetNumberOfWeights(0): Alpha is used. -->
      <DoubleVectorProperty name="Weights"
                            label="Weights"
                            command="SetWeight"
                            clean_command="RemoveAllWeights"
                            set_number_command="SetNumberOfWeights"
                            repeat_command="1"
                            use_index="1"
                            number_of_elements="0"
                            number_of_elements_per_command="1">
        <DoubleRangeDomain name="range" />
        <Documentation>
          One weight per shape, source first, then the targets in order; when
          given they override Alpha. They must sum to 1 (an error otherwise);
          negative weights extrapolate. Empty by default (use Alpha). A
          Channels table, when connected, gives the weights instead.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="StructureStiffness"
                            label="Structure Stiffness"
                            command="SetStructureStiffness"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range" min="1e-12" />
        <Documentation>
          Stiffness of the structure springs on the tet edges (on the surface
          edges for a surface network). Default 1, must be positive.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="BendingStiffness"
                            label="Bending Stiffness"
                            command="SetBendingStiffness"
                            number_of_elements="1"
                            default_values="0.1">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Stiffness of the bending springs across interior tet faces and surface
          edges. Default 0.1, at least 0 (0 drops them).
        </Documentation>
      </DoubleVectorProperty>

      <!-- Network ======================================================= -->
      <IntVectorProperty name="NetworkMode"
                         label="Network Mode"
                         command="SetNetworkMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto" />
          <Entry value="1" text="Volumetric" />
          <Entry value="2" text="Surface" />
          <Entry value="3" text="Shell" />
        </EnumerationDomain>
        <Documentation>
          Which network to build. Auto (default): volumetric for a closed
          manifold source, a shell of tets behind an open one (a face, a mask;
          see Shell Thickness), a surface network with a warning for anything
          else. Volumetric: an error on an open source. Surface: structure and
          bending springs on the surface only (floppy: every blend is solved
          from the cold start so that it does not depend on the history).
          Shell: the shell for any source.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ShellThickness"
                            label="Shell Thickness"
                            command="SetShellThickness"
                            number_of_elements="1"
                            default_values="0.01"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0001" max="0.5" />
        <Documentation>
          Thickness of the shell behind an open surface, as a fraction of the
          source's bounding-box diagonal: default 0.01, in [0.0001, 0.5]. The
          surface is offset behind itself along smoothed normals (thinner where
          a crease would fold it) and every triangle with its offset is a prism
          of three tets; the back is carried into every target along that
          target's normals. A change rebuilds the network.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="TetGenRadiusEdgeRatio"
                            label="TetGen Radius Edge Ratio"
                            command="SetTetGenRadiusEdgeRatio"
                            number_of_elements="1"
                            default_values="1.414"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="10" />
        <Documentation>
          TetGen's radius-edge quality bound (-q), default 1.414, in [1, 10]:
          smaller gives more and rounder tets.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaxTetVolume"
                            label="Max Tet Volume"
                            command="SetMaxTetVolume"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Largest tet volume as a fraction of the enclosed volume (TetGen -a),
          default 0 (no bound), in [0, 1].
        </Documentation>
      </DoubleVectorProperty>

      <!-- Solver ======================================================== -->
      <DoubleVectorProperty name="Tolerance"
                            label="Tolerance"
                            command="SetTolerance"
                            number_of_elements="1"
                            default_values="1e-6"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-12" max="0.1" />
        <Documentation>
          Convergence: the largest Newton step below Tolerance x the bounding-box
          diagonal and the gradient below Tolerance x the force scale (the largest
          stiffness of the springs, the volume and the area term, times the mean
          rest length).
          Default 1e-6, in [1e-12, 0.1].
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="MaxIterations"
                         label="Max Iterations"
                         command="SetMaxIterations"
                         number_of_elements="1"
                         default_values="1000"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000" />
        <Documentation>
          Newton iterations at most per update, default 1000, in [1, 100000]. A
          solve that does not converge outputs its best iterate with Converged =
          0 and a warning.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="VolumeStiffness"
                            label="Volume Stiffness"
                            command="SetVolumeStiffness"
                            number_of_elements="1"
                            default_values="5.0">
        <DoubleRangeDomain name="range" min="0.0" />
        <Documentation>
          Stiffness of the volume term, which pulls every tet's volume to the
          blend of its volumes in the shapes (default 5.0, at least 0; 0 with
          Area Stiffness 0 is the paper's pure spring network). Volumetric
          networks only. Over a closed surface the springs' rest lengths carry
          the blended volumes and areas as well, and the term keeps a fifth of
          its stiffness; an open surface's shell takes all of it.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="AreaStiffness"
                            label="Area Stiffness"
                            command="SetAreaStiffness"
                            number_of_elements="1"
                            default_values="15.0">
        <DoubleRangeDomain name="range" min="0.0" />
        <Documentation>
          Stiffness of the area term, which pulls every surface triangle's area
          to the blend of its areas in the shapes (default 15.0, at least 0; 0
          leaves the areas to the springs). A rig with weight maps or
          in-betweens blends without it.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="EquilibriumMethod"
                         label="Equilibrium Method"
                         command="SetEquilibriumMethod"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="2" text="L-BFGS on the kept factor" />
          <Entry value="0" text="Newton" />
          <Entry value="1" text="L-BFGS on the spring Laplacian" />
        </EnumerationDomain>
        <Documentation>
          How a free blend finds its equilibrium (the same convergence test for
          all; contact solves always use Newton). L-BFGS on the kept factor
          (default): the kept sparse Cholesky factor of the projected Hessian as
          the initial Hessian, refactored when slow, 2-3 times faster per step
          than Newton on sweeps. Newton: truncated Newton, the validation path.
          L-BFGS on the spring Laplacian: more, cheaper iterations, half the
          memory.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="LinearSolver"
                         label="Linear Solver"
                         command="SetLinearSolver"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="2" text="Automatic" />
          <Entry value="0" text="Cholesky" />
          <Entry value="1" text="Multigrid" />
        </EnumerationDomain>
        <Documentation>
          The linear algebra under Newton and L-BFGS on the kept factor.
          Automatic (default): multigrid from 200,000 free unknowns (about 67k
          network points) on where the Cholesky factor would fill much (a solid),
          Cholesky below and for a thin shell. Cholesky: a sparse Cholesky
          factor, exact, whose cost grows like n^2 and memory like n^(4/3).
          Multigrid: smoothed-aggregation algebraic multigrid, whose cost and
          memory grow like the network. The result is the same to the
          Tolerance.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="UseExactHessian"
                         label="Use Exact Hessian"
                         command="SetUseExactHessian"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Use the exact Hessian where it is positive definite (quadratic
          convergence near the equilibrium) instead of the per-spring projected
          one. Default off: the projected Hessian with reused factorizations was
          faster on the shapes measured.
        </Documentation>
      </IntVectorProperty>

      <!-- Self-contact ================================================== -->
      <IntVectorProperty name="SelfCollision"
                         label="Self Collision"
                         command="SetSelfCollision"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Keep the blended surface from passing through itself (a finger bent
          beyond its target, lips that close): parts of the surface that are
          not neighbours on the source push each other apart by a barrier when
          they come closer than Self Contact Distance. Default on: a blend that
          does not touch itself is not changed, and the check costs a few
          milliseconds. Point data SelfContact marks the points held; field
          data SelfIntersections counts the triangle pairs of the output that
          intersect (a warning when not 0), OwnSelfIntersections those of them
          that are not where the shapes themselves intersect (a blend may cross
          where its shapes do, and only there).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="SelfContactDistance"
                            label="Self Contact Distance"
                            command="SetSelfContactDistance"
                            number_of_elements="1"
                            default_values="0.002"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-5" max="0.1" />
        <Documentation>
          The self-contact distance as a fraction of the source's bounding-box
          diagonal: default 0.002, in [1e-5, 0.1]. Larger leaves a wider gap
          where the surface folds onto itself.
        </Documentation>
      </DoubleVectorProperty>

      <!-- Contact ======================================================= -->
      <!-- ProxyListDomain order sets the default: "None" (a NullProxy that
           ParaView's implicit_functions group defines) comes first, so
           SetObstacleFunction(nullptr) is the default. The Plane, Box and
           Sphere proxies carry their own 3D widgets (PropertyGroup
           panel_widget); Clip's ClipFunction needs no extra hint for them. -->
      <ProxyProperty name="ObstacleFunction"
                     label="Obstacle Function"
                     command="SetObstacleFunction">
        <ProxyGroupDomain name="groups">
          <Group name="implicit_functions" />
        </ProxyGroupDomain>
        <ProxyListDomain name="proxy_list">
          <Proxy group="implicit_functions" name="None" />
          <Proxy group="implicit_functions" name="Plane" />
          <Proxy group="implicit_functions" name="Box" />
          <Proxy group="implicit_functions" name="Sphere" />
        </ProxyListDomain>
        <Documentation>
          An analytic obstacle: the points where the implicit function is
          negative are inside (the side of a plane opposite its normal, the
          inside of a box or sphere). None by default. It pushes the blend like
          the obstacle surfaces do.
        </Documentation>
      </ProxyProperty>

      <DoubleVectorProperty name="ContactTolerance"
                            label="Contact Tolerance"
                            command="SetContactTolerance"
                            number_of_elements="1"
                            default_values="1e-3"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-6" max="0.1" />
        <Documentation>
          How deep an output surface point may end inside an obstacle, as a
          fraction of the bounding-box diagonal. Default 1e-3, in [1e-6, 0.1].
        </Documentation>
      </DoubleVectorProperty>

      <!-- RemoveAllAnchorPointIds(); SetNumberOfAnchorPointIds(n);
           SetAnchorPointId(i, id_i): the same pattern as Weights. -->
      <IdTypeVectorProperty name="AnchorPointIds"
                            label="Anchor Point Ids"
                            command="SetAnchorPointId"
                            clean_command="RemoveAllAnchorPointIds"
                            set_number_command="SetNumberOfAnchorPointIds"
                            repeat_command="1"
                            use_index="1"
                            number_of_elements="0"
                            number_of_elements_per_command="1">
        <IntRangeDomain name="range" min="0" />
        <Documentation>
          Point ids (network points; the surface points are 0..n-1 in the
          source's order) that follow the linear blend instead of the springs.
          They hold the shape where obstacles push it, so that contact does not
          let it slide away. Empty by default: without obstacles the result is
          rigidly aligned to the linear blend; with obstacles the 2 % of the
          surface points that move least across the shapes are anchored, with
          a warning.
        </Documentation>
      </IdTypeVectorProperty>

      <!-- Time ========================================================== -->
      <IntVectorProperty name="UseTimeAsAlpha"
                         label="Use Time As Alpha"
                         command="SetUseTimeAsAlpha"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Offer Number Of Time Steps time steps over [0, 1] and take the requested
          time as Alpha, so that ParaView's animation plays the blend. Default off.
          A connected Channels table takes precedence (its frames are the time
          steps).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NumberOfTimeSteps"
                         label="Number Of Time Steps"
                         command="SetNumberOfTimeSteps"
                         number_of_elements="1"
                         default_values="11">
        <IntRangeDomain name="range" min="2" max="10000" />
        <Documentation>
          How many time steps Use Time As Alpha offers, evenly spaced over [0, 1]
          (both ends included). Default 11, in [2, 10000].
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="enabled_state"
                                   property="UseTimeAsAlpha"
                                   value="1" />
        </Hints>
      </IntVectorProperty>

      <!-- The time steps the filter advertises (TIME_STEPS on its outputs);
           the TimeKeeper and the animation toolbar read these two. -->
      <DoubleVectorProperty name="TimestepValues"
                            information_only="1"
                            repeatable="1">
        <TimeStepsInformationHelper />
        <Documentation>
          The time steps offered: the frames of the Channels table when one is
          connected, else the blend parameters while Use Time As Alpha is on.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="TimeRange"
                            information_only="1">
        <TimeRangeInformationHelper />
        <Documentation>
          The time range: the Channels table's first and last frames, or [0, 1]
          while Use Time As Alpha is on.
        </Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Blend">
        <Property name="Alpha" />
        <Property name="Weights" />
        <Property name="UseTimeAsAlpha" />
        <Property name="NumberOfTimeSteps" />
      </PropertyGroup>
      <PropertyGroup label="Network">
        <Property name="StructureStiffness" />
        <Property name="VolumeStiffness" />
        <Property name="AreaStiffness" />
        <Property name="BendingStiffness" />
        <Property name="NetworkMode" />
        <Property name="ShellThickness" />
        <Property name="TetGenRadiusEdgeRatio" />
        <Property name="MaxTetVolume" />
      </PropertyGroup>
      <PropertyGroup label="Solver">
        <Property name="Tolerance" />
        <Property name="MaxIterations" />
        <Property name="UseExactHessian" />
        <Property name="EquilibriumMethod" />
        <Property name="LinearSolver" />
      </PropertyGroup>
      <PropertyGroup label="Contact">
        <Property name="ObstacleFunction" />
        <Property name="ContactTolerance" />
        <Property name="AnchorPointIds" />
        <Property name="SelfCollision" />
        <Property name="SelfContactDistance" />
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="SpringBlend" />
      </Hints>
      <!-- End SpringBlend -->
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="BlendDistortion"
                 class="vtkBlendDistortionFilter"
                 label="Blend Distortion">
      <Documentation
        short_help="Volume, area and triangle distortion of a blended surface against its reference shapes."
        long_help="Compares a blended surface with the reference shapes and weights it blends, so that the spring blend and the linear blend can be compared on the same shapes.">
        The references' values are blended with the weights (V* = sum_k w_k V_k
        and likewise for areas and edge lengths). Output "Metrics" is a one-row
        table with VolumeError (V / V* - 1, V the signed enclosed volume),
        AreaError (A / A* - 1), TriangleAreaDistortionMean and Max
        (|A_f / A*_f - 1|) and EdgeStrainMean and Max (|L_e / L*_e - 1| over the
        surface edges); "Surface" is the blended surface, triangulated, with
        cell data AreaDistortion and point data EdgeStrain, ready to colour.
      </Documentation>

      <OutputPort index="0" name="Metrics" />
      <OutputPort index="1" name="Surface" />

      <InputProperty name="Blend"
                     command="SetInputConnection"
                     port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          The blended surface to measure (for example the Surface output of
          Spring Blend, or a linear blend), with the references' points and cells.
        </Documentation>
      </InputProperty>

      <InputProperty name="References"
                     command="AddInputConnection"
                     clean_command="RemoveAllReferences"
                     port_index="1"
                     multiple_input="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          The reference shapes, source first and then the targets, in weight order.
        </Documentation>
      </InputProperty>

      <DoubleVectorProperty name="Alpha"
                            label="Alpha"
                            command="SetAlpha"
                            number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="-1" max="2" />
        <Documentation>
          Blend parameter for two references: the reference weights are
          (1 - Alpha, Alpha). Default 0.5. Ignored when Weights are given.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Weights"
                            label="Weights"
                            command="SetWeight"
                            clean_command="RemoveAllWeights"
                            set_number_command="SetNumberOfWeights"
                            repeat_command="1"
                            use_index="1"
                            number_of_elements="0"
                            number_of_elements_per_command="1">
        <DoubleRangeDomain name="range" />
        <Documentation>
          One weight per reference, in order; when given they override Alpha and
          must sum to 1. Empty by default (use Alpha).
        </Documentation>
      </DoubleVectorProperty>

      <Hints>
        <ShowInMenu category="SpringBlend" />
      </Hints>
      <!-- End BlendDistortion -->
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
