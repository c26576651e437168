// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSegSegmentColors
 * @brief   Colours for segment labels: a palette of 22 distinct colours and
 *          an indexed lookup table in which neighbouring segments never
 *          share a colour.
 *
 * The palette is Kenneth Kelly's set of colours of maximum contrast (1965)
 * without its white, black and grey (three of its colours replaced by
 * clearer ones), plus a teal, a magenta and a dark blue: grey is
 * left for what is in no segment (label -1), so that a segment never looks
 * unsegmented.
 *
 * BuildLookupTable gives each label of a cell or point array of a mesh a
 * palette colour and an annotation (its value). Label l gets colour
 * l mod 22 (so up to 22 segments all differ) unless a neighbouring segment
 * (sharing an edge of the mesh) already has it; then the first colour no
 * neighbour has. Neighbours differ whenever no segment has 22 neighbours or
 * more (then the colour fewest of them have). Labels below 0 are grey.
 * Used by `meshseg render --categorical`, the benchmark's contact sheet and
 * the ParaView plugin's colouring of SegmentId.
 *
 * @code
 * vtkNew<vtkLookupTable> lut;
 * vtkMeshSegSegmentColors::BuildLookupTable(mesh, mesh->GetCellData()->GetArray("SegmentId"), lut);
 * mapper->SetLookupTable(lut); mapper->UseLookupTableScalarRangeOn();
 * @endcode
 */
#ifndef vtkMeshSegSegmentColors_h
#define vtkMeshSegSegmentColors_h

#include "MeshSegFiltersModule.h" // for export macro
#include "vtkObject.h"

class vtkDataArray;
class vtkLookupTable;
class vtkPolyData;

class MESHSEGFILTERS_EXPORT vtkMeshSegSegmentColors : public vtkObject
{
public:
  static vtkMeshSegSegmentColors* New();
  vtkTypeMacro(vtkMeshSegSegmentColors, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The number of palette colours (22).
  static int GetNumberOfColors();
  /// Colour `index` of the palette (taken modulo the palette size), RGB in [0, 1].
  static void GetColor(int index, double rgb[3]);
  /// The colour of label -1 (in no segment): light grey.
  static void GetNoSegmentColor(double rgb[3]);

  /**
   * Makes `lut` an indexed lookup table with one annotated colour per
   * distinct label of `labels`, a one-component array of the cell data or
   * of the point data of `mesh` (values rounded to integers). Returns false
   * (and leaves `lut` untouched) when `labels` is in neither.
   */
  static bool BuildLookupTable(vtkPolyData* mesh, vtkDataArray* labels, vtkLookupTable* lut);

protected:
  vtkMeshSegSegmentColors() = default;
  ~vtkMeshSegSegmentColors() override = default;

private:
  vtkMeshSegSegmentColors(const vtkMeshSegSegmentColors&) = delete;
  void operator=(const vtkMeshSegSegmentColors&) = delete;
};

#endif
