#pragma once
// Side-by-side panels: PNG images (each drawn by FrameRenderer at the same pixels per length
// unit, e.g. the last frame of every run of a sweep) placed left to right on a white strip,
// top-aligned, as the paper's multi-panel figures (Fig. 2, 4, 5).
#include <string>
#include <vector>

namespace macromd {

// PNG bytes of the strip. RunError naming the file when an image cannot be read.
[[nodiscard]] std::string compose_panels_png(const std::vector<std::string>& png_paths);

}  // namespace macromd
