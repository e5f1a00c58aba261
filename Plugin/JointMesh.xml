<?xml version="1.0"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!-- Server-manager proxies of the JointMesh plugin. Every default_values here equals the default
     of jointmesh::MeshOptions (resp. GeometryOptions) and of the filter's constructor:
     Testing/Filters/TestFilterDefaults checks it. -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">

    <SourceProxy name="JointParticleMesher" class="vtkJointParticleMesher" label="Joint Particle Mesher">
      <Documentation
        short_help="Meshes a rock-joint network with the balanced-particle method."
        long_help="Meshes a network of planar joint polygons (rock joints, fractures) with the balanced-particle method of Duan, Li and Feng.">
        The polygon cells of the input are the joints; the cell arrays JointId and SetId are
        carried to the output when present (otherwise a joint's id is its cell index). Method
        Conforming (the default): every joint is meshed whole, with one node shared by both
        joints on every intersection, so the network's mesh is conforming. Method Paper: the
        joints are split along their intersections, each face is filled with particles of one
        radius, the particles are relaxed until they balance and their centres are triangulated
        per face. Output "Mesh": triangles with cell arrays JointId, SetId, FaceId and Quality
        (radius ratio), point array OnIntersection, and the run report as field data (the
        string Relaxation says what the relaxation did; Converged is the Paper method's only). Output
        "Nodes": one vertex per node with point arrays JointId, FaceId, Boundary and
        OnIntersection. Output "Intersections" (Conforming; empty for Paper): one polyline of mesh
        nodes per intersection segment, with cell arrays JointA and JointB (the two joint ids).
        Under MPI every rank meshes a share of the joints and outputs its piece, with GlobalNodeIds.
      </Documentation>
      <OutputPort name="Mesh" index="0" id="port0" />
      <OutputPort name="Nodes" index="1" id="port1" />
      <OutputPort name="Intersections" index="2" id="port2" />

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>Poly data whose polygon cells are the joints.</Documentation>
      </InputProperty>

      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Paper" />
          <Entry value="1" text="Conforming" />
        </EnumerationDomain>
        <Documentation>
          The meshing method. Conforming (the default): joints meshed whole, one node shared on
          every intersection (no gap). Paper: the paper's method, faces split along the
          intersections, with a gap between faces that meet.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ParticleRadius" command="SetParticleRadius" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Particle radius r; the mesh spacing is about 2r. 0 picks it from the largest joint
          (D_max / 60 rounded down to one significant digit); Particle Radius Used shows the
          radius of the last run. A negative radius is refused (an error, no mesh).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ParticleRadiusUsed" label="Particle Radius Used"
                            command="GetParticleRadiusUsed" information_only="1"
                            number_of_elements="1" default_values="0" panel_visibility="default">
        <SimpleDoubleInformationHelper />
        <Documentation>
          The particle radius of the last run (after Apply): Particle Radius, or the automatic
          radius when that is 0. 0 before the first run and after a failed one.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="ClipToDomain" command="SetClipToDomain" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Clip the joints to the domain box before meshing (the paper's boundary truncation).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="DomainBounds" command="SetDomainBounds" number_of_elements="6"
                            default_values="0 -1 0 -1 0 -1">
        <Documentation>
          The domain box (xmin, xmax, ymin, ymax, zmin, zmax) ClipToDomain clips to. Left unset
          (a min above its max, the default) the input's field array DomainBounds is used.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ClipToDomain"
                                   value="1" />
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="RemoveSmallFaces" command="SetRemoveSmallFaces" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          The paper's rule (method Paper only): drop the faces that have an edge shorter than 4r.
          Every removed face is reported.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method"
                                   value="0" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="FaithfulPaper" command="SetFaithfulPaper" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Method Paper only: start and relax the particles as the paper does (random placement,
          damped dynamics) to reproduce its examples, instead of the project's lattice start and
          FIRE integrator. About 20 times more relaxation steps.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method"
                                   value="0" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="RandomSeed" command="SetRandomSeed" number_of_elements="1"
                         default_values="1">
        <IntRangeDomain name="range" min="0" />
        <Documentation>
          Seed of every random choice: the same seed gives the same mesh.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="MaximumNumberOfSteps" command="SetMaximumNumberOfSteps"
                         number_of_elements="1" default_values="20000">
        <IntRangeDomain name="range" min="0" />
        <Documentation>
          Limit of relaxation steps. Paper: reaching it is reported (field data Relaxation "step
          limit N reached, not converged", Converged = 0, a warning). 0 triangulates the seeded
          particles without relaxing them. Conforming uses at most 20 steps per joint (from a
          lattice start, smoothing follows) and always runs them (Relaxation "20 steps per
          joint, fixed for the Conforming method"; no Converged).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="StallSteps" command="SetStallSteps" number_of_elements="1"
                         default_values="2000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" />
        <Documentation>
          Method Paper only, not with Faithful Paper (whose damped dynamics plateau for thousands
          of steps before they converge): stop the relaxation when its largest overlap has not
          improved by 1% in this many steps (field data Relaxation "stalled after N steps", Converged
          = 0, a warning); the mesh is built from that state. 0: only the step limit stops it.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method"
                                   value="0" />
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="ConvergenceOverlap" command="SetConvergenceOverlap"
                            number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="0.001" max="1" />
        <Documentation>
          The relaxation has converged when the largest overlap of two particles divided by r is
          below this.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="TractionFactor" command="SetTractionFactor"
                            number_of_elements="1" default_values="0.02" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.2" />
        <Documentation>
          Method Paper only: the pull of every particle toward its face's centre, the paper's
          k_g = TractionFactor k_n r / D_max (E13). 0.02 is the paper's value; with it the largest
          networks (thousands of faces) keep a few contacts where joints cross just above the
          convergence overlap, and 0.01 lets them converge.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method"
                                   value="0" />
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" />
        <Documentation>
          Threads of the solver; 0 uses every core, at most 1024 (a larger number is taken as
          1024). The mesh does not depend on it.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="MaximumNumberOfNodes" command="SetMaximumNumberOfNodes"
                            number_of_elements="1" default_values="5e+07" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" />
        <Documentation>
          Resource guard: a run whose estimated number of nodes (per joint, its area / (pi r^2)
          plus its perimeter / (2 r)) is above this is refused at once, with the estimate and the
          memory it would take (about 400 bytes a node), instead of seeding for minutes. At least 1.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="SkipBadJoints" command="SetSkipBadJoints" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Mesh the valid joints and list the invalid ones (in a warning and in the field array
          SkippedJointIds) instead of failing.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="PlanarityTolerance" command="SetPlanarityTolerance"
                            number_of_elements="1" default_values="1e-06" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Largest distance of a joint's vertex from its best-fit plane, relative to the joint's
          diameter: joints within it are flattened, joints beyond it are rejected. From 0 to at
          most 1 (a larger value is taken as 1).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="SizeFieldMode" label="Size Field Mode" command="SetSizeFieldMode"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Uniform" />
          <Entry value="1" text="By Joint Size" />
          <Entry value="2" text="From Array" />
        </EnumerationDomain>
        <Documentation>
          Both methods (the Paper method gives every face of a joint particles of radius h_j / 2):
          where each joint's mesh size h_j comes from. Uniform: the spacing 2r of Particle Radius for every
          joint (today's mesh). By Joint Size: the joint's diameter over Elements Across. From
          Array: the input cell array Size Array Name. The last two are clamped to [Minimum Size,
          Maximum Size]. The Mesh's point array Size and the run report's SmallestSize and
          LargestSize show the sizes used.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ElementsAcross" label="Elements Across" command="SetElementsAcross"
                            number_of_elements="1" default_values="10">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Size Field Mode By Joint Size: the number of elements across a joint's diameter D_j,
          h_j = D_j / N (the paper's "100-1000 particles per face" rule, joint by joint). Must be
          above 0.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SizeFieldMode"
                                   value="1" />
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MinimumSize" label="Minimum Size" command="SetMinimumSize"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Size Field Mode By Joint Size or From Array: the smallest joint size h_j; 0 is no
          lower limit. A negative value is refused.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SizeFieldMode"
                                   value="0" inverse="1" />
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaximumSize" label="Maximum Size" command="SetMaximumSize"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Size Field Mode By Joint Size or From Array: the largest joint size h_j; 0 is no upper
          limit. Below Minimum Size (and not 0) is refused.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SizeFieldMode"
                                   value="0" inverse="1" />
        </Hints>
      </DoubleVectorProperty>

      <StringVectorProperty name="SizeArrayName" label="Size Array Name" command="SetSizeArrayName"
                            number_of_elements="1" default_values="">
        <ArrayListDomain name="array_list" attribute_type="cell">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          Size Field Mode From Array: the input's cell array giving each joint's mesh size
          (one numeric component, every value finite and above 0), e.g. computed from the
          transmissivity. A missing array or a bad value is refused, naming the joint.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SizeFieldMode"
                                   value="2" />
        </Hints>
      </StringVectorProperty>

      <DoubleVectorProperty name="IntersectionRefinement" label="Intersection Refinement"
                            command="SetIntersectionRefinement" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1" />
        <Documentation>
          Method Conforming: k, the mesh size on every intersection line is the smaller of its
          two joints' sizes over k, growing by Size Gradation away from it (dfnWorks refines to
          h / 2: k = 2). 1 is no refinement. Below 1 is refused.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="SizeGradation" label="Size Gradation" command="SetSizeGradation"
                            number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Method Conforming, with a size field (a mode other than Uniform, or Intersection
          Refinement above 1): g, how fast the size grows away from a smaller one, h(x) =
          min(h_j, h_i + g |x - x_i|), so h / k becomes h within (k - 1) h / (k g). Must be
          above 0.
        </Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Meshing">
        <Property name="Method" />
        <Property name="ParticleRadius" />
        <Property name="ParticleRadiusUsed" />
        <Property name="ClipToDomain" />
        <Property name="DomainBounds" />
        <Property name="RemoveSmallFaces" />
      </PropertyGroup>
      <PropertyGroup label="SizeField">
        <Property name="SizeFieldMode" />
        <Property name="ElementsAcross" />
        <Property name="MinimumSize" />
        <Property name="MaximumSize" />
        <Property name="SizeArrayName" />
        <Property name="IntersectionRefinement" />
        <Property name="SizeGradation" />
      </PropertyGroup>
      <PropertyGroup label="Relaxation">
        <Property name="RandomSeed" />
        <Property name="FaithfulPaper" />
        <Property name="MaximumNumberOfSteps" />
        <Property name="StallSteps" />
        <Property name="ConvergenceOverlap" />
        <Property name="TractionFactor" />
      </PropertyGroup>
      <PropertyGroup label="Advanced" panel_visibility="advanced">
        <Property name="NumberOfThreads" />
        <Property name="MaximumNumberOfNodes" />
        <Property name="SkipBadJoints" />
        <Property name="PlanarityTolerance" />
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Joint Network" />
        <!-- Surface, not Surface With Edges: on a dense mesh the black triangle edges cover the
             set colours (dfn128 turns dark blue all over), and the only dark lines left are
             the Intersections (drawn black and 3 px wide by Plugin/JointMeshDisplays.cxx). -->
        <RepresentationType view="RenderView" type="Surface" port="0" />
        <RepresentationType view="RenderView" type="Points" port="1" />
        <!-- Nodes not shown on Apply: view type "None" (ParaView 5.11's only per-port visibility
             hint) creates no display; the Pipeline Browser's eye shows them on demand. -->
        <View type="None" port="1" />
        <RepresentationType view="RenderView" type="Wireframe" port="2" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="JointSplitter" class="vtkJointSplitter" label="Joint Splitter">
      <Documentation
        short_help="Splits a rock-joint network into faces along the intersections."
        long_help="Splits a network of planar joint polygons along their intersections, as the mesher does first.">
        The polygon cells of the input are the joints (cell arrays JointId and SetId when
        present). Output "Faces": the faces after the paper's splitting, with cell arrays
        JointId, SetId and FaceId. Output "Intersections": one line per pair of joints that
        touch, with cell arrays JointA, JointB (the two joint ids) and Kind (0 crossing,
        1 T-junction, 2 shared edge, 3 point, 4 coplanar overlap).
      </Documentation>
      <OutputPort name="Faces" index="0" id="port0" />
      <OutputPort name="Intersections" index="1" id="port1" />

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>Poly data whose polygon cells are the joints.</Documentation>
      </InputProperty>

      <DoubleVectorProperty name="SmallFaceEdgeLength" command="SetSmallFaceEdgeLength"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Remove the faces with an edge shorter than this (the paper uses 4r); 0 keeps every face.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="ClipToDomain" command="SetClipToDomain" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Clip the joints to the domain box first.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="DomainBounds" command="SetDomainBounds" number_of_elements="6"
                            default_values="0 -1 0 -1 0 -1">
        <Documentation>
          The domain box (xmin, xmax, ymin, ymax, zmin, zmax); unset (the default) uses the
          input's field array DomainBounds.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ClipToDomain"
                                   value="1" />
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="SkipBadJoints" command="SetSkipBadJoints" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Split the valid joints and list the invalid ones instead of failing.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="PlanarityTolerance" command="SetPlanarityTolerance"
                            number_of_elements="1" default_values="1e-06" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Largest distance of a joint's vertex from its best-fit plane, relative to the joint's
          diameter. From 0 to at most 1 (a larger value is taken as 1).
        </Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Meshing">
        <Property name="SmallFaceEdgeLength" />
        <Property name="ClipToDomain" />
        <Property name="DomainBounds" />
      </PropertyGroup>
      <PropertyGroup label="Advanced" panel_visibility="advanced">
        <Property name="SkipBadJoints" />
        <Property name="PlanarityTolerance" />
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Joint Network" />
        <RepresentationType view="RenderView" type="Surface With Edges" port="0" />
        <RepresentationType view="RenderView" type="Wireframe" port="1" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="JointConnectivity" class="vtkJointConnectivity" label="Joint Connectivity">
      <Documentation
        short_help="Clusters of intersecting joints, isolated joints, boundary-connected clusters."
        long_help="The connectivity of a joint network: clusters, isolated joints, clusters connecting chosen faces of the domain box, and the edge list.">
        Works on a joint network (before meshing): the polygon cells of the input are the joints
        (cell arrays JointId and SetId when present). Two joints are connected when they
        intersect along a segment of positive length. Output "Joints": the joints with every
        input cell array and the cell arrays ClusterId (0 the largest cluster, by decreasing
        size), ClusterSize, Isolated and BoundaryConnected (the cluster touches every chosen
        boundary face); field data NumberOfClusters, LargestClusterSize, NumberOfIsolated,
        NumberOfBoundaryConnectedClusters, BoundaryConnectedJointFraction,
        BoundaryConnectedAreaFraction, RemovedJointIds, NumberOfRemovedJoints, SkippedJointIds.
        Output "Edges": a table joint_a, joint_b, length (one row per connected pair), to save
        as CSV for graph-based flow tools.
      </Documentation>
      <OutputPort name="Joints" index="0" id="port0" />
      <OutputPort name="Edges" index="1" id="port1" />

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>Poly data whose polygon cells are the joints (a joint network, not a mesh).</Documentation>
      </InputProperty>

      <IntVectorProperty name="BoundaryXMin" command="SetBoundaryXMin" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>The domain box face x-min (x = xmin) is one of the boundary faces that a boundary-connected cluster must all touch.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="BoundaryXMax" command="SetBoundaryXMax" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>The domain box face x-max (x = xmax) is one of the boundary faces that a boundary-connected cluster must all touch.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="BoundaryYMin" command="SetBoundaryYMin" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>The domain box face y-min (y = ymin) is one of the boundary faces that a boundary-connected cluster must all touch.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="BoundaryYMax" command="SetBoundaryYMax" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>The domain box face y-max (y = ymax) is one of the boundary faces that a boundary-connected cluster must all touch.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="BoundaryZMin" command="SetBoundaryZMin" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>The domain box face z-min (z = zmin) is one of the boundary faces that a boundary-connected cluster must all touch.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="BoundaryZMax" command="SetBoundaryZMax" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>The domain box face z-max (z = zmax) is one of the boundary faces that a boundary-connected cluster must all touch.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="KeepLargestCluster" command="SetKeepLargestCluster" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Keep only the joints of the largest cluster; the others are listed in the field array RemovedJointIds.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="KeepBoundaryConnected" command="SetKeepBoundaryConnected" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Keep only the joints of clusters that touch every chosen boundary face (at least one face must be chosen); the others are listed in RemovedJointIds.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="RemoveIsolated" command="SetRemoveIsolated" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Remove the joints that intersect no other joint; they are listed in RemovedJointIds.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="PointContactsConnect" command="SetPointContactsConnect" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Count two joints touching at a single point as connected (off: only intersections of positive length connect).</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="FaceTolerance" command="SetFaceTolerance"
                            number_of_elements="1" default_values="1e-09" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          A joint touches a box face when one of its vertices lies on the face's plane or beyond,
          within this tolerance times the box's longest edge.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="ClipToDomain" command="SetClipToDomain" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Clip the joints to the domain box first.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="DomainBounds" command="SetDomainBounds" number_of_elements="6"
                            default_values="0 -1 0 -1 0 -1">
        <Documentation>
          The domain box (xmin, xmax, ymin, ymax, zmin, zmax) whose faces are the boundary faces
          (and which ClipToDomain clips to); unset (the default) uses the input's field array
          DomainBounds.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="SkipBadJoints" command="SetSkipBadJoints" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Analyse the valid joints and list the invalid ones (SkippedJointIds) instead of failing.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="PlanarityTolerance" command="SetPlanarityTolerance"
                            number_of_elements="1" default_values="1e-06" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Largest distance of a joint's vertex from its best-fit plane, relative to the joint's
          diameter.
        </Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Boundary">
        <Property name="BoundaryXMin" />
        <Property name="BoundaryXMax" />
        <Property name="BoundaryYMin" />
        <Property name="BoundaryYMax" />
        <Property name="BoundaryZMin" />
        <Property name="BoundaryZMax" />
        <Property name="DomainBounds" />
        <Property name="ClipToDomain" />
      </PropertyGroup>
      <PropertyGroup label="Selection">
        <Property name="KeepLargestCluster" />
        <Property name="KeepBoundaryConnected" />
        <Property name="RemoveIsolated" />
      </PropertyGroup>
      <PropertyGroup label="Advanced" panel_visibility="advanced">
        <Property name="PointContactsConnect" />
        <Property name="FaceTolerance" />
        <Property name="SkipBadJoints" />
        <Property name="PlanarityTolerance" />
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Joint Network" />
        <RepresentationType view="RenderView" type="Surface With Edges" port="0" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="JointMeshToUnstructuredGrid" class="vtkJointMeshToUnstructuredGrid"
                 label="Joint Mesh To Unstructured Grid">
      <Documentation
        short_help="The joint mesh as an unstructured grid with MaterialIDs, to save as .vtu, .pvtu or Exodus II."
        long_help="Converts the Mesh of the Joint Particle Mesher to a vtkUnstructuredGrid with the cell arrays MaterialIDs and ElementBlockIds, so that Save Data offers .vtu, .pvtu and Exodus II.">
        The input is the Mesh output of the Joint Particle Mesher (triangles with JointId and
        SetId). The output has the same points, triangles and arrays (every joint property, the
        field data) as an unstructured grid, plus the Int32 cell arrays MaterialIDs (the name
        OpenGeoSys reads: the SetId or the JointId of the triangle, as it is) and
        ElementBlockIds (MaterialIDs + 1), from which ParaView's Exodus II writer makes one
        element block per set or per joint. With Intersection Bars the intersection lines follow
        as 2-node line elements (VTK_LINE) in one element block of their own (the largest
        triangle block id + 1), with MaterialIDs -1 and cell arrays JointA and JointB; the
        triangles' other cell arrays are NaN, -1 or empty on them. Save as .vtu with Save Data
        (VTK UnstructuredGrid writer) or as .exo (Exodus II writer).
      </Documentation>
      <OutputPort name="UnstructuredGrid" index="0" id="port0" />

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The Mesh output (port 0) of the Joint Particle Mesher.</Documentation>
      </InputProperty>

      <IntVectorProperty name="MaterialIDsFrom" command="SetMaterialIDsFrom" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="SetId" />
          <Entry value="1" text="JointId" />
        </EnumerationDomain>
        <Documentation>
          What the cell array MaterialIDs is made of: the triangle's SetId (one Exodus element
          block per set) or its JointId (one block per joint).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="IntersectionBars" command="SetIntersectionBars" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Append the intersection lines (the edges shared by triangles of two joints) as 2-node
          line cells, one Exodus element block of bars, with cell arrays JointA and JointB.
        </Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Output">
        <Property name="MaterialIDsFrom" />
        <Property name="IntersectionBars" />
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Joint Network" />
        <RepresentationType view="RenderView" type="Surface With Edges" port="0" />
      </Hints>
    </SourceProxy>

  </ProxyGroup>

  <!-- The gmsh writer: File > Save Data offers "Gmsh MSH 4.1 (*.msh)" for the mesher's Mesh. -->
  <ProxyGroup name="writers">
    <WriterProxy name="JointGmshWriter" class="vtkJointGmshWriter" label="Gmsh MSH 4.1">
      <Documentation short_help="Write a joint mesh as gmsh MSH 4.1."
        long_help="Writes the Joint Particle Mesher's Mesh as a gmsh MSH 4.1 file with one physical group per joint or set and the intersection lines.">
        Writes the Mesh of the Joint Particle Mesher (triangles with JointId and SetId) as a gmsh
        MSH 4.1 file (ASCII, or binary): every node once, one surface entity per joint in a physical group
        joint_JointId (or set_SetId), the intersection lines (edges of triangles of two joints) as
        line elements in physical groups intersection_A_B. Joint properties are not part of the
        format: FileName.csv beside maps each physical tag to its joints and sets.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="joint_ids" attribute_type="cell" number_of_components="1"/>
        <Documentation>The Mesh output of the Joint Particle Mesher.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The .msh file to write.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="GroupBySet" command="SetGroupBySet" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>One 2D physical group per set (set_SetId) instead of one per joint
        (joint_JointId).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Binary" command="SetBinary" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Write MSH 4.1 binary (this machine's byte order) instead of
        ASCII.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WriteGroupsCsv" command="SetWriteGroupsCsv" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Also write FileName.csv: tag,name,joint_id,set_id, one line per
        joint.</Documentation>
      </IntVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <Property name="FileName" show="0"/>
        <WriterFactory extensions="msh" file_description="Gmsh MSH 4.1"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
