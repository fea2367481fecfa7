#pragma once
// The VTK ImageData file of one field window, for ParaView (docs/fields.md):
//   <ImageData WholeExtent="0 nx 0 ny 0 nz" Origin="lo" Spacing="cell size">  (2D: nz = 0)
//     <FieldData>  TimeValue (Float64), step (Int64)
//     <CellData>   samples (Int64), valid (UInt8), every field column of the CSV as a Float64
//                  scalar by the same name, and `velocity` as a 3-component vector (z = 0 in
//                  2D) for glyphs and streamlines
// Cells in VTK's order, which is the CSV's: x fastest, then y, then z. Arrays are raw binary in
// <AppendedData encoding="raw">, each a UInt64 byte count and the values (header_type UInt64).
#include <string>

#include "macromd/observe/field_window.hpp"

namespace macromd {

[[nodiscard]] std::string format_field_vti(const FieldWindow& window);

}  // namespace macromd
