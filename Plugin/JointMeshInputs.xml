<?xml version="1.0"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!-- Server-manager proxies of the JointMesh network inputs: the reader of joint network files
     and the stochastic network source. Every default_values here equals the default of the
     class's constructor (vtkJointNetworkReader, vtkJointNetworkSource):
     Testing/Inputs/TestInputDefaults.cxx checks it. -->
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
        File, Open offers it for .fab, .dat and .csv files whose first line fits a network
        format (other .dat and .csv files are left to their readers); for a network .csv
        ParaView's CSV reader claims the file too, and ParaView asks which reader to use. In
        Python: JointNetworkReader(FileName=...). Bad input is an error naming the file and the
        line.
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
        <!-- Every extension the reader understands; CanReadFile reads the first line, so
             other .dat and .csv files go to their readers. ParaView lists no reader (a proxy
             with a ReaderFactory hint) in the Sources menu: File > Open is the way in. -->
        <ReaderFactory extensions="fab dat csv"
                       file_description="Joint network files (FracMan fab, dfnWorks polygons dat, network csv)" />
        <RepresentationType view="RenderView" type="Surface With Edges" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="JointNetworkSource" class="vtkJointNetworkSource" label="Joint Network Source">
      <Documentation
        short_help="Generates a stochastic joint network of any number of sets."
        long_help="Generates a stochastic joint (fracture) network of any number of sets in a box.">
        Generates joints of any number of sets: centres uniform in the domain box, orientations
        around each set's mean (uniform spread or Fisher), sizes from a size law, each joint
        clipped to the box. The sets are the rows of the Sets table (add or remove rows in the
        GUI); a set with Count 0 and P32 0 is unused. The defaults are the paper's 128-joint
        example (three sets). Output: one polygon cell per joint with the cell arrays JointId,
        SetId (the row, from 1), Size, DipDirection, Dip and Area, and the field array
        DomainBounds. Same RandomSeed, same network.
      </Documentation>
      <DoubleVectorProperty name="Sets" command="AddSet" clean_command="RemoveAllSets"
        repeat_command="1" number_of_elements_per_command="16" number_of_elements="48"
        default_values="43 0 0 30 10 0 1 1 1 2 0 0.5 2 0 6 1
                        43 0 120 60 10 0 1 1 1 2 0 0.5 2 0 6 1
                        42 0 240 80 10 0 1 1 1 2 0 0.5 2 0 6 1">
        <Documentation>
          The joint sets, one row (16 numbers) a set; in Python a flat list of 16 numbers a set
          (Sets=[...row 1..., ...row 2..., ...]). Columns:
          Count: number of joints (a whole number), used when P32 is 0; a set with Count 0 and
          P32 0 is unused.
          P32: intensity, clipped joint area per unit volume of the domain (1/length); above 0 it
          replaces Count (joints are added until the set's clipped area reaches P32 times the
          domain volume).
          MeanDipDirection: degrees clockwise from north (y); x is east, z up.
          MeanDip: degrees from horizontal, 0 to 90.
          Spread: the paper's uniform perturbation, dip direction and dip each drawn within plus
          or minus Spread degrees of the mean; used when Kappa is 0.
          Kappa: Fisher concentration; above 0 the poles are drawn from a Fisher distribution
          around the mean pole (63% of them within about 81/sqrt(Kappa) degrees).
          SizeLaw: 0 constant (Size); 1 uniform in [SizeMin, SizeMax]; 2 log-normal (ln size
          normal of mean SizeLogMean and standard deviation SizeLogStdDev, kept in [SizeMin,
          SizeMax]); 3 truncated power law (density proportional to size^-(SizeAlpha+1) on
          [SizeMin, SizeMax]). The size is a disk's radius (circumradius of its polygon) or a
          rectangle's half-length along strike.
          Size, SizeMin, SizeMax, SizeLogMean, SizeLogStdDev, SizeAlpha: the size law's
          parameters.
          Shape: 0 disk (a regular polygon of VertexCount vertices inscribed in the disk, an
          ellipse if AspectRatio is not 1); 1 rectangle.
          VertexCount: vertices of a disk's polygon, a whole number, at least 3 (6: the paper's
          hexagons).
          AspectRatio: extent along dip over extent along strike, above 0 (1: disks and squares).
          A bad value is an error naming the set and the column.
        </Documentation>
        <Hints>
          <ShowComponentLabels>
          <ComponentLabel component="0" label="Count" />
          <ComponentLabel component="1" label="P32" />
          <ComponentLabel component="2" label="MeanDipDirection" />
          <ComponentLabel component="3" label="MeanDip" />
          <ComponentLabel component="4" label="Spread" />
          <ComponentLabel component="5" label="Kappa" />
          <ComponentLabel component="6" label="SizeLaw (0 constant, 1 uniform, 2 log-normal, 3 power law)" />
          <ComponentLabel component="7" label="Size" />
          <ComponentLabel component="8" label="SizeMin" />
          <ComponentLabel component="9" label="SizeMax" />
          <ComponentLabel component="10" label="SizeLogMean" />
          <ComponentLabel component="11" label="SizeLogStdDev" />
          <ComponentLabel component="12" label="SizeAlpha" />
          <ComponentLabel component="13" label="Shape (0 disk, 1 rectangle)" />
          <ComponentLabel component="14" label="VertexCount" />
          <ComponentLabel component="15" label="AspectRatio" />
          </ShowComponentLabels>
          <AllowRestoreDefaults />
        </Hints>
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
      <IntVectorProperty name="TransmissivityModel" command="SetTransmissivityModel"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None" />
          <Entry value="1" text="Constant" />
          <Entry value="2" text="Log-normal" />
          <Entry value="3" text="Size-correlated (T = a r^b)" />
        </EnumerationDomain>
        <Documentation>
          Hydraulic properties of every joint, from a random stream of their own (the same
          RandomSeed gives the same values; the geometry does not depend on them). Other than
          None, the joints get the cell arrays Transmissivity (T, m^2/s), Aperture (e, m, by the
          cubic law T = rho g e^3 / (12 mu)) and Permeability (e^2 / 12, m^2). Constant: T =
          Transmissivity. Log-normal: ln T normal of mean TransmissivityLogMean and standard
          deviation TransmissivityLogStdDev. Size-correlated: T = a r^b with a =
          TransmissivityCoefficient, b = TransmissivityExponent, r the joint's Size (m).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Transmissivity" command="SetTransmissivity" number_of_elements="1"
                            default_values="1e-06">
        <Documentation>
          Constant model: the transmissivity T of every joint, m^2/s (> 0).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TransmissivityLogMean" command="SetTransmissivityLogMean" number_of_elements="1"
                            default_values="-13.815510557964274">
        <Documentation>
          Log-normal model: mean of ln T (T in m^2/s); the default is ln(1e-6).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TransmissivityLogStdDev" command="SetTransmissivityLogStdDev" number_of_elements="1"
                            default_values="1">
        <Documentation>
          Log-normal model: standard deviation of ln T (>= 0).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TransmissivityCoefficient" command="SetTransmissivityCoefficient" number_of_elements="1"
                            default_values="6.7e-09">
        <Documentation>
          Size-correlated model T = a r^b: the coefficient a (> 0; T in m^2/s, r in m). The default is dfnWorks' example.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TransmissivityExponent" command="SetTransmissivityExponent" number_of_elements="1"
                            default_values="1.4">
        <Documentation>
          Size-correlated model T = a r^b: the exponent b. The default is dfnWorks' example.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SetHydraulics" command="AddSetHydraulics"
        clean_command="RemoveAllSetHydraulics" repeat_command="1"
        number_of_elements_per_command="6" number_of_elements="0">
        <Documentation>
          Per-set hydraulic models, one row (6 numbers) a set: row k applies to set k (the k-th
          row of Sets) instead of TransmissivityModel and its parameters, which keep applying to
          the sets after the last row (no rows, the default: every set uses them). In Python a
          flat list of 6 numbers a row. Columns: Model (0 none, 1 constant, 2 log-normal, 3
          size-correlated T = a r^b), Transmissivity (constant T, m^2/s), LogMean and LogStdDev
          (of ln T, T in m^2/s), Coefficient a and Exponent b (T = a r^b, r the joint's Size in
          m); the aperture follows from the cubic law as for every set. A set with Model 0 among
          sets with a model gets NaN in the hydraulic arrays. More rows than sets is an error, as
          is a bad value (naming the set).
        </Documentation>
        <Hints>
          <ShowComponentLabels>
          <ComponentLabel component="0" label="Model (0 none, 1 constant, 2 log-normal, 3 T = a r^b)" />
          <ComponentLabel component="1" label="Transmissivity" />
          <ComponentLabel component="2" label="LogMean" />
          <ComponentLabel component="3" label="LogStdDev" />
          <ComponentLabel component="4" label="Coefficient" />
          <ComponentLabel component="5" label="Exponent" />
          </ShowComponentLabels>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FluidDensity" command="SetFluidDensity" number_of_elements="1"
                            default_values="998.2" panel_visibility="advanced">
        <Documentation>
          Cubic-law aperture: fluid density rho, kg/m^3 (> 0); the default is water at 20 C.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FluidViscosity" command="SetFluidViscosity" number_of_elements="1"
                            default_values="0.001002" panel_visibility="advanced">
        <Documentation>
          Cubic-law aperture: dynamic viscosity mu, Pa s (> 0); the default is water at 20 C.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Gravity" command="SetGravity" number_of_elements="1"
                            default_values="9.80665" panel_visibility="advanced">
        <Documentation>
          Cubic-law aperture: gravitational acceleration g, m/s^2 (> 0).
        </Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Joint sets (one row a set)">
        <Property name="Sets" />
      </PropertyGroup>
      <PropertyGroup label="Domain">
        <Property name="DomainBounds" />
        <Property name="RandomSeed" />
        <Property name="MaximumJointsPerSet" />
      </PropertyGroup>
      <PropertyGroup label="Hydraulic properties">
        <Property name="TransmissivityModel" />
        <Property name="Transmissivity" />
        <Property name="TransmissivityLogMean" />
        <Property name="TransmissivityLogStdDev" />
        <Property name="TransmissivityCoefficient" />
        <Property name="TransmissivityExponent" />
        <Property name="SetHydraulics" />
        <Property name="FluidDensity" />
        <Property name="FluidViscosity" />
        <Property name="Gravity" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Joint Network" />
        <RepresentationType view="RenderView" type="Surface With Edges" />
      </Hints>
    </SourceProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
