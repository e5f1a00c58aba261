# SPDX-License-Identifier: GPL-3.0-or-later
# ParaView tests: pvpython (label "python"), pvbatch under MPI (label "python"), the GUI under
# Xvfb (label "gui"), and the example script. The plugin is loaded by path.
find_program(JOINTMESH_PVPYTHON pvpython HINTS "${ParaView_PREFIX_PATH}/bin")
find_program(JOINTMESH_PVBATCH pvbatch HINTS "${ParaView_PREFIX_PATH}/bin")
find_program(JOINTMESH_PARAVIEW paraview HINTS "${ParaView_PREFIX_PATH}/bin")
find_program(JOINTMESH_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(JOINTMESH_SYSTEM_PYTHON python3)
find_program(JOINTMESH_XVFB_RUN xvfb-run)
find_program(JOINTMESH_XVFB Xvfb)
find_package(MPI QUIET COMPONENTS C)

set(plugin "$<TARGET_FILE:JointMesh>")
set(out "${CMAKE_CURRENT_BINARY_DIR}/out")
set(common --plugin "${plugin}" --data "${JOINTMESH_CASES_DIR}" --out "${out}")
# The tests use OpenMP threads as the machine has them; they read no timing.

if(NOT JOINTMESH_PVPYTHON)
  message(STATUS "JointMesh: pvpython not found, no pvpython tests")
else()
  add_test(NAME Python.Plugin COMMAND "${JOINTMESH_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPlugin.py"
    ${common} --xml "${PROJECT_SOURCE_DIR}/Plugin/JointMesh.xml")
  # two_joints at E1's radius (0.1, the paper's); dfn128 at r = 0.2 instead of E1's 0.06 (8k
  # instead of 68k particles) to keep the suite fast.
  add_test(NAME Python.Mesher.two_joints
    COMMAND "${JOINTMESH_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestMesher.py" ${common} --case two_joints)
  add_test(NAME Python.Mesher.dfn128
    COMMAND "${JOINTMESH_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestMesher.py" ${common} --case dfn128
      --radius 0.2)
  set_tests_properties(Python.Plugin Python.Mesher.two_joints Python.Mesher.dfn128
    PROPERTIES LABELS python TIMEOUT 600)
  # The default method (Conforming): two_joints and three_orthogonal at E1's radius, dfn128 at r = 0.2 (suite time),
  # and the PorePy sample through JointNetworkReader, clipped to its domain.
  add_test(NAME Python.Conforming.two_joints
    COMMAND "${JOINTMESH_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestConforming.py" ${common} --case two_joints)
  add_test(NAME Python.Conforming.three_orthogonal
    COMMAND "${JOINTMESH_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestConforming.py" ${common}
      --case three_orthogonal)
  add_test(NAME Python.Conforming.dfn128
    COMMAND "${JOINTMESH_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestConforming.py" ${common} --case dfn128
      --radius 0.2)
  add_test(NAME Python.Conforming.porepy
    COMMAND "${JOINTMESH_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestConforming.py" ${common}
      --file "${JOINTMESH_TESTDATA_DIR}/porepy_benchmark_3d_case_3.csv" --clip 1)
  set_tests_properties(Python.Conforming.two_joints Python.Conforming.three_orthogonal
    Python.Conforming.dfn128 Python.Conforming.porepy
    PROPERTIES LABELS python TIMEOUT 600)
  # The size field (issue 12) through the proxy, both methods: By Joint Size on dfn128 (k = 2 for
  # Conforming, a radius per face for Paper), Uniform at r = 0.2.
  add_test(NAME Python.SizeField COMMAND "${JOINTMESH_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestSizeField.py" ${common})
  set_tests_properties(Python.SizeField PROPERTIES LABELS python TIMEOUT 600)
  # The resource guard through the plugin: dfn128 at r = 0.0005 refused at once with the estimate.
  add_test(NAME Python.ResourceGuard
    COMMAND "${JOINTMESH_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestResourceGuard.py" ${common})
  set_tests_properties(Python.ResourceGuard PROPERTIES LABELS python TIMEOUT 600)
  # The volume mesher (issue 14) on dfn128 in its box, saved as .vtu and read back (r = 0.2 for
  # the suite's time; the solver test Dfn128InItsBox meshes the default r = 0.06).
  if(JOINTMESH_WITH_VOLUME)
    add_test(NAME Python.Volume.dfn128
      COMMAND "${JOINTMESH_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestVolume.py" ${common})
    set_tests_properties(Python.Volume.dfn128 PROPERTIES LABELS python TIMEOUT 600)
  endif()
  # Joint Connectivity on dfn128 against a union-find over the splitter's intersections.
  add_test(NAME Python.Connectivity
    COMMAND "${JOINTMESH_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestConnectivity.py" ${common})
  set_tests_properties(Python.Connectivity PROPERTIES LABELS python TIMEOUT 600)
  # The .fab's Transmissivity on every triangle, both methods, against the file parsed in the test.
  add_test(NAME Python.Properties
    COMMAND "${JOINTMESH_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestProperties.py" ${common}
      --file "${JOINTMESH_TESTDATA_DIR}/porepy_example2.fab")
  set_tests_properties(Python.Properties PROPERTIES LABELS python TIMEOUT 600)
  # The gmsh writer through SaveData, read back with gmsh (python3-gmsh) when pvpython imports it.
  execute_process(COMMAND "${JOINTMESH_PVPYTHON}" -c "import gmsh" RESULT_VARIABLE pv_gmsh OUTPUT_QUIET ERROR_QUIET)
  if(pv_gmsh EQUAL 0)
    add_test(NAME Python.GmshWriter.two_joints
      COMMAND "${JOINTMESH_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestGmshWriter.py" ${common} --case two_joints)
    add_test(NAME Python.GmshWriter.dfn128
      COMMAND "${JOINTMESH_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestGmshWriter.py" ${common} --case dfn128
        --radius 0.2)
    set_tests_properties(Python.GmshWriter.two_joints Python.GmshWriter.dfn128
      PROPERTIES LABELS "python;outputs" TIMEOUT 600)
  else()
    message(STATUS "JointMesh: pvpython cannot import gmsh (python3-gmsh), no gmsh writer test")
  endif()
  # Issue 13's round trip: a .fab with properties in 2 sets, both methods, saved as .vtu, Exodus
  # (.e and .exo) and .msh, read back with VTK and gmsh (the gmsh part only where pvpython has it).
  if(pv_gmsh EQUAL 0)
    set(formats_gmsh 1)
  else()
    set(formats_gmsh 0)
  endif()
  add_test(NAME Python.Formats
    COMMAND "${JOINTMESH_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestFormats.py" ${common}
      --file "${JOINTMESH_TESTDATA_DIR}/two_sets_properties.fab" --gmsh ${formats_gmsh})
  set_tests_properties(Python.Formats PROPERTIES LABELS "python;outputs" TIMEOUT 600)
  # The volume saved for solvers (issue 14): Exodus II by ParaView's writer and .msh by the
  # plugin's volume writer, read back by VTK's Exodus reader and by gmsh (where pvpython has it).
  if(JOINTMESH_WITH_VOLUME)
    add_test(NAME Python.VolumeSave
      COMMAND "${JOINTMESH_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestVolumeSave.py" ${common}
        --gmsh ${formats_gmsh})
    set_tests_properties(Python.VolumeSave PROPERTIES LABELS "python;outputs" TIMEOUT 600)
  endif()
endif()

# Debian's pvbatch renders through X only (no EGL/OSMesa): the picture needs Xvfb, on a display
# Xvfb picks itself (RunOnXvfb.py; xvfb-run -a lost its display to a race now and then).
if(JOINTMESH_PVBATCH AND JOINTMESH_XVFB AND JOINTMESH_SYSTEM_PYTHON)
  add_test(NAME Python.Example
    COMMAND "${JOINTMESH_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/RunOnXvfb.py"
      "${JOINTMESH_PVBATCH}" "${PROJECT_SOURCE_DIR}/Examples/mesh_network.py"
      --plugin "${plugin}" "${JOINTMESH_CASES_DIR}/two_joints.vtp" "${out}/example")
  # xvfb-run -a and Xvfb -displayfd race for a free display when started at the same moment.
  # RUN_SERIAL: under CPU load from a parallel test pvbatch was seen to abort at its first window
  # ("bad X server connection") several times in a row; alone it takes ~4 s.
  set_tests_properties(Python.Example PROPERTIES LABELS python TIMEOUT 600 FIXTURES_SETUP example
    RESOURCE_LOCK xserver RUN_SERIAL TRUE)
  # The output files exist (md5sum fails on a missing file).
  add_test(NAME Python.ExampleOutputs COMMAND "${CMAKE_COMMAND}" -E md5sum
    "${out}/example/Mesh.vtp" "${out}/example/Nodes.vtp" "${out}/example/Intersections.vtp"
    "${out}/example/two_joints.png" "${out}/example/two_joints.title.txt")
  set_tests_properties(Python.ExampleOutputs PROPERTIES LABELS python FIXTURES_REQUIRED example)
  # The picture's title line (also written to <network>.title.txt): the network, the method, the
  # radius, the node and triangle counts and the quality figures, with numbers.
  add_test(NAME Python.ExampleTitle COMMAND "${JOINTMESH_SYSTEM_PYTHON}"
    "${CMAKE_CURRENT_SOURCE_DIR}/CheckExampleTitle.py" "${out}/example/two_joints.title.txt" two_joints)
  set_tests_properties(Python.ExampleTitle PROPERTIES LABELS python FIXTURES_REQUIRED example)
endif()

if(JOINTMESH_PVBATCH AND MPIEXEC_EXECUTABLE AND JOINTMESH_SYSTEM_PYTHON)
  add_test(NAME Python.MPI
    COMMAND "${JOINTMESH_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/RunMPI.py"
      --mpiexec "${MPIEXEC_EXECUTABLE}" --pvbatch "${JOINTMESH_PVBATCH}" ${common})
  set_tests_properties(Python.MPI PROPERTIES LABELS python TIMEOUT 900)
  # Issue 15: the Conforming method distributed over 1, 2 and 3 ranks (input all on rank 0,
  # round-robin, spatial slabs, Redistribute DataSet), the union of the .pvtp pieces by
  # GlobalNodeIds against the one-rank mesh, every rank's reduced report against one rank's.
  add_test(NAME Python.MPIConforming.dfn128
    COMMAND "${JOINTMESH_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/RunMPIConforming.py"
      --mpiexec "${MPIEXEC_EXECUTABLE}" --pvbatch "${JOINTMESH_PVBATCH}" ${common} --case dfn128 --radius 0.2)
  add_test(NAME Python.MPIConforming.hexagons
    COMMAND "${JOINTMESH_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/RunMPIConforming.py"
      --mpiexec "${MPIEXEC_EXECUTABLE}" --pvbatch "${JOINTMESH_PVBATCH}" ${common} --case hexagons:1800
      --radius 0.2)
  # A joint that fails on its owner rank only: every rank ends with the error, nothing output.
  add_test(NAME Python.MPIConforming.FailureOnOneRank
    COMMAND "${JOINTMESH_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/RunMPIConforming.py"
      --mpiexec "${MPIEXEC_EXECUTABLE}" --pvbatch "${JOINTMESH_PVBATCH}" ${common} --case dfn128 --radius 0.2
      --fail-joint 64)
  set_tests_properties(Python.MPIConforming.dfn128 Python.MPIConforming.hexagons
    Python.MPIConforming.FailureOnOneRank PROPERTIES LABELS python TIMEOUT 1800)
  # Issue 15: the Paper method on 1, 2 (twice, and with spatial input) and 3 ranks with a halo,
  # the union of the .pvtp pieces by GlobalNodeIds against the one-rank mesh, bit for bit.
  add_test(NAME Python.MPIPaper.dfn128
    COMMAND "${JOINTMESH_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/RunMPIPaper.py"
      --mpiexec "${MPIEXEC_EXECUTABLE}" --pvbatch "${JOINTMESH_PVBATCH}" ${common} --case dfn128)
  set_tests_properties(Python.MPIPaper.dfn128 PROPERTIES LABELS python TIMEOUT 1800)
  # Issue 15: pvserver on 2 ranks on a free localhost port, a pvpython client meshes and fetches.
  find_program(JOINTMESH_PVSERVER pvserver HINTS "${ParaView_PREFIX_PATH}/bin")
  if(JOINTMESH_PVSERVER AND JOINTMESH_PVPYTHON)
    add_test(NAME Python.ClientServer
      COMMAND "${JOINTMESH_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/RunClientServer.py"
        --mpiexec "${MPIEXEC_EXECUTABLE}" --pvserver "${JOINTMESH_PVSERVER}" --pvpython "${JOINTMESH_PVPYTHON}"
        ${common})
    set_tests_properties(Python.ClientServer PROPERTIES LABELS python TIMEOUT 900)
  endif()
else()
  message(STATUS "JointMesh: pvbatch or mpiexec not found, no MPI test")
endif()

# The help behind each proxy's "?" button: a page per filter, source, reader and writer naming
# all its properties, in the .qch the plugin embeds. Added even when the help is not built
# (JOINTMESH_PLUGIN_HELP OFF or its tools missing) so that it fails then, naming why.
if(JOINTMESH_SYSTEM_PYTHON)
  add_test(NAME GUI.HelpPages
    COMMAND "${JOINTMESH_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestHelpPages.py"
      --help-dir "${JOINTMESH_PLUGIN_HELP_DIR}"
      "${PROJECT_SOURCE_DIR}/Plugin/JointMesh.xml" "${PROJECT_SOURCE_DIR}/Plugin/JointMeshInputs.xml")
  set_tests_properties(GUI.HelpPages PROPERTIES LABELS gui TIMEOUT 60)
endif()

if(JOINTMESH_PARAVIEW AND JOINTMESH_XVFB AND JOINTMESH_SYSTEM_PYTHON)
  add_test(NAME GUI.Mesher
    COMMAND "${JOINTMESH_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/RunGUI.py"
      --paraview "${JOINTMESH_PARAVIEW}" --plugin "${plugin}"
      --network "${JOINTMESH_CASES_DIR}/two_joints.vtp" --out "${out}/gui")
  set_tests_properties(GUI.Mesher PROPERTIES LABELS gui TIMEOUT 600 RESOURCE_LOCK xserver)
else()
  message(STATUS "JointMesh: paraview or xvfb-run not found, no GUI test")
endif()
