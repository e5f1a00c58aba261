<?xml version="1.0"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!-- Server-manager proxies of the JointMesh network inputs: the reader of joint network files
     and the stochastic network source. Every default_values here equals the default of the
     class's constructor (vtkJointNetworkReader, vtkJointNetworkSource):
     Testing/Python/TestNetworkSource.py checks it. -->
<ServerManagerConfiguration>
  <ProxyGroup name="sources">

    <SourceProxy name="JointNetworkReader" class="vtkJointNetworkReader" label="Joint Network Reader">
      <Documentation
        short_help="Reads a joint (fracture) network file."
        long_help="Reads a joint network: FracMan .fab, dfnWorks polygons.dat, PorePy CSV, the project's CSV or a disk CSV.">
        Reads a joint (fracture) network file into one polygon cell per joint with the cell
        arrays JointId and SetId, every per-joint property of the file as a further cell array,
        and the domain box of the file (when it has one) as the field array DomainBounds, which
        Joint Particle Mesher uses for ClipToDomain. The format is detected from the content.
        Registered for .fab and .dat (a file whose first lines fit no network format is left to
        other readers); for a .csv file create the reader explicitly (Sources, Joint Network,
        Joint Network Reader, or JointNetworkReader(FileName=...) in Python), since ParaView's
        CSV reader claims .csv. Bad input is an error naming the file and the line.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0">
        <FileListDomain name="files" />
        <Documentation>The joint network file to read.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Format" command="SetFormat" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto" />
          <Entry value="1" text="Project CSV" />
          <Entry value="2" text="PorePy CSV" />
          <Entry value="3" text="Disk CSV" />
          <Entry value="4" text="FracMan FAB" />
          <Entry value="5" text="dfnWorks DAT" />
        </EnumerationDomain>
        <Documentation>
          The file format. Auto detects it from the content. Project CSV: a header line, then
          joint_id,set_id,x0,y0,z0,... a joint. PorePy CSV: an optional domain line
          xmin,ymin,zmin,xmax,ymax,zmax, then x0,y0,z0,... a polygon. Disk CSV:
          id,cx,cy,cz,radius,dip_direction,dip[,set] a disk (degrees; x east, y north, z up).
          FracMan FAB: the ASCII .fab format. dfnWorks DAT: polygons.dat.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DiskVertexCount" command="SetDiskVertexCount" number_of_elements="1"
                         default_values="6">
        <IntRangeDomain name="range" min="3" max="1000" />
        <Documentation>
          Disk CSV only: vertices of the regular polygon that stands for each disk (6: the
          paper's hexagons).
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="fab dat"
                       file_description="Joint network files (FracMan fab, dfnWorks polygons dat)" />
        <ShowInMenu category="Joint Network" />
        <RepresentationType view="RenderView" type="Surface With Edges" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="JointNetworkSource" class="vtkJointNetworkSource" label="Joint Network Source">
      <Documentation
        short_help="Generates a stochastic joint network of up to three sets."
        long_help="Generates a stochastic joint (fracture) network of up to three sets in a box.">
        Generates joints of up to three sets: centres uniform in the domain box, orientations
        around each set's mean (uniform spread or Fisher), sizes from a size law, each joint
        clipped to the box. Every per-set property has three values, one per set (columns: set
        1, 2, 3); a set with Count 0 and P32 0 is unused. The defaults are the paper's 128-joint
        example. Output: one polygon cell per joint with the cell arrays JointId, SetId, Size,
        DipDirection, Dip and Area, and the field array DomainBounds. Same RandomSeed, same
        network.
      </Documentation>
      <IntVectorProperty name="Count" command="SetCount" number_of_elements="3"
        default_values="43 43 42">
        <IntRangeDomain name="range" min="0 0 0" />
        <Documentation>Number of joints of each set (columns: set 1, 2, 3), used when its P32 is 0. A set with Count 0 and P32 0 is unused.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="P32" command="SetP32" number_of_elements="3"
        default_values="0 0 0">
        <DoubleRangeDomain name="range" min="0 0 0" />
        <Documentation>Intensity of each set: clipped joint area per unit volume of the domain (1/length). When above 0 it replaces Count: joints are added until the set's clipped area reaches P32 times the domain volume.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MeanDipDirection" command="SetMeanDipDirection" number_of_elements="3"
        default_values="0 120 240">
        <Documentation>Mean dip direction of each set, degrees clockwise from north (y); x is east, z up.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MeanDip" command="SetMeanDip" number_of_elements="3"
        default_values="30 60 80">
        <DoubleRangeDomain name="range" min="0 0 0" max="90 90 90" />
        <Documentation>Mean dip of each set, degrees from horizontal, 0 to 90.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Spread" command="SetSpread" number_of_elements="3"
        default_values="10 10 10">
        <DoubleRangeDomain name="range" min="0 0 0" />
        <Documentation>Uniform perturbation of each set (the paper's): dip direction and dip each drawn uniformly within plus or minus Spread degrees of the mean. Used when Kappa is 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Kappa" command="SetKappa" number_of_elements="3"
        default_values="0 0 0">
        <DoubleRangeDomain name="range" min="0 0 0" />
        <Documentation>Fisher concentration of each set. Above 0 the poles are drawn from a Fisher distribution of this concentration around the mean pole instead of the uniform spread (63% of the poles lie within about 81/sqrt(Kappa) degrees of the mean).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SizeLaw" command="SetSizeLaw" number_of_elements="3"
        default_values="1 1 1">
        <IntRangeDomain name="range" min="0 0 0" max="3 3 3" />
        <Documentation>Size law of each set: 0 constant (Size); 1 uniform in [SizeMin, SizeMax]; 2 log-normal (ln size normal of mean SizeLogMean and standard deviation SizeLogStdDev, kept in [SizeMin, SizeMax]); 3 truncated power law (density proportional to size^-(SizeAlpha+1) on [SizeMin, SizeMax]). The size is a disk's radius (circumradius of its polygon) or a rectangle's half-length along strike.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Size" command="SetSize" number_of_elements="3"
        default_values="1 1 1">
        <Documentation>Size of each set under the constant law (0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SizeMin" command="SetSizeMin" number_of_elements="3"
        default_values="1 1 1">
        <Documentation>Smallest size of each set (uniform, log-normal and power laws).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SizeMax" command="SetSizeMax" number_of_elements="3"
        default_values="2 2 2">
        <Documentation>Largest size of each set (uniform, log-normal and power laws).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SizeLogMean" command="SetSizeLogMean" number_of_elements="3"
        default_values="0 0 0">
        <Documentation>Log-normal law: mean of ln(size) of each set; the median size is exp(SizeLogMean).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SizeLogStdDev" command="SetSizeLogStdDev" number_of_elements="3"
        default_values="0.5 0.5 0.5">
        <DoubleRangeDomain name="range" min="0 0 0" />
        <Documentation>Log-normal law: standard deviation of ln(size) of each set.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SizeAlpha" command="SetSizeAlpha" number_of_elements="3"
        default_values="2 2 2">
        <Documentation>Truncated power law: exponent alpha (above 0) of each set.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Shape" command="SetShape" number_of_elements="3"
        default_values="0 0 0">
        <IntRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>Shape of each set's joints: 0 disk (a regular polygon of VertexCount vertices inscribed in the disk, an ellipse if AspectRatio is not 1); 1 rectangle.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="VertexCount" command="SetVertexCount" number_of_elements="3"
        default_values="6 6 6">
        <IntRangeDomain name="range" min="3 3 3" />
        <Documentation>Vertices of each set's disk polygons, at least 3 (6: the paper's hexagons).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AspectRatio" command="SetAspectRatio" number_of_elements="3"
        default_values="1 1 1">
        <Documentation>Extent along dip over extent along strike of each set's joints, above 0 (1: disks and squares).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DomainBounds" command="SetDomainBounds" number_of_elements="6"
                            default_values="0 10 0 10 0 10">
        <Documentation>
          The domain box (xmin, xmax, ymin, ymax, zmin, zmax): joint centres are uniform in it
          and the joints are clipped to it. It is output as the field array DomainBounds.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RandomSeed" command="SetRandomSeed" number_of_elements="1"
                         default_values="1">
        <IntRangeDomain name="range" min="0" />
        <Documentation>Seed of the random numbers: the same seed gives the same network.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumJointsPerSet" command="SetMaximumJointsPerSet"
                         number_of_elements="1" default_values="100000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" />
        <Documentation>
          Guard for P32 sets: a set that needs more joints than this is an error (never a silent
          stop).
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Sets (columns: set 1, 2, 3)">
        <Property name="Count" />
        <Property name="P32" />
      </PropertyGroup>
      <PropertyGroup label="Orientation">
        <Property name="MeanDipDirection" />
        <Property name="MeanDip" />
        <Property name="Spread" />
        <Property name="Kappa" />
      </PropertyGroup>
      <PropertyGroup label="Size">
        <Property name="SizeLaw" />
        <Property name="Size" />
        <Property name="SizeMin" />
        <Property name="SizeMax" />
        <Property name="SizeLogMean" />
        <Property name="SizeLogStdDev" />
        <Property name="SizeAlpha" />
      </PropertyGroup>
      <PropertyGroup label="Shape">
        <Property name="Shape" />
        <Property name="VertexCount" />
        <Property name="AspectRatio" />
      </PropertyGroup>
      <PropertyGroup label="Domain">
        <Property name="DomainBounds" />
        <Property name="RandomSeed" />
        <Property name="MaximumJointsPerSet" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Joint Network" />
        <RepresentationType view="RenderView" type="Surface With Edges" />
      </Hints>
    </SourceProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
