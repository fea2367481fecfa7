#pragma once
// Where a finished averaging window goes: the CSV and VTI files (io/field_files.hpp), the PNG
// maps (render/field_map.hpp), a test. The averager knows no file format.
#include "macromd/observe/field_window.hpp"

namespace macromd {

class FieldSink {
 public:
  virtual ~FieldSink() = default;
  virtual void write(const FieldWindow& window) = 0;
  // The run is over: complete any file that spans windows.
  virtual void finish() {}
};

}  // namespace macromd
