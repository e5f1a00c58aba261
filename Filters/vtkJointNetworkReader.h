// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkJointNetworkReader
 * @brief   reads a joint (fracture) network file: FracMan .fab, dfnWorks polygons.dat, PorePy
 * CSV, the project's CSV or a disk CSV
 *
 * A thin wrapper around jointmesh::ReadNetworkFile (Solver/include/jointmesh/NetworkReaders.h):
 * the format is detected from the file's content (Format = AUTO) or forced.
 *
 * Output: a vtkPolyData with one polygon cell per joint, in file order, each with its own
 * points (shared vertices are not merged), and
 * - the Int32 cell arrays `JointId` and `SetId` (the names vtkJointParticleMesher reads);
 * - every per-joint property of the file as a double cell array of the same name (FracMan: the
 *   PROPERTIES by their names; disk CSV: `radius`, `dip_direction`, `dip` and further columns);
 * - field data: `DomainBounds` (6 doubles xmin, xmax, ymin, ymax, zmin, zmax) when the file has a
 *   domain box (PorePy CSV); vtkJointParticleMesher clips to it with ClipToDomain;
 *   `NetworkFormat` (string: the format read, e.g. "FracManFab"); for FracMan files `SetNames`
 *   (the SETS section, indexed by SetId: `SetNames[s]` is the name of set s, "" for an id
 *   without a name; ids above 100000 or below 0 are left out with a warning) and `Metadata`
 *   ("Key = value" of the FORMAT section).
 *
 * Bad input (malformed numbers, wrong vertex counts, a header count that disagrees with the
 * body, a FileName that is not a regular file or is above 1 GiB, a Format outside FormatType) is
 * an error naming the file and the line (or the property), and RequestData fails with
 * an empty output: a file is read completely or not at all. Remarks that do not stop the read
 * (e.g. a FracMan normal that disagrees with its polygon) are warnings; Info remarks (a skipped
 * ROCKBLOCK section, TESSFRACTURE triangles read as joints, with the cell array TessFractureId)
 * are plain text of the output window.
 *
 * Under MPI the whole network is piece 0; the other pieces are empty.
 *
 * @sa vtkJointNetworkSource vtkJointParticleMesher
 */
#ifndef vtkJointNetworkReader_h
#define vtkJointNetworkReader_h

#include "JointMeshFiltersModule.h"  // for export macro

#include <vtkPolyDataAlgorithm.h>

#include <string>  // for FileName

class JOINTMESHFILTERS_EXPORT vtkJointNetworkReader : public vtkPolyDataAlgorithm {
 public:
  static vtkJointNetworkReader* New();
  vtkTypeMacro(vtkJointNetworkReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The file formats; the values are those of jointmesh::NetworkFormat.
  enum FormatType {
    AUTO = 0,
    PROJECT_CSV = 1,
    POREPY_CSV = 2,
    DISK_CSV = 3,
    FRACMAN_FAB = 4,
    DFNWORKS_DAT = 5
  };

  ///@{
  /// The file to read.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// The format: AUTO (detect from the content, the default) or one of FormatType to force it.
  /// Another value is kept, and RequestData refuses it with an error naming Format.
  vtkSetMacro(Format, int);
  vtkGetMacro(Format, int);
  ///@}

  ///@{
  /// Disk CSV: vertices of the regular polygon that stands for each disk, 3 to 1000. Default 6
  /// (the paper's hexagons).
  vtkSetClampMacro(DiskVertexCount, int, 3, 1000);
  vtkGetMacro(DiskVertexCount, int);
  ///@}

  /// 1 when the content of `fileName` is one of the formats (jointmesh::DetectNetworkFormat,
  /// which reads only the first content lines), 0 otherwise. ParaView asks it before choosing
  /// this reader for a .fab or .dat file, so that other .dat files go to their own readers.
  virtual int CanReadFile(const char* fileName);

 protected:
  vtkJointNetworkReader();
  ~vtkJointNetworkReader() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
                         vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
                  vtkInformationVector* outputVector) override;

  std::string FileName;
  int Format;
  int DiskVertexCount;

 private:
  vtkJointNetworkReader(const vtkJointNetworkReader&) = delete;
  void operator=(const vtkJointNetworkReader&) = delete;
};

#endif
