# SPDX-License-Identifier: GPL-3.0-or-later
# A plain VTK application (no ParaView) that meshes a joint network with the installed JointMesh:
#   cmake -S Examples/EmbedVTK -B build-embed -DCMAKE_PREFIX_PATH=<JointMesh install prefix>
#   cmake --build build-embed && build-embed/EmbedVTK Examples/Data/two_joints.vtp mesh.vtp
cmake_minimum_required(VERSION 3.16)
project(EmbedVTK LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(JointMesh 0.1 REQUIRED)                 # JointMesh::Filters (and the VTK it was built with)
find_package(VTK REQUIRED COMPONENTS IOXML)          # to read and write .vtp

add_executable(EmbedVTK EmbedVTK.cxx)
target_link_libraries(EmbedVTK PRIVATE JointMesh::Filters VTK::IOXML)
