// Pixel differences between two images (a report's frame or plot and its baseline).
#pragma once

#include <cstddef>

#include "render/image.hpp"

namespace biped9::report {

struct ImageDiff {
  bool same_size = false;
  std::size_t differing = 0;  // pixels with a channel differing by more than the tolerance
  int max_difference = 0;     // the largest channel difference, 0..255
  // Same size: `current` faded to light grey, differing pixels in red (brighter the larger the
  // difference); empty otherwise.
  render::Image image;
};

// Channel differences |current − baseline| ≤ tolerance (0..255) count as equal.
ImageDiff diff_images(const render::Image& current, const render::Image& baseline, int tolerance);

}  // namespace biped9::report
