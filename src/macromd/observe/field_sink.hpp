#pragma once
// Where a finished averaging window goes: the CSV and VTI files (io/field_files.hpp), the PNG
// maps (render/field_map.hpp), a test. The averager knows no file format.
#include "macromd/core/state_stream.hpp"
#include "macromd/observe/field_window.hpp"

namespace macromd {

class FieldSink {
 public:
  virtual ~FieldSink() = default;
  virtual void write(const FieldWindow& window) = 0;
  // The run is over: complete any file that spans windows.
  virtual void finish() {}
  // What a checkpoint keeps of a sink that writes across windows (a collection's entries).
  virtual void write_state(StateWriter& /*out*/) const {}
  virtual void read_state(StateReader& /*in*/) {}
};

}  // namespace macromd
