<?xml version="1.0"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!-- The volume mesher's proxy (built with JOINTMESH_WITH_VOLUME). Every default_values equals
     jointmesh::VolumeOptions' default and the filter's constructor's: Testing/Filters/TestFilterVolume
     checks it. -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="JointVolumeMesher" class="vtkJointVolumeMesher" label="Joint Volume Mesher">
      <Documentation
        short_help="Tetrahedral mesh of the domain box around a conforming joint mesh (DFM)."
        long_help="Meshes the rock around the joints with tetrahedra (TetGen) that keep every joint triangle as a face on both sides.">
        Input: the Mesh output of Joint Particle Mesher (method Conforming, joints clipped to the
        domain box with Clip To Domain), and optionally its Intersections. Output "Volume": the
        tetrahedra of the box, cell arrays Quality (the smallest dihedral angle, degrees) and
        RadiusEdgeRatio, the run report as field data (NumberOfTetrahedra, NumberOfNodes,
        WorstDihedralAngle, WorstRadiusEdgeRatio, FractionGood, NumberOfSteinerPoints,
        NumberOfSteinerPointsOnBox, SecondsTotal, ...). Output "JointFaces": the joint triangles as
        faces of the volume mesh, cell arrays JointId, SetId, TetA and TetB (the two tetrahedra on
        either side). Output "VolumeWithJointFaces", for solvers' files: the tetrahedra followed by
        the joint triangles in one grid on the same points, cell arrays ElementBlockIds (1 the
        rock, JointId + 2 a joint), JointId and SetId (-1 on the tetrahedra); save it as Exodus II
        (one element block for the rock and one per joint) or as gmsh .msh (physical groups rock
        and joint_JointId). The joint nodes keep their coordinates and are the first points of
        every output. A joint mesh whose joints cross without shared edges, a node outside the box or
        an empty mesh is an error.
      </Documentation>
      <OutputPort name="Volume" index="0" id="port0" />
      <OutputPort name="JointFaces" index="1" id="port1" />
      <OutputPort name="VolumeWithJointFaces" index="2" id="port2" />

      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The joint mesh: the Mesh output of Joint Particle Mesher (Conforming).</Documentation>
      </InputProperty>

      <InputProperty name="Intersections" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          Optional: the Intersections output of the same mesher run; each segment is checked to
          be an edge of the joint mesh (field NumberOfIntersectionEdges, IntersectionEdgesMissing).
        </Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>

      <DoubleVectorProperty name="Gradation" command="SetGradation" number_of_elements="1"
                            default_values="0.3">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>
          How fast the element size grows away from the joints: per unit distance,
          h = h_joint + Gradation d (h_joint the joint mesh's edge length there), up to Maximum
          Size, in the box faces' meshes and, with Grade Inside, in the tetrahedra.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="GradeInside" command="SetGradeInside" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Follow the graded size inside the box too (TetGen's -m with a background lattice of the
          sizes): the tetrahedra next to a joint match its spacing and grow by Gradation. Off (the
          default): TetGen's quality refinement grades the tetrahedra from the joints' triangles by
          itself, as fast as the quality bounds allow (the fewest tetrahedra: 0.8 million on dfn128
          against 1.3 million with Grade Inside at Gradation 0.3), and Gradation acts on the box
          faces only.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="MaximumSize" command="SetMaximumSize" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          The largest tetrahedron edge length (a volume bound of the regular tetrahedron of this
          edge); 0 is automatic, a tenth of the box's longest side.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="RadiusEdgeRatio" command="SetRadiusEdgeRatio" number_of_elements="1"
                            default_values="1.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="10" />
        <Documentation>
          TetGen's quality bound: circumradius over shortest edge of a tetrahedron (the regular one
          has 0.612). Tetrahedra on the joints and the box faces cannot always be mended, since
          their faces are kept.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MinimumDihedralAngle" command="SetMinimumDihedralAngle"
                            number_of_elements="1" default_values="10" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="30" />
        <Documentation>
          TetGen's quality bound: the smallest dihedral angle in degrees it aims for.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="DomainBounds" command="SetDomainBounds" number_of_elements="6"
                            default_values="0 -1 0 -1 0 -1">
        <Documentation>
          The domain box (xmin, xmax, ymin, ymax, zmin, zmax); unset (the default) uses the
          input's field array DomainBounds, else the joint mesh's bounding box. Every node must be
          inside it.
        </Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Meshing">
        <Property name="Gradation" />
        <Property name="GradeInside" />
        <Property name="MaximumSize" />
        <Property name="DomainBounds" />
      </PropertyGroup>
      <PropertyGroup label="Advanced" panel_visibility="advanced">
        <Property name="RadiusEdgeRatio" />
        <Property name="MinimumDihedralAngle" />
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Joint Network" />
        <RepresentationType view="RenderView" type="Surface With Edges" port="0" />
        <RepresentationType view="RenderView" type="Surface" port="1" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <!-- The volume's gmsh writer: File > Save Data offers "Gmsh MSH 4.1 volume (*.msh)" for the
       volume mesher's VolumeWithJointFaces (an unstructured grid; the joint mesh's writer,
       JointGmshWriter, takes polydata). -->
  <ProxyGroup name="writers">
    <WriterProxy name="JointVolumeGmshWriter" class="vtkJointVolumeGmshWriter" label="Gmsh MSH 4.1 volume">
      <Documentation short_help="Write a volume mesh with its joint faces as gmsh MSH 4.1."
        long_help="Writes the Joint Volume Mesher's VolumeWithJointFaces as a gmsh MSH 4.1 file: the tetrahedra in the physical group rock, each joint's triangles in a group joint_JointId.">
        Writes the VolumeWithJointFaces output of the Joint Volume Mesher (tetrahedra and joint
        triangles with JointId) as a gmsh MSH 4.1 ASCII file: every point one node, one surface
        entity and 2D physical group joint_JointId per joint holding its triangles (element tags
        1..F), one volume entity in the 3D physical group rock holding the tetrahedra.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <InputArrayDomain name="joint_ids" attribute_type="cell" number_of_components="1"/>
        <Documentation>The VolumeWithJointFaces output of the Joint Volume Mesher.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The .msh file to write.</Documentation>
      </StringVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <Property name="FileName" show="0"/>
        <WriterFactory extensions="msh" file_description="Gmsh MSH 4.1 volume"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
