#pragma once
// The image output of a run, one `[[output.image]]` of the scenario (docs/rendering.md): at
// its interval it draws the owned particles (FrameRenderer) to
// `<run dir>/images/frame_<step, 9 digits>.png`, and when the run is over it assembles the
// frames into `<run dir>/movie.mp4` if the ffmpeg program is installed.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "macromd/observe/observer.hpp"
#include "macromd/render/frame_renderer.hpp"
#include "macromd/scenario/scenario.hpp"

namespace macromd {

// The checked content of one image output.
struct ImageSettings {
  std::string color_by = "species";  // species, group, speed, kinetic_energy, potential_energy
  RenderSettings render;
  std::string title;  // before the step and time in the title line; empty: the scenario name
  bool highlight_tools = true;  // tools and fixed groups in grey whatever the colouring
  bool movie = true;
  int fps = 24;
  std::string directory = "images";  // frames folder in the run directory
  // The scenario's time unit tau in seconds ([units]): the title shows the time in SI too.
  // 0: reduced time only. Not an image option; the run sets it.
  double time_unit_si = 0.0;
};

// The title line: "<title>   step <n>   t = <reduced>", then "(<SI time>)" when the time unit is
// known, e.g. "squeeze   step 12000   t = 60 (19.75 µs)".
[[nodiscard]] std::string frame_title(const std::string& title, std::int64_t step, double time,
                                      double time_unit_si);

// Reads the options of an image output for a run in `dimension` (2 or 3) dimensions. Throws
// InputError at spec.origin.of(key) for an unknown key or colour quantity, a quantity not
// available yet (coordination), an unknown colour map, a size outside 16 ... 16384 pixels, a
// malformed view, view_direction, slice or range, a 3D-only key in 2D, and so on.
[[nodiscard]] ImageSettings read_image_settings(const OutputSpec& spec, int dimension);

template <int D>
class SnapshotObserver final : public Observer<D> {
 public:
  SnapshotObserver(std::int64_t interval, ImageSettings settings, std::string run_dir,
                   std::string scenario_name);

  // Colouring by species or group needs no energies or velocities.
  [[nodiscard]] bool needs_state() const override;
  // Writes this step's frame (creating the frames folder the first time). RunError naming the
  // file when it cannot be written.
  void observe(const System<D>& system, const StepInfo<D>& info) override;
  // Makes the movie from two or more frames when asked for and ffmpeg is on PATH; otherwise,
  // or when ffmpeg fails, says so in one line on stderr. Never throws for the movie.
  void finish(const System<D>& system) override;
  // The frames so far (by file name: a resumed run may name its directory differently).
  void write_state(StateWriter& out) const override;
  void read_state(StateReader& in, const System<D>& system) override;

  [[nodiscard]] const std::vector<std::string>& frames() const { return frames_; }
  [[nodiscard]] std::string frames_directory() const;
  // movie.mp4 for the default frames folder, else <directory>.mp4, in the run directory.
  [[nodiscard]] std::string movie_path() const;
  [[nodiscard]] const FrameRenderer& renderer() const { return renderer_; }
  // "frame_000001000.png"
  [[nodiscard]] static std::string frame_name(std::int64_t step);

 private:
  ImageSettings settings_;
  std::string run_dir_;
  std::string scenario_name_;
  FrameRenderer renderer_;
  std::vector<std::string> frames_;
  std::vector<double> value_;  // per-frame scratch, kept for its memory
  std::vector<ParticleStyle> style_;
  bool directory_made_ = false;
  bool finished_ = false;
};

// The observer for one `[[output.image]]`, its options checked (read_image_settings): the
// entry point for the run command.
template <int D>
[[nodiscard]] std::unique_ptr<Observer<D>> make_image_writer(const OutputSpec& spec,
                                                             const std::string& run_dir,
                                                             const std::string& scenario_name,
                                                             double time_unit_si = 0.0);

}  // namespace macromd
