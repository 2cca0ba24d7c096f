// image_file.h: an image written to a file whole (PNG through libpng, EXR through the codecs
// module), atomically: into a temporary beside the target, renamed into place, so the target is
// never partial or clobbered.
#pragma once

#include <string>

#include "image/pixel_view.h"

namespace dlls {

// A path's extension in lower case (".png").
std::string lowerExtension(const std::string &path);

// The format follows the extension (.png, .exr; any case); bits per channel 0 takes the
// format's own (PNG 8, EXR 32), else PNG 8 or 16, EXR 32. dotsPerInch > 0 is recorded
// (PNG pHYs, EXR its resolution), in [0, 1e6]. Throws Error (Unsupported, InvalidArgument, Io).
void writeImageFile(const std::string &path, const PixelView &view, int bitsPerChannel,
                    double dotsPerInch);

}  // namespace dlls
