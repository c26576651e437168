// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkMeshSegLegacyMetadata.h
 * @brief Private to vtkMeshSegLegacyInput (not wrapped): what follows an
 * array's data in a legacy VTK file, passed over as VTK 9.2's
 * vtkDataReader::ReadArray reads it: blanks, then an optional METADATA block
 * of component names and INFORMATION keys, up to a blank line.
 *
 * Refused: a run of 256 blanks, on which ReadArray re-reads the same window
 * forever; component names cut by the end of the file; a vector key whose
 * length is negative (VTK's reserve throws) or larger than the rest of the
 * file holds (it reserves it); a key value that fails to read while keys
 * remain, after which ReadInformation reads empty lines forever (its stream
 * failed, but not at its end).
 */
#ifndef vtkMeshSegLegacyMetadata_h
#define vtkMeshSegLegacyMetadata_h

#include <string>

class vtkMeshSegLegacyInput;

namespace vtkMeshSegLegacyMetadata
{
/// Passes over the blanks and metadata after the data of `what` (an array
/// of `components` components); false when refused or lost.
bool Skip(vtkMeshSegLegacyInput& input, const std::string& what, long long components);
}

#endif
